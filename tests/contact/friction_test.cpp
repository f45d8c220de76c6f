// Every friction law of thesis fig 2.4 at zero, small, large and negative sliding speed, against
// the closed forms of eqs 2.7-2.15, plus the limits that tie the laws together.
#include "contact/friction.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace pushbelt {
namespace {

constexpr double FN = 1000.0;  // N

FrictionLaw law_of(FrictionModel m) {
  FrictionLaw l;
  l.model = m;
  l.mu = 0.08;
  l.mu_static = 0.10;
  l.stribeck_velocity = 0.1;
  l.viscous_slope = 0.01;
  l.viscous_damping = 2000.0;
  l.regularization_velocity = 1e-3;
  return l;
}

class EveryLaw : public ::testing::TestWithParam<FrictionModel> {};

TEST_P(EveryLaw, IsOddInTheSlidingSpeed) {
  const FrictionLaw l = law_of(GetParam());
  for (double v : {1e-6, 1e-3, 0.05, 0.3, 5.0}) {
    EXPECT_DOUBLE_EQ(friction_force(l, -v, FN), -friction_force(l, v, FN)) << v;
    EXPECT_GT(friction_force(l, v, FN), 0.0) << "friction must oppose sliding, v = " << v;
  }
}

TEST_P(EveryLaw, ZeroSpeedGivesNoForceAndTheStaticBound) {
  const FrictionLaw l = law_of(GetParam());
  EXPECT_EQ(friction_force(l, 0.0, FN), 0.0);
  const double expected_bound = GetParam() == FrictionModel::coulomb                                          ? 0.08 * FN
                                : (GetParam() == FrictionModel::coulomb_static || GetParam() == FrictionModel::stribeck) ? 0.10 * FN
                                                                                                              : 0.0;
  EXPECT_DOUBLE_EQ(static_limit(l, FN), expected_bound);
  EXPECT_EQ(is_set_valued(GetParam()), expected_bound > 0);
}

TEST_P(EveryLaw, NoNormalForceNoFriction) {
  if (GetParam() == FrictionModel::viscous) GTEST_SKIP() << "eq 2.11 does not depend on FN";
  const FrictionLaw l = law_of(GetParam());
  EXPECT_EQ(friction_force(l, 0.2, 0.0), 0.0);
  EXPECT_EQ(friction_force(l, 0.2, -5.0), 0.0);
  EXPECT_EQ(friction_coefficient(l, 0.2, 0.0), 0.0);
}

TEST_P(EveryLaw, VectorFormActsAlongTheFullSlidingVelocity) {
  const FrictionLaw l = law_of(GetParam());
  const Eigen::Vector3d v(0.03, -0.04, 0.0);  // tangential and radial sliding, |v| = 0.05
  const Eigen::Vector3d f = friction_force(l, v, FN);
  EXPECT_NEAR(f.norm(), friction_force(l, 0.05, FN), 1e-12);
  EXPECT_NEAR(f.normalized().dot(v.normalized()), 1.0, 1e-14);
  EXPECT_TRUE(friction_force(l, Eigen::Vector3d::Zero(), FN).isZero());
}

TEST_P(EveryLaw, NameRoundTrips) {
  EXPECT_EQ(friction_model_from_name(friction_model_name(GetParam())), GetParam());
}

INSTANTIATE_TEST_SUITE_P(Fig2_4, EveryLaw, ::testing::ValuesIn(all_friction_models().begin(), all_friction_models().end()),
                         [](const auto& info) {
                           std::string n(friction_model_name(info.param));
                           for (char& c : n) {
                             if (c == '-') c = '_';
                           }
                           return n;
                         });

TEST(Coulomb, IsConstantAtAnySpeed) {  // eq 2.8
  const FrictionLaw l = law_of(FrictionModel::coulomb);
  for (double v : {1e-9, 1e-3, 1.0, 100.0}) EXPECT_DOUBLE_EQ(friction_force(l, v, FN), 80.0);
  EXPECT_DOUBLE_EQ(friction_coefficient(l, -2.0, FN), -0.08);
}

TEST(CoulombStatic, SlidesAtMuCAndSticksUpToMuS) {  // eqs 2.9-2.10
  const FrictionLaw l = law_of(FrictionModel::coulomb_static);
  EXPECT_DOUBLE_EQ(friction_force(l, 1e-9, FN), 80.0);
  EXPECT_DOUBLE_EQ(friction_force(l, 10.0, FN), 80.0);
  EXPECT_DOUBLE_EQ(static_limit(l, FN), 100.0);
}

TEST(Viscous, IsLinearAndIgnoresTheNormalForce) {  // eq 2.11
  const FrictionLaw l = law_of(FrictionModel::viscous);
  EXPECT_DOUBLE_EQ(friction_force(l, 0.01, FN), 20.0);
  EXPECT_DOUBLE_EQ(friction_force(l, 0.01, 5 * FN), 20.0);
  EXPECT_DOUBLE_EQ(friction_force(l, -3.0, FN), -6000.0);
}

TEST(Viscoplastic, IsViscousBelowAndCoulombAboveTheKnee) {  // eq 2.12
  const FrictionLaw l = law_of(FrictionModel::viscoplastic);
  const double knee = 0.08 * FN / 2000.0;  // 0.04 m/s
  EXPECT_DOUBLE_EQ(friction_force(l, 0.5 * knee, FN), 2000.0 * 0.5 * knee);
  EXPECT_DOUBLE_EQ(friction_force(l, knee, FN), 80.0);
  EXPECT_DOUBLE_EQ(friction_force(l, 10 * knee, FN), 80.0);
  EXPECT_DOUBLE_EQ(friction_force(l, -10 * knee, FN), -80.0);
}

TEST(Stribeck, FallsFromStaticToCoulombOverTheStribeckVelocity) {  // eqs 2.13-2.14
  FrictionLaw l = law_of(FrictionModel::stribeck);
  l.viscous_slope = 0.0;
  EXPECT_NEAR(friction_coefficient(l, 1e-9, FN), 0.10, 1e-12);                          // just off zero: mu_s
  EXPECT_NEAR(friction_coefficient(l, 0.1, FN), 0.08 + 0.02 * std::exp(-1.0), 1e-15);    // v = v1
  EXPECT_NEAR(friction_coefficient(l, 1.0, FN), 0.08, 1e-12);                            // far above v1: mu_c
  EXPECT_LT(friction_coefficient(l, 0.2, FN), friction_coefficient(l, 0.1, FN));         // falling branch
  l.viscous_slope = 0.01;
  EXPECT_NEAR(friction_coefficient(l, 10.0, FN), 0.08 + 0.1, 1e-12);                     // viscous rise at high speed
}

TEST(ContinuousStribeck, IsContinuousAtZeroAndTendsToStribeck) {  // eq 2.15
  const FrictionLaw l = law_of(FrictionModel::continuous_stribeck);
  const FrictionLaw s = law_of(FrictionModel::stribeck);
  // At v = v_reg: 2/pi atan(1) = 1/2 of the Stribeck value.
  EXPECT_NEAR(friction_force(l, 1e-3, FN), 0.5 * stribeck_curve(l, 1e-3) * FN + 0.01 * 1e-3 * FN, 1e-12);
  // Continuous through zero: small speed, small force.
  EXPECT_LT(std::fabs(friction_force(l, 1e-8, FN)), 1e-3);
  // Far above v_reg it is the Stribeck law (atan -> pi/2, error ~ v_reg / v).
  for (double v : {0.05, 0.2, 2.0}) {
    EXPECT_NEAR(friction_force(l, v, FN), friction_force(s, v, FN), friction_force(s, v, FN) * 2.0 / std::numbers::pi * 1e-3 / v * 1.01)
        << v;
  }
}

TEST(StribeckLimits, EqualCoefficientsGiveCoulomb) {
  FrictionLaw s = law_of(FrictionModel::stribeck);
  s.mu_static = s.mu;
  s.viscous_slope = 0.0;
  const FrictionLaw c = law_of(FrictionModel::coulomb);
  for (double v : {-2.0, -1e-4, 1e-4, 0.1, 7.0}) EXPECT_DOUBLE_EQ(friction_force(s, v, FN), friction_force(c, v, FN));
}

TEST(Friction, UnknownModelNameIsNotAccepted) {
  EXPECT_FALSE(friction_model_from_name("lugre").has_value());
  EXPECT_FALSE(friction_model_from_name("").has_value());
}

}  // namespace
}  // namespace pushbelt
