// The batched contact law against the scalar one (contact/point_contact.hpp), contact by contact,
// for every law it takes: open, closing and opening contacts, the damper's clamp, stick and slide,
// creep; each lane independent of its neighbours; and the laws it refuses.
#include "contact/point_contact_batch.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace pushbelt {
namespace {

using Vec3 = Eigen::Vector3d;

PointContactLaw law_of(FrictionModel model) {
  PointContactLaw c;
  c.stiffness = 7.5e6;
  c.damping = 40;
  c.tangential_stiffness = 5e6;
  c.tangential_damping = 5;
  c.law.model = model;
  c.law.mu = 0.03;
  c.law.mu_static = 0.035;
  c.law.stribeck_velocity = 0.1;
  c.law.viscous_slope = model == FrictionModel::coulomb || model == FrictionModel::coulomb_static ? 0.0 : 0.02;
  return c;
}

struct Case {
  Vec3 n, v, xi, damper, friction;
  double penetration;
};

// Contacts of every kind: a fifth open, some with the damper pulling the normal force to nothing,
// the rest loaded, their springs from well inside the friction cone to well outside it, sliding
// speeds from um/s (the series of the Stribeck curve) to m/s (past its exponential).
std::vector<Case> random_cases(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  std::vector<Case> cases;
  for (int i = 0; i < count; ++i) {
    Case c;
    c.n = Vec3(u(rng), u(rng), u(rng)).normalized();
    c.penetration = i % 5 == 0 ? -1e-6 * unit(rng) : 2e-6 * unit(rng);
    const double speed = std::pow(10.0, -6.0 + 6.0 * unit(rng));
    c.v = speed * Vec3(u(rng), u(rng), u(rng));
    if (i % 7 == 3) c.v += (5.0 * 7.5e6 * c.penetration / 40) * c.n;  // opening fast: the damper takes all
    const double fn = 7.5e6 * std::max(c.penetration, 0.0);
    c.xi = (2.0 * unit(rng) * 0.035 * fn / 5e6) * Vec3(u(rng), u(rng), u(rng)).normalized();
    c.damper = 40 * 1e-3 * u(rng) * c.n;
    c.friction = 0.03 * fn * Vec3(u(rng), u(rng), u(rng));
    cases.push_back(c);
  }
  return cases;
}

void fill(ContactBatch& b, int i, const Case& c) {
  b.nx[i] = c.n.x(), b.ny[i] = c.n.y(), b.nz[i] = c.n.z();
  b.penetration[i] = c.penetration;
  b.vx[i] = c.v.x(), b.vy[i] = c.v.y(), b.vz[i] = c.v.z();
  b.xi_x[i] = c.xi.x(), b.xi_y[i] = c.xi.y(), b.xi_z[i] = c.xi.z();
  b.damper_x[i] = c.damper.x(), b.damper_y[i] = c.damper.y(), b.damper_z[i] = c.damper.z();
  b.friction_before_x[i] = c.friction.x(), b.friction_before_y[i] = c.friction.y(), b.friction_before_z[i] = c.friction.z();
}

Vec3 at(const double* x, const double* y, const double* z, int i) { return Vec3(x[i], y[i], z[i]); }

void expect_near(const Vec3& a, const Vec3& b, double scale, const std::string& what) {
  EXPECT_LE((a - b).norm(), 1e-12 * scale + 1e-300) << what << ": " << a.transpose() << " against " << b.transpose();
}

// Every lane against point_contact on the same contact.
void expect_matches_scalar(const PointContactLaw& law, const std::vector<Case>& cases, const std::string& name) {
  const double dt = 7e-7;
  for (std::size_t first = 0; first < cases.size(); first += ContactBatch::N) {
    ContactBatch b;
    for (int i = 0; i < ContactBatch::N; ++i) fill(b, i, cases[first + i]);
    point_contact_batch(law, dt, b);
    for (int i = 0; i < ContactBatch::N; ++i) {
      const Case& c = cases[first + i];
      Vec3 xi = c.xi;
      const PointContactResult r = point_contact(law, c.n, c.penetration, c.v, dt, xi, ContactBefore{c.damper, c.friction});
      const std::string what = name + " contact " + std::to_string(first + i);
      const double force_scale = 1.0 + r.force.norm();
      expect_near(at(b.force_x, b.force_y, b.force_z, i), r.force, force_scale, what + " force");
      expect_near(at(b.friction_x, b.friction_y, b.friction_z, i), r.friction, force_scale, what + " friction");
      expect_near(at(b.xi_x, b.xi_y, b.xi_z, i), xi, 1e-6, what + " xi");
      EXPECT_NEAR(b.normal_force[i], r.normal_force, 1e-12 * force_scale) << what;
      EXPECT_NEAR(b.slip_speed[i], r.slip_speed, 1e-12 * (1.0 + r.slip_speed)) << what;
      EXPECT_NEAR(b.power[i], r.power, 1e-9 * (1.0 + std::abs(r.power))) << what;
      EXPECT_NEAR(b.friction_power[i], r.friction_power, 1e-9 * (1.0 + std::abs(r.friction_power))) << what;
      EXPECT_NEAR(b.elastic[i], r.elastic, 1e-12 * (1e-9 + r.elastic)) << what;
      EXPECT_EQ(b.sliding[i], r.sliding) << what;
    }
  }
}

TEST(PointContactBatch, EveryLaneIsTheScalarLawForEveryLawItTakes) {
  std::mt19937 rng(31);
  const std::vector<Case> cases = random_cases(rng, 20 * ContactBatch::N);
  int sliding = 0, stuck = 0, open = 0;
  for (const Case& c : cases) {
    Vec3 xi = c.xi;
    const PointContactResult r = point_contact(law_of(FrictionModel::stribeck), c.n, c.penetration, c.v, 7e-7, xi);
    open += c.penetration <= 0;
    sliding += r.sliding;
    stuck += c.penetration > 0 && r.normal_force > 0 && !r.sliding;
  }
  // The cases hold every branch many times over.
  EXPECT_GT(open, 100);
  EXPECT_GT(sliding, 100);
  EXPECT_GT(stuck, 100);
  for (FrictionModel model : {FrictionModel::coulomb, FrictionModel::coulomb_static, FrictionModel::stribeck,
                              FrictionModel::continuous_stribeck}) {
    const std::string name(friction_model_name(model));
    PointContactLaw law = law_of(model);
    ASSERT_TRUE(batchable(law));
    expect_matches_scalar(law, cases, name);
    law.stick_relaxation_time = 3e-5;
    expect_matches_scalar(law, cases, name + " with a relaxation time");
    law.stick_creep_velocity = 1e-3;
    expect_matches_scalar(law, cases, name + " with a load-following creep");
    law.friction = false;
    expect_matches_scalar(law, cases, name + " without friction");
  }
}

// A contact gives the same bits wherever it sits in the batch and whatever sits beside it.
TEST(PointContactBatch, ALaneDoesNotDependOnItsPlaceOrItsNeighbours) {
  std::mt19937 rng(5);
  const std::vector<Case> cases = random_cases(rng, 2 * ContactBatch::N);
  const PointContactLaw law = law_of(FrictionModel::continuous_stribeck);
  ContactBatch first;
  for (int i = 0; i < ContactBatch::N; ++i) fill(first, i, cases[i]);
  point_contact_batch(law, 7e-7, first);
  for (int shift : {1, 7, 13}) {
    ContactBatch other;
    for (int i = 0; i < ContactBatch::N; ++i) fill(other, i, cases[ContactBatch::N + i]);
    for (int i = 0; i < ContactBatch::N; ++i) fill(other, (i + shift) % ContactBatch::N, cases[i]);
    point_contact_batch(law, 7e-7, other);
    for (int i = 0; i < ContactBatch::N; ++i) {
      const int j = (i + shift) % ContactBatch::N;
      ASSERT_EQ(other.force_x[j], first.force_x[i]);
      ASSERT_EQ(other.force_y[j], first.force_y[i]);
      ASSERT_EQ(other.force_z[j], first.force_z[i]);
      ASSERT_EQ(other.xi_x[j], first.xi_x[i]);
      ASSERT_EQ(other.power[j], first.power[i]);
      ASSERT_EQ(other.sliding[j], first.sliding[i]);
    }
  }
}

// Sliding at a speed where the Stribeck curve is at its sliding value: the friction is
// (mu + c0 v) FN against the slip, and what it dissipates is that times the speed.
TEST(PointContactBatch, ASlidingContactCarriesTheSlidingFriction) {
  const PointContactLaw law = law_of(FrictionModel::stribeck);
  ContactBatch b;
  const Case slide{Vec3(0, 0, 1), Vec3(2.0, 0, 0), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 1e-6};
  for (int i = 0; i < ContactBatch::N; ++i) fill(b, i, slide);
  point_contact_batch(law, 7e-7, b);
  const double fn = 7.5e6 * 1e-6, limit = (0.03 + 0.02 * 2.0) * fn;
  EXPECT_TRUE(b.sliding[0]);
  EXPECT_NEAR(b.friction_x[0], -limit, 1e-12 * limit);
  EXPECT_NEAR(b.normal_force[0], fn, 1e-12 * fn);
  // Of the friction's power the spring's stored energy is booked, from nothing to (limit)^2 / 2 kt.
  const double stored = 0.5 * limit * limit / 5e6;
  EXPECT_NEAR(b.friction_power[0], 0.5 * limit * 2.0 - stored / 7e-7, 1e-9 * limit * 2.0);
}

TEST(PointContactBatch, RefusesTheLawsItDoesNotTake) {
  PointContactLaw law = law_of(FrictionModel::stribeck);
  EXPECT_TRUE(batchable(law));
  law.stick_creep_length = 2e-5;  // a bounded creep carries its count in the record
  EXPECT_FALSE(batchable(law));
  law = law_of(FrictionModel::stribeck);
  law.spring_slider = false;  // friction straight from the law
  EXPECT_FALSE(batchable(law));
  for (FrictionModel model : {FrictionModel::viscous, FrictionModel::viscoplastic}) EXPECT_FALSE(batchable(law_of(model)));
}

}  // namespace
}  // namespace pushbelt
