// Lateral guidance of the ring packs (docs/element_model.md, issue 14 part 4). The saddle is
// crowned across the belt and each layer's inner edge meets the neck's side wall.
//  - One block, one layer placed by hand: the saddle force of a pack displaced by e on a crown of
//    radius R is k delta along the crown's normal, tilted by asin(e / (R + h)) (the geometry a
//    point on a cylinder gives: the tilt points away from the top, as for a ball on a dome); a pack
//    pushed into the neck by delta gets k_pillar delta away from it, on the block the reaction.
//  - The variator at LOW and OD (the belt planes of the two pulleys differ by the misalignment):
//    after a short run every layer of both packs is on its saddle within the geometric clearance,
//    (saddle width - ring width) / 2 each side of the saddle's middle.
// For the numbers of docs/element_model.md: PB_OFFSETS=1 prints the offsets along the run,
// PB_SECOND_HALF=<s> lengthens the measured part (default 0.003 s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "contact/ring_spline.hpp"
#include "sim/engine/stages.hpp"
#include "sim/engine/step.hpp"
#include "sim/run/run.hpp"
#include "tests/support/dem_fixture.hpp"

namespace pushbelt {
namespace {

// Block 0 upright at the origin (geometry frame = world frame); layer 0 of pack 0 a straight
// line of nodes along x through `centre`, every other body parked far away.
Data one_block_one_layer(const Model& m, const Vec3& centre) {
  Data d = make_data(m);
  test::park_everything(m, d);
  test::place_block(m, d, 0, Vec3::Zero(), Mat3::Identity());
  const int n = m.ring.nodes;
  const double spacing = m.ring.segment_rest[0];
  // Every other layer straight over its saddle, centred and 1 um clear of the one beneath (the
  // saddle and head planes are unbounded, so a layer parked away would touch them).
  for (int l = 0; l < m.ring.layer_count(); ++l) {
    const int pack = l / m.ring.layers, k = l % m.ring.layers;
    const Vec3 line = l == 0 ? centre
                             : Vec3(0.0, m.block.geom.saddle_height + (k + 0.5) * m.ring.thickness + 1e-6, m.ring.pack_z[pack]);
    for (int i = 0; i < n; ++i) d.rings.pos[std::size_t(l) * n + i] = line + Vec3((i - n / 2) * spacing, 0.0, 0.0);
  }
  for (SplineHint& h : d.saddle_hint) h = {n / 2 - 1, 0.5};
  for (SplineHint& h : d.head_hint) h = {n / 2 - 1, 0.5};
  for (SplineHint& h : d.pillar_hint) h = {n / 2 - 1, 0.5};
  return d;
}

Vec3 saddle_point_world(const Model& m, const Data& d, int pack) {
  return d.blocks.pos[0] + d.block_rot[0] * m.block.saddle_points[std::size_t(pack) * m.block.saddle_per_pack];
}

TEST(PackGuidance, CrownedSaddleForceFollowsTheCrownNormal) {
  // One saddle point, so the whole pack stiffness acts at the point the geometry is set up for.
  const Model m = test::reference_model({{"belt.block.saddle_crown_radius_mm", "150"}, {"belt.rings.layers", "3"}, {"contact.saddle_points", "1"}});
  const double R = 0.15, k = m.block_ring.stiffness, half_t = 0.5 * m.ring.thickness;
  const double delta = 2e-6;  // the layer's inner surface this far into the saddle
  for (double e : {-4e-4, 0.0, 2.5e-4}) {
    // Pack centre on the crown's normal at angle phi, half a layer minus delta off the surface.
    const Vec3 s(-0.5 * m.block.geom.thickness, m.block.geom.saddle_height, m.ring.pack_z[0]);  // geometry frame = world
    ASSERT_NEAR((saddle_point_world(m, one_block_one_layer(m, s), 0) - s).norm(), 0.0, 1e-12);
    const double phi = std::asin(e / R);
    const Vec3 centre = s + Vec3(0.0, -R, 0.0) + (R + half_t - delta) * Vec3(0.0, std::cos(phi), std::sin(phi));
    Data d = one_block_one_layer(m, centre);
    stage_clear(m, d);
    stage_block_ring(m, d);
    const ContactPoint& c = d.saddle[0];
    EXPECT_NEAR(c.normal_force, k * delta, 1e-9 * k * delta) << e;
    // On the block: the reaction, lateral part k delta sin(phi) pushing the block towards the
    // offset side; so the ring is pushed away from the top, -N e / R to first order on the block.
    const Vec3 f = d.acc.block_force[0];
    EXPECT_NEAR(f.z(), -k * delta * std::sin(phi), 1e-9 * k * delta) << e;
    EXPECT_NEAR(f.y(), -k * delta * std::cos(phi), 1e-9 * k * delta) << e;
    // The ring nodes get the opposite force in the gather (the spline weights sum to one).
    stage_ring_gather(m, d);
    Vec3 on_ring = Vec3::Zero();
    for (int i = 0; i < m.ring.nodes; ++i) on_ring += d.acc.node_force[i];
    EXPECT_NEAR((on_ring + f).norm(), 0.0, 1e-9 * k * delta) << e;
  }
}

TEST(PackGuidance, FlatSaddleHasNoLateralForce) {
  const Model m = test::reference_model({{"belt.block.saddle_crown_radius_mm", "0"}, {"belt.rings.layers", "3"}, {"contact.saddle_points", "1"}});
  const double half_t = 0.5 * m.ring.thickness;
  const Vec3 centre(0.0, m.block.geom.saddle_height + half_t - 2e-6, m.ring.pack_z[0] + 3e-4);
  Data d = one_block_one_layer(m, centre);
  stage_clear(m, d);
  stage_block_ring(m, d);
  EXPECT_NEAR(d.saddle[0].normal_force, m.block_ring.stiffness * 2e-6, 1e-9);
  EXPECT_EQ(d.acc.block_force[0].z(), 0.0);
}

// Pack 0 (on the block's +z side) pushed delta into the neck: its edge at neck_width/2 - delta.
TEST(PackGuidance, PackPushedIntoTheNeckGetsThePillarPenalty) {
  const Model m = test::reference_model(
      {{"belt.block.saddle_crown_radius_mm", "0"}, {"belt.rings.layers", "3"}, {"contact.ring_pillar.enabled", "true"}, {"contact.saddle_points", "1"}});
  ASSERT_TRUE(m.ring_pillar_on);
  const double half_t = 0.5 * m.ring.thickness, delta = 3e-6;
  const double z = 0.5 * m.block.geom.neck_width + 0.5 * m.ring.width - delta;
  const Vec3 centre(0.0, m.block.geom.saddle_height + half_t - 1e-6, z);
  Data d = one_block_one_layer(m, centre);
  stage_clear(m, d);
  stage_block_ring(m, d);
  const ContactPoint& wall = d.pillar[0];  // block 0, pack 0, layer 0
  const double expected = m.ring_pillar.stiffness * delta;
  EXPECT_NEAR(wall.penetration, delta, 1e-12);
  EXPECT_NEAR(wall.normal_force, expected, 1e-9 * expected);
  // The layers above are centred: no wall contact for them.
  for (int k = 1; k < m.ring.layers; ++k) EXPECT_EQ(d.pillar[k].normal_force, 0.0) << k;
  // The block gets the reaction towards the neck (-z); the layer +z.
  EXPECT_NEAR(d.acc.block_force[0].z(), -expected, 1e-9 * expected);
  stage_ring_gather(m, d);
  double on_ring = 0;
  for (int i = 0; i < m.ring.nodes; ++i) on_ring += d.acc.node_force[i].z();
  EXPECT_NEAR(on_ring, expected, 1e-9 * expected);
  // Clear of the wall by 1 um: nothing.
  Data clear = one_block_one_layer(m, centre + Vec3(0.0, 0.0, delta + 1e-6));
  stage_clear(m, clear);
  stage_block_ring(m, clear);
  EXPECT_EQ(clear.pillar[0].normal_force, 0.0);
}

// Lateral offset of every layer of both packs from the middle of each block's saddle, the largest
// over all blocks: the layer's spline point nearest the saddle point, along the block's z axis.
struct Offsets {
  std::array<double, 2> max_abs{0.0, 0.0};
};
Offsets pack_offsets(const Model& m, const Data& d) {
  Offsets o;
  const int n = m.ring.nodes;
  for (int b = 0; b < m.block.count; ++b) {
    const Mat3& R = d.block_rot[b];
    const Vec3 up = R * m.block.radial_axis, axial = R * m.block.axial_axis;
    for (int pack = 0; pack < 2; ++pack) {
      // The saddle's middle point and its walking hint (records (b * 2 + pack) * points + i).
      const int points = m.block.saddle_per_pack;
      const Vec3 s = d.blocks.pos[b] + R * m.block.middle_saddle_point(pack);
      const SplineHint& h = d.saddle_hint[std::size_t(b * 2 + pack) * points + points / 2];
      for (int k = 0; k < m.ring.layers; ++k) {
        const std::size_t base = std::size_t(m.ring.layer_index(pack, k)) * n;
        const Vec3 q = s + ((k + 0.5) * m.ring.thickness) * up;
        const SplinePoint sp = closest_on_spline({&d.rings.pos[base], &d.ring_scale[base], n}, q, h.segment, h.u, 20);
        o.max_abs[pack] = std::max(o.max_abs[pack], std::fabs((sp.position - s).dot(axial)));
      }
    }
  }
  return o;
}

// A short run at the ratio, the largest offsets over its second half (sampled every 0.2 ms).
Offsets run_offsets(double ratio, const std::vector<Override>& extra = {}) {
  std::vector<Override> o = {{"belt.rings.layers", "3"},          {"belt.rings.nodes_per_layer", "60"},
                             {"operation.ratio", std::to_string(ratio)}, {"simulation.end_time", "0.006"},
                             {"simulation.ramp_time", "0.002"},          {"simulation.threads", "1"}};
  o.insert(o.end(), extra.begin(), extra.end());
  const Model m = test::reference_model(o);
  Data d = make_data(m);
  assemble_belt(m, d);
  Model first = m;
  first.opt.end_time = 0.003;
  run_simulation(first, d, RunConfig{});
  Offsets worst;
  if (std::getenv("PB_OFFSETS")) {
    Data d0 = make_data(m);
    assemble_belt(m, d0);
    const Offsets a = pack_offsets(m, d0);
    std::printf("at assembly: %.1f %.1f um\n", a.max_abs[0] * 1e6, a.max_abs[1] * 1e6);
  }
  const double second_half = std::getenv("PB_SECOND_HALF") ? std::atof(std::getenv("PB_SECOND_HALF")) : 0.003;
  const long steps = std::lround(second_half / m.opt.dt), every = std::max(1L, std::lround(2e-4 / m.opt.dt));
  for (long k = 1; k <= steps; ++k) {
    step(m, d);
    if (k % every == 0) {
      const Offsets now = pack_offsets(m, d);
      for (int p = 0; p < 2; ++p) worst.max_abs[p] = std::max(worst.max_abs[p], now.max_abs[p]);
      if (std::getenv("PB_OFFSETS")) std::printf("t %.4f: %.1f %.1f um\n", d.time, now.max_abs[0] * 1e6, now.max_abs[1] * 1e6);
    }
  }
  EXPECT_TRUE(d.diagnosis.empty()) << d.diagnosis;
  return worst;
}

double half_clearance(const Model& m) { return 0.5 * (m.block.geom.saddle_width() - m.ring.width); }

TEST(PackGuidance, PacksRunOnTheirSaddlesAtLowAndOverdrive) {
  const Model m = test::reference_model();
  const double bound = half_clearance(m);
  ASSERT_GT(bound, 0.0);
  for (double ratio : {0.45, 2.25}) {
    const Offsets o = run_offsets(ratio, {{"contact.ring_pillar.enabled", "true"}, {"contact.ring_ring_normal", "blocks"}});
    std::printf("ratio %.2f: max |z offset| pack 0 %.1f um, pack 1 %.1f um (clearance %.1f um)\n", ratio, o.max_abs[0] * 1e6,
                o.max_abs[1] * 1e6, bound * 1e6);
    for (int p = 0; p < 2; ++p) EXPECT_LT(o.max_abs[p], bound) << "ratio " << ratio << " pack " << p;
  }
}

// The same runs with the guidance off (flat saddle, no neck walls, the layer normal in the belt
// plane): the numbers of the report, not a check (run with --gtest_also_run_disabled_tests).
TEST(PackGuidance, DISABLED_OffsetsWithoutGuidance) {
  for (double ratio : {0.45, 2.25}) {
    const Offsets o = run_offsets(ratio, {{"belt.block.saddle_crown_radius_mm", "0"},
                                          {"contact.ring_pillar.enabled", "false"},
                                          {"contact.ring_ring_normal", "belt-plane"}});
    std::printf("unguided ratio %.2f: max |z offset| pack 0 %.1f um, pack 1 %.1f um\n", ratio, o.max_abs[0] * 1e6, o.max_abs[1] * 1e6);
  }
}

}  // namespace
}  // namespace pushbelt
