// Parametric geometry of one pushbelt block (element) and what follows from it: mass properties,
// a closed triangle mesh, and the contact features the element-level simulator uses.
//
// Block frame (metres): x along the running direction (the front face leads), y radially outward,
// z = x cross y across the belt. The origin is on the rocking edge, in the block's mid-plane
// (z = 0): the rocking edge is the line y = 0 on the front face x = 0, the block's pitch line.
//
//   y
//   ^   +-----------------------+          head (ears over both ring packs)
//   |   +-------+       +-------+  <- head underside = saddle + slot height
//   |   ring    | neck  |   ring           ring slots: one pack each side of the neck
//   |   +-------+       +-------+  <- saddles at y = saddle_height
//   0  --\----- rocking edge ----/--       flanks at the sheave angle, pitch width at y = 0
//   |     \                     /
//   |      +-------------------+  <- bottom at y = saddle_height - flank_height
//
// Seen from the side, the front face is flat above the rocking edge and tapers below it (the block
// is bottom_thickness thick at its bottom), so neighbours can pivot about the rocking edge on the
// pulley arcs; the back face is flat.
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

#include "contact/mesh.hpp"

namespace pushbelt {

struct BlockGeometry {
  double thickness = 0;         // t, above the rocking edge [m]
  double bottom_thickness = 0;  // at the bottom, front face tapered below the rocking edge [m]
  double width = 0;             // at the pitch line (rocking edge) [m]
  double flank_angle = 0;       // half-angle of the flanks, matching the sheave wedge angle [rad]
  double flank_height = 0;      // radial height from the bottom to the saddles [m]
  double saddle_height = 0;     // saddles above the rocking edge [m]
  double neck_width = 0;        // pillar between the two ring slots [m]
  double slot_height = 0;       // ring slot, saddle to head underside [m]
  double head_width = 0;        // [m]
  double head_height = 0;       // [m]
  double nose_diameter = 0;     // nose on the front face of the head, hole in the back face [m]
  double nose_length = 0;       // how far the nose protrudes [m]
  double nose_clearance = 0;    // radial clearance of the nose in the neighbour's hole [m]
  double density = 0;           // [kg/m^3]
  double saddle_crown_radius = 0;  // saddle crowned across the belt about the running axis; 0: flat [m]

