#include "contact/convex_piece.hpp"

#include <BulletCollision/CollisionShapes/btConeShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace pushbelt {
namespace {

// Bullet's length unit here: one micrometre (see the header).
constexpr double bullet_unit = 1e-6;  // [m]

btVector3 to_bullet(const Eigen::Vector3d& x) { return btVector3(x.x() / bullet_unit, x.y() / bullet_unit, x.z() / bullet_unit); }
Eigen::Vector3d from_bullet(const btVector3& x) { return Eigen::Vector3d(x.x(), x.y(), x.z()) * bullet_unit; }

btTransform bullet_pose(const Eigen::Matrix3d& r, const Eigen::Vector3d& t) {
  btMatrix3x3 basis(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2));
  return btTransform(basis, to_bullet(t));
}

}  // namespace

ConvexPiece make_convex_piece(const std::string& name, const TriangleMesh& mesh) {
  auto fail = [&](const std::string& what) { throw ConvexPieceError("piece '" + name + "' " + what); };
  if (mesh.triangles.size() < 4 || mesh.vertices.size() < 4) fail("has fewer than 4 triangles: not a solid");
  // The convexity check below compares every vertex with every face: bounded, so a hostile file
  // cannot make it run for hours.
  if (mesh.vertices.size() > max_piece_vertices) {
    fail("has " + std::to_string(mesh.vertices.size()) + " vertices, more than the " + std::to_string(max_piece_vertices) +
         " a convex piece may have (simplify it)");
  }
  if (!is_closed(mesh)) fail("is not a closed surface (some edge is not shared by exactly two triangles of opposite direction)");
  const double volume = mesh_mass_properties(mesh, 1.0).volume;
  if (!(volume > 0)) fail("encloses no positive volume (are its triangles inward-facing?)");

  ConvexPiece p;
  p.name = name;
  p.mesh = mesh;
  p.volume = volume;
  Eigen::Vector3d lo = mesh.vertices.front(), hi = lo;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double size = (hi - lo).maxCoeff();
  // The faces: triangles that lie in one plane make one face, its plane fitted to all of them (the
  // area-weighted normal, the mean offset of their corners). A sliver's own plane is not good
  // enough: a file's float32 corners (2 nm on a block) tilt a 40 um wide, 2 mm long triangle by
  // 5e-5 rad, and its plane then misses the face's far end by half a micrometre. Larger triangles
  // first, so they set the planes; a triangle joins a face when its corners lie within a quarter
  // of the tolerance of the face's plane and it faces the same way. Triangles with no area (a fan
  // over corners in a line) have no plane and are skipped.
  struct Group {
    Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero();  // area-weighted (twice the area)
    HullFace plane;
    Eigen::Vector3d corner_sum = Eigen::Vector3d::Zero();
    int corners = 0;
  };
  struct Triangle {
    Eigen::Vector3d n;  // twice the area along the normal
    std::size_t index;
  };
  std::vector<Triangle> by_area;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    const Eigen::Vector3d n = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    if (n.norm() > 1e-12 * size * size) by_area.push_back({n, i});
  }
  std::sort(by_area.begin(), by_area.end(), [](const Triangle& a, const Triangle& b) { return a.n.norm() > b.n.norm(); });
  const double join = 0.25 * (convex_tolerance + 1e-9 * size);
  std::vector<Group> groups;
  for (const auto& [n, i] : by_area) {
    const auto& t = mesh.triangles[i];
    const double area = n.norm();
    Group* home = nullptr;
    for (Group& g : groups) {
      if (g.plane.normal.dot(n) <= 0.99 * area) continue;
      bool in_plane = true;
      for (int k = 0; k < 3; ++k) in_plane = in_plane && std::fabs(g.plane.normal.dot(mesh.vertices[t[k]]) - g.plane.offset) <= join;
      if (in_plane) {
        home = &g;
        break;
      }
    }
    if (!home) {
      groups.emplace_back();
      home = &groups.back();
    }
    home->normal_sum += n;
    for (int k = 0; k < 3; ++k) home->corner_sum += mesh.vertices[t[k]];
    home->corners += 3;
    home->plane.normal = home->normal_sum.normalized();
    home->plane.offset = home->plane.normal.dot(home->corner_sum) / home->corners;
  }
  // Every face of a closed convex surface lies in a supporting plane: no vertex is in front of it.
  // A dent or a notch (an L-shaped piece) puts vertices in front of some face's plane. 10 nm of
  // tolerance forgives the rounding of a file's coordinates, a hundredth of a contact's
  // micrometre penetrations.
  for (const Group& g : groups) {
    double worst = 0;
    for (const Eigen::Vector3d& v : mesh.vertices) worst = std::max(worst, g.plane.normal.dot(v) - g.plane.offset);
    if (worst > convex_tolerance + 1e-9 * size) {
      char text[200];
      std::snprintf(text, sizeof text, "is not convex: a vertex stands %.3g mm in front of one of its faces (split it into convex pieces)",
                    worst * 1e3);
      fail(text);
    }
    p.faces.push_back(g.plane);
  }

  // Bullet's support mapping over the corners, built once.
  auto shape = std::make_shared<btConvexHullShape>();
  for (const Eigen::Vector3d& v : mesh.vertices) shape->addPoint(to_bullet(v), false);
  shape->recalcLocalAabb();
  shape->setMargin(0.0);
  p.shape = std::move(shape);
  return p;
}

