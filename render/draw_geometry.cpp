#include "render/draw_geometry.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace pushbelt {
namespace {

DrawVertex vertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n, const std::array<float, 4>& c) {
  return {{float(p.x()), float(p.y()), float(p.z())}, {float(n.x()), float(n.y()), float(n.z())}, {c[0], c[1], c[2], c[3]}};
}

constexpr std::array<float, 4> white = {1, 1, 1, 1};

}  // namespace

std::array<float, 4> linear_rgba(const Rgb& c, double alpha) {
  return {float(srgb_to_linear(c.r)), float(srgb_to_linear(c.g)), float(srgb_to_linear(c.b)), float(alpha)};
}

std::vector<DrawVertex> shaded_triangles(const TriangleMesh& mesh, double crease_angle) {
  const std::size_t nt = mesh.triangles.size();
  std::vector<Eigen::Vector3d> face_normal(nt);  // length: twice the area
  std::vector<std::vector<int>> around(mesh.vertices.size());
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangles[t];
    face_normal[t] = (mesh.vertices[tri[1]] - mesh.vertices[tri[0]]).cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]]);
    for (int k = 0; k < 3; ++k) around[tri[k]].push_back(int(t));
  }
  const double cos_crease = std::cos(crease_angle);
  std::vector<DrawVertex> out;
  out.reserve(3 * nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const Eigen::Vector3d own = face_normal[t].normalized();
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles[t][k];
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int other : around[v]) {
        if (face_normal[other].normalized().dot(own) >= cos_crease) sum += face_normal[other];
      }
      out.push_back(vertex(mesh.vertices[v], sum.norm() > 0 ? sum.normalized() : own, white));
    }
  }
  return out;
}

// Each node gets a frame: tangent from its neighbours, `across` made normal to it, and the radial
// direction tangent x across (outward for a loop running counter-clockwise about `across`).
std::vector<DrawVertex> band_triangles_from_colours(const RingLayer& ring, const std::vector<std::array<float, 4>>& colours) {
  const int n = static_cast<int>(ring.nodes.size());
  std::vector<DrawVertex> out;
  if (n < 3) return out;
  std::vector<Eigen::Vector3d> radial(n), across(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d t = (ring.nodes[(i + 1) % n] - ring.nodes[(i + n - 1) % n]).normalized();
    across[i] = (ring.across - ring.across.dot(t) * t).normalized();
    radial[i] = t.cross(across[i]);
  }
  // Drawn a little thinner than they are, so the seams between stacked layers show as fine dark
  // lines instead of one flush surface.
  const double hw = 0.5 * ring.width, ht = 0.5 * 0.85 * ring.thickness;
  // The four faces of the band: outer, +across edge, inner, -across edge (corner signs, normal).
  struct Face {
    double r0, a0, r1, a1;  // corner 0 and corner 1 of the section, in (radial, across) half-sizes
    double nr, na;          // face normal in (radial, across)
  };
  const Face faces[4] = {{1, -1, 1, 1, 1, 0}, {1, 1, -1, 1, 0, 1}, {-1, 1, -1, -1, -1, 0}, {-1, -1, 1, -1, 0, -1}};
  out.reserve(std::size_t(n) * 4 * 6);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    for (const Face& f : faces) {
      auto corner = [&](int k, double r, double a) { return Eigen::Vector3d(ring.nodes[k] + r * ht * radial[k] + a * hw * across[k]); };
      auto normal = [&](int k) { return Eigen::Vector3d(f.nr * radial[k] + f.na * across[k]); };
      const Eigen::Vector3d p0 = corner(i, f.r0, f.a0), p1 = corner(i, f.r1, f.a1);
      const Eigen::Vector3d q0 = corner(j, f.r0, f.a0), q1 = corner(j, f.r1, f.a1);
      // Counter-clockwise seen from outside the band.
      out.push_back(vertex(p0, normal(i), colours[i]));
      out.push_back(vertex(q0, normal(j), colours[j]));
      out.push_back(vertex(q1, normal(j), colours[j]));
      out.push_back(vertex(p0, normal(i), colours[i]));
      out.push_back(vertex(q1, normal(j), colours[j]));
      out.push_back(vertex(p1, normal(i), colours[i]));
    }
  }
  return out;
}

TriangleMesh cylinder_mesh(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, int segments) {
  const Eigen::Vector3d axis = (b - a).normalized();
  const Eigen::Vector3d u = axis.unitOrthogonal(), w = axis.cross(u);
  std::vector<Eigen::Vector3d> bottom;
  for (int k = 0; k < segments; ++k) {
    const double ang = 2 * M_PI * k / segments;
    bottom.push_back(a + radius * (std::cos(ang) * u + std::sin(ang) * w));
  }
  return extruded_polygon(bottom, b - a);
}

void append_rect(std::vector<OverlayVertex>& out, double x0, double y0, double x1, double y1, const Rgb& c, double alpha) {
  const OverlayVertex v[4] = {{float(x0), float(y0), {float(c.r), float(c.g), float(c.b), float(alpha)}},
                              {float(x1), float(y0), {float(c.r), float(c.g), float(c.b), float(alpha)}},
                              {float(x1), float(y1), {float(c.r), float(c.g), float(c.b), float(alpha)}},
                              {float(x0), float(y1), {float(c.r), float(c.g), float(c.b), float(alpha)}}};
  for (int k : {0, 1, 2, 0, 2, 3}) out.push_back(v[k]);
}

void append_gradient_rect(std::vector<OverlayVertex>& out, double x0, double y0, double x1, double y1, const Rgb& top,
                          const Rgb& bottom) {
  const OverlayVertex v[4] = {{float(x0), float(y0), {float(top.r), float(top.g), float(top.b), 1}},
                              {float(x1), float(y0), {float(top.r), float(top.g), float(top.b), 1}},
                              {float(x1), float(y1), {float(bottom.r), float(bottom.g), float(bottom.b), 1}},
                              {float(x0), float(y1), {float(bottom.r), float(bottom.g), float(bottom.b), 1}}};
  for (int k : {0, 1, 2, 0, 2, 3}) out.push_back(v[k]);
}

void append_strokes(std::vector<OverlayVertex>& out, const TextStrokes& text, const Rgb& c) {
  const float col[4] = {float(c.r), float(c.g), float(c.b), 1.0f};
  const double h = 0.5 * text.line_width;
  auto push = [&](const Eigen::Vector2d& p) { out.push_back({float(p.x()), float(p.y()), {col[0], col[1], col[2], col[3]}}); };
  constexpr int disc_sides = 10;
  for (const Stroke& s : text.strokes) {
    for (std::size_t i = 0; i + 1 < s.size(); ++i) {
      const Eigen::Vector2d d = s[i + 1] - s[i];
      if (d.norm() == 0) continue;
      const Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()).normalized() * h;
      const Eigen::Vector2d a0 = s[i] + n, a1 = s[i + 1] + n, b1 = s[i + 1] - n, b0 = s[i] - n;
      for (const Eigen::Vector2d* p : {&a0, &a1, &b1, &a0, &b1, &b0}) push(*p);
    }
    for (const Eigen::Vector2d& p : s) {
      for (int k = 0; k < disc_sides; ++k) {
        const double a0 = 2 * M_PI * k / disc_sides, a1 = 2 * M_PI * (k + 1) / disc_sides;
        push(p);
        push(p + h * Eigen::Vector2d(std::cos(a0), std::sin(a0)));
        push(p + h * Eigen::Vector2d(std::cos(a1), std::sin(a1)));
      }
    }
  }
}

}  // namespace pushbelt
