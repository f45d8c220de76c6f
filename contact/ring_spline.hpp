// Contact geometry on a ring layer: the closed chain of nodes read as a C1 cubic Hermite spline,
// so the layer is smooth where blocks and outer layers touch it. A polyline would put a sagitta of
// l^2 / (8 R), tens of micrometres, between the contact and the true arc.
//
// The tangent at node i is the Catmull-Rom one, (x[i+1] - x[i-1]) / 2, scaled by
// f_i = 4 tan(theta/4) / sin(theta) for the turn angle theta at that node: on a circle this is the
// tangent length that makes the cubic follow the arc (error of order theta^6 R instead of the
// plain Catmull-Rom 0.023 theta^4 R), on a straight line f = 1. The factors are frozen during a
// step, so the point is still a fixed linear combination of four nodes with weights that sum to
// one: forces spread with them conserve momentum.
//
// Partners are found by walking: a point keeps its segment and parameter from the last step and
// Newton's method moves it along the spline, crossing into neighbouring segments as needed.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>

namespace pushbelt {

// The four nodes that shape segment j (from node j to node j+1), as indices into the layer.
inline std::array<int, 4> spline_support(int segment, int nodes);

// Arc-correcting tangent factor at a node from its two neighbours (1 on a straight line).
double tangent_scale(const Eigen::Vector3d& before, const Eigen::Vector3d& at, const Eigen::Vector3d& after);
// The same from the unit directions of the chord into the node and the chord out of it (the DEM
// has them from its axial springs, so no square root is taken twice).
double tangent_scale_of_directions(const Eigen::Vector3d& into, const Eigen::Vector3d& out_of);

// Basis weights at u in [0, 1] for nodes j-1, j, j+1, j+2 with tangent factors f1 (node j) and f2
// (node j+1), and their first and second derivatives in u. With f1 = f2 = 1: Catmull-Rom.
inline std::array<double, 4> spline_weights(double u, double f1 = 1.0, double f2 = 1.0);
inline std::array<double, 4> spline_weights_d1(double u, double f1 = 1.0, double f2 = 1.0);
std::array<double, 4> spline_weights_d2(double u, double f1 = 1.0, double f2 = 1.0);

struct SplinePoint {
  int segment = 0;
  double u = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d tangent = Eigen::Vector3d::Zero();  // d(position)/du, not normalised
  std::array<int, 4> support{};
  std::array<double, 4> weights{};
};

// A layer: its nodes (count n) and the tangent factor of each (nullptr: all 1, Catmull-Rom).
struct SplineLayer {
  const Eigen::Vector3d* nodes = nullptr;
  const double* scale = nullptr;
  int n = 0;
};

// Evaluates the spline of a layer at (segment, u).
SplinePoint spline_at(const SplineLayer& layer, int segment, double u);

// The point of the layer closest to p, starting the walk at (segment, u). At most `max_steps`
// Newton steps; the result always lies on the spline.
inline SplinePoint closest_on_spline(const SplineLayer& layer, const Eigen::Vector3d& p, int segment, double u, int max_steps = 8);
// The same, written into `out`: a caller that keeps the points in an array takes them this way,
// field by field, instead of copying a returned one whole (the copy's wide loads stall on the
// narrower stores that wrote it).
inline void closest_on_spline(const SplineLayer& layer, const Eigen::Vector3d& p, int segment, double u, SplinePoint& out,
                              int max_steps = 8);

// Velocity of the spline point: the same weights applied to the node velocities.
inline Eigen::Vector3d spline_velocity(const Eigen::Vector3d* v, const SplinePoint& sp) {
  return sp.weights[0] * v[sp.support[0]] + sp.weights[1] * v[sp.support[1]] + sp.weights[2] * v[sp.support[2]] +
         sp.weights[3] * v[sp.support[3]];
}

// Definitions inline: every ring contact of every step walks its spline.
inline std::array<int, 4> spline_support(int j, int n) {
  if (j >= 1 && j + 2 < n) return {j - 1, j, j + 1, j + 2};  // away from the seam of the loop
  auto wrap = [n](int i) { return ((i % n) + n) % n; };
  return {wrap(j - 1), wrap(j), wrap(j + 1), wrap(j + 2)};
}

// Hermite form: c(u) = h00 P1 + h01 P2 + h10 m1 + h11 m2 with m1 = f1 (P2 - P0) / 2 and
// m2 = f2 (P3 - P1) / 2, written as weights on P0..P3.
inline std::array<double, 4> spline_weights(double u, double f1, double f2) {
  const double u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  return {-0.5 * f1 * h10, h00 - 0.5 * f2 * h11, h01 + 0.5 * f1 * h10, 0.5 * f2 * h11};
}

inline std::array<double, 4> spline_weights_d1(double u, double f1, double f2) {
  const double u2 = u * u;
  const double h00 = 6 * u2 - 6 * u, h10 = 3 * u2 - 4 * u + 1, h01 = -6 * u2 + 6 * u, h11 = 3 * u2 - 2 * u;
  return {-0.5 * f1 * h10, h00 - 0.5 * f2 * h11, h01 + 0.5 * f1 * h10, 0.5 * f2 * h11};
}

namespace spline_detail {

struct Factors {
  double f1 = 1, f2 = 1;
};
inline Factors factors(const SplineLayer& L, const std::array<int, 4>& s) {
  if (!L.scale) return {};
  return {L.scale[s[1]], L.scale[s[2]]};
}

}  // namespace spline_detail

// Gauss-Newton on f(u) = (c(u) - p) . c'(u) = 0 (the curvature term r . c'' is dropped: the hint
// is already close, so the step is tiny and the iteration converges all the same); when u leaves
// [0, 1] the walk continues in the neighbouring segment. The returned point and weights are the
// Taylor update of the last evaluation, exact to the square of the last (tiny) step.
inline void closest_on_spline(const SplineLayer& L, const Eigen::Vector3d& p, int segment, double u, SplinePoint& sp, int max_steps) {
  const Eigen::Vector3d* x = L.nodes;
  const int n = L.n;
  // A hint is a segment of the layer already; only one that is not (a new layer) needs the division.
  int j = segment >= 0 && segment < n ? segment : ((segment % n) + n) % n;
  for (int it = 0; it < max_steps; ++it) {
    const auto s = spline_support(j, n);
    const spline_detail::Factors fa = spline_detail::factors(L, s);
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
      sp.segment = j;
      sp.u = u - step;
      // Element by element: copied as a whole, the array went out as two 8-byte stores and back in
      // as one 16-byte load, which cannot take its data from them and waits for them to retire.
      for (int m = 0; m < 4; ++m) sp.support[m] = s[m];
      for (int m = 0; m < 4; ++m) sp.weights[m] = w[m] - step * d1[m];
      sp.position = c - step * c1;
      sp.tangent = c1;  // its change over the tiny step does not matter for a direction
      return;
    }
    u -= step;
    while (u > 1.0) {
      u -= 1.0;
      j = j + 1 == n ? 0 : j + 1;
    }
    while (u < 0.0) {
      u += 1.0;
      j = j == 0 ? n - 1 : j - 1;
    }
    if (done) break;
  }
  sp = spline_at(L, j, u);
}

inline SplinePoint closest_on_spline(const SplineLayer& L, const Eigen::Vector3d& p, int segment, double u, int max_steps) {
  SplinePoint sp;
  closest_on_spline(L, p, segment, u, sp, max_steps);
  return sp;
}

}  // namespace pushbelt
