// The DEM contact laws: the penalty normal force never pulls and its damper only dissipates;
// the spring-slider sticks below the friction limit without drift and slides at the law's value
// above it, always dissipating; its creeping stick relaxes as a Maxwell element, by at most its
// creep length when it has one.
#include "contact/spring_slider.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "contact/normal_contact.hpp"
#include "contact/point_contact.hpp"
#include "contact/step_dissipation.hpp"

namespace pushbelt {
namespace {

using Vec3 = Eigen::Vector3d;

FrictionLaw stribeck() {
  FrictionLaw l;
  l.model = FrictionModel::stribeck;
  l.mu = 0.08;
  l.mu_static = 0.1;
  l.stribeck_velocity = 0.1;
  return l;
}

TEST(NormalContact, NeverPullsAndDampingOnlyDissipates) {
  EXPECT_EQ(normal_contact(1e8, 1e3, -1e-6, 0.0).force, 0.0);
  const auto r = normal_contact(1e8, 1e3, 1e-6, 0.05);
  EXPECT_NEAR(r.force, 100.0 + 50.0, 1e-9);
  EXPECT_NEAR(r.dissipation, 50.0 * 0.05, 1e-12);
  // Separating fast: the damped force would be negative; it is cut at zero, still dissipating.
  const auto s = normal_contact(1e8, 1e3, 1e-6, -1.0);
  EXPECT_EQ(s.force, 0.0);
  EXPECT_GT(s.dissipation, 0.0);
  EXPECT_NEAR(s.elastic_energy, 0.5 * 1e8 * 1e-12, 1e-18);
}

TEST(SpringSlider, SticksWithoutDriftBelowTheLimit) {
  Vec3 xi = Vec3::Zero();
  const double k = 1e7, fn = 1000.0, dt = 1e-6;
  // A slip that stretches the spring to 50 N, then none: the force stays, no creep.
  TangentialResult r;
  for (int i = 0; i < 5; ++i) r = spring_slider(stribeck(), k, 0.0, fn, Vec3(1.0, 0, 0), dt, xi);
  EXPECT_FALSE(r.sliding);
  EXPECT_NEAR(r.force.x(), -k * 5e-6, 1e-9);
  for (int i = 0; i < 1000; ++i) r = spring_slider(stribeck(), k, 0.0, fn, Vec3::Zero(), dt, xi);
  EXPECT_NEAR(r.force.x(), -50.0, 1e-9);
}

TEST(SpringSlider, SlidesAtTheLawAboveTheLimit) {
  Vec3 xi = Vec3::Zero();
  const double k = 1e7, fn = 1000.0, dt = 1e-6;
  TangentialResult r, before;
  const Vec3 slip(0.3, 0.4, 0.0);  // 0.5 m/s: far above v1, mu -> 0.08
  for (int i = 0; i < 200; ++i) {
    before = r;
    r = spring_slider(stribeck(), k, 0.0, fn, slip, dt, xi);
  }
  EXPECT_TRUE(r.sliding);
  EXPECT_NEAR(r.force.norm(), stribeck_curve(stribeck(), 0.5) * fn, 1e-9);
  EXPECT_NEAR(r.force.normalized().dot(-slip.normalized()), 1.0, 1e-12);
  // Sliding steadily, a step books the friction force times the sliding speed.
  EXPECT_NEAR(step_dissipation(before.force, before.elastic_energy, r.force, r.elastic_energy, slip, dt), r.force.norm() * 0.5, 1e-6);
  // The static peak holds just off zero speed.
  EXPECT_NEAR(sliding_limit(stribeck(), 1e-9, fn, true), 100.0, 1e-9);
}

TEST(PointContact, OpenContactForgetsItsHistory) {
  PointContactLaw c;
  c.stiffness = 1e8;
  c.tangential_stiffness = 1e7;
  c.law = stribeck();
  c.stick_relaxation_time = 1e-4;
  c.stick_creep_length = 5e-6;
  Vec3 xi(1e-6, 0, 0);
  double creep = 3e-6;  // what the creep used up while the contact was closed
  const auto r = point_contact(c, Vec3::UnitZ(), -1e-7, Vec3(1, 0, 0), 1e-6, xi, {}, &creep);
  EXPECT_EQ(r.force.norm(), 0.0);
  EXPECT_EQ(xi.norm(), 0.0);
  EXPECT_EQ(creep, 0.0);
  // Closed: normal along n, friction against the slip, in the tangent plane.
  const auto s = point_contact(c, Vec3::UnitZ(), 1e-6, Vec3(0.2, 0, -0.01), 1e-6, xi);
  EXPECT_NEAR(s.normal_force, 100.0, 1e-9);
  EXPECT_NEAR(s.friction.z(), 0.0, 1e-15);
  EXPECT_LT(s.friction.x(), 0.0);
}

// With a relaxation time the stuck spring is a Maxwell element, xi' = v - xi / tau: held still it
// forgets its stretch as exp(-t / tau) (implicit Euler: (1 + dt / tau)^-n), and under a steady
// creep speed v it settles at xi = v tau, whatever it held before.
TEST(SpringSlider, RelaxingStickForgetsItsHistoryAsAMaxwellElement) {
  const double k = 3e7, fn = 100.0, dt = 1e-6, tau = 1e-3;
  Vec3 xi(0.3e-6, 0, 0);  // 9 N, inside the 10 N stick limit
  TangentialResult r;
  r.force = -k * xi;
  r.elastic_energy = 0.5 * k * xi.squaredNorm();
  const double held = r.elastic_energy;
  double lost = 0;
  const int n = 3000;     // three relaxation times
  for (int i = 0; i < n; ++i) {
    const TangentialResult before = r;
    r = spring_slider(stribeck(), k, 0.0, fn, Vec3::Zero(), dt, xi, tau);
    lost += dt * step_dissipation(before.force, before.elastic_energy, r.force, r.elastic_energy, Vec3::Zero(), dt);
  }
  EXPECT_FALSE(r.sliding);
  EXPECT_NEAR(-r.force.x() / 9.0, std::exp(-n * dt / tau), 2e-3);
  // The creep dissipates what the spring gives up, and only that.
  EXPECT_NEAR(lost, held - r.elastic_energy, 1e-12 * held);
  EXPECT_GT(lost, 0.9 * held);
  // A steady creep of 0.1 mm/s from either side ends at the same force, k v tau = 3 N.
  for (double start : {-0.3e-6, 0.3e-6}) {
    Vec3 x(start, 0, 0);
    for (int i = 0; i < 20000; ++i) r = spring_slider(stribeck(), k, 0.0, fn, Vec3(1e-4, 0, 0), dt, x, tau);
    EXPECT_NEAR(-r.force.x(), k * 1e-4 * tau, 1e-3) << start;
  }
  // Without relaxation the held stretch stays to the last bit.
  Vec3 kept(0.3e-6, 0, 0);
  for (int i = 0; i < n; ++i) r = spring_slider(stribeck(), k, 0.0, fn, Vec3::Zero(), dt, kept);
  EXPECT_EQ(kept.x(), 0.3e-6);
}

// With a creep velocity v_c the stuck spring's Maxwell time follows the load, limit / (k v_c): a
// contact held still forgets its stretch in that time, and a steady slip v below v_c carries
// limit v / v_c at any normal force, so the contact reaches its sliding limit at v_c (the linear
// creep of a fixed tau reaches it only at limit / (k tau), which grows with the load).
TEST(SpringSlider, CreepVelocityScalesTheMaxwellTimeWithTheLoad) {
  const double k = 3e7, dt = 1e-6, vc = 1e-3;
  for (double fn : {30.0, 100.0, 300.0}) {
    const double limit = 0.1 * fn;  // the static value of the Stribeck law at rest
    const double tau = limit / (k * vc);
    EXPECT_DOUBLE_EQ(stick_creep_rate(k, limit, 0.0, vc), 1.0 / tau);
    Vec3 xi(0.9 * limit / k, 0, 0);
    TangentialResult r;
    const int n = int(2 * tau / dt);
    for (int i = 0; i < n; ++i) r = spring_slider(stribeck(), k, 0.0, fn, Vec3::Zero(), dt, xi, 0.0, vc);
    EXPECT_FALSE(r.sliding);
    EXPECT_NEAR(-r.force.x() / (0.9 * limit), std::pow(1.0 + dt / tau, -n), 1e-9) << fn;
    EXPECT_NEAR(-r.force.x() / (0.9 * limit), std::exp(-2.0), 2e-3) << fn;
    // Steady slip at a quarter and at half of v_c, from either side: limit v / v_c (the Stribeck
    // curve is flat to 2e-6 at these speeds).
    for (double v : {0.25 * vc, 0.5 * vc}) {
      for (double start : {-0.9, 0.9}) {
        Vec3 x(start * limit / k, 0, 0);
        for (int i = 0; i < int(30 * tau / dt); ++i) r = spring_slider(stribeck(), k, 0.0, fn, Vec3(v, 0, 0), dt, x, 0.0, vc);
        EXPECT_FALSE(r.sliding);
        EXPECT_NEAR(-r.force.x() / limit, v / vc, 1e-5) << fn << " " << v << " " << start;
      }
    }
    // At twice v_c it slides at the limit.
    Vec3 x = Vec3::Zero();
    for (int i = 0; i < int(30 * tau / dt); ++i) r = spring_slider(stribeck(), k, 0.0, fn, Vec3(2 * vc, 0, 0), dt, x, 0.0, vc);
    EXPECT_TRUE(r.sliding);
    EXPECT_NEAR(-r.force.x(), fn * stribeck_curve(stribeck(), 2 * vc), 1e-9 * fn);
  }
  // A fixed relaxation time and a creep velocity add their rates (two creep paths in parallel).
  EXPECT_DOUBLE_EQ(stick_creep_rate(k, 10.0, 1e-3, vc), 1e3 + k * vc / 10.0);
  EXPECT_EQ(stick_creep_rate(k, 10.0, 0.0, 0.0), 0.0);
  // An unloaded contact has no limit and nothing to creep against.
  EXPECT_EQ(stick_creep_rate(k, 0.0, 0.0, vc), 0.0);
}

// A bounded creep (creep_length L) relaxes a stretch as the unbounded one does while the creep it
// needs is below L, and then holds: a mass pushed along a contact by a steady force F below the
// friction limit creeps on at F / (k tau + c) without the bound, and with it stops after L + F / k of
// travel (L of creep and the spring's own stretch), the stick holding F as the elastic one does.
TEST(SpringSlider, BoundedCreepForgetsAStretchThenHoldsASteadyLoad) {
  const double k = 3e7, fn = 100.0, dt = 1e-6, tau = 1e-3, length = 2e-6;
  // Held still: 0.3 um relaxes as the Maxwell element, using 0.3 um (less what is left) of the 2 um.
  Vec3 free_xi(0.3e-6, 0, 0), bounded_xi = free_xi;
  double used = 0;
  TangentialResult free_r, bounded_r;
  for (int i = 0; i < 3000; ++i) {
    free_r = spring_slider(stribeck(), k, 0.0, fn, Vec3::Zero(), dt, free_xi, tau);
    bounded_r = spring_slider(stribeck(), k, 0.0, fn, Vec3::Zero(), dt, bounded_xi, tau, 0.0, length, &used);
  }
  EXPECT_EQ(bounded_xi.x(), free_xi.x());
  EXPECT_NEAR(used, 0.3e-6 - bounded_xi.x(), 1e-18);
  // The unloaded contact starts afresh.
  spring_slider(stribeck(), k, 0.0, 0.0, Vec3::Zero(), dt, bounded_xi, tau, 0.0, length, &used);
  EXPECT_EQ(used, 0.0);
  // A 10 g mass pushed by 5 N (half the 10 N limit) on a damped contact, symplectic Euler.
  const double mass = 0.01, push = 5.0, c = 0.4 * std::sqrt(k * mass);
  auto travel = [&](double bound, double& speed, double& creep) {
    double x = 0, v = 0;
    Vec3 xi = Vec3::Zero();
    creep = 0;
    TangentialResult r;
    for (int i = 0; i < 100000; ++i) {  // 0.1 s, 100 relaxation times
      r = spring_slider(stribeck(), k, c, fn, Vec3(v, 0, 0), dt, xi, tau, 0.0, bound, &creep);
      v += dt * (push + r.force.x()) / mass;
      x += dt * v;
      EXPECT_FALSE(r.sliding);
    }
    speed = v;
    return x;
  };
  double v_free = 0, v_bounded = 0, creep_free = 0, creep_bounded = 0;
  const double x_free = travel(0.0, v_free, creep_free);
  const double x_bounded = travel(length, v_bounded, creep_bounded);
  EXPECT_NEAR(v_free / (push / (k * tau + c)), 1.0, 1e-6);  // the spring k v tau and the damper c v carry F
  EXPECT_GT(x_free, 7 * length);
  EXPECT_EQ(creep_bounded, length);
  EXPECT_NEAR(x_bounded / (length + push / k), 1.0, 1e-3);
  EXPECT_LT(std::fabs(v_bounded), 1e-9);
}

TEST(SpringSlider, BoundWithAFreeDirectionCapsOnlyTheCreepAcrossIt) {
  const double k = 3e7, fn = 100.0, dt = 1e-6, tau = 1e-3, length = 2e-6;
  const double mass = 0.01, c = 0.4 * std::sqrt(k * mass);
  const Vec3 running(1, 0, 0);
  // A 10 g mass pushed on a damped contact (limit 10 N) by `push`, symplectic Euler over 0.1 s.
  auto travel = [&](const Vec3& push, const Vec3* free_direction, Vec3& speed, double& creep) {
    Vec3 x = Vec3::Zero(), v = Vec3::Zero(), xi = Vec3::Zero();
    creep = 0;
    for (int i = 0; i < 100000; ++i) {
      const TangentialResult r = spring_slider(stribeck(), k, c, fn, v, dt, xi, tau, 0.0, length, &creep, free_direction);
      v += dt * (push + r.force) / mass;
      x += dt * v;
      EXPECT_FALSE(r.sliding);
    }
    speed = v;
    return x;
  };
  // Along the free direction the bound takes nothing: the unbounded Maxwell element, to the bits.
  Vec3 v_free, v_along;
  double creep_free = 0, creep_along = 0;
  travel(Vec3(4, 0, 0), nullptr, v_free, creep_free);
  Vec3 xi_unbounded = Vec3::Zero(), x_unbounded = Vec3::Zero(), v_unbounded = Vec3::Zero();
  for (int i = 0; i < 100000; ++i) {
    const TangentialResult r = spring_slider(stribeck(), k, c, fn, v_unbounded, dt, xi_unbounded, tau);
    v_unbounded += dt * (Vec3(4, 0, 0) + r.force) / mass;
    x_unbounded += dt * v_unbounded;
  }
  const Vec3 x_along = travel(Vec3(4, 0, 0), &running, v_along, creep_along);
  EXPECT_EQ(x_along.x(), x_unbounded.x());
  EXPECT_LT(creep_along, 1e-15);
  EXPECT_EQ(creep_free, length);  // without the free direction the same push uses the bound up
  EXPECT_NEAR(v_along.x() / (4.0 / (k * tau + c)), 1.0, 1e-6);
  // Pushed at 45 degrees: along the running direction it creeps on as if unbounded; across it,
  // it stops after the bound and the spring's stretch, as the bounded element does.
  Vec3 v_both;
  double creep_both = 0;
  const Vec3 x_both = travel(Vec3(3, 3, 0), &running, v_both, creep_both);
  EXPECT_NEAR(v_both.x() / (3.0 / (k * tau + c)), 1.0, 1e-6);
  EXPECT_EQ(creep_both, length);
  EXPECT_NEAR(x_both.y() / (length + 3.0 / k), 1.0, 1e-3);
  EXPECT_LT(std::fabs(v_both.y()), 1e-9);
}

}  // namespace
}  // namespace pushbelt
