// The warm start (simulation.warm_start: reduced; sim/engine/warm_start.cpp, the assembly's use
// of it): the assembled state, evaluated by the element level's own contact and ring laws before
// any step, carries the reduced pushbelt model's forces: its clamping forces on both sheaves, its
// band tension, its strand compressions; the play sits where the model has no compression and the
// ring layers are stretched as its strands' tensions ask.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/core/input_error.hpp"
#include "sim/engine/belt_assembly.hpp"
#include "sim/engine/step.hpp"
#include "sim/engine/warm_start.hpp"
#include "tests/support/scenes.hpp"

namespace pushbelt {
namespace {

// LOW at about half the pushbelt model's torque capacity at 20 kN (tau 0.5 of the quick plan).
// One row of flank points: the sinks below are those of every flank point pressed in alike (two
// rows across the thickness sit x^2 / (2 R) apart on the cone).
const std::vector<Override> low_loaded = {{"operation.ratio", "0.45"}, {"operation.primary_torque", "42"},
                                          {"operation.primary_speed", "300"}, {"contact.flank_rows", "1"}};

std::vector<Override> with(std::vector<Override> a, const std::vector<Override>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(WarmStart, TheAssembledBeltCarriesThePushbeltModelsForces) {
  const Model m = scenes::reference_model(with(low_loaded, {{"simulation.warm_start", "reduced"}}));
  ASSERT_TRUE(m.warm.on);
  const VariatorForces& model = m.warm.forces;
  ASSERT_EQ(model.regime, "low_positive");
  const AssembledForces f = assembled_forces(m);
  // The sheaves (the secondary's set force, the primary's Psi Fs) and the rings' mean tension are
  // what the corrections of the build matched, to their tolerance.
  EXPECT_NEAR(f.axial[secondary], model.Fs, 1e-3 * model.Fs);
  EXPECT_NEAR(f.axial[primary], model.Fp, 1e-3 * model.Fp);
  EXPECT_NEAR(f.band_tension, m.warm.band_tension, 1e-3 * m.warm.band_tension);
  EXPECT_EQ(m.warm.assembled_Fs, f.axial[secondary]);
  // The corrections' sinks are where the first guess of every flank point pressed in alike put
  // them, give or take the rows that do not touch (a few tenths of a micrometre on 10-15 um).
  const double sin_beta = m.pulley[primary].sin_beta;
  EXPECT_GT(m.warm.sink[primary], 5e-6);
  EXPECT_GT(m.warm.sink[secondary], 1e-6);
  EXPECT_LT(m.warm.sink[primary], 5e-6 / sin_beta);
  // The strands were not corrected: strand A (lower, out of the primary) pushes with the model's
  // Q_A by the blocks' own contact law at their placement; strand B has the play and no force.
  EXPECT_GT(model.compression_a, 1000.0);
  EXPECT_EQ(model.compression_b, 0.0);
  EXPECT_NEAR(f.strands.lower, model.compression_a, 0.02 * model.compression_a);
  EXPECT_EQ(f.strands.lower_touching, f.strands.lower_blocks);
  EXPECT_GT(f.strands.lower_blocks, 20);
  EXPECT_EQ(f.strands.upper_touching, 0);
  EXPECT_EQ(f.strands.upper, 0.0);
}

// A 5 mm rolling rocking edge keeps the strands' blocks a thickness apart and the arcs' pitch length
// the sharp edge's (belt/block_geometry.hpp), so the warm start's stations still give the model's
// strand forces: a cylinder standing proud of the flat face by rho (1 - cos theta_0) pressed
// every strand block about 4 um into the next and put 1.3 kN more into strand A here.
TEST(WarmStart, ARollingEdgeLeavesTheStrandsAsTheModelHasThem) {
  const Model m = scenes::reference_model(with(low_loaded, {{"simulation.warm_start", "reduced"}, {"belt.block.rocking_edge_radius", "0.005"}}));
  ASSERT_TRUE(m.block.rocking_edge.rolls());
  const VariatorForces& model = m.warm.forces;
  const AssembledForces f = assembled_forces(m);
  EXPECT_NEAR(f.strands.lower, model.compression_a, 0.02 * model.compression_a);
  EXPECT_EQ(f.strands.upper_touching, 0);
  EXPECT_EQ(f.strands.upper, 0.0);
}

TEST(WarmStart, AColdStartAtTheSamePointCarriesTheRingsAssemblyTensionInstead) {
  // Why a cold start takes revolutions: its rings carry the tension they were cut for, well off
  // the one this point's clamping force asks for, and no block pushes.
  const Model cold = scenes::reference_model(low_loaded);
  const Model warm = scenes::reference_model(with(low_loaded, {{"simulation.warm_start", "reduced"}}));
  ASSERT_FALSE(cold.warm.on);
  const AssembledForces f = assembled_forces(cold);
  EXPECT_NEAR(f.band_tension, cold.ring.assembly_tension, 0.05 * cold.ring.assembly_tension);
  EXPECT_GT(warm.warm.band_tension - f.band_tension, 0.2 * f.band_tension);
  EXPECT_EQ(f.strands.lower, 0.0);
}

TEST(WarmStart, ThePlayGathersWhereTheModelHasNoCompression) {
  const Model m = scenes::reference_model(with(low_loaded, {{"simulation.warm_start", "reduced"}}));
  const double L = m.dims.belt_length + 2.0 * M_PI * m.block.edge_height;
  const double zp = m.pulley[primary].belt_plane_z(m.pulley[primary].c_target);
  const double zs = m.pulley[secondary].belt_plane_z(warm_secondary_face(m));
  const BeltCurve edges(m.warm.path, m.dims.center_distance, m.block.edge_height, zp, zs);
  const std::vector<double> s = block_stations(m, edges);
  ASSERT_EQ(int(s.size()), m.block.count);
  // The loop closes: the spacings add up to its length, the gaps of the open blocks to the play
  // plus the compressed blocks' overlap.
  double open_gaps = 0, overlap = 0;
  for (int b = 0; b < m.block.count; ++b) {
    double spacing = s[std::size_t((b + 1) % m.block.count)] - s[std::size_t(b)];
    if (spacing < 0) spacing += edges.length();
    const double gap = spacing - m.block.geom.thickness;
    const bool compressed = warm_compression_at(m.warm, edges.at(s[std::size_t(b)])) > 1e-6;
    if (compressed) {
      EXPECT_LE(gap, 0.0) << "block " << b;
      // Pressed together by Q on the rocking edge's two points at most (the arcs).
      EXPECT_GT(gap, -m.warm.forces.compression_a / (2.0 * m.block_block.stiffness) * 1.01) << "block " << b;
      overlap -= gap;
    } else {
      EXPECT_GT(gap, 0.0) << "block " << b;
      open_gaps += gap;
    }
  }
  const double edge_loop = edges.length();
  EXPECT_NEAR(open_gaps - overlap, edge_loop - m.block.count * m.block.geom.thickness, 1e-9);
  // The warm path's loop differs from the rigid one's by the radii's shift only (micrometres).
  EXPECT_NEAR(edge_loop, L, 2e-4);
}

TEST(WarmStart, RingLayersAreStretchedByTheStrandsTensions) {
  const Model m = scenes::reference_model(with(low_loaded, {{"simulation.warm_start", "reduced"}}));
  Data d = make_data(m);
  assemble_belt(m, d);
  // Mean node spacing of the inner layer of pack 0 on each strand, away from the arcs.
  const BeltCurve curve = pitch_curve(m);
  double sum[2] = {0, 0};
  int count[2] = {0, 0};
  const int n = m.ring.nodes;
  for (int i = 0; i < n; ++i) {
    const Vec3& a = d.rings.pos[std::size_t(i)];
    const Vec3& b = d.rings.pos[std::size_t((i + 1) % n)];
    const double reach[2] = {m.pulley[primary].outer_radius, m.pulley[secondary].outer_radius};
    const PathPoint pa = curve.locate(a, reach[0], reach[1]), pb = curve.locate(b, reach[0], reach[1]);
    if (pa.segment != pb.segment) continue;
    const int which = pa.segment == PathSegment::lower_strand ? 0 : pa.segment == PathSegment::upper_strand ? 1 : -1;
    if (which < 0) continue;
    sum[which] += (b - a).norm();
    ++count[which];
  }
  ASSERT_GT(count[0], 5);
  ASSERT_GT(count[1], 5);
  const double ratio = (sum[0] / count[0]) / (sum[1] / count[1]);
  // Hooke's law on every layer alike: l_A / l_B = 1 + (S_A - S_B) / (packs layers EA) to first order.
  const double expected = (m.warm.forces.tension_a - m.warm.forces.tension_b) / (m.ring.packs * m.ring.layers * m.ring.EA);
  ASSERT_GT(expected, 1e-5);
  EXPECT_NEAR(ratio - 1.0, expected, 0.05 * expected);
}

TEST(WarmStart, AtMedAndZeroTorqueTheRadiiMoveByTheSinkOnly) {
  // rg 1 and zero torque with rings cut for this clamping force (the default fit force is the
  // operating one): the model's band tension is the rings' assembly tension and both pulleys carry
  // Fs, so both sink alike, and the secondary's radius grows by what the primary's sinks (the two
  // wraps equal, the loop's length kept).
  const Model m = scenes::reference_model({{"operation.primary_torque", "0"}, {"simulation.warm_start", "reduced"}, {"contact.flank_rows", "1"}});
  ASSERT_NEAR(m.warm.forces.Fs, 20000.0, 1e-9);
  ASSERT_NEAR(m.warm.forces.psi, 1.0, 1e-9);
  const double sink = m.warm.sink[primary];
  EXPECT_NEAR(m.path.Rp - m.warm.path.Rp, sink, 1e-15);
  EXPECT_NEAR(m.warm.sink[secondary], sink, 0.01 * sink);
  EXPECT_NEAR(m.warm.path.Rs - m.path.Rs, sink, 0.05 * sink);
  // About the frictionless wedge's: each flank carries Fs / cos(beta) over the blocks in the wrap,
  // a point d = F / k of it, d / sin(beta) radially; the rows that do not touch and the arcs' end
  // blocks take some of it.
  const double in_wrap = m.block.count * m.path.Rs * m.path.wrap_secondary / m.dims.belt_length;
  const double per_point = 20000.0 / m.pulley[secondary].cos_beta / in_wrap * 2.0 / double(m.block.flank_points.size());
  const double wedge = per_point / m.block_pulley.stiffness / m.pulley[secondary].sin_beta;
  EXPECT_NEAR(sink, wedge, 0.25 * wedge);
}

TEST(WarmStart, DeformableSheavesStartDeflectedByTheAssembledLoads) {
  // MED, 80 N m, plate sheaves: the faces start in their static answer to the belt's loads, and
  // the belt sits deeper by what they give way; the clamping forces are still the model's.
  const Model m = scenes::deformable_model({{"simulation.warm_start", "reduced"}});
  ASSERT_TRUE(m.warm.sheaves_deflected);
  const Model rigid = scenes::reference_model({{"simulation.warm_start", "reduced"}});
  EXPECT_NEAR(m.warm.assembled_Fs, m.warm.forces.Fs, 1e-3 * m.warm.forces.Fs);
  EXPECT_NEAR(m.warm.assembled_Fp, m.warm.forces.Fp, 1e-3 * m.warm.forces.Fp);
  // The plates give way by far more than the flank contacts: the sinks are many times the rigid ones.
  for (int pi = 0; pi < 2; ++pi) EXPECT_GT(m.warm.sink[pi], 5.0 * rigid.warm.sink[pi]) << pi;
  // The assembly starts every face at the warm start's state.
  Data d = make_data(m);
  assemble_belt(m, d);
  double largest = 0;
  for (int face = 0; face < 4; ++face) {
    EXPECT_EQ(d.sheave_face[face].field.table, m.warm.sheave_face[face].field.table) << face;
    for (double v : d.sheave_face[face].field.table) largest = std::max(largest, std::fabs(v));
  }
  EXPECT_GT(largest, 1e-5);
  // With the deflection switched off (the ablation) the faces stay flat and the sinks are the
  // rigid sheaves' own.
  const Model held = scenes::deformable_model({{"simulation.warm_start", "reduced"}, {"simulation.disable", "sheave_deflection"}});
  EXPECT_FALSE(held.warm.sheaves_deflected);
  for (int pi = 0; pi < 2; ++pi) EXPECT_NEAR(held.warm.sink[pi], rigid.warm.sink[pi], 1e-3 * rigid.warm.sink[pi]) << pi;
}

TEST(WarmStart, PointsItCannotStartFromAreRefusedNamingTheKey) {
  auto refused = [](const std::vector<Override>& sets, const std::string& key) {
    try {
      scenes::reference_model(with(sets, {{"simulation.warm_start", "reduced"}}));
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      return;
    }
    ADD_FAILURE() << "not refused: " << key;
  };
  refused({{"operation.secondary_sheave", "position"}}, "simulation.warm_start");
  refused({{"operation.primary_sheave", "force"}}, "simulation.warm_start");
  refused({{"operation.secondary_load", "speed"}}, "simulation.warm_start");
  refused({{"operation.primary_torque", "400"}}, "operation.primary_torque");
}

}  // namespace
}  // namespace pushbelt
