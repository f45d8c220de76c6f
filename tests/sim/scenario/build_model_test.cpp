// Building the Model: mass properties and counts from the geometry, the critical step against an
// independent single-spring estimate, and the refusals (unstable step override, zero clamping
// force, a belt that cannot be assembled), each naming its key.
#include "sim/engine/model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "belt/block_pieces.hpp"
#include "sim/engine/belt_assembly.hpp"
#include "sim/engine/data.hpp"
#include "contact/mesh_io.hpp"
#include "sim/core/input_error.hpp"
#include "sim/scenario/scenario.hpp"
#include "tests/support/dem_fixture.hpp"
#include "tests/support/process.hpp"

namespace pushbelt {
namespace {

TEST(Model, ReferenceBeltHasAbout360BlocksAndTheRingsNest) {
  const Model m = test::reference_model();
  EXPECT_EQ(m.block.count, 361);
  EXPECT_NEAR(m.block.play, 0.650 - 361 * 0.0018, 1e-12);
  EXPECT_EQ(m.ring.layer_count(), 24);
  // Each layer about 2 pi t longer than the one beneath (equal strain at assembly).
  for (int k = 1; k < m.ring.layers; ++k) {
    EXPECT_NEAR(m.ring.free_length[k] - m.ring.free_length[k - 1], 2 * M_PI * m.ring.thickness, 1e-6);
  }
  // Pretension of the belt's fit force at rg 1, S = 2 F tan(beta) / pi; the reference runs at rg 1,
  // where it is also the zero-torque tension of its 20 kN on either wrap.
  EXPECT_NEAR(m.path.wrap_secondary, M_PI, 1e-12);
  EXPECT_NEAR(m.ring.assembly_tension, 2 * 20000 * std::tan(11 * M_PI / 180) / M_PI, 1e-9);
}

// The mean strain of each layer of the assembled belt, over its node chords.
std::vector<double> assembled_layer_strain(const Model& m) {
  Data d = make_data(m);
  assemble_belt(m, d);
  std::vector<double> out;
  const int n = m.ring.nodes;
  for (int l = 0; l < m.ring.layer_count(); ++l) {
    const std::size_t base = std::size_t(l) * n;
    double loop = 0;
    for (int i = 0; i < n; ++i) loop += (d.rings.pos[base + (i + 1) % n] - d.rings.pos[base + i]).norm();
    out.push_back(loop / m.ring.free_length[l % m.ring.layers] - 1.0);
  }
  return out;
}

// The rings are the belt's: a scenario at another clamping force or ratio runs the same rings, and
// only belt.rings.fit_clamping_force changes their free lengths, by the strain of its tension
// S = 2 F tan(beta) / pi: L_free = L_loop / (1 + S / (packs layers E A)).
TEST(Model, RingsAreCutForTheBeltsFitForceNotTheScenariosClampingForceOrRatio) {
  const Model at_20kN = test::reference_model();
  const Model at_9850N = test::reference_model({{"operation.secondary_clamping_force", "9850"}});
  EXPECT_EQ(at_9850N.ring.free_length, at_20kN.ring.free_length);
  EXPECT_EQ(at_9850N.ring.segment_rest, at_20kN.ring.segment_rest);

  const double full_pack = 2.0 * at_20kN.ring.layers * at_20kN.ring.EA;
  const double fit_strain = 2 * 20000 * std::tan(11 * M_PI / 180) / M_PI / full_pack;
  const Model cut_at_10kN = test::reference_model({{"belt.rings.fit_clamping_force", "10000"}});
  for (int k = 0; k < at_20kN.ring.layers; ++k) {
    EXPECT_NEAR(cut_at_10kN.ring.free_length[k] / at_20kN.ring.free_length[k], (1.0 + fit_strain) / (1.0 + 0.5 * fit_strain), 1e-12);
  }

  // Assembled on its path, every layer carries the fit strain (3.03e-4), at MED to 3e-6 (the four
  // chords across the arc-strand junctions); at LOW and OD to 1.5e-5, with the misaligned belt
  // planes. Cut for the operating ratio, as before, LOW was 4.3e-5 below it and OD 6.0e-5 above.
  const Model od = test::reference_model({{"operation.ratio", "2.25"}});
  const Model low = test::reference_model({{"operation.ratio", "0.45"}});
  ASSERT_GT(std::abs(od.path.wrap_secondary - M_PI), 0.4);
  ASSERT_GT(std::abs(low.path.wrap_secondary - M_PI), 0.4);
  for (const double e : assembled_layer_strain(at_20kN)) EXPECT_NEAR(e, fit_strain, 3e-6);
  for (const double e : assembled_layer_strain(od)) EXPECT_NEAR(e, fit_strain, 1.5e-5);
  for (const double e : assembled_layer_strain(low)) EXPECT_NEAR(e, fit_strain, 1.5e-5);
}

// The quick plans' light belt: three layers that together are the reference pack. Its stiffness,
// mass and height are the pack's, so it stretches as much between the fit force and a run's own
// force (and keeps the belt's play), and every layer is cut to the same fit strain.
TEST(Model, ThreeLayerRingsAreTheReferencePackInThreeLayers) {
  const Model full = test::reference_model();
  const Model light = test::reference_model(three_layer_rings(load_scenario(std::nullopt), full.ring.nodes));
  ASSERT_EQ(light.ring.layers, 3);
  ASSERT_EQ(light.ring.nodes, full.ring.nodes);
  auto pack_mass = [](const Model& m) {
    double sum = 0;
    for (int k = 0; k < m.ring.layers; ++k) sum += m.ring.node_mass[k] * m.ring.nodes;
    return sum;
  };
  auto pack_top = [](const Model& m) { return m.ring.offset[m.ring.layers - 1] + 0.5 * m.ring.thickness; };
  EXPECT_NEAR(light.ring.layers * light.ring.EA / (full.ring.layers * full.ring.EA), 1.0, 1e-12);
  EXPECT_NEAR(pack_mass(light) / pack_mass(full), 1.0, 1e-3);  // the layers' loops differ by their radii
  EXPECT_NEAR(pack_top(light), pack_top(full), 1e-12);
  const double fit_strain = 2 * 20000 * std::tan(11 * M_PI / 180) / M_PI / (2.0 * full.ring.layers * full.ring.EA);
  for (const double e : assembled_layer_strain(light)) EXPECT_NEAR(e, fit_strain, 3e-6);
}

TEST(Model, CriticalStepIsBelowTheStiffestSingleSpring) {
  const Model m = test::reference_model();
  // Whatever the coupling, the step cannot exceed 2 / omega of one ring segment's axial spring on
  // its node, nor of one block on all its face springs.
  const double k_axial = m.ring.EA / m.ring.segment_rest[0];
  EXPECT_LT(m.opt.critical_dt, 2.0 / std::sqrt(2 * k_axial / m.ring.node_mass[0]));
  EXPECT_LT(m.opt.critical_dt, 2.0 / std::sqrt(4 * m.block_block.stiffness / m.block.mass));
  EXPECT_GT(m.opt.critical_dt, 1e-8);
  EXPECT_LE(m.opt.dt, m.opt.critical_dt);
  EXPECT_FALSE(m.opt.step_limits.empty());
}

// The faces are given by their restitution: a head-on collision of two free blocks (reduced mass
// m / 2) on all four face points must rebound with it, so each point's damper is that of the
// damping ratio zeta(e) on a quarter of the reduced mass; e = 0.57174 is the old ratio 0.2.
TEST(Model, FaceDampingGivesTheScenarioRestitution) {
  const Model m = test::reference_model();
  const double zeta = m.block_block.damping / (2.0 * std::sqrt(m.block_block.stiffness * m.block.mass / 8.0));
  EXPECT_NEAR(std::exp(-zeta * (M_PI - 2.0 * std::asin(zeta)) / std::sqrt(1.0 - zeta * zeta)), 0.57174, 1e-9);
  EXPECT_NEAR(zeta, 0.2, 1e-4);
}

TEST(Model, UnstableStepOverrideIsRefused) {
  try {
    test::reference_model({{"simulation.time_step", "1e-5"}});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "simulation.time_step");
    EXPECT_NE(std::string(e.what()).find("exceeds the critical step"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(test::reference_model({{"simulation.time_step", "1e-7"}}));
}

TEST(Model, ZeroClampingForceIsRefused) {
  EXPECT_THROW(load_scenario(std::nullopt, {{"operation.secondary_clamping_force", "0"}}), InputError);
  const auto r = test::run_pushbelt("run --out /tmp/pushbelt_refused --set operation.secondary_clamping_force=0");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("operation.secondary_clamping_force"), std::string::npos) << r.err;
}

TEST(Model, BeltThatCannotBeAssembledIsRefused) {
  // Ring pack too thick for the slot, blocks too thick for the belt, a torque-driven primary
  // with nothing to hold the speed: each names its key.
  const auto cases = std::vector<std::pair<Override, std::string>>{
      {{"belt.rings.layers", "15"}, "belt.rings.layers"},
      {{"belt.block.thickness", "0.07"}, "belt.block.thickness"},
      {{"operation.primary_drive", "torque"}, "operation.secondary_load"},
      {{"belt.block.bottom_thickness", "0.0019"}, "belt.block.bottom_thickness"}};
  for (const auto& [set, key] : cases) {
    try {
      test::reference_model({set});
      ADD_FAILURE() << set.key << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
    }
  }
}

TEST(Model, RingTooCoarseForTheSmallRadiusIsRefusedWithTheCountThatWorks) {
  // The spline through l-spaced nodes misses an arc-strand junction by about 0.3 l^2/(8R): at
  // 30 nodes on a 0.7 m belt that is several layer thicknesses. The message names the count
  // that keeps the miss under the layer thickness, and that count is accepted.
  std::string needed;
  try {
    test::reference_model({{"belt.rings.nodes_per_layer", "30"}});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "belt.rings.nodes_per_layer");
    const std::string what = e.what();
    const auto at = what.find("value >= ");
    ASSERT_NE(at, std::string::npos) << what;
    needed = what.substr(at + 9, what.find(' ', at + 9) - at - 9);
  }
  const Model m = test::reference_model({{"belt.rings.nodes_per_layer", needed}});
  const double l = m.ring.free_length[0] / m.ring.nodes;
  EXPECT_LT(0.3 * l * l / (8.0 * std::min(m.path.Rp, m.path.Rs)), m.ring.thickness);
}

// One node per block: as many nodes as blocks, each a quarter of the 90-node mass. Explicit, the
// axial springs' alternating mode (omega = 2 sqrt(EA / (l0 m))) limits the step to a quarter of
// the 90-node one; implicit, they leave the ring node's limit to its contacts.
double ring_along_limit(const Model& m) {
  for (const auto& [what, dt] : m.opt.step_limits) {
    if (what.find("along its layer") != std::string::npos) return dt;
  }
  return 0;
}

TEST(Model, OneNodePerBlockAndImplicitAxialSprings) {
  const Model coarse = test::reference_model();
  const Model fine = test::reference_model({{"belt.rings.node_placement", "per_block"}});
  ASSERT_EQ(fine.ring.nodes, fine.block.count);
  EXPECT_NEAR(fine.ring.node_mass[0] * fine.ring.nodes, coarse.ring.node_mass[0] * coarse.ring.nodes,
              2e-3 * coarse.ring.node_mass[0] * coarse.ring.nodes);  // the chords differ by l^2 / (24 R^2)
  const double axial_limit = 2.0 / (2.0 * std::sqrt(fine.ring.EA / (fine.ring.segment_rest[0] * fine.ring.node_mass[0])));
  EXPECT_LE(ring_along_limit(fine), axial_limit);
  EXPECT_LT(ring_along_limit(fine), 0.5 * ring_along_limit(coarse));
  const Model implicit = test::reference_model({{"belt.rings.node_placement", "per_block"},
                                                {"belt.rings.axial_integration", "implicit"},
                                                {"contact.ring_ring.stiffness", "7.5e6"},
                                                {"contact.ring_ring.tangential_stiffness", "5e6"}});
  EXPECT_TRUE(implicit.ring.implicit_axial);
  EXPECT_GT(ring_along_limit(implicit), ring_along_limit(coarse));
  // With the layer contacts at the same stiffness per length, the step is not below today's.
  EXPECT_GE(implicit.opt.critical_dt, coarse.opt.critical_dt);
}

TEST(Model, BlockMeshGivesTheBlockItsMassAndInertia) {
  // A box of a x b x c at density rho: mass rho a b c, principal inertias m (b^2 + c^2) / 12 and
  // cyclic. The simulated block takes these from the mesh, not from the parametric outline.
  const double a = 0.0018, b = 0.015, c = 0.030;
  const std::string path = (std::filesystem::temp_directory_path() / "pushbelt_box_block.obj").string();
  {
    std::ofstream f(path);
    f.precision(17);
    for (int i = 0; i < 8; ++i) f << "v " << ((i & 1) ? 0.0 : -a) << ' ' << ((i & 2) ? b : 0.0) << ' ' << ((i & 4) ? 0.5 * c : -0.5 * c) << "\n";
    // Outward faces of the cube with vertex index bits (x, y, z) -> 1 + x + 2y + 4z.
    f << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  }
  const Model parametric = test::reference_model();
  const Model m = test::reference_model({{"belt.block.mesh", path}});
  const double rho = load_scenario(std::nullopt, {}).belt.block.density;
  const double mass = rho * a * b * c;
  // assimp reads vertices in single precision: 1e-7 relative per coordinate.
  EXPECT_NEAR(m.block.mass, mass, 1e-6 * mass);
  EXPECT_GT(std::abs(m.block.mass - parametric.block.mass), 0.01 * mass);
  std::array<double, 3> expected{mass * (b * b + c * c) / 12, mass * (a * a + c * c) / 12, mass * (a * a + b * b) / 12};
  std::array<double, 3> got{m.block.principal_inertia.x(), m.block.principal_inertia.y(), m.block.principal_inertia.z()};
  std::sort(expected.begin(), expected.end());
  std::sort(got.begin(), got.end());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], expected[i], 3e-6 * expected[i]) << i;
  EXPECT_NE(m.block.mass_source.find("pushbelt_box_block.obj"), std::string::npos) << m.block.mass_source;
  EXPECT_EQ(parametric.block.mass_source, "parametric");
  std::filesystem::remove(path);
}

