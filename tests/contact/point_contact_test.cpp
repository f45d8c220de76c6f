// The composed point contact: the penalty normal law with friction, and the frictionless contact
// the ablation switches use, which keeps the normal force and drops every tangential part.
#include <gtest/gtest.h>

#include "contact/point_contact.hpp"

namespace pushbelt {
namespace {

PointContactLaw coulomb_contact(bool friction) {
  PointContactLaw c;
  c.stiffness = 1e9;
  c.damping = 200;
  c.tangential_stiffness = 1e8;
  c.tangential_damping = 10;
  c.law.model = FrictionModel::coulomb;
  c.law.mu = 0.1;
  c.law.mu_static = 0.1;
  c.spring_slider = false;
  c.friction = friction;
  return c;
}

TEST(PointContact, FrictionlessContactKeepsOnlyTheNormalLaw) {
  const Eigen::Vector3d n(0, 0, 1), v(0.5, 0.0, -0.01);  // sliding 0.5 m/s, closing 1 cm/s
  const double pen = 1e-6;
  for (bool spring_slider : {false, true}) {
    PointContactLaw with = coulomb_contact(true), without = coulomb_contact(false);
    with.spring_slider = without.spring_slider = spring_slider;
    Eigen::Vector3d xi_with(1e-7, 0, 0), xi_without(1e-7, 0, 0);
    // The step before carried the same damper force (2 N along n): a steady closing.
    const ContactBefore before{200 * 0.01 * n, Eigen::Vector3d::Zero()};
    // With friction it slid the step before as it slides now, at mu fn against the slip.
    const double fn_before = 1e9 * pen + 200 * 0.01;
    const ContactBefore sliding{before.damper, Eigen::Vector3d(-0.1 * fn_before, 0, 0)};
    xi_with = Eigen::Vector3d(0.1 * fn_before / 1e8, 0, 0);
    const PointContactResult a = point_contact(with, n, pen, v, 1e-6, xi_with, sliding);
    const PointContactResult b = point_contact(without, n, pen, v, 1e-6, xi_without, before);
    // Normal law alone: k d + c vn, the damper's power c vn^2; the frictionless contact drops
    // the spring it held, and books that energy as the friction's.
    const double fn = 1e9 * pen + 200 * 0.01;
    EXPECT_DOUBLE_EQ(b.normal_force, fn);
    EXPECT_EQ(b.force, fn * n);
    EXPECT_EQ(b.friction, Eigen::Vector3d::Zero());
    const double dropped = spring_slider ? 0.5 * 1e8 * 1e-14 / 1e-6 : 0.0;
    EXPECT_NEAR(b.power, 200 * 0.01 * 0.01 + dropped, 1e-12);
    EXPECT_NEAR(b.friction_power, dropped, 1e-12);
    EXPECT_EQ(xi_without, Eigen::Vector3d::Zero());
    EXPECT_FALSE(b.sliding);
    // The same contact with friction: the same normal force and a tangential part against the slip.
    EXPECT_DOUBLE_EQ(a.normal_force, fn);
    EXPECT_LT(a.friction.x(), 0.0);
    EXPECT_NEAR(a.friction_power, 0.1 * fn * 0.5, 1e-9);  // mu fn times the sliding speed
    EXPECT_GT(a.power, b.power);
  }
}

}  // namespace
}  // namespace pushbelt
