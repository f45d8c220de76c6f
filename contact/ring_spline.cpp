#include "contact/ring_spline.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace pushbelt {

std::array<int, 4> spline_support(int j, int n) {
  if (j >= 1 && j + 2 < n) return {j - 1, j, j + 1, j + 2};  // away from the seam of the loop
  auto wrap = [n](int i) { return ((i % n) + n) % n; };
  return {wrap(j - 1), wrap(j), wrap(j + 1), wrap(j + 2)};
}

// For turn angle theta between the chords a and b: f = 4 tan(theta/4) / sin(theta), from
// sin and cos of theta by the half-angle formula twice; 1 + 3 theta^2 / 16 for tiny angles.
double tangent_scale(const Eigen::Vector3d& before, const Eigen::Vector3d& at, const Eigen::Vector3d& after) {
  const Eigen::Vector3d a = at - before, b = after - at;
  const double ab = a.norm() * b.norm();
  if (!(ab > 0)) return 1.0;
  const double s = a.cross(b).norm() / ab, c = a.dot(b) / ab;
  if (s < 1e-4 && c > 0) return 1.0 + 0.1875 * s * s;
  const double t2 = s / (1.0 + c);                       // tan(theta / 2)
  const double t4 = t2 / (1.0 + std::sqrt(1.0 + t2 * t2));  // tan(theta / 4)
  return 4.0 * t4 / s;
}

// Hermite form: c(u) = h00 P1 + h01 P2 + h10 m1 + h11 m2 with m1 = f1 (P2 - P0) / 2 and
// m2 = f2 (P3 - P1) / 2, written as weights on P0..P3.
std::array<double, 4> spline_weights(double u, double f1, double f2) {
  const double u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  return {-0.5 * f1 * h10, h00 - 0.5 * f2 * h11, h01 + 0.5 * f1 * h10, 0.5 * f2 * h11};
}

std::array<double, 4> spline_weights_d1(double u, double f1, double f2) {
  const double u2 = u * u;
  const double h00 = 6 * u2 - 6 * u, h10 = 3 * u2 - 4 * u + 1, h01 = -6 * u2 + 6 * u, h11 = 3 * u2 - 2 * u;
  return {-0.5 * f1 * h10, h00 - 0.5 * f2 * h11, h01 + 0.5 * f1 * h10, 0.5 * f2 * h11};
}

std::array<double, 4> spline_weights_d2(double u, double f1, double f2) {
  const double h00 = 12 * u - 6, h10 = 6 * u - 4, h01 = -12 * u + 6, h11 = 6 * u - 2;
  return {-0.5 * f1 * h10, h00 - 0.5 * f2 * h11, h01 + 0.5 * f1 * h10, 0.5 * f2 * h11};
}

namespace {

struct Factors {
  double f1 = 1, f2 = 1;
};
inline Factors factors(const SplineLayer& L, const std::array<int, 4>& s) {
  if (!L.scale) return {};
  return {L.scale[s[1]], L.scale[s[2]]};
}

}  // namespace

SplinePoint spline_at(const SplineLayer& L, int segment, double u) {
  SplinePoint sp;
  sp.segment = ((segment % L.n) + L.n) % L.n;
  sp.u = u;
  sp.support = spline_support(sp.segment, L.n);
  const Factors f = factors(L, sp.support);
  sp.weights = spline_weights(u, f.f1, f.f2);
  const auto d1 = spline_weights_d1(u, f.f1, f.f2);
  for (int m = 0; m < 4; ++m) {
    sp.position += sp.weights[m] * L.nodes[sp.support[m]];
    sp.tangent += d1[m] * L.nodes[sp.support[m]];
  }
  return sp;
}

// Gauss-Newton on f(u) = (c(u) - p) . c'(u) = 0 (the curvature term r . c'' is dropped: the hint
// is already close, so the step is tiny and the iteration converges all the same); when u leaves
// [0, 1] the walk continues in the neighbouring segment. The returned point and weights are the
// Taylor update of the last evaluation, exact to the square of the last (tiny) step.
SplinePoint closest_on_spline(const SplineLayer& L, const Eigen::Vector3d& p, int segment, double u, int max_steps) {
  const Eigen::Vector3d* x = L.nodes;
  const int n = L.n;
  int j = ((segment % n) + n) % n;
  for (int it = 0; it < max_steps; ++it) {
    const auto s = spline_support(j, n);
    const Factors fa = factors(L, s);
    const auto w = spline_weights(u, fa.f1, fa.f2), d1 = spline_weights_d1(u, fa.f1, fa.f2);
    const Eigen::Vector3d &x0 = x[s[0]], &x1 = x[s[1]], &x2 = x[s[2]], &x3 = x[s[3]];
    const Eigen::Vector3d c = w[0] * x0 + w[1] * x1 + w[2] * x2 + w[3] * x3;
    const Eigen::Vector3d c1 = d1[0] * x0 + d1[1] * x1 + d1[2] * x2 + d1[3] * x3;
    double step = (c - p).dot(c1) / c1.squaredNorm();
    // Never more than one segment per step.
    if (step > 1.0) step = 1.0;
    if (step < -1.0) step = -1.0;
    // |step| < 1e-4 leaves a position error of order step^2 times the segment: below 1e-10 m.
    const bool done = std::fabs(step) < 1e-4;
    if ((done || it + 1 == max_steps) && u - step >= 0.0 && u - step <= 1.0) {
      SplinePoint sp;
      sp.segment = j;
      sp.u = u - step;
      sp.support = s;
      for (int m = 0; m < 4; ++m) sp.weights[m] = w[m] - step * d1[m];
      sp.position = c - step * c1;
      sp.tangent = c1;  // its change over the tiny step does not matter for a direction
      return sp;
    }
    u -= step;
    while (u > 1.0) {
      u -= 1.0;
      j = (j + 1) % n;
    }
    while (u < 0.0) {
      u += 1.0;
      j = (j + n - 1) % n;
    }
    if (done) break;
  }
  return spline_at(L, j, u);
}

}  // namespace pushbelt
