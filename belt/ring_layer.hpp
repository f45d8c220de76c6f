// Axial elasticity of a ring layer between two nodes: a linear spring EA / l0 on the elongation
// with a damper on its rate. A pure function, shared by the element-level simulator's ring stage
// and the tests that check a ring layer alone (capstan, wave speed).
#pragma once

#include <Eigen/Core>

namespace pushbelt {

struct SegmentForce {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit, from node a to node b
  double tension = 0;   // EA (l - l0) / l0 + c dl/dt [N]; the force on a is +tension * direction
  double rate = 0;      // dl/dt [m/s]
  double power = 0;     // damper dissipation c (dl/dt)^2 [W]
  double elastic = 0;   // EA / (2 l0) (l - l0)^2 [J]
};

inline SegmentForce segment_force(double EA, double rest_length, double damping, const Eigen::Vector3d& xa,
                                  const Eigen::Vector3d& xb, const Eigen::Vector3d& va, const Eigen::Vector3d& vb) {
  SegmentForce f;
  const Eigen::Vector3d dx = xb - xa;
  const double length = dx.norm();
  f.direction = dx / length;
  f.rate = f.direction.dot(vb - va);
  const double stretch = length - rest_length;
  f.tension = EA * stretch / rest_length + damping * f.rate;
  f.power = damping * f.rate * f.rate;
  f.elastic = 0.5 * EA / rest_length * stretch * stretch;
  return f;
}

}  // namespace pushbelt