// belt.block.contact: mesh with the reference block's pieces, generated from the keys or read
// from the asset file, builds the parametric block's contact model: to rounding when generated, to
// assimp's single precision (1e-7 of a coordinate, 1e-9 m) when read.
TEST(Model, MeshContactOfTheReferencePiecesIsTheParametricModel) {
  // The pieces have the sharp edge: the parametric block with the reference's 5 mm edge off.
  const Model parametric = test::reference_model({{"belt.block.rocking_edge_radius", "0"}});
  const std::string asset = std::string(PUSHBELT_SOURCE_DIR) + "/assets/meshes/block_p811_pieces.obj";
  struct Case {
    std::vector<Override> overrides;
    double position, mass;  // tolerances [m], [-]
  };
  for (const Case& c : {Case{{{"belt.block.contact", "mesh"}, {"belt.block.rocking_edge_radius", "0"}}, 1e-11, 1e-9},
                        Case{{{"belt.block.contact", "mesh"}, {"belt.block.rocking_edge_radius", "0"}, {"belt.block.mesh", asset}}, 2e-9, 1e-6}}) {
    const Model m = test::reference_model(c.overrides);
    const double tol = c.position;
    const BlockModel &a = parametric.block, &b = m.block;
    EXPECT_NEAR(b.mass, a.mass, c.mass * a.mass);
    EXPECT_LT((b.principal_inertia - a.principal_inertia).norm(), 10 * c.mass * a.principal_inertia.norm());
    // Compared where they are on the block (geometry frame): the principal axes of the two mass
    // models, equal to 1e-12, may turn the body frame by 1e-8 rad.
    auto same = [&](const Vec3& pb, const Vec3& pa) { return ((b.R_gb * pb + b.com_geom) - (a.R_gb * pa + a.com_geom)).norm() < tol; };
    ASSERT_EQ(b.flank_points.size(), a.flank_points.size());
    for (std::size_t i = 0; i < a.flank_points.size(); ++i) {
      EXPECT_TRUE(same(b.flank_points[i], a.flank_points[i])) << i;
      EXPECT_EQ(b.flank_side[i], a.flank_side[i]);
      EXPECT_NEAR(b.flank_back[i], a.flank_back[i], tol);
      EXPECT_NEAR(b.flank_front[i], a.flank_front[i], tol);
    }
    for (int k = 0; k < 4; ++k) EXPECT_TRUE(same(b.front_points[k], a.front_points[k])) << k;
    EXPECT_TRUE(same(b.back_plane_point, a.back_plane_point));
    for (std::size_t k = 0; k < a.saddle_points.size(); ++k) EXPECT_TRUE(same(b.saddle_points[k], a.saddle_points[k])) << k;
    for (int k = 0; k < 2; ++k) EXPECT_TRUE(same(b.head_points[k], a.head_points[k])) << k;
    EXPECT_NE(b.mass_source.find("convex pieces"), std::string::npos) << b.mass_source;
  }
}

