// Contact geometry on a ring layer: the closed chain of nodes read as a uniform Catmull-Rom
// spline, so the layer is smooth (C1) where blocks and outer layers touch it. A polyline would
// put a sagitta of l^2 / (8 R), tens of micrometres, between the contact and the true arc; the
// spline's error on a circle is 0.023 theta^4 R between nodes (theta the node spacing angle).
//
// Partners are found by walking: a point keeps its segment and parameter from the last step and
// Newton's method moves it along the spline, crossing into neighbouring segments as needed.
#pragma once

#include <Eigen/Core>

#include <array>

namespace pushbelt {

// The four nodes that shape segment j (from node j to node j+1), as indices into the layer.
std::array<int, 4> spline_support(int segment, int nodes);

// Catmull-Rom basis weights at u in [0, 1] for nodes j-1, j, j+1, j+2 (they sum to one, so forces
// spread with them conserve momentum), and their first and second derivatives.
std::array<double, 4> spline_weights(double u);
std::array<double, 4> spline_weights_d1(double u);
std::array<double, 4> spline_weights_d2(double u);

struct SplinePoint {
  int segment = 0;
  double u = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d tangent = Eigen::Vector3d::Zero();  // d(position)/du, not normalised
  std::array<int, 4> support{};
  std::array<double, 4> weights{};
};

// Evaluates the spline of a layer (nodes: pointer to its first node, count n) at (segment, u).
SplinePoint spline_at(const Eigen::Vector3d* nodes, int n, int segment, double u);

// The point of the layer closest to p, starting the walk at (segment, u). At most `max_steps`
// Newton steps; the result always lies on the spline.
SplinePoint closest_on_spline(const Eigen::Vector3d* nodes, int n, const Eigen::Vector3d& p, int segment, double u,
                              int max_steps = 8);

// Velocity of the spline point: the same weights applied to the node velocities.
Eigen::Vector3d spline_velocity(const Eigen::Vector3d* node_velocities, const SplinePoint& sp);

}  // namespace pushbelt
