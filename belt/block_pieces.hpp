// The block as named convex pieces: what `belt.block.contact: mesh` takes its contact geometry
// from, and what `pushbelt mesh --part block-pieces` writes for a researcher to edit in a CAD tool.
//
// A piece's name says what it touches:
//   flank_pz*, flank_mz*  the flank on the +z / -z side of the block (geometry frame): it touches
//                         the sheave on that side; its top is the saddle the ring pack sits on;
//   head*                 the head: its underside holds the outer ring layer in, its front face
//                         pushes the next block in the strands;
//   anything else         structure: it counts for the mass and the front and back faces.
// The rocking edge is where the mesh puts it: the ridge between the front face's flat part and its
// taper, found as the pieces' support point in the direction halfway between the two.
//
// The reference block (the belt.block.* keys) splits into four pieces: the two flanks
// (from the neck out to the flank, bottom to saddle), the neck (the column between them, from the
// bottom to the head) and the head. Their union is block_mesh's solid.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "belt/block_geometry.hpp"
#include "contact/convex_piece.hpp"
#include "contact/mesh_io.hpp"

namespace pushbelt {

// Variants of the reference block that `pushbelt mesh` offers.
struct BlockPieceShape {
  // Flank crowned over its height: an arc of this radius across the flank, touching the flat flank
  // at the crown height and receding from it above and below. 0: flat.
  double flank_crown_radius = 0;  // [m]
  double flank_crown_height = std::numeric_limits<double>::quiet_NaN();  // geometry y of the crown's top [m]; NaN: the flank's mid-height
  int crown_facets = 24;          // flat facets over the flank's height of a crowned flank
  // The rocking edge moved radially (outward > 0): the front face is flat above it and tapers
  // below it, down to the same bottom thickness.
  double rocking_edge_shift = 0;  // [m]
  // The rocking edge rounded: an arc of this radius tangent to the flat front face and to the
  // taper, in edge_facets flat facets (16 over the reference taper keep every facet corner 0.3 um
  // inside its neighbours' planes at 5 mm, well beyond the float32 rounding of a file read back).
  // 0: sharp.
  double rocking_edge_radius = 0;  // [m]
  int edge_facets = 16;
};

// The reference block's pieces, closed and convex, in the block's geometry frame (metres). A
// saddle crown of the geometry (saddle_crown_radius: a cylinder about the running axis whose top
// line lies under the pack centre at the saddle height) is cut into the flank pieces' tops: each
// flank piece ends where the crown's lower end meets it, and a piece of its own name
// (flank_pz_saddle, flank_mz_saddle) carries the crown in flat facets.
std::vector<NamedMesh> reference_block_pieces(const BlockGeometry& g, const BlockPieceShape& shape = {});

// The contact features the element level reads off the pieces, in the geometry frame, sampled where
// the parametric block samples its own (block_geometry.hpp), so the reference block's pieces give
// the parametric contact to rounding.
struct BlockContactFeatures {
  FlankPoints flank;                        // as flank_sample_points: the +z flank first
  std::vector<double> flank_back, flank_front;  // how far each flank point's row may move along x
  std::array<Eigen::Vector3d, 4> front;     // as front_face_points: rocking-edge points, head-top points
  // A curved or faceted rocking edge: where the front profile touches at the pitches of
  // edge_profile_pitch over the mesh's own taper angle (block_geometry.hpp RockingEdge::profile); empty
  // when every pitch finds the same ridge (a sharp edge).
  std::vector<Eigen::Vector2d> edge_profile;
  double edge_profile_phi = 0;              // the taper's angle the profile spans [rad]
  double back_x = 0;                        // the back face's x
  std::array<std::vector<Eigen::Vector3d>, 2> saddle;  // per pack (+z, -z): as saddle_sample_points
  // The saddles' crown across the belt, a circle fitted to the +z saddle's top: as
  // belt.block.saddle_crown_radius (0: flat).
  double saddle_crown_radius = 0;  // [m]
  std::array<Eigen::Vector3d, 2> head;      // per pack: the head's underside over the pack centre
  MassProperties mass;                      // of the pieces at the block's density
};

// The pieces and their roles. make_block_pieces throws BlockMeshError (belt/block_mesh_file.hpp),
// naming `source`, when a piece is open, inverted or not convex, or a role has no piece.
struct BlockPieces {
  std::vector<ConvexPiece> pieces;
  std::vector<int> flank_plus, flank_minus, head;  // indices into pieces
};
BlockPieces make_block_pieces(const std::vector<NamedMesh>& parts, const std::string& source);

// The contact features. `levels`, `rows`, `saddle_points` are the contact.* sampling keys;
// `pack_z` the packs' centre (geometry z of the +z pack); `seat_radius` the rocking edge's radius
// for the groove check (groove_fit). Throws BlockMeshError when a sample misses its pieces, a
// flank does not fit the groove, a saddle's top is neither flat nor a crown centred under its pack,
// or the back face is not flat where the neighbour's front points touch it.
BlockContactFeatures block_contact_features(const BlockPieces& pieces, const BlockGeometry& g, int levels, int rows,
                                            int saddle_points, double pack_z, double seat_radius, double wedge_angle);

// The parametric block's own features (block_geometry.hpp), in the same form.
BlockContactFeatures parametric_contact_features(const BlockGeometry& g, int levels, int rows, int saddle_points, double pack_z);

// How far each flank's pieces stand off the groove's sheave (signed: negative is into it) when the
// block sits with its rocking-edge line at `radius` in a groove of the given wedge angle whose
// faces pass through the parametric flanks at that line (Bullet's GJK/EPA against each sheave's
// cone solid).
std::array<double, 2> groove_fit(const BlockPieces& pieces, const BlockGeometry& g, double radius, double wedge_angle);
// Two saddle crowns are the same when both are level (0) or both crowned to within 1 %: the
// tolerance between a mesh's two saddles, and between a mesh's crown and the scenario's key.
inline bool same_saddle_crown(double a, double b) { return (a > 0) == (b > 0) && std::fabs(a - b) <= 0.01 * std::max(a, b); }

// A flank may stand off or into the groove by at most this: the belt path and the ring packs are
// laid out for the parametric block's width at the rocking edge (belt.block.width).
inline constexpr double groove_fit_tolerance = 25e-6;  // [m]

}  // namespace pushbelt
