#include "contact/mesh.hpp"

#include <Eigen/Geometry>

#include <map>
#include <stdexcept>
#include <utility>

namespace pushbelt {

void TriangleMesh::append(const TriangleMesh& other) {
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

// Each triangle spans a tetrahedron with the origin; summing their signed volume, first and second
// moments gives those of the enclosed solid. For the tetrahedron (0, a, b, c) of volume v:
//   integral of x dV      = v (a + b + c) / 4
//   integral of x x^T dV  = v / 20 (a a^T + b b^T + c c^T + (a + b + c)(a + b + c)^T)
MassProperties mesh_mass_properties(const TriangleMesh& mesh, double density) {
  double volume = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  // Moments about a point near the mesh keep the sums well conditioned far from the origin.
  Eigen::Vector3d ref = Eigen::Vector3d::Zero();
  for (const auto& v : mesh.vertices) ref += v;
  if (!mesh.vertices.empty()) ref /= double(mesh.vertices.size());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]] - ref;
    const Eigen::Vector3d b = mesh.vertices[t[1]] - ref;
    const Eigen::Vector3d c = mesh.vertices[t[2]] - ref;
    const double v = a.dot(b.cross(c)) / 6.0;
    const Eigen::Vector3d s = a + b + c;
    volume += v;
    first += v * s / 4.0;
    second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  MassProperties m;
  m.volume = volume;
  m.mass = density * volume;
  if (volume == 0.0) return m;
  const Eigen::Vector3d com_rel = first / volume;
  m.center_of_mass = ref + com_rel;
  // Second moment about the centre of mass, then the inertia tensor I = tr(C) 1 - C.
  const Eigen::Matrix3d c_com = density * (second - volume * com_rel * com_rel.transpose());
  m.inertia = c_com.trace() * Eigen::Matrix3d::Identity() - c_com;
  return m;
}

bool is_closed(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (a == b) return false;
      if (++directed[{a, b}] > 1) return false;
    }
  }
  for (const auto& [edge, count] : directed) {
    if (!directed.count({edge.second, edge.first})) return false;
  }
  return !mesh.triangles.empty();
}

TriangleMesh lofted_sections(const std::vector<std::vector<Eigen::Vector3d>>& sections) {
  if (sections.size() < 2) throw std::invalid_argument("lofted_sections: at least 2 sections");
  const int n = static_cast<int>(sections.front().size());
  for (const auto& s : sections) {
    if (static_cast<int>(s.size()) != n || n < 3) throw std::invalid_argument("lofted_sections: loops must match, >= 3 points");
  }
  TriangleMesh m;
  for (const auto& s : sections) m.vertices.insert(m.vertices.end(), s.begin(), s.end());
  const int top = static_cast<int>(sections.size() - 1) * n;
  // Bottom cap faces away from the rest: reversed fan. Top cap: fan in loop order.
  for (int i = 1; i + 1 < n; ++i) {
    m.triangles.push_back({0, i + 1, i});
    m.triangles.push_back({top, top + i, top + i + 1});
  }
  for (int k = 0; k < top; k += n) {
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      m.triangles.push_back({k + i, k + j, k + n + j});
      m.triangles.push_back({k + i, k + n + j, k + n + i});
    }
  }
  return m;
}

TriangleMesh lofted_polygons(const std::vector<Eigen::Vector3d>& bottom, const std::vector<Eigen::Vector3d>& top) {
  return lofted_sections({bottom, top});
}

TriangleMesh extruded_polygon(const std::vector<Eigen::Vector3d>& outline, const Eigen::Vector3d& sweep) {
  std::vector<Eigen::Vector3d> top;
  for (const auto& p : outline) top.push_back(p + sweep);
  return lofted_polygons(outline, top);
}

}  // namespace pushbelt
