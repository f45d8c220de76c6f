// The sheave face as a contact surface: the cone z = c + side r tan(beta) of a rigid sheave. This
// is the seam for deformable sheaves: a deflection field u(r, theta) of the face (tilt, dishing,
// Fourier modes in theta) adds to the cone's axial position and tilts its normal, so contact code
// asks only for the gap, normal and surface velocity at a point and never sees the cone itself.
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace pushbelt {

// A sheave face at one instant, in world coordinates.
struct SheaveFace {
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();  // axis position (x, y), direction +z
  double c = 0;              // axial offset of the cone: z = c + side r tan(beta)
  int side = +1;             // +1: the face bounds the groove on its +z side
  double tan_beta = 0, sin_beta = 0, cos_beta = 0;
  double omega = 0;          // shaft speed about +z [rad/s]
  double c_rate = 0;         // axial speed of the face (moveable sheave) [m/s]
  double outer_radius = 0;   // beyond it the face ends
};

struct SheaveContact {
  double gap = 0;                                      // distance from the face into the groove [m]; < 0 penetrates
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();    // unit, from the face into the groove (force on the block)
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // velocity of the face material at the point [m/s]
  double radius = 0;                                   // distance of the point from the axis [m]
  bool on_face = false;                                // radius within the face
};

// Gap, normal and face velocity for a point p. For the cone z = c + s r tan(b) the gap along the
// face normal is g = (s (c - z) + r tan b) cos b, growing into the groove, and the normal is
// n = sin(b) e_r - s cos(b) e_z (the sheaves push the block radially outward).
inline SheaveContact sheave_contact(const SheaveFace& f, const Eigen::Vector3d& p) {
  SheaveContact c;
  const double dx = p.x() - f.axis.x(), dy = p.y() - f.axis.y();
  const double r = std::sqrt(dx * dx + dy * dy);
  c.radius = r;
  c.on_face = r > 0 && r <= f.outer_radius;
  if (!(r > 0)) return c;
  const double ex = dx / r, ey = dy / r;
  c.gap = (f.side * (f.c - p.z()) + r * f.tan_beta) * f.cos_beta;
  c.normal = Eigen::Vector3d(f.sin_beta * ex, f.sin_beta * ey, -f.side * f.cos_beta);
  c.velocity = Eigen::Vector3d(-f.omega * dy, f.omega * dx, f.c_rate);
  return c;
}

}  // namespace pushbelt
