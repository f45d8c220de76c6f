// A convex piece of a body's mesh, the unit Bullet's convex geometry works on: its mesh, its face
// planes for ray and inside tests in double precision, and a btConvexHullShape built once, for
// support points and GJK/EPA distances.
//
// Bullet runs here in its double-precision build (Debian's bullet-float64), and the GJK/EPA
// queries are posed in micrometres about the piece: Bullet's solvers stop at absolute tolerances
// of 1e-4 of their length unit, which in metres would be 100 um, a hundred times the penetrations
// of a block on a sheave. In micrometres they are 0.1 nm.
#pragma once

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "contact/mesh.hpp"

class btConvexHullShape;

namespace pushbelt {

// Why a mesh cannot be a convex piece (open, inverted, not convex, degenerate).
class ConvexPieceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct HullFace {
  Eigen::Vector3d normal;  // outward, unit
  double offset = 0;       // normal . x = offset on the face
};

struct ConvexPiece {
  std::string name;
  TriangleMesh mesh;                      // as given (closed, outward)
  std::vector<HullFace> faces;            // the plane of every face (its triangles in one plane, fitted together)
  double volume = 0;
  std::shared_ptr<const btConvexHullShape> shape;  // Bullet's hull, zero margin, micrometres
};

// Builds the piece from a closed, outward-oriented, convex mesh (no vertex further than
// convex_tolerance in front of any triangle's plane). Throws ConvexPieceError naming the piece and
// the fault.
inline constexpr double convex_tolerance = 1e-8;  // [m]
inline constexpr std::size_t max_piece_vertices = 20000;
ConvexPiece make_convex_piece(const std::string& name, const TriangleMesh& mesh);

// The corner of the hull farthest along `direction` (Bullet's support mapping).
Eigen::Vector3d support_point(const ConvexPiece& piece, const Eigen::Vector3d& direction);

// Signed distance from `point` to the hull's surface: negative inside (the depth), positive
// outside (an upper bound from the face planes; exact where one face is nearest).
double plane_distance(const ConvexPiece& piece, const Eigen::Vector3d& point);

// Where a ray from `origin` along unit `direction` leaves the hull: the distance along the ray, or
// nothing when the ray misses it. An origin outside is allowed (the ray's entry is then skipped).
std::optional<double> ray_exit(const ConvexPiece& piece, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction);

// The solid of one sheave of a groove: the region beyond its conical face, {s (z - z_apex) >= r tan b}
// in the pulley frame (r the distance from the z axis, s = +1 for the face that looks towards -z,
// i.e. the sheave on the +z side of the groove), cut off `depth` beyond the apex.
struct ConeSolid {
  double z_apex = 0;   // where the face's cone meets the axis [m]
  double tan_beta = 0;
  int side = +1;
  double depth = 0.1;  // axial size of the solid [m]: larger than any belt radius times tan b
};

// Signed distance between the piece (at `rotation`, `translation` in the pulley frame) and the cone
// solid, by Bullet's GJK (apart) or EPA (overlapping: minus the depth), in metres.
double signed_distance(const ConvexPiece& piece, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation,
                       const ConeSolid& cone);

}  // namespace pushbelt
