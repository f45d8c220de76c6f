// The scenario edge of the reduced models: the reference holds the thesis's fitted values, gamma
// is interpolated as documented, and combinations the models refuse name the key to change.
#include "sim/scenario/reduced_scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/core/input_error.hpp"

namespace pushbelt {
namespace {

TEST(ReducedScenario, ReferenceHoldsTheThesisFits) {
  const Scenario s = load_scenario(std::nullopt);
  EXPECT_DOUBLE_EQ(s.reduced.continuous.mu, 0.1);
  EXPECT_NEAR(s.reduced.continuous.slip_angle, 0.8, 1e-15);
  EXPECT_NEAR(s.reduced.pushbelt.slip_angle_low, 0.05, 1e-15);
  EXPECT_NEAR(s.reduced.pushbelt.slip_angle_od, 0.22, 1e-15);
  EXPECT_DOUBLE_EQ(s.friction.block_pulley.mu, 0.08);  // mu2
  EXPECT_DOUBLE_EQ(s.friction.block_ring.mu, 0.03);    // mu1
  // AE of the continuous belt: both ring packs.
  EXPECT_NEAR(s.reduced.continuous.axial_stiffness, ring_pack_stiffness(s), 1e-3 * ring_pack_stiffness(s));
}

TEST(ReducedScenario, PushbeltGammaIsLinearInLogRatio) {
  const Scenario s = load_scenario(std::nullopt);
  const auto& p = s.reduced.pushbelt;
  EXPECT_NEAR(pushbelt_slip_angle(p, 0.5), 0.05, 1e-15);
  EXPECT_NEAR(pushbelt_slip_angle(p, 1.0), 0.0, 1e-15);
  EXPECT_NEAR(pushbelt_slip_angle(p, 2.5), 0.22, 1e-15);
  EXPECT_NEAR(pushbelt_slip_angle(p, 0.45), 0.05, 1e-15);  // constant outside the fits
  EXPECT_NEAR(pushbelt_slip_angle(p, 3.0), 0.22, 1e-15);
  EXPECT_NEAR(pushbelt_slip_angle(p, std::sqrt(2.5)), 0.11, 1e-15);  // halfway in ln(rg)
  EXPECT_NEAR(pushbelt_slip_angle(p, std::sqrt(0.5)), 0.025, 1e-15);
  EXPECT_NEAR(pushbelt_slip_angle(p, 2.25), 0.22 * std::log(2.25) / std::log(2.5), 1e-15);
}

TEST(ReducedScenario, OverridesReplaceScenarioValues) {
  const Scenario s = load_scenario(std::nullopt);
  ReducedOverrides o;
  o.mu = 0.09;
  o.mu1 = 0.0;
  o.slip_angle = 0.04;
  o.friction = "viscoplastic";
  const ContinuousBeltParams c = continuous_belt_params(s, o);
  EXPECT_EQ(c.law.model, FrictionModel::viscoplastic);
  EXPECT_DOUBLE_EQ(c.law.mu, 0.09);
  EXPECT_DOUBLE_EQ(c.slip_angle, 0.04);
  EXPECT_DOUBLE_EQ(c.law.viscous_damping, s.friction.block_pulley.viscous_damping);
  const PushbeltParams p = pushbelt_params(s, 2.0, o);
  EXPECT_DOUBLE_EQ(p.mu_pulley, 0.09);
  EXPECT_DOUBLE_EQ(p.mu_ring, 0.0);
  EXPECT_DOUBLE_EQ(p.slip_angle, 0.04);
}

std::string refusal(const Scenario& s, const ReducedOverrides& o = {}) {
  try {
    continuous_belt_params(s, o);
    pushbelt_params(s, 1.5, o);
    traction_curve(s);
  } catch (const InputError& e) {
    return e.key();
  }
  return "";
}

TEST(ReducedScenario, RefusalsNameTheKey) {
  // A traction curve whose peak lies below its knee is refused when the scenario loads.
  try {
    load_scenario(std::nullopt, {{"reduced.traction.peak_slip", "0.005"}});
    ADD_FAILURE() << "peak_slip below knee_slip accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "reduced.traction.peak_slip");
  }
  ReducedOverrides coulomb;
  coulomb.friction = "coulomb";
  // mu sin(gamma) >= tan(beta): 0.3 sin(80 deg) > tan(11 deg).
  EXPECT_EQ(refusal(load_scenario(std::nullopt, {{"reduced.continuous.mu", "0.3"}, {"reduced.continuous.gamma_deg", "80"}}), coulomb),
            "reduced.continuous.gamma_deg");
  EXPECT_EQ(refusal(load_scenario(std::nullopt, {{"friction.block_ring.mu", "0.5"}, {"friction.block_ring.mu_static", "0.5"}})),
            "friction.block_ring.mu");
  ReducedOverrides stribeck;
  stribeck.friction = "stribeck";
  EXPECT_EQ(refusal(load_scenario(std::nullopt, {{"reduced.continuous.mu", "0.2"}}), stribeck), "friction.block_pulley.mu_static");
  EXPECT_EQ(refusal(load_scenario(std::nullopt)), "");
}

}  // namespace
}  // namespace pushbelt
