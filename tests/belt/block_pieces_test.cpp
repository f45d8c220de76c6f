// The block's convex pieces: the reference pieces make the parametric block's solid, and their
// contact features are the parametric block's (block_geometry.hpp formulas); the variants move
// what they claim to move; pieces that cannot be a block are refused, each with its reason.
#include "belt/block_pieces.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "belt/block_mesh_file.hpp"
#include "sim/scenario/scenario.hpp"

namespace pushbelt {
namespace {

BlockGeometry reference_block() { return load_scenario(std::nullopt).belt.block; }
double pack_z(const BlockGeometry& g) { return g.pack_center_z(); }
constexpr double seat = 0.05;  // a rocking-edge radius within the reference variator's range [m]

TEST(BlockPieces, ReferencePiecesAreTheParametricBlock) {
  const BlockGeometry g = reference_block();
  const std::vector<NamedMesh> parts = reference_block_pieces(g);
  ASSERT_EQ(parts.size(), 4u);
  const BlockPieces b = make_block_pieces(parts, "reference");
  EXPECT_EQ(b.flank_plus.size(), 1u);
  EXPECT_EQ(b.flank_minus.size(), 1u);
  EXPECT_EQ(b.head.size(), 1u);
  const BlockContactFeatures f = block_contact_features(b, g, 5, 1, 1, pack_z(g), seat, g.flank_angle);
  const MassProperties a = block_mass_properties(g);
  EXPECT_NEAR(f.mass.volume, a.volume, 1e-12 * a.volume);
  EXPECT_NEAR(f.mass.mass, a.mass, 1e-12 * a.mass);
  EXPECT_LT((f.mass.center_of_mass - a.center_of_mass).norm(), 1e-12);
  EXPECT_LT((f.mass.inertia - a.inertia).norm(), 1e-10 * a.inertia.norm());
}

TEST(BlockPieces, ReferencePiecesGiveTheParametricContactFeatures) {
  const BlockGeometry g = reference_block();
  const BlockPieces b = make_block_pieces(reference_block_pieces(g), "reference");
  for (int rows : {1, 3}) {
    const int levels = 4, saddles = 3;
    const BlockContactFeatures f = block_contact_features(b, g, levels, rows, saddles, pack_z(g), seat, g.flank_angle);
    const FlankPoints nominal = flank_sample_points(g, levels, rows);
    ASSERT_EQ(f.flank.points.size(), nominal.points.size());
    for (std::size_t i = 0; i < nominal.points.size(); ++i) {
      const Eigen::Vector3d& q = nominal.points[i];
      EXPECT_LT((f.flank.points[i] - q).norm(), 1e-12) << i;
      EXPECT_NEAR(f.flank_back[i], -g.thickness - q.x(), 1e-9) << i;
      EXPECT_NEAR(f.flank_front[i], g.front_x(q.y()) - q.x(), 1e-9) << i;
    }
    const auto front = front_face_points(g);
    for (int k = 0; k < 4; ++k) EXPECT_LT((f.front[k] - front[k]).norm(), 1e-12) << k;
    EXPECT_NEAR(f.back_x, -g.thickness, 1e-15);
    for (int k = 0; k < 2; ++k) {
      const double z = k == 0 ? pack_z(g) : -pack_z(g);
      const auto saddle = saddle_sample_points(g, z, saddles);
      ASSERT_EQ(f.saddle[k].size(), saddle.size());
      for (std::size_t i = 0; i < saddle.size(); ++i) EXPECT_LT((f.saddle[k][i] - saddle[i]).norm(), 1e-12);
      EXPECT_LT((f.head[k] - Eigen::Vector3d(-0.5 * g.thickness, g.head_bottom_y(), z)).norm(), 1e-12);
    }
  }
  // The flanks meet the groove's faces exactly at the rocking edge's radius.
  const std::array<double, 2> fit = groove_fit(b, g, seat, g.flank_angle);
  EXPECT_NEAR(fit[0], 0.0, 1e-9);
  EXPECT_NEAR(fit[1], 0.0, 1e-9);
}

TEST(BlockPieces, MovedRockingEdgeIsWhereTheNeighbourPushes) {
  const BlockGeometry g = reference_block();
  for (double shift : {-1e-3, 1e-3}) {
    BlockPieceShape shape;
    shape.rocking_edge_shift = shift;
    const BlockPieces b = make_block_pieces(reference_block_pieces(g, shape), "moved edge");
    const BlockContactFeatures f = block_contact_features(b, g, 5, 1, 1, pack_z(g), seat, g.flank_angle);
    // Still sharp over its own taper, steeper or shallower than the keys' one.
    EXPECT_TRUE(f.edge_profile.empty()) << shift;
    EXPECT_NEAR(f.edge_profile_phi, std::atan((g.thickness - g.bottom_thickness) / (shift - g.bottom_y())), 1e-12) << shift;
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(f.front[k].y(), shift, 1e-12);
      EXPECT_NEAR(f.front[k].x(), 0.0, 1e-15);
      EXPECT_NEAR(std::fabs(f.front[k].z()), 0.8 * g.flank_half_width(shift), 1e-12);
    }
    // Flat front face above the edge, tapered below it to the same bottom thickness: the flank
    // levels' reach along the thickness (+z flank, levels from the bottom up).
    for (int i = 0; i < 5; ++i) {
      const double y = f.flank.points[i].y();
      const double taper = y >= shift ? 0.0 : (g.thickness - g.bottom_thickness) * (shift - y) / (shift - g.bottom_y());
      EXPECT_NEAR(f.flank_front[i] - f.flank_back[i], g.thickness - taper, 1e-12) << i;
    }
  }
}

// A flank crowned with its top at the upper quarter of the flank: the top touches where the flat
// flank does, the rest recedes by the arc; pressed uniformly into a flat face, the pressure's
// centre moves from the flat flank's mid-height towards the crown.
TEST(BlockPieces, CrownedFlankRecedesByItsArcAndMovesThePressureTowardsTheCrown) {
  const BlockGeometry g = reference_block();
  const double y0 = g.bottom_y(), y1 = g.saddle_height;
  BlockPieceShape shape;
  shape.flank_crown_radius = 0.05;
  shape.flank_crown_height = y0 + 0.75 * (y1 - y0);
  shape.crown_facets = 64;
  const BlockPieces b = make_block_pieces(reference_block_pieces(g, shape), "crowned");
  const int levels = 8;
  const BlockContactFeatures f = block_contact_features(b, g, levels, 1, 1, pack_z(g), seat, g.flank_angle);
  const double cos_b = std::cos(g.flank_angle);
  double pressure = 0, moment = 0;
  const double approach = 5e-6;  // of the flank into a flat face along its normal
  for (int i = 0; i < levels; ++i) {
    const Eigen::Vector3d& p = f.flank.points[i];  // +z flank, mid-thickness
    const double recess = (g.flank_half_width(p.y()) - p.z()) * cos_b;
    const double d = p.y() - shape.flank_crown_height;
    const double arc = shape.flank_crown_radius - std::sqrt(shape.flank_crown_radius * shape.flank_crown_radius - d * d);
    // Facets are chords of the arc: they recede at most (facet height)^2 / (8 r) less.
    const double facet = (y1 - y0) / shape.crown_facets;
    EXPECT_GE(recess, arc - facet * facet / (8 * shape.flank_crown_radius) - 1e-12) << i;
    EXPECT_LE(recess, arc + 1e-12) << i;
    const double depth = std::max(0.0, approach - recess);
    pressure += depth;
    moment += depth * p.y();
  }
  ASSERT_GT(pressure, 0);
  const double centre = moment / pressure;
  const double flat_centre = 0.5 * (y0 + y1);
  EXPECT_GT(centre, flat_centre + 0.25 * (shape.flank_crown_height - flat_centre));
  EXPECT_LE(centre, shape.flank_crown_height + (y1 - y0) / levels);
  // Its top still meets the groove (to the nanometres GJK/EPA resolves on the cone's curve: the
  // crown touches it at a point, not along a line).
  EXPECT_LT(std::fabs(groove_fit(b, g, seat, g.flank_angle)[0]), 1e-8);
}

std::string error_of(const std::vector<NamedMesh>& parts, const BlockGeometry& g) {
  try {
    const BlockPieces b = make_block_pieces(parts, "bad.obj");
    block_contact_features(b, g, 5, 1, 1, pack_z(g), seat, g.flank_angle);
  } catch (const BlockMeshError& e) {
    return e.what();
  }
  return {};
}

TEST(BlockPieces, RefusesPiecesThatCannotBeABlock) {
  const BlockGeometry g = reference_block();
  const std::vector<NamedMesh> good = reference_block_pieces(g);
  // No flank on one side.
  std::vector<NamedMesh> one_flank = good;
  one_flank[1].name = "side";
  EXPECT_NE(error_of(one_flank, g).find("no flank piece on the -z side"), std::string::npos) << error_of(one_flank, g);
  // Inside out.
  std::vector<NamedMesh> inverted = good;
  for (auto& t : inverted[3].mesh.triangles) std::swap(t[1], t[2]);
  EXPECT_NE(error_of(inverted, g).find("piece 'head' encloses no positive volume"), std::string::npos) << error_of(inverted, g);
  // Open.
  std::vector<NamedMesh> open = good;
  open[0].mesh.triangles.pop_back();
  EXPECT_NE(error_of(open, g).find("piece 'flank_pz' is not a closed surface"), std::string::npos) << error_of(open, g);
  // Both flanks 0.1 mm too wide: into the sheaves.
  std::vector<NamedMesh> wide = good;
  for (int k = 0; k < 2; ++k) {
    for (auto& v : wide[k].mesh.vertices) v.z() += (k == 0 ? 1 : -1) * 1e-4;
  }
  // Its depth is the shift along the flank's normal.
  char expected[96];
  std::snprintf(expected, sizeof expected, "falls outside the groove: its +z flank stands %.1f um into the sheave",
                1e-4 * std::cos(g.flank_angle) * 1e6);
  EXPECT_NE(error_of(wide, g).find(expected), std::string::npos) << error_of(wide, g);
  // The whole block one flank's worth narrower than the groove.
  std::vector<NamedMesh> narrow = good;
  for (auto& v : narrow[0].mesh.vertices) v.z() -= 1e-4;
  EXPECT_NE(error_of(narrow, g).find("off the sheave"), std::string::npos) << error_of(narrow, g);
}


// A saddle crowned across the belt: a cylinder of radius R about the running axis, its top line
// under the pack centre at the saddle height. The pieces cut it into the flanks' tops; reading it
// back gives R and the saddle points on the crown's top, and the solid loses the circle segment
// over each saddle: the integral of the sag R - sqrt(R^2 - e^2) over the saddle's width, times the
// thickness (the flank's slope makes the segment's outer end differ by 0.2 % of it).
TEST(BlockPieces, CrownedSaddleIsReadBackAsItsCircle) {
  BlockGeometry g = reference_block();
  const BlockPieces flat = make_block_pieces(reference_block_pieces(g), "flat");
  EXPECT_EQ(block_contact_features(flat, g, 5, 1, 3, pack_z(g), seat, g.flank_angle).saddle_crown_radius, 0.0);
  const double R = 0.1;
  g.saddle_crown_radius = R;
  const std::vector<NamedMesh> parts = reference_block_pieces(g);
  ASSERT_EQ(parts.size(), 6u);
  EXPECT_EQ(parts[4].name, "flank_pz_saddle");
  EXPECT_EQ(parts[5].name, "flank_mz_saddle");
  const BlockPieces b = make_block_pieces(parts, "crowned");
  const BlockContactFeatures f = block_contact_features(b, g, 5, 1, 3, pack_z(g), seat, g.flank_angle);
  EXPECT_NEAR(f.saddle_crown_radius, R, 1e-3 * R);
  // The crown's outer end touches the sheave's face along the flank's top edge, where EPA finds no
  // depth: the pieces still meet the groove exactly at the rocking edge.
  const std::array<double, 2> fit = groove_fit(b, g, seat, g.flank_angle);
  EXPECT_NEAR(fit[0], 0.0, 1e-8);
  EXPECT_NEAR(fit[1], 0.0, 1e-8);
  for (int k = 0; k < 2; ++k) {
    const auto nominal = saddle_sample_points(g, k == 0 ? pack_z(g) : -pack_z(g), 3);
    for (std::size_t i = 0; i < nominal.size(); ++i) EXPECT_LT((f.saddle[k][i] - nominal[i]).norm(), 1e-10) << k << " " << i;
  }
  const double z0 = 0.5 * g.neck_width, z1 = g.flank_half_width(g.saddle_height);
  double segment = 0;  // Simpson over the saddle's width
  const int n = 200;
  for (int i = 0; i <= n; ++i) {
    const double e = z0 + (z1 - z0) * i / n - pack_z(g);
    segment += (i == 0 || i == n ? 1 : i % 2 ? 4 : 2) * (R - std::sqrt(R * R - e * e));
  }
  segment *= (z1 - z0) / (3.0 * n);
  const double lost = block_mass_properties(g).volume - f.mass.volume;
  EXPECT_NEAR(lost, 2.0 * g.thickness * segment, 0.01 * lost);
  // A crown tighter than the saddle is wide is no crown the contact can read.
  g.saddle_crown_radius = 0.5 * g.saddle_width();
  EXPECT_THROW(reference_block_pieces(g), std::invalid_argument);
}

// What the contact cannot read is refused, each with its reason: a saddle top that is tilted, one
// that is not a circle, a crown beside the pack centre, two saddles that differ, and a back face
// that is not flat where the next block touches it.
TEST(BlockPieces, RefusesSaddlesAndBackFacesTheContactCannotRead) {
  BlockGeometry g = reference_block();
  const std::vector<NamedMesh> flat = reference_block_pieces(g);
  const double ys = g.saddle_height, zp = pack_z(g), w = g.saddle_width();
  std::vector<NamedMesh> tilted = flat;
  for (auto& v : tilted[0].mesh.vertices) {
    if (std::fabs(v.y() - ys) < 1e-12) v.y() += 2e-5 * (v.z() - zp) / w;
  }
  EXPECT_NE(error_of(tilted, g).find("the +z saddle's top is straight but tilted"), std::string::npos) << error_of(tilted, g);
  g.saddle_crown_radius = 0.1;
  const std::vector<NamedMesh> crowned = reference_block_pieces(g);
  // A roof of two flat halves instead of the arc, through the same top and ends.
  std::vector<NamedMesh> roof = crowned;
  double y_low = ys;
  for (const auto& v : roof[4].mesh.vertices) y_low = std::min(y_low, v.y());
  for (auto& v : roof[4].mesh.vertices) {
    if (v.y() > y_low + 1e-9) v.y() = ys - 0.5 * (ys - y_low) * std::fabs(v.z() - zp) / (0.5 * w);
  }
  EXPECT_NE(error_of(roof, g).find("the +z saddle's top is neither level nor a circular crown"), std::string::npos) << error_of(roof, g);
  std::vector<NamedMesh> beside = crowned;
  for (auto& v : beside[4].mesh.vertices) v.z() += 1e-4;
  for (auto& v : beside[0].mesh.vertices) {
    if (v.z() > 0.5 * g.neck_width + 1e-9) v.z() += 1e-4;  // the flank under it goes along, so the crown still sits on it
  }
  EXPECT_NE(error_of(beside, g).find("beside the pack centre"), std::string::npos) << error_of(beside, g);
  std::vector<NamedMesh> one_crowned = crowned;
  one_crowned[1] = flat[1];
  one_crowned.pop_back();
  g.saddle_crown_radius = 0;
  EXPECT_NE(error_of(one_crowned, g).find("the two saddles differ"), std::string::npos) << error_of(one_crowned, g);
  std::vector<NamedMesh> head_forward = flat;
  for (auto& v : head_forward[3].mesh.vertices) {
    if (std::fabs(v.x() + g.thickness) < 1e-12) v.x() += 1e-4;
  }
  EXPECT_NE(error_of(head_forward, g).find("the back face is not flat where the next block's head touches it"), std::string::npos)
      << error_of(head_forward, g);
}

}  // namespace
// A rounded rocking edge: an arc of radius r tangent to the flat front face and to the taper, its
// centre r behind the face at height r tan(phi / 2). The profile read off the pieces is where a
// plane pitched by theta touches that arc, c + r (cos theta, sin theta), to the facets' half-angle
// (the support is the facet corner nearest the direction); the sharp reference has none.
TEST(BlockPieces, RoundedRockingEdgeProfileFollowsItsArc) {
  const BlockGeometry g = reference_block();
  const BlockContactFeatures sharp =
      block_contact_features(make_block_pieces(reference_block_pieces(g), "sharp"), g, 5, 1, 1, pack_z(g), seat, g.flank_angle);
  EXPECT_TRUE(sharp.edge_profile.empty());
  for (double r : {0.002, 0.005}) {
    BlockPieceShape shape;
    shape.rocking_edge_radius = r;
    const BlockPieces b = make_block_pieces(reference_block_pieces(g, shape), "rounded edge");
    const BlockContactFeatures f = block_contact_features(b, g, 5, 1, 1, pack_z(g), seat, g.flank_angle);
    const double phi = taper_angle(g);
    const Eigen::Vector2d centre(-r, r * std::tan(0.5 * phi));
    // The profile spans the taper's angle, found on the mesh.
    EXPECT_NEAR(f.edge_profile_phi, phi, 1e-9);
    const double facet_error = r * 0.5 * phi / shape.edge_facets + 1e-12;
    ASSERT_FALSE(f.edge_profile.empty()) << r;
    const int n = int(f.edge_profile.size());
    for (int k = 0; k < n; ++k) {
      const double theta = edge_profile_pitch(f.edge_profile_phi, k, n);
      const Eigen::Vector2d arc = centre + r * Eigen::Vector2d(std::cos(theta), std::sin(theta));
      EXPECT_LT((f.edge_profile[k] - arc).norm(), facet_error) << r << " sample " << k;
    }
    // From the first sample's pitch to the last's, the contact travels the arc between them: its
    // chord 2 r sin(dtheta / 2).
    const double dtheta = f.edge_profile_phi * (n - 1) / n;
    EXPECT_NEAR((f.edge_profile.front() - f.edge_profile.back()).norm(), 2 * r * std::sin(0.5 * dtheta), 2 * facet_error);
  }
}

}  // namespace pushbelt
