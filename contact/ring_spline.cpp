#include "contact/ring_spline.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace pushbelt {

// For turn angle theta between the unit chords a and b, f = 4 tan(theta/4) / sin(theta). With
// h = cos(theta/2) = sqrt((1 + cos theta) / 2), sin(theta) = 2 sin(theta/2) h and
// tan(theta/4) = sin(theta/2) / (1 + h), so f = 2 / (h (1 + h)): one square root of a sum near 2,
// exact to rounding at any small angle (no series needed), from the dot product alone.
double tangent_scale_of_directions(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double half_one_plus_c = 0.5 * (1.0 + a.dot(b));  // h^2
  return 2.0 / (std::sqrt(half_one_plus_c) + half_one_plus_c);
}

double tangent_scale(const Eigen::Vector3d& before, const Eigen::Vector3d& at, const Eigen::Vector3d& after) {
  const Eigen::Vector3d a = at - before, b = after - at;
  const double la = a.norm(), lb = b.norm();
  if (!(la * lb > 0)) return 1.0;
  return tangent_scale_of_directions(a / la, b / lb);
}

std::array<double, 4> spline_weights_d2(double u, double f1, double f2) {
  const double h00 = 12 * u - 6, h10 = 6 * u - 4, h01 = -12 * u + 6, h11 = 6 * u - 2;
  return {-0.5 * f1 * h10, h00 - 0.5 * f2 * h11, h01 + 0.5 * f1 * h10, 0.5 * f2 * h11};
}

SplinePoint spline_at(const SplineLayer& L, int segment, double u) {
  SplinePoint sp;
  sp.segment = ((segment % L.n) + L.n) % L.n;
  sp.u = u;
  sp.support = spline_support(sp.segment, L.n);
  const spline_detail::Factors f = spline_detail::factors(L, sp.support);
  sp.weights = spline_weights(u, f.f1, f.f2);
  const auto d1 = spline_weights_d1(u, f.f1, f.f2);
  for (int m = 0; m < 4; ++m) {
    sp.position += sp.weights[m] * L.nodes[sp.support[m]];
    sp.tangent += d1[m] * L.nodes[sp.support[m]];
  }
  return sp;
}

}  // namespace pushbelt
