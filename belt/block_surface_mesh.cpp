#include "belt/block_surface_mesh.hpp"

#include <cmath>
#include <stdexcept>

namespace pushbelt {
namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// Inside or on the boundary of triangle abc (counter-clockwise), with a tolerance relative to its size.
bool in_closed_triangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                        double eps) {
  return cross2(a, b, p) >= -eps && cross2(b, c, p) >= -eps && cross2(c, a, p) >= -eps;
}

}  // namespace

std::vector<Eigen::Vector2d> block_outline(const BlockGeometry& g) {
  const double yb = g.bottom_y(), ys = g.saddle_height, yh = g.head_bottom_y(), yt = g.top_y();
  const double hb = g.flank_half_width(yb), h0 = g.flank_half_width(0.0), hs = g.flank_half_width(ys);
  const double n = 0.5 * g.neck_width, H = 0.5 * g.head_width;
  // Along the -z side from the bottom to the top, then back down the +z side.
  return {{yb, -hb}, {0.0, -h0}, {ys, -hs}, {ys, -n}, {yh, -n}, {yh, -H}, {yt, -H},
          {yt, H},   {yh, H},    {yh, n},   {ys, n},  {ys, hs}, {0.0, h0}, {yb, hb}};
}

std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<Eigen::Vector2d>& polygon) {
  std::vector<int> left(polygon.size());
  for (std::size_t i = 0; i < left.size(); ++i) left[i] = int(i);
  double size = 0;
  for (const auto& p : polygon) size = std::max(size, p.cwiseAbs().maxCoeff());
  const double eps = 1e-12 * size * size;
  std::vector<std::array<int, 3>> out;
  while (left.size() > 3) {
    bool clipped = false;
    const int m = int(left.size());
    for (int k = 0; k < m && !clipped; ++k) {
      const int ia = left[(k + m - 1) % m], ib = left[k], ic = left[(k + 1) % m];
      const Eigen::Vector2d &a = polygon[ia], &b = polygon[ib], &c = polygon[ic];
      if (cross2(a, b, c) <= eps) continue;  // reflex or straight: not an ear
      bool blocked = false;
      for (int j : left) {
        if (j == ia || j == ib || j == ic) continue;
        if (in_closed_triangle(polygon[j], a, b, c, eps)) {
          blocked = true;
          break;
        }
      }
      if (blocked) continue;
      out.push_back({ia, ib, ic});
      left.erase(left.begin() + k);
      clipped = true;
    }
    if (!clipped) throw std::invalid_argument("triangulate_polygon: not a simple counter-clockwise polygon");
  }
  if (cross2(polygon[left[0]], polygon[left[1]], polygon[left[2]]) > eps) out.push_back({left[0], left[1], left[2]});
  return out;
}

// Vertices: the outline at the back face (0..n-1), then on the front face (n..2n-1). The front
// face is two planes meeting at the rocking edge, so it is triangulated as the part below y = 0
// (the tapered quad) and the part above; the back face is one plane.
TriangleMesh block_surface_mesh(const BlockGeometry& g) {
  const std::vector<Eigen::Vector2d> outline = block_outline(g);
  const int n = static_cast<int>(outline.size());
  const int rock_minus = 1, rock_plus = n - 2;
  TriangleMesh mesh;
  for (const auto& p : outline) mesh.vertices.emplace_back(-g.thickness, p.x(), p.y());
  for (const auto& p : outline) mesh.vertices.emplace_back(g.front_x(p.x()), p.x(), p.y());

  for (const auto& t : triangulate_polygon(outline)) mesh.triangles.push_back({t[0], t[2], t[1]});  // faces -x

  auto add_front_piece = [&](const std::vector<int>& loop) {
    std::vector<Eigen::Vector2d> piece;
    for (int i : loop) piece.push_back(outline[i]);
    for (const auto& t : triangulate_polygon(piece)) mesh.triangles.push_back({n + loop[t[0]], n + loop[t[1]], n + loop[t[2]]});
  };
  add_front_piece({0, rock_minus, rock_plus, n - 1});
  std::vector<int> upper;
  for (int i = rock_minus; i <= rock_plus; ++i) upper.push_back(i);
  add_front_piece(upper);

  // Side walls: one planar quad per outline edge, back to front.
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh.triangles.push_back({i, j, n + j});
    mesh.triangles.push_back({i, n + j, n + i});
  }
  return mesh;
}

}  // namespace pushbelt
