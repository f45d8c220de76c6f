#include "pulleys/sheave_mesh.hpp"

#include <Eigen/Core>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pushbelt {

double SheaveShape::face_z(double r) const { return -(r - inner_radius) * std::tan(wedge_angle); }

double SheaveShape::back_z() const { return face_z(outer_radius) - back_thickness; }

// The profile runs counter-clockwise in the (r, z) half-plane: down the bore, out along the back,
// up the rim, in along the cone face. Each profile edge swept between two angles is a planar quad.
TriangleMesh sheave_mesh(const SheaveShape& s, int segments) {
  if (segments < 3 || !(s.inner_radius >= 0) || !(s.outer_radius > s.inner_radius) || !(s.back_thickness > 0)) {
    throw std::invalid_argument("sheave_mesh: needs 0 <= inner < outer radius, back_thickness > 0, >= 3 segments");
  }
  const Eigen::Vector2d profile[4] = {
      {s.inner_radius, 0.0}, {s.inner_radius, s.back_z()}, {s.outer_radius, s.back_z()}, {s.outer_radius, s.face_z(s.outer_radius)}};
  TriangleMesh mesh;
  for (int k = 0; k < segments; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / segments;
    for (const auto& p : profile) mesh.vertices.emplace_back(p.x() * std::cos(angle), p.x() * std::sin(angle), p.y());
  }
  auto id = [&](int k, int j) { return (k % segments) * 4 + j; };
  for (int k = 0; k < segments; ++k) {
    for (int j = 0; j < 4; ++j) {
      const int a = id(k, j), b = id(k, (j + 1) % 4), c = id(k + 1, (j + 1) % 4), d = id(k + 1, j);
      mesh.triangles.push_back({a, c, b});
      mesh.triangles.push_back({a, d, c});
    }
  }
  return mesh;
}

}  // namespace pushbelt