Eigen::Vector3d support_point(const ConvexPiece& piece, const Eigen::Vector3d& direction) {
  return from_bullet(piece.shape->localGetSupportingVertexWithoutMargin(btVector3(direction.x(), direction.y(), direction.z())));
}

double plane_distance(const ConvexPiece& piece, const Eigen::Vector3d& point) {
  double d = -std::numeric_limits<double>::infinity();
  for (const HullFace& f : piece.faces) d = std::max(d, f.normal.dot(point) - f.offset);
  return d;
}

// Slab method over the face planes: the ray is inside every face's half-space between its latest
// entry and its earliest exit.
std::optional<double> ray_exit(const ConvexPiece& piece, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  double enter = 0.0, leave = std::numeric_limits<double>::infinity();
  for (const HullFace& f : piece.faces) {
    const double along = f.normal.dot(direction), beyond = f.normal.dot(origin) - f.offset;
    if (along == 0.0) {
      if (beyond > 0) return std::nullopt;  // parallel to the face and outside it
      continue;
    }
    const double t = -beyond / along;
    if (along > 0) {
      leave = std::min(leave, t);
    } else {
      enter = std::max(enter, t);
    }
  }
  if (!(leave >= enter) || !std::isfinite(leave)) return std::nullopt;
  return leave;
}

double signed_distance(const ConvexPiece& piece, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation,
                       const ConeSolid& cone) {
  // btConeShapeZ has its apex at +height/2 on its axis and opens towards -z; the solid of a face
  // that looks towards -z (side +1) opens towards +z, so it is the cone turned over.
  const double height = cone.depth / bullet_unit;
  btConeShapeZ solid(height / cone.tan_beta, height);
  solid.setMargin(0.0);
  btTransform at;
  at.setIdentity();
  if (cone.side > 0) {
    at.setBasis(btMatrix3x3(btQuaternion(btVector3(1, 0, 0), std::numbers::pi)));
    at.setOrigin(btVector3(0, 0, cone.z_apex / bullet_unit + 0.5 * height));
  } else {
    at.setOrigin(btVector3(0, 0, cone.z_apex / bullet_unit - 0.5 * height));
  }
  btGjkEpaSolver2::sResults r;
  const btTransform pose = bullet_pose(rotation, translation);
  const btVector3 guess(0, 0, cone.side > 0 ? 1.0 : -1.0);
  if (btGjkEpaSolver2::Distance(piece.shape.get(), pose, &solid, at, guess, r)) return r.distance * bullet_unit;
  if (btGjkEpaSolver2::Penetration(piece.shape.get(), pose, &solid, at, guess, r)) return -(r.witnesses[0] - r.witnesses[1]).norm() * bullet_unit;
  // A piece that touches the face along an edge, to rounding, is neither apart nor inside, and EPA
  // finds no polytope to expand. Drawn back from the face by 1 um, GJK measures the gap; the piece
  // stood that much less the draw along the face's normal (cos b of it) off the face.
  const double draw = 1e-6;
  const double cos_b = 1.0 / std::sqrt(1.0 + cone.tan_beta * cone.tan_beta);
  const btTransform drawn = bullet_pose(rotation, translation - Eigen::Vector3d(0, 0, cone.side * draw));
  if (btGjkEpaSolver2::Distance(piece.shape.get(), drawn, &solid, at, guess, r)) return r.distance * bullet_unit - draw * cos_b;
  throw ConvexPieceError("piece '" + piece.name + "': Bullet's GJK/EPA found neither a distance nor a depth against the sheave");
}

}  // namespace pushbelt
