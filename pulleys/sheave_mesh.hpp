// Sheave bodies as closed triangle meshes: a disc whose inner side is the cone the belt runs on.
// Used for the sheave mesh files and for drawing; the contact code works with the exact cone.
#pragma once

#include "contact/mesh.hpp"

namespace pushbelt {

// One sheave in its own frame: axis along z, the conical face looking along +z and passing
// z = 0 at the inner radius; the face recedes by tan(wedge_angle) per metre of radius (the groove
// widens outward) and the body lies behind it, back_thickness thick at the outer radius.
struct SheaveShape {
  double inner_radius = 0;    // hub bore [m]
  double outer_radius = 0;    // rim [m]
  double wedge_angle = 0;     // beta, face half-angle [rad]
  double back_thickness = 0;  // body behind the face at the rim [m]

  // Axial position of the face at radius r (negative: behind the face at the inner radius) [m].
  double face_z(double r) const;
  // Axial position of the flat back of the body [m].
  double back_z() const;
};

// The sheave revolved from its (r, z) profile in `segments` steps: closed, outward-oriented. Its
// volume is that of the true solid times (segments / 2 pi) sin(2 pi / segments) (cross-sections are
// regular polygons inscribed in the circles).
TriangleMesh sheave_mesh(const SheaveShape& shape, int segments = 120);

}  // namespace pushbelt
