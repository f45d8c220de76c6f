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

#include "sim/engine/stages.hpp"
#include "tests/support/dem_fixture.hpp"

namespace pushbelt {
namespace {

struct Settled {
  double normal = 0;           // sum of the flank normal forces [N]
  double radial_friction = 0;  // sum of the flank friction along the outward radius [N]
  double radial_friction_early = 0, radial_friction_mid = 0;  // the same at 1/6 and 1/3 of the duration [N]
};

// Block 0 at the middle of the secondary wrap, started `start` outside the groove (negative:
// pressed in), then pushed inward by F for `duration` with everything else at rest.
Settled press_into_groove(const Model& m, double start, double F, double duration) {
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
  Settled s;
  for (int k = 0; k < steps; ++k) {
    stage_clear(m, d);
    stage_block_sheave(m, d);
    d.acc.block_force[0] -= F * outward;
    stage_integrate(m, d);
    if (k == steps / 6) s.radial_friction_early = radial_friction();
    if (k == steps / 3) s.radial_friction_mid = radial_friction();
  }
  for (std::size_t j = 0; j < m.block.flank_points.size(); ++j) s.normal += d.flank[j].normal_force;
  s.radial_friction = radial_friction();
  return s;
}

TEST(StickRelaxation, RadialFrictionInARigidGrooveRelaxesWhateverTheEntry) {
  const double F = 40.0;  // about one block's share of the ring's radial load at MED
  const double tau = 2e-4, duration = 0.03;
  const Model creeping = test::reference_model({{"contact.block_pulley.stick_relaxation_time", std::to_string(tau)}});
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
  const Model elastic = test::reference_model();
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
  const Model creeping = test::reference_model({{"contact.block_pulley.stick_creep_velocity", std::to_string(vc)}});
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

}  // namespace
}  // namespace pushbelt
