// The indeterminate stick of a rigid groove (docs/design.md §7, issue 14): a block pressed into the
// groove by a radial load F can hold any radial friction within +-mu N in equilibrium, so an
// elastic stick that never relaxes keeps whatever its entry left. With the creeping stick
// (contact.block_pulley.stick_relaxation_time) the radial friction must relax to zero whatever the
// entry history, and the flanks then carry the load through the wedge alone: sum N sin(beta) = F.
// The groove relaxes slower than the contact: while the friction relaxes the block sinks in, and
// its sinking speed keeps the creeping spring stretched. With a sink s, N = kn s sin(beta) and the
// radial friction kt tau s' cos^2(beta) per point, so F - sum N sin(beta) decays with
//   T = kt tau cos^2(beta) / (kn sin^2(beta)),
// about 16 tau for the reference contact (beta 11 deg, kt / kn = 0.6).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/engine/stages.hpp"
#include "tests/support/dem_fixture.hpp"

namespace pushbelt {
namespace {

struct Settled {
  double normal = 0;           // sum of the flank normal forces [N]
  double radial_friction = 0;  // sum of the flank friction along the outward radius [N]
  double radial_friction_early = 0, radial_friction_mid = 0;  // the same at 1/6 and 1/3 of the duration [N]
  double travel = 0, travel_mid = 0;  // the block's travel along the groove, at the end and at half time [m]
  double speed = 0;                   // its speed along the groove at the end [m/s]
};

// Block 0 at the middle of the secondary wrap, started `start` outside the groove (negative:
// pressed in), then pushed inward by F for `duration` with everything else at rest, and along the
// groove by `push` from `push_from` on (its travel counted from there).
Settled press_into_groove(const Model& m, double start, double F, double duration, double push = 0, double push_from = 0) {
  Data d = make_data(m);
  test::park_everything(m, d);
  const BeltCurve curve = pitch_curve(m);
  const PathPoint p = curve.at(curve.segment_start(PathSegment::secondary_arc) + 0.5 * curve.segment_length(PathSegment::secondary_arc));
  const double zb = m.pulley[secondary].belt_plane_z(d.pulley[secondary].c);
  const Vec3 edge = p.position + 0.5 * m.block.geom.thickness * p.tangent + start * p.normal;
  test::place_block(m, d, 0, Vec3(edge.x(), edge.y(), zb), block_geometry_frame(p));
  const Vec3 outward(p.normal.x(), p.normal.y(), 0.0);
  const int steps = int(duration / m.opt.dt);
  auto radial_friction = [&] {
    double f = 0;
    for (std::size_t j = 0; j < m.block.flank_points.size(); ++j) f += d.flank[j].friction.dot(outward);
    return f;
  };
  const Vec3 along(p.tangent.x(), p.tangent.y(), 0.0);
  const int push_step = int(push_from / m.opt.dt);
  Vec3 x0 = d.blocks.pos[0];
  Settled s;
  for (int k = 0; k < steps; ++k) {
    if (k == push_step) x0 = d.blocks.pos[0];
    stage_clear(m, d);
    stage_block_sheave(m, d);
    d.acc.block_force[0] += -F * outward + (k >= push_step ? push : 0.0) * along;
    stage_integrate(m, d);
    if (k == steps / 6) s.radial_friction_early = radial_friction();
    if (k == steps / 3) s.radial_friction_mid = radial_friction();
    if (k == steps / 2) s.travel_mid = (d.blocks.pos[0] - x0).dot(along);
  }
  for (std::size_t j = 0; j < m.block.flank_points.size(); ++j) s.normal += d.flank[j].normal_force;
  s.radial_friction = radial_friction();
  s.travel = (d.blocks.pos[0] - x0).dot(along);
  s.speed = d.blocks.vel[0].dot(along);
  return s;
}

// The creep laws as the tests set them, whatever the reference's defaults.
// One row of flank points: the closed forms below count the points of one line along each flank.
std::vector<Override> flank_creep(double tau, double length, const std::string& bound = "all") {
  return {{"contact.flank_rows", "1"},
          {"contact.block_pulley.stick_relaxation_time", std::to_string(tau)},
          {"contact.block_pulley.stick_creep_length", std::to_string(length)},
          {"contact.block_pulley.stick_creep_bound", bound}};
}

TEST(StickRelaxation, RadialFrictionInARigidGrooveRelaxesWhateverTheEntry) {
  const double F = 40.0;  // about one block's share of the ring's radial load at MED
  const double tau = 2e-4, duration = 0.03;
  const Model creeping = test::reference_model(flank_creep(tau, 0.0));
  const PulleyModel& pm = creeping.pulley[secondary];
  const double T = (creeping.block_pulley.tangential_stiffness * tau + creeping.block_pulley.tangential_damping) *
                   pm.cos_beta * pm.cos_beta / (creeping.block_pulley.stiffness * pm.sin_beta * pm.sin_beta);
  ASSERT_GT(duration, 8 * T);
  // Falling in from 5 um outside and pushed out from 8 um too deep: opposite entries.
  for (double start : {5e-6, -8e-6}) {
    const Settled s = press_into_groove(creeping, start, F, duration);
    EXPECT_LT(std::fabs(s.radial_friction), 0.02 * F) << "entry " << start;
    EXPECT_NEAR(s.normal * pm.sin_beta, F, 0.02 * F) << "entry " << start;
    // From 1/6 to 1/3 of the run the friction decays by exp(-duration / (6 T)).
    const double expected = std::exp(-duration / (6 * T));
    EXPECT_NEAR(s.radial_friction_mid / s.radial_friction_early, expected, 0.1 * expected) << "entry " << start;
  }
  const double sin_beta = pm.sin_beta;
  // The elastic stick that never relaxes keeps each entry's friction: the two entries end apart.
  const Model elastic = test::reference_model(flank_creep(0.0, 0.0));
  const Settled in = press_into_groove(elastic, 5e-6, F, 0.012);
  const Settled out = press_into_groove(elastic, -8e-6, F, 0.012);
  EXPECT_GT(std::fabs(in.normal - out.normal), 0.05 * F / sin_beta) << in.normal << " vs " << out.normal;
  EXPECT_GT(std::fabs(in.radial_friction), 0.1 * F);
}

// The creep that follows the load (contact.block_pulley.stick_creep_velocity v_c): each point's
// Maxwell time is its sliding limit over kt v_c, so the groove forgets with
// T = (mu_s N kt / (kt v_c) + c) cos^2(beta) / (kn sin^2(beta)) at the points' settled load N,
// and the radial friction relaxes to zero from either entry as with a fixed time.
TEST(StickRelaxation, CreepVelocityRelaxesTheGrooveWhateverTheEntry) {
  const double F = 40.0, vc = 1e-3, duration = 0.03;
  std::vector<Override> keys = flank_creep(0.0, 0.0);
  keys.push_back({"contact.block_pulley.stick_creep_velocity", std::to_string(vc)});
  const Model creeping = test::reference_model(keys);
  const PulleyModel& pm = creeping.pulley[secondary];
  const ContactModel& c = creeping.block_pulley;
  // The settled load per flank point, from the wedge alone.
  const double n_point = F / pm.sin_beta / double(creeping.block.flank_points.size());
  const double tau = c.law.mu_static * n_point / (c.tangential_stiffness * vc);
  const double T = (c.tangential_stiffness * tau + c.tangential_damping) * pm.cos_beta * pm.cos_beta /
                   (c.stiffness * pm.sin_beta * pm.sin_beta);
  ASSERT_GT(duration, 8 * T);
  for (double start : {5e-6, -8e-6}) {
    const Settled s = press_into_groove(creeping, start, F, duration);
    EXPECT_LT(std::fabs(s.radial_friction), 0.02 * F) << "entry " << start;
    EXPECT_NEAR(s.normal * pm.sin_beta, F, 0.02 * F) << "entry " << start;
  }
}

// The bounded creep (contact.block_pulley.stick_creep_length L, the candidate for the flanks'
// default, p811_all_features.yaml): the groove's entry friction relaxes from either entry as without the bound, since that takes a few
// um of creep. A steady push along the seated block at half the friction limit, which the
// unbounded creep lets it slide through at about P / (n (kt tau + c)) for as long as it lasts, is
// held once the flank points have used their creep: the block stops (its most loaded points slide
// on a little once their creep is used, until the others take the load, so it stops after a few L).
TEST(StickRelaxation, BoundedCreepForgetsTheEntryAndHoldsASteadyPush) {
  const double F = 40.0, tau = 3e-5, length = 2e-5, duration = 0.03, seated = 0.003;
  const Model bounded = test::reference_model(flank_creep(tau, length));
  const Model unbounded = test::reference_model(flank_creep(tau, 0.0));
  const PulleyModel& pm = bounded.pulley[secondary];
  const ContactModel& c = bounded.block_pulley;
  for (double start : {5e-6, -8e-6}) {
    const Settled s = press_into_groove(bounded, start, F, duration);
    EXPECT_LT(std::fabs(s.radial_friction), 0.02 * F) << "entry " << start;
    EXPECT_NEAR(s.normal * pm.sin_beta, F, 0.02 * F) << "entry " << start;
  }
  // Half the friction limit of the settled flanks, mu_s N with N sin(beta) = F.
  const double points = double(bounded.block.flank_points.size());
  const double normal = F / pm.sin_beta;
  const double push = 0.5 * c.law.mu_static * normal;
  const Settled held = press_into_groove(bounded, 5e-6, F, duration, push, seated);
  const Settled crept = press_into_groove(unbounded, 5e-6, F, duration, push, seated);
  std::printf("held: travel %.3g m (%.3g at half time), speed %.3g m/s; unbounded: travel %.3g m, speed %.3g m/s\n", held.travel,
              held.travel_mid, held.speed, crept.travel, crept.speed);
  EXPECT_GT(held.travel, 0.5 * length);
  EXPECT_LT(held.travel, 5 * length);
  EXPECT_LT(std::fabs(held.speed), 1e-6);
  // Unbounded, the block slides on at the steady creep, of the order of P / (n (kt tau + c)):
  // over the second half of the run it moves on by a few L, the bounded one by a fraction of one.
  const double creep_speed = push / (points * (c.tangential_stiffness * tau + c.tangential_damping));
  EXPECT_GT(crept.speed, 0.5 * creep_speed);
  EXPECT_LT(held.travel - held.travel_mid, 0.1 * length);
  EXPECT_GT(crept.travel - crept.travel_mid, 1.5 * length);
}

// The bound across the running direction only (contact.block_pulley.stick_creep_bound radial):
// the entry's friction is radial, so it relaxes as with the whole bound; a push along the running
// direction, as the arcs' torque loads a block, is not bounded, so the block creeps through it as
// the unbounded creep does (to 1e-6), while the whole bound holds it.
TEST(StickRelaxation, RadialBoundForgetsTheEntryAndLeavesTheRunningCreepFree) {
  const double F = 40.0, tau = 3e-5, length = 2e-5, duration = 0.03, seated = 0.003;
  const Model radial = test::reference_model(flank_creep(tau, length, "radial"));
  const Model unbounded = test::reference_model(flank_creep(tau, 0.0));
  const Model bounded = test::reference_model(flank_creep(tau, length));
  const PulleyModel& pm = radial.pulley[secondary];
  for (double start : {5e-6, -8e-6}) {
    const Settled s = press_into_groove(radial, start, F, duration);
    EXPECT_LT(std::fabs(s.radial_friction), 0.02 * F) << "entry " << start;
    EXPECT_NEAR(s.normal * pm.sin_beta, F, 0.02 * F) << "entry " << start;
  }
  const double push = 0.5 * radial.block_pulley.law.mu_static * F / pm.sin_beta;
  const Settled free_run = press_into_groove(radial, 5e-6, F, duration, push, seated);
  const Settled crept = press_into_groove(unbounded, 5e-6, F, duration, push, seated);
  const Settled held = press_into_groove(bounded, 5e-6, F, duration, push, seated);
  std::printf("radial bound: travel %.6g m, speed %.6g m/s; unbounded: %.6g m, %.6g m/s; whole bound: %.3g m\n", free_run.travel,
              free_run.speed, crept.travel, crept.speed, held.travel);
  EXPECT_NEAR(free_run.travel / crept.travel, 1.0, 1e-6);
  EXPECT_NEAR(free_run.speed / crept.speed, 1.0, 1e-6);
  // Over the second half of the run it moves on by a few L; the whole bound by a fraction of one.
  EXPECT_GT(free_run.travel - free_run.travel_mid, 1.5 * length);
  EXPECT_LT(held.travel - held.travel_mid, 0.1 * length);
}

}  // namespace
}  // namespace pushbelt
