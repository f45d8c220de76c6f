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

namespace pushbelt {

// The four nodes that shape segment j (from node j to node j+1), as indices into the layer.
std::array<int, 4> spline_support(int segment, int nodes);

// Arc-correcting tangent factor at a node from its two neighbours (1 on a straight line).
double tangent_scale(const Eigen::Vector3d& before, const Eigen::Vector3d& at, const Eigen::Vector3d& after);

// Basis weights at u in [0, 1] for nodes j-1, j, j+1, j+2 with tangent factors f1 (node j) and f2
// (node j+1), and their first and second derivatives in u. With f1 = f2 = 1: Catmull-Rom.
std::array<double, 4> spline_weights(double u, double f1 = 1.0, double f2 = 1.0);
std::array<double, 4> spline_weights_d1(double u, double f1 = 1.0, double f2 = 1.0);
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
SplinePoint closest_on_spline(const SplineLayer& layer, const Eigen::Vector3d& p, int segment, double u, int max_steps = 8);

// Velocity of the spline point: the same weights applied to the node velocities.
inline Eigen::Vector3d spline_velocity(const Eigen::Vector3d* v, const SplinePoint& sp) {
  return sp.weights[0] * v[sp.support[0]] + sp.weights[1] * v[sp.support[1]] + sp.weights[2] * v[sp.support[2]] +
         sp.weights[3] * v[sp.support[3]];
}

}  // namespace pushbelt