// A rocking edge 1 mm further in: the blocks push one another on a loop 2 pi mm shorter than the
// pitch line, so the belt holds as many fewer blocks as that takes (with the same play left).
TEST(Model, MovedRockingEdgeSetsTheBlockCountOnItsLoop) {
  const Model parametric = test::reference_model();
  const Model m = test::reference_model(
      {{"belt.block.contact", "mesh"}, {"belt.block.rocking_edge_radius", "0"}, {"belt.block.mesh", std::string(PUSHBELT_SOURCE_DIR) + "/assets/meshes/block_p811_edge_down_1mm.obj"}});
  EXPECT_NEAR(m.block.edge_height, -1e-3, 1e-9);
  EXPECT_EQ(parametric.block.edge_height, 0.0);
  const Scenario s = load_scenario(std::nullopt, {});
  const double loop = s.belt.length - 2 * M_PI * 1e-3;
  EXPECT_EQ(m.block.count, int(std::floor((loop - s.belt.play) / s.belt.block.thickness)));
  EXPECT_LT(m.block.count, parametric.block.count);
  EXPECT_NEAR(m.block.play, loop - m.block.count * s.belt.block.thickness, 1e-9);
  EXPECT_GE(m.block.play, s.belt.play - 1e-9);
}

// A rounded rocking edge in the mesh (5 mm, assets/): the model's edge rolls on the mesh's profile
// over the mesh's taper, where the sharp reference pieces keep the one ridge.
TEST(Model, RoundedRockingEdgeOfTheMeshRollsOnItsProfile) {
  const std::string assets = std::string(PUSHBELT_SOURCE_DIR) + "/assets/meshes/";
  const Model sharp = test::reference_model({{"belt.block.contact", "mesh"}, {"belt.block.rocking_edge_radius", "0"}, {"belt.block.mesh", assets + "block_p811_pieces.obj"}});
  EXPECT_FALSE(sharp.block.rocking_edge.rolls());
  const Model m = test::reference_model({{"belt.block.contact", "mesh"}, {"belt.block.rocking_edge_radius", "0"}, {"belt.block.mesh", assets + "block_p811_rounded_edge_5mm.obj"}});
  const RockingEdge& e = m.block.rocking_edge;
  ASSERT_TRUE(e.rolls());
  EXPECT_EQ(e.radius, 0.0);
  const double phi = taper_angle(m.block.geom), r = 5e-3;
  EXPECT_NEAR(e.phi, phi, 1e-6);
  // Each sample on the arc about (-r, r tan(phi / 2)), to the facets' half-angle and the file's
  // single-precision coordinates.
  const int n = int(e.profile.size());
  for (int k = 0; k < n; k += n - 1) {
    const double theta = edge_profile_pitch(e.phi, k, n);
    const Eigen::Vector2d arc(-r + r * std::cos(theta), r * std::tan(0.5 * phi) + r * std::sin(theta));
    EXPECT_LT((e.profile[k] - arc).norm(), r * 0.5 * phi / 16 + 1e-8) << k;
  }
  // The pitch line of the pushing runs through the edge's point a quarter down the taper's
  // pitches: on the arc, above the sharp edge's line and below the arc's top.
  EXPECT_GT(m.block.edge_height, 0.0);
  EXPECT_LT(m.block.edge_height, r * std::tan(0.5 * phi));
}

