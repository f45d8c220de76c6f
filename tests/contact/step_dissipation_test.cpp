// The step's dissipation against the energy the integrator itself takes out: bodies moved by
// symplectic Euler (kick, then drift) on a penalty contact, a damper and a spring-slider, with the
// step close to the stability limit, where the fastest contact modes of the DEM run. The trapezoid
// booking must account for what leaves the kinetic and elastic energy to round-off (plus one step's
// boundary term); the rate at the start of the step must not, which is what it replaced.
#include "contact/step_dissipation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "contact/normal_contact.hpp"
#include "contact/point_contact.hpp"

namespace pushbelt {
namespace {

using Vec3 = Eigen::Vector3d;

// A mass m held between two walls by two preloaded penalty contacts (stiffness k, damping ratio
// zeta each, preload penetration p0), let go at rest half a preload off centre and integrated by
// symplectic Euler at omega dt until the vibration has died out. Neither contact opens, so what
// the integrator took out is the energy above the centred rest state.
struct DampedContact {
  double booked_trapezoid = 0, booked_with_springs = 0, booked_start_rate = 0, taken_out = 0, final_kinetic = 0;
};

DampedContact decay(double omega_dt, double zeta) {
  const double m = 1e-3, k = 1e8, p0 = 1e-6;
  const double omega = std::sqrt(2 * k / m), dt = omega_dt / omega, c = 2 * zeta * std::sqrt(k * m);
  double y = 0.5 * p0, v = 0;  // the mass's offset towards wall A, and its velocity
  DampedContact out;
  Vec3 force_before = Vec3::Zero(), damper_before = Vec3::Zero();
  double elastic_before = 0, start = 0;
  for (int n = 0; n < 200000; ++n) {
    // Wall A is penetrated by p0 + y, wall B by p0 - y; each pushes the mass away from itself.
    const NormalContactResult a = normal_contact(k, c, p0 + y, v), b = normal_contact(k, c, p0 - y, -v);
    const Vec3 force(b.force - a.force, 0, 0), v_rel(v, 0, 0);
    const double elastic = a.elastic_energy + b.elastic_energy;
    // The dampers' parts of the two forces, as the DEM books them; the springs' are not losses.
    const Vec3 damper(normal_damper_force(k, b.force, p0 - y) - normal_damper_force(k, a.force, p0 + y), 0, 0);
    if (n == 0) {
      start = elastic;  // at rest: the springs hold it all
    } else {
      out.booked_trapezoid += dt * step_dissipation(damper_before, 0.0, damper, 0.0, v_rel, dt);
      out.booked_with_springs += dt * step_dissipation(force_before, elastic_before, force, elastic, v_rel, dt);
    }
    out.booked_start_rate += dt * (a.dissipation + b.dissipation);
    force_before = force;
    damper_before = damper;
    elastic_before = elastic;
    v += dt * force.x() / m;
    y += dt * v;
  }
  out.final_kinetic = 0.5 * m * v * v;
  out.taken_out = start - 2 * 0.5 * k * p0 * p0;  // the centred rest state keeps both preloads
  return out;
}

TEST(StepDissipation, ADampedContactNearTheStabilityLimitBooksWhatTheIntegratorTakesOut) {
  for (const double omega_dt : {0.1, 0.8, 1.3}) {
    const DampedContact d = decay(omega_dt, 0.2);
    ASSERT_GT(d.taken_out, 0);
    EXPECT_LT(d.final_kinetic, 1e-12 * d.taken_out) << "omega dt " << omega_dt;
    // Round-off only: 2e5 steps of sums. The whole force with its springs' energy books the same:
    // on a fixed geometry the springs' trapezoid is their energy change, exactly.
    EXPECT_NEAR(d.booked_trapezoid / d.taken_out, 1.0, 1e-9) << "omega dt " << omega_dt;
    EXPECT_NEAR(d.booked_with_springs / d.taken_out, 1.0, 1e-9) << "omega dt " << omega_dt;
  }
  // The rate at the start of the step books more than the integrator took, by a fraction that
  // grows with omega dt (2 / (1 + cos(omega dt)) for light damping): 1.0026, 1.26 and 3.01 times
  // at omega dt 0.1, 0.8 and 1.3 (damping ratio 0.28 on the two walls together).
  EXPECT_NEAR(decay(0.1, 0.2).booked_start_rate / decay(0.1, 0.2).taken_out, 1.0, 0.005);
  EXPECT_GT(decay(0.8, 0.2).booked_start_rate / decay(0.8, 0.2).taken_out, 1.2);
  EXPECT_GT(decay(1.3, 0.2).booked_start_rate / decay(1.3, 0.2).taken_out, 2.5);
}

// A block on a tangential spring that never slides (high normal force), vibrating: nothing is
// dissipated, so nothing may be booked. The start-of-step rate books k v^2 dt / 2 every step.
TEST(StepDissipation, AStuckSpringSliderBooksNoLoss) {
  PointContactLaw law;
  law.stiffness = 1e8;
  law.tangential_stiffness = 5e7;
  law.law.model = FrictionModel::coulomb;
  law.law.mu = 0.1;
  const double m = 1e-3, dt = 1.2 / std::sqrt(law.tangential_stiffness / m);
  const Vec3 n(0, 0, 1);
  double y = 0, v = 0.01;  // tangential position and velocity along x
  Vec3 xi = Vec3::Zero(), force_before = Vec3::Zero();
  double elastic_before = 0, trapezoid = 0, start_rate = 0, moved = 0;
  const double penetration = 1e-5;  // 1000 N normal: a limit of 100 N the spring never reaches
  for (int step = 0; step < 20000; ++step) {
    const Vec3 v_rel(v, 0, 0);
    // The contact's own books, from the friction it carried the step before.
    const PointContactResult r = point_contact(law, n, penetration, v_rel, dt, xi, ContactBefore{Vec3::Zero(), force_before});
    ASSERT_FALSE(r.sliding);
    // The normal spring holds its energy; only the tangential part changes.
    const Vec3 friction = r.friction;
    const double elastic = 0.5 * law.tangential_stiffness * xi.squaredNorm();
    trapezoid += dt * r.power;
    start_rate += dt * (-friction.dot(v_rel) - (elastic - elastic_before) / dt);
    force_before = friction;
    elastic_before = elastic;
    v += dt * friction.x() / m;
    y += dt * v;
    moved = std::max(moved, std::fabs(y));
  }
  const double scale = 0.5 * law.tangential_stiffness * moved * moved;  // the vibration's energy
  EXPECT_GT(scale, 0);
  EXPECT_LT(std::fabs(trapezoid), 1e-9 * scale * 20000);
  EXPECT_GT(start_rate, 100 * scale);  // 2e4 steps of a loss it does not have
}

// A contact that slides steadily books the friction force times the sliding speed, as before.
TEST(StepDissipation, SteadySlidingBooksFrictionTimesSpeed) {
  const Vec3 f(-80.0, 0, 0), v(0.5, 0, 0);
  EXPECT_DOUBLE_EQ(step_dissipation(f, 0.0, f, 0.0, v, 1e-6), 40.0);
  // A ring segment's damper at a steady elongation rate: c rate^2.
  EXPECT_DOUBLE_EQ(segment_damper_dissipation(50.0, 0.2, 0.2), 2.0);
  // The damper's part of a normal force: what is left of it after the spring's k delta.
  EXPECT_DOUBLE_EQ(normal_damper_force(1e8, 150.0, 1e-6), 50.0);
  EXPECT_DOUBLE_EQ(normal_damper_force(1e8, 0.0, 1e-6), -100.0);  // cut at zero: it took the spring back
  EXPECT_DOUBLE_EQ(normal_damper_force(1e8, 0.0, -1e-6), 0.0);    // open
}

}  // namespace
}  // namespace pushbelt
