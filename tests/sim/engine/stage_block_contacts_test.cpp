// Block contacts against independent answers: a block pressed into the groove carries the
// clamping force through the wedge (radial = 2 tan(beta) axial), and two blocks meeting in free
// space exchange no force before they touch and keep their total momentum through the impact.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/engine/stages.hpp"
#include "tests/support/dem_fixture.hpp"

namespace pushbelt {
namespace {

// One row of flank points (each level's point where the flat flank is tangent to the cone) and the
// reference's two rows across the thickness (fixed points t / 4 either side of the mid-plane, which
// sit x^2 / (2 r), about 2 um, further out on the cone, so they are pressed in by 6 um).
void clamped_block_balances_through_the_wedge(int rows) {
  const Model m = test::reference_model({{"contact.flank_rows", std::to_string(rows)}});
  Data d = make_data(m);
  test::park_everything(m, d);
  // Block 0 on the secondary, at the middle of the wrap, pushed radially inward by dr: every
  // flank contact line then penetrates its sheave by dr sin(beta) (at the thickness where the
  // flat flank is tangent to the cone, its mid-plane radial here).
  const BeltCurve curve = pitch_curve(m);
  const PathPoint p = curve.at(curve.segment_start(PathSegment::secondary_arc) + 0.5 * curve.segment_length(PathSegment::secondary_arc));
  const double dr = rows == 1 ? 2e-6 : 6e-6;
  const double zb = m.pulley[secondary].belt_plane_z(d.pulley[secondary].c);
  // Rocking edge half a thickness ahead of the path point, so the block's mid-plane is radial.
  const Vec3 edge = p.position + 0.5 * m.block.geom.thickness * p.tangent - dr * p.normal;
  test::place_block(m, d, 0, Vec3(edge.x(), edge.y(), zb), block_geometry_frame(p));
  stage_clear(m, d);
  stage_block_sheave(m, d);

  const PulleyModel& pm = m.pulley[secondary];
  const double delta = dr * pm.sin_beta;
  const int np = int(m.block.flank_points.size());
  double total_normal = 0;
  for (int j = 0; j < np; ++j) {
    const ContactPoint& c = d.flank[j];
    ASSERT_TRUE(c.active) << "point " << j;
    if (rows == 1) {
      EXPECT_NEAR(c.penetration, delta, 1e-4 * delta) << "point " << j;
      EXPECT_NEAR(c.normal_force, m.block_pulley.stiffness * delta, 1e-3 * m.block_pulley.stiffness * delta);
    } else {
      EXPECT_GT(c.penetration, 0.3 * delta) << "point " << j;
      EXPECT_LT(c.penetration, delta) << "point " << j;
    }
    total_normal += c.normal_force;
  }
  const SheaveReaction& r = d.acc.sheave[0];
  EXPECT_EQ(r.pulley, secondary);
  // Axial: each sheave takes half the normal force times cos(beta), the two in opposite senses.
  const double axial = 0.5 * total_normal * pm.cos_beta;
  EXPECT_NEAR(std::fabs(r.axial_moveable), axial, 1e-6 * axial);
  EXPECT_NEAR(r.axial_fixed, -r.axial_moveable, 1e-6 * axial);
  // Radial: the sheaves push the block outward with 2 tan(beta) times the clamping force.
  const Vec3 radial_dir = (p.position - pm.axis).normalized();
  // (Two rows: each point's cone normal is turned by x / r about the axis, so its radial part is
  // cos(x / r) of it, 4e-5 less at x = t / 4.)
  const double turned = rows == 1 ? 1e-6 : 1e-4;
  EXPECT_NEAR(d.acc.block_force[0].dot(radial_dir), 2.0 * std::tan(std::atan(pm.tan_beta)) * axial, turned * axial);
  EXPECT_NEAR(d.acc.block_force[0].z(), 0.0, 1e-9 * axial);
  // No motion, no friction, no torque on the shaft.
  EXPECT_NEAR(r.torque, 0.0, 1e-9);
}

TEST(BlockSheave, ClampedBlockBalancesTheClampingForceThroughTheWedge) {
  clamped_block_balances_through_the_wedge(1);
  clamped_block_balances_through_the_wedge(2);
}

TEST(BlockSheave, BlockOutsideTheGrooveFeelsNothing) {
  const Model m = test::reference_model();
  Data d = make_data(m);
  test::park_everything(m, d);
  const BeltCurve curve = pitch_curve(m);
  const PathPoint p = curve.at(curve.segment_start(PathSegment::primary_arc) + 0.3 * curve.segment_length(PathSegment::primary_arc));
  const double zb = m.pulley[primary].belt_plane_z(d.pulley[primary].c);
  // 5 um outward: the groove is wider there than the block.
  test::place_block(m, d, 0, Vec3(p.position.x(), p.position.y(), zb) + 5e-6 * p.normal, block_geometry_frame(p));
  stage_clear(m, d);
  stage_block_sheave(m, d);
  EXPECT_EQ(d.acc.block_force[0].norm(), 0.0);
  EXPECT_EQ(d.acc.sheave[0].pulley, primary);
}

TEST(BlockBlock, NoForceBeforeContactAndMomentumKeptThroughTheImpact) {
  // The sharp edge: the four front points on the front face's plane, the gap the one between the
  // faces (an unpitched neighbour of the rolling edge touches the same plane, on the cylinder's top).
  const Model m = test::reference_model({{"belt.block.rocking_edge_radius", "0"}});
  Data d = make_data(m);
  test::park_everything(m, d);
  // Block 1 at rest, block 0 behind it with a 20 um gap closing at 0.5 m/s, far from everything.
  const Mat3 frame = Mat3::Identity();
  const double t = m.block.geom.thickness, gap = 20e-6;
  test::place_block(m, d, 1, Vec3(0.0, 0.5, 0.0), frame);
  test::place_block(m, d, 0, Vec3(-t - gap, 0.5, 0.0), frame);
  d.blocks.vel[0] = Vec3(0.5, 0.0, 0.0);
  const Vec3 p0 = m.block.mass * (d.blocks.vel[0] + d.blocks.vel[1]);
  bool touched = false;
  double first_contact_time = -1;
  for (int k = 0; k < 400000 && d.time < 2e-4; ++k) {
    stage_clear(m, d);
    stage_block_pairs(m, d);
    stage_block_pair_gather(m, d);
    const bool force = d.acc.block_force[0].norm() > 0 || d.acc.block_force[1].norm() > 0;
    if (force && !touched) {
      touched = true;
      first_contact_time = d.time;
    }
    stage_integrate(m, d);
  }
  ASSERT_TRUE(touched);
  // Closing 20 um at 0.5 m/s takes 40 us: no force before (within one step).
  EXPECT_NEAR(first_contact_time, gap / 0.5, 2 * m.opt.dt);
  const Vec3 p1 = m.block.mass * (d.blocks.vel[0] + d.blocks.vel[1]);
  EXPECT_LT((p1 - p0).norm(), 1e-12 * p0.norm());
  // After the impact they separate; the damper keeps the restitution below one.
  const double v_rel = d.blocks.vel[1].x() - d.blocks.vel[0].x();
  EXPECT_GT(v_rel, 0.0);
  EXPECT_LT(v_rel, 0.5);
  EXPECT_EQ(d.acc.block_force[2].norm(), 0.0);  // parked blocks never took part
}

// A mesh's rounded rocking edge (5 mm, assets/) rolls: with the block ahead pitched by theta, the
// pair stage presses where the edge's profile touches a plane of that pitch (block_geometry.hpp
// rocking_edge_contact), moving down the edge as theta grows, not on one ridge.
TEST(BlockBlock, RoundedMeshEdgeTouchesWhereItsProfileMeetsThePitchedNeighbour) {
  const Model m = test::reference_model({{"belt.block.contact", "mesh"}, {"belt.block.rocking_edge_radius", "0"},
                                         {"belt.block.mesh", std::string(PUSHBELT_SOURCE_DIR) + "/assets/meshes/block_p811_rounded_edge_5mm.obj"}});
  ASSERT_TRUE(m.block.rocking_edge.rolls());
  const double t = m.block.geom.thickness, depth = 0.2e-6;
  double previous_y = 1;
  for (double theta : {0.02, 0.06, 0.1}) {
    Data d = make_data(m);
    test::park_everything(m, d);
    d.capture.on = true;
    d.capture.face.assign(d.face.size(), ContactDetail{});
    d.capture.nose.assign(d.nose.size(), ContactDetail{});
    const Vec3 origin(0.0, 0.5, 0.0);
    test::place_block(m, d, 0, origin, Mat3::Identity());
    // The block ahead pitched down by theta, its back face depth behind the expected contact.
    const Eigen::Vector2d u(std::cos(theta), -std::sin(theta));
    const Eigen::Vector2d c = rocking_edge_contact(m.block.rocking_edge, u);
    const Mat3 frame = Eigen::AngleAxisd(-theta, Vec3::UnitZ()).toRotationMatrix();
    const Vec3 u3(u.x(), u.y(), 0.0);
    test::place_block(m, d, 1, origin + Vec3(c.x(), c.y(), 0.0) + (t - depth) * u3, frame);
    stage_clear(m, d);
    stage_block_pairs(m, d);
    for (int j = 0; j < 2; ++j) {
      ASSERT_GT(d.face[std::size_t(j)].normal_force, 0.0) << theta;
      const Vec3 g = d.capture.face[std::size_t(j)].at - origin;
      EXPECT_NEAR(g.x(), c.x(), 1e-12) << theta;
      EXPECT_NEAR(g.y(), c.y(), 1e-12) << theta;
    }
    // Down the edge by about r dtheta from one pitch to the next (0.2 mm at 0.04 rad).
    if (previous_y < 1) EXPECT_LT(c.y(), previous_y - 0.5 * 5e-3 * 0.04) << theta;
    previous_y = c.y();
  }
}

}  // namespace
}  // namespace pushbelt
