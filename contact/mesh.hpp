// Closed triangle meshes and their mass properties (volume, centre of mass, inertia tensor) by the
// divergence theorem, exact for any closed, consistently outward-oriented polyhedron. Used for the
// block geometry (parametric or read from a mesh file), the sheave meshes and rendering.
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

namespace pushbelt {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside

  // Appends another mesh (its indices shifted).
  void append(const TriangleMesh& other);
};

struct MassProperties {
  double volume = 0;                                           // [m^3]
  double mass = 0;                                             // [kg]
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();    // [m], mesh frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();           // about the centre of mass, mesh axes [kg m^2]
};

// Mass properties of a closed mesh of uniform density. A mesh with inward-facing triangles gives a
// negative volume; an open mesh gives a meaningless result, so check is_closed() first.
MassProperties mesh_mass_properties(const TriangleMesh& mesh, double density);

// True when every edge is shared by exactly two triangles with opposite directions (a closed,
// consistently oriented surface).
bool is_closed(const TriangleMesh& mesh);

// Shell of a convex prism: the polygon `outline` (counter-clockwise seen from +axis direction,
// in the plane through `origin`) swept along `axis` by `length`. Used to build block and sheave
// meshes from extruded outlines.
TriangleMesh extruded_polygon(const std::vector<Eigen::Vector3d>& outline, const Eigen::Vector3d& sweep);

// A closed mesh from two polygons of the same vertex count (bottom and top loop, both
// counter-clockwise seen from outside the bottom), joined by quads: a "loft" of convex sections.
TriangleMesh lofted_polygons(const std::vector<Eigen::Vector3d>& bottom, const std::vector<Eigen::Vector3d>& top);
// The same through a stack of sections, each joined to the next by quads, capped at both ends.
TriangleMesh lofted_sections(const std::vector<std::vector<Eigen::Vector3d>>& sections);

}  // namespace pushbelt
