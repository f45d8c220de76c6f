#include "contact/ring_spline.hpp"

#include <cmath>

namespace pushbelt {

std::array<int, 4> spline_support(int j, int n) {
  if (j >= 1 && j + 2 < n) return {j - 1, j, j + 1, j + 2};  // away from the seam of the loop
  auto wrap = [n](int i) { return ((i % n) + n) % n; };
  return {wrap(j - 1), wrap(j), wrap(j + 1), wrap(j + 2)};
}

// Uniform Catmull-Rom: c(u) = 1/2 [(-u^3 + 2u^2 - u) P0 + (3u^3 - 5u^2 + 2) P1
//                                  + (-3u^3 + 4u^2 + u) P2 + (u^3 - u^2) P3].
std::array<double, 4> spline_weights(double u) {
  const double u2 = u * u, u3 = u2 * u;
  return {0.5 * (-u3 + 2 * u2 - u), 0.5 * (3 * u3 - 5 * u2 + 2), 0.5 * (-3 * u3 + 4 * u2 + u), 0.5 * (u3 - u2)};
}

std::array<double, 4> spline_weights_d1(double u) {
  const double u2 = u * u;
  return {0.5 * (-3 * u2 + 4 * u - 1), 0.5 * (9 * u2 - 10 * u), 0.5 * (-9 * u2 + 8 * u + 1), 0.5 * (3 * u2 - 2 * u)};
}

std::array<double, 4> spline_weights_d2(double u) {
  return {0.5 * (-6 * u + 4), 0.5 * (18 * u - 10), 0.5 * (-18 * u + 8), 0.5 * (6 * u - 2)};
}

SplinePoint spline_at(const Eigen::Vector3d* x, int n, int segment, double u) {
  SplinePoint sp;
  sp.segment = ((segment % n) + n) % n;
  sp.u = u;
  sp.support = spline_support(sp.segment, n);
  sp.weights = spline_weights(u);
  const auto d1 = spline_weights_d1(u);
  for (int m = 0; m < 4; ++m) {
    sp.position += sp.weights[m] * x[sp.support[m]];
    sp.tangent += d1[m] * x[sp.support[m]];
  }
  return sp;
}

// Newton on f(u) = (c(u) - p) . c'(u) = 0; when u leaves [0, 1] the walk continues in the
// neighbouring segment with u shifted by one. The hint of the last step is already converged,
// so a step or two track the motion; the returned point is the Taylor update of the last
// evaluation, exact to the square of the last (tiny) Newton step.
SplinePoint closest_on_spline(const Eigen::Vector3d* x, int n, const Eigen::Vector3d& p, int segment, double u, int max_steps) {
  int j = ((segment % n) + n) % n;
  Eigen::Vector3d c, c1, c2;
  double step = 0;
  for (int it = 0; it < max_steps; ++it) {
    const auto s = spline_support(j, n);
    const auto w = spline_weights(u), d1 = spline_weights_d1(u), d2 = spline_weights_d2(u);
    c = w[0] * x[s[0]] + w[1] * x[s[1]] + w[2] * x[s[2]] + w[3] * x[s[3]];
    c1 = d1[0] * x[s[0]] + d1[1] * x[s[1]] + d1[2] * x[s[2]] + d1[3] * x[s[3]];
    c2 = d2[0] * x[s[0]] + d2[1] * x[s[1]] + d2[2] * x[s[2]] + d2[3] * x[s[3]];
    const Eigen::Vector3d r = c - p;
    const double f = r.dot(c1);
    const double df = c1.squaredNorm() + r.dot(c2);
    step = df > 0 ? f / df : f / c1.squaredNorm();
    // Never more than one segment per Newton step.
    if (step > 1.0) step = 1.0;
    if (step < -1.0) step = -1.0;
    // |step| < 1e-4 leaves a position error of order step^2 times the segment: below 1e-10 m.
    const bool done = std::fabs(step) < 1e-4;
    if (done || it + 1 == max_steps) {
      // Stay in this segment for the Taylor update when it does not leave it.
      if (u - step >= 0.0 && u - step <= 1.0) {
        SplinePoint sp;
        sp.segment = j;
        sp.u = u - step;
        sp.support = s;
        sp.weights = spline_weights(sp.u);
        sp.position = c - step * c1;
        sp.tangent = c1 - step * c2;
        return sp;
      }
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
  return spline_at(x, n, j, u);
}

Eigen::Vector3d spline_velocity(const Eigen::Vector3d* v, const SplinePoint& sp) {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (int m = 0; m < 4; ++m) out += sp.weights[m] * v[sp.support[m]];
  return out;
}

}  // namespace pushbelt