// A crowned saddle: the key's crown goes into the reference pieces and comes back out of them, and
// out of a file of them read back in single precision; a key that the mesh's saddles do not have
// is refused, as it would be dropped silently.
TEST(Model, SaddleCrownOfTheMeshIsTheModels) {
  const Model reference = test::reference_model({{"belt.block.contact", "mesh"}, {"belt.block.rocking_edge_radius", "0"}, {"belt.block.saddle_crown_radius_mm", "150"}});
  EXPECT_NEAR(reference.block.geom.saddle_crown_radius, 0.15, 1e-3 * 0.15);
  BlockGeometry g = load_scenario(std::nullopt, {}).belt.block;
  g.saddle_crown_radius = 0.15;
  const std::string path = testing::TempDir() + "/pushbelt_crowned_saddle.obj";
  write_named_obj(reference_block_pieces(g), path);
  const Model file = test::reference_model({{"belt.block.contact", "mesh"}, {"belt.block.rocking_edge_radius", "0"}, {"belt.block.mesh", path}, {"belt.block.saddle_crown_radius_mm", "150"}});
  EXPECT_NEAR(file.block.geom.saddle_crown_radius, 0.15, 1e-3 * 0.15);
  // The same file with the key left level, and the flat reference file with a crowned key.
  const auto level = test::run_pushbelt("scenario --set belt.block.contact=mesh --set belt.block.rocking_edge_radius=0 --set belt.block.mesh=" + path);
  EXPECT_EQ(level.status, 2);
  EXPECT_NE(level.err.find("belt.block.saddle_crown_radius_mm"), std::string::npos) << level.err;
  EXPECT_NE(level.err.find("the key says level, the saddles of the mesh are crowned to 150"), std::string::npos) << level.err;
  const auto crowned = test::run_pushbelt("scenario --set belt.block.contact=mesh --set belt.block.rocking_edge_radius=0 --set belt.block.saddle_crown_radius_mm=150 --set belt.block.mesh=" +
                                          std::string(PUSHBELT_SOURCE_DIR) + "/assets/meshes/block_p811_pieces.obj");
  EXPECT_EQ(crowned.status, 2);
  EXPECT_NE(crowned.err.find("the key says crowned to 150 mm, the saddles of the mesh are level"), std::string::npos) << crowned.err;
  std::filesystem::remove(path);
}