  // Derived heights in the block frame.
  double bottom_y() const { return saddle_height - flank_height; }
  double head_bottom_y() const { return saddle_height + slot_height; }
  double top_y() const { return saddle_height + slot_height + head_height; }
  double nose_y() const { return head_bottom_y() + 0.5 * head_height; }
  // Half-width of the flanks at height y (they widen outward at the flank angle).
  double flank_half_width(double y) const;
  // Front face position at height y: 0 above the rocking edge, tapering below it.
  double front_x(double y) const;
  // Across the belt, the centre of the +z ring pack: the middle of its saddle (the -z pack mirrors it).
  double pack_center_z() const { return 0.5 * (0.5 * neck_width + flank_half_width(saddle_height)); }
  // Width of each saddle (from the neck to the flank) at the saddle height.
  double saddle_width() const { return flank_half_width(saddle_height) - 0.5 * neck_width; }
};

// Checks the geometry can be built (positive sizes, the taper and slots fit, flank angle in
// (0, 45) deg). Returns an empty string when it can, else what is wrong, naming the parameter as
// the scenario key's last part ("bottom_thickness must be ...").
std::string block_geometry_problem(const BlockGeometry& g);

// Mass, centre of mass and inertia tensor (about the centre of mass, block axes) by exact
// integration of the block's rectangular slabs over the height.
MassProperties block_mass_properties(const BlockGeometry& g);

// Closed, outward-oriented triangle mesh of the block in the block frame (body, neck, head; the
// nose and hole are left out, their volumes nearly cancel). Its mesh_mass_properties equal
// block_mass_properties.
TriangleMesh block_mesh(const BlockGeometry& g);

// Where the block can touch the sheaves: sample points on each flank (block frame) with the
// flank's outward normal. n_radial levels from near the bottom to near the saddle, n_across
// points over the thickness at each level.
struct FlankPoints {
  std::vector<Eigen::Vector3d> points;  // first half on the +z flank, second half on the -z flank
  Eigen::Vector3d normal_plus_z;        // outward normal of the +z flank: (0, -sin b, cos b)
  Eigen::Vector3d normal_minus_z;       // (0, -sin b, -cos b)
};
FlankPoints flank_sample_points(const BlockGeometry& g, int n_radial, int n_across);

// Points on the front face that can touch the next block's back face (x = -thickness in that
// block's frame): the two ends of the rocking edge and two points at the top of the head; on the
// arcs the blocks pivot on the first, in the strands they touch on all four.
std::array<Eigen::Vector3d, 4> front_face_points(const BlockGeometry& g);

// Points on one saddle (the pack's seat) at geometry height saddle_height, across the thickness:
// n points at the centres of n equal parts of x in [-thickness, 0], at the pack centre z.
std::vector<Eigen::Vector3d> saddle_sample_points(const BlockGeometry& g, double pack_z, int n);

// Half-angle of the taper below the rocking edge, seen from the side: the front face runs back by
// thickness - bottom_thickness over the depth -bottom_y, so tan(phi) = (t - t_bottom) / depth.
double taper_angle(const BlockGeometry& g);

// A convex rocking edge: the front face near the rocking edge is a cylinder of radius `radius`
// whose axis runs along the block's axial direction (geometry z), spanning the surface normals
// from the flat face's (+x) down to the taper's ((cos phi, -sin phi)), angles [-phi, 0] from +x.
// The cylinder is tangent to the flat face (x = 0) at the height radius tan(theta_0 / 2),
// theta_0 = reference_pitch, so its centre is at radius (-1, tan(theta_0 / 2)). A neighbour at no
// relative pitch (a strand) then touches the flat face's plane, as on the sharp edge, and one
// pitched by -theta_0 has its back plane through the origin, as on the sharp edge: at both the
// belt keeps the sharp edge's pitch length. At a relative pitch theta the neighbour's back plane
// sits radius (1 - cos theta + tan(theta_0 / 2) sin theta) further forward: behind the sharp
// edge's between 0 and -theta_0, ahead of it beyond. (A cylinder through the origin at -theta_0
// stood radius (1 - cos theta_0) proud of the flat face: 3.4 um per strand block at MED for a
// 5 mm edge, 0.64 mm over the strands, three times the reference's play.)
struct RockingEdge {
  double radius = 0;           // [m]; 0: the sharp edge at the origin
  double phi = 0;              // taper angle [rad]
  double reference_pitch = 0;  // [rad], >= 0
  // A mesh's own edge (belt.block.contact: mesh) instead of the cylinder: the geometry (x, y)
  // where its front profile touches a plane whose normal is pitched by theta_k = -phi (k + 0.5) / n,
  // k = 0 .. n - 1 (edge_profile_pitch); empty for a sharp edge or the cylinder.
  std::vector<Eigen::Vector2d> profile;
  Eigen::Vector2d center() const;  // geometry (x, y)
  // The contact point moves with the neighbour's pitch: a cylinder or a mesh's curved edge.
  bool rolls() const { return radius > 0 || !profile.empty(); }
};
// The pitch of sample k of n of a mesh edge's profile over the taper angle phi.
inline double edge_profile_pitch(double phi, int k, int n) { return -phi * (k + 0.5) / n; }
RockingEdge rocking_edge(const BlockGeometry& g, double radius, double reference_pitch);
// The reference pitch whose cylinder leaves the belt's pitch length on two arcs of na and nb
// blocks at relative pitches theta_a and theta_b as the sharp edge has it: the sum of the
// neighbours' offsets over the arcs' blocks is zero, tan(theta_0 / 2) = sum (1 - cos theta) /
// sum sin theta (theta_0 = theta_a when the two are equal).
double rocking_edge_reference_pitch(double na, double theta_a, double nb, double theta_b);

// Where the rocking edge touches the neighbour's back plane. A mesh's profile: interpolated
// linearly in the pitch between its samples, held at the end samples beyond them. Else the
// cylinder point nearest to it,
// i.e. centre + radius * u, u the neighbour's running axis in this block's geometry (x, y) plane
// (its pitch theta relative to this block is atan2(u_y, u_x); on an arc theta < 0). theta is
// limited to the cylinder's extent [-phi, 0]: beyond it the flat face or the taper would touch,
// and the contact stays at the end of the cylinder. Returns geometry (x, y).
Eigen::Vector2d rocking_edge_contact(const RockingEdge& e, const Eigen::Vector2d& neighbour_running);

// Number of blocks of a belt: as many as leave at least `play` of the pitch length free.
int block_count(double pitch_length, double play, double thickness);

}  // namespace pushbelt
