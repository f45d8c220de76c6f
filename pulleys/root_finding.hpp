// Scalar root finding and maximisation for the reduced models: the shooting problems of the belt
// models (onset of the active arc, entry sliding speed), tension levels that match a clamping
// force, and stationary points of the slip dynamics all reduce to one monotone scalar equation.
// Brent's method keeps the robustness of bisection and converges superlinearly on smooth
// functions, so these nested solves stay in milliseconds.
#pragma once

#include <functional>
#include <optional>

namespace pushbelt {

struct RootOptions {
  double x_tolerance = 1e-14;  // absolute, added to a relative 4 eps |x|
  int max_iterations = 200;
};

// A root of f in [a, b] when f(a) and f(b) differ in sign (or one is zero); nullopt otherwise.
// Any root in the interval is returned; for a monotone f it is the root.
std::optional<double> find_root(const std::function<double(double)>& f, double a, double b, RootOptions options = {});

// The same with the end values already known (saves two evaluations in nested solves).
std::optional<double> find_root(const std::function<double(double)>& f, double a, double fa, double b, double fb,
                                RootOptions options = {});

// Location of the maximum of a unimodal f on [a, b] by golden-section search, to x_tolerance.
double golden_section_max(const std::function<double(double)>& f, double a, double b, double x_tolerance, int max_iterations = 200);

}  // namespace pushbelt