// Piece files that cannot be a block: each refused with exit 2, the key and what is wrong.
TEST(Model, BadBlockPieceFilesAreRefused) {
  const BlockGeometry g = load_scenario(std::nullopt, {}).belt.block;
  const std::vector<NamedMesh> good = reference_block_pieces(g);
  auto refused = [&](std::vector<NamedMesh> parts, const std::string& expected, const std::string& name) {
    const std::string path = testing::TempDir() + "/pushbelt_bad_pieces_" + name + ".obj";
    write_named_obj(parts, path);
    const auto r = test::run_pushbelt("scenario --set belt.block.contact=mesh --set belt.block.rocking_edge_radius=0 --set belt.block.mesh=" + path);
    EXPECT_EQ(r.status, 2) << name;
    EXPECT_NE(r.err.find("belt.block.mesh"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << name << ": " << r.err;
    std::filesystem::remove(path);
  };
  std::vector<NamedMesh> open = good;
  open[2].mesh.triangles.pop_back();
  refused(open, "piece 'neck' is not a closed surface", "open");
  std::vector<NamedMesh> inverted = good;
  for (auto& t : inverted[0].mesh.triangles) std::swap(t[1], t[2]);
  refused(inverted, "piece 'flank_pz' encloses no positive volume", "inverted");
  std::vector<NamedMesh> unnamed = good;
  unnamed[1].name = "wing";
  refused(unnamed, "has no flank piece on the -z side", "no_flank");
  std::vector<NamedMesh> wide = good;
  for (auto& v : wide[0].mesh.vertices) v.z() += 2e-4;
  refused(wide, "falls outside the groove: its +z flank stands", "outside_groove");
  // The single-surface block mesh has no named pieces at all.
  const auto r = test::run_pushbelt("scenario --set belt.block.contact=mesh --set belt.block.rocking_edge_radius=0 --set belt.block.mesh=" + std::string(PUSHBELT_SOURCE_DIR) +
                                    "/assets/meshes/block_p811.obj");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("has no flank piece"), std::string::npos) << r.err;
  // A convex rocking edge of the keys cannot be laid over a mesh's front face.
  const auto e = test::run_pushbelt("scenario --set belt.block.contact=mesh --set belt.block.rocking_edge_radius=0.005");
  EXPECT_EQ(e.status, 2);
  EXPECT_NE(e.err.find("belt.block.rocking_edge_radius"), std::string::npos) << e.err;
  // A scenario that only switches to a mesh is named at its belt.block.contact and told to zero
  // the reference's edge.
  const auto only = test::run_pushbelt("scenario --set belt.block.contact=mesh");
  EXPECT_EQ(only.status, 2);
  EXPECT_NE(only.err.find("belt.block.contact"), std::string::npos) << only.err;
  EXPECT_NE(only.err.find("needs belt.block.rocking_edge_radius: 0"), std::string::npos) << only.err;
}

TEST(Model, RunCommandNeedsAnOutputDirectory) {
  const auto r = test::run_pushbelt("run --set simulation.end_time=1e-5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  const auto t = test::run_pushbelt("run --out /tmp/pushbelt_refused --threads -1");
  EXPECT_EQ(t.status, 2);
}

}  // namespace
}  // namespace pushbelt

namespace pushbelt {
namespace {

TEST(Run, DivergingRunStopsWithADiagnosisAndKeepsItsFiles) {
  // Three meganewtons of clamping crush the contacts at once: the run must say where and stop.
  const std::string dir = "/tmp/pushbelt_diverged_test";
  std::filesystem::remove_all(dir);  // a run of another scenario there would be refused
  const auto r = test::run_pushbelt("run --quiet --out " + dir +
                                    " --set operation.secondary_clamping_force=3e6 --set simulation.end_time=0.001");
  EXPECT_EQ(r.status, 3) << r.err;
  const std::string summary = test::slurp(dir + "/summary.json");
  EXPECT_NE(summary.find("\"status\": \"diverged\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("block "), std::string::npos) << summary;
  EXPECT_NE(summary.find("penetration"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("nan"), std::string::npos);
  EXPECT_FALSE(test::slurp(dir + "/timeseries.csv").empty());
}

}  // namespace
}  // namespace pushbelt
