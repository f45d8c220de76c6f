// The clamping controller's part of the Model (sim/scenario/build_control.cpp): the traction at the
// setpoint from the scenario's curve, the bandwidths in rad/s, and every controller the operating
// mode cannot carry refused with the key that must change and what it may be.
#include <gtest/gtest.h>

#include <cmath>

#include "pulleys/slip_control.hpp"
#include "sim/core/input_error.hpp"
#include "sim/scenario/build_model.hpp"
#include "tests/support/process.hpp"

namespace pushbelt {
namespace {

Model model(const std::vector<Override>& sets) { return build_model(load_scenario(std::nullopt, sets)); }

// Slip control with the beltbox's secondary inertia (shaft and load motor, thesis fig 3.7), as
// assets/scenarios/p811_slip_control.yaml has it, and the overrides of a case.
std::vector<Override> slip(std::vector<Override> sets) {
  sets.insert(sets.begin(), {{"control.clamping", "slip"}, {"variator.secondary.shaft_inertia", "0.35"}});
  return sets;
}

TEST(BuildControl, SetpointTractionAndBandwidthsComeFromTheScenario) {
  const Model m = model(slip({{"control.slip.setpoint", "0.02"}, {"simulation.ramp_time", "0.03"}}));
  EXPECT_EQ(m.control.mode, ClampingMode::slip);
  // The reference curve: slope 5 to 1 % (mu 0.05), 1.6 to 2.5 %, peak 0.074 there.
  EXPECT_NEAR(m.control.before_step.mu, 0.05 + 1.6 * 0.01, 1e-12);
  // Designed for the falling branch (-0.5) although the curve still rises at 2 % (1.6).
  EXPECT_NEAR(m.control.before_step.design_slope, -0.5, 1e-12);
  EXPECT_EQ(m.control.target(1e9).slip, 0.02);  // no step asked: the setpoint holds
  const Model stepped = model(slip({{"control.slip.step", "0.01"}, {"control.slip.step_time", "0.25"}}));
  EXPECT_EQ(stepped.control.target(0.2499).slip, 0.02);
  EXPECT_NEAR(stepped.control.target(0.25).slip, 0.03, 1e-15);
  EXPECT_NEAR(stepped.control.target(0.25).mu, 0.074 - 0.5 * 0.005, 1e-12);  // beyond the peak at 2.5 %
  EXPECT_NEAR(m.control.mu_max, 0.074, 1e-12);
  EXPECT_NEAR(m.control.actuator_bandwidth, 2 * M_PI * 20, 1e-9);
  EXPECT_NEAR(m.control.closed_loop_bandwidth, 2 * M_PI * 4, 1e-9);
  EXPECT_EQ(m.control.start_time, 0.03);  // it takes over when the load ramp ends
  EXPECT_EQ(model({}).control.mode, ClampingMode::fixed);
}

// Eq 5.3 inverted: at the threshold torque the safety strategy asks exactly the minimum force
// (pulleys/slip_control's eq 5.3, not this function's algebra), and the thresholds grow with the
// primary radius, from LOW to OD (thesis 7.3: why OD gains little).
TEST(BuildControl, MinimumForceTorqueIsWhereEquation5_3AsksTheMinimum) {
  double last = 0;
  for (const char* ratio : {"0.45", "1", "2.25"}) {
    for (const char* margin : {"0", "30"}) {
      const Scenario s = load_scenario(std::nullopt, {{"operation.ratio", ratio}, {"control.clamping", "safety-factor"},
                                                      {"operation.secondary_sheave", "force"}, {"control.safety_factor", "1.3"},
                                                      {"control.safety_torque", margin}, {"control.minimum_clamping_force", "8184"}});
      const Model m = build_model(s);
      for (double psi : {0.8, 1.0, 1.4}) {
        const MinimumForceTorques t = minimum_force_torques(s, psi);
        const double capacity = 1.3 * t.safety + std::stod(margin);
        EXPECT_NEAR(safety_factor_secondary_force(1.0, capacity, m.path.Rp, m.pulley[secondary].cos_beta, m.control.mu_max, psi), 8184,
                    1e-6)
            << "rg " << ratio << " margin " << margin << " psi " << psi;
        // The slip controller's belt at the minimum: mu(2 %) = 0.066 of the reference curve.
        EXPECT_NEAR(t.slip, 2 * 0.066 * m.path.Rp * 8184 * std::min(psi, 1.0) / m.pulley[secondary].cos_beta, 1e-9);
      }
      if (std::string(margin) == "0") {
        EXPECT_GT(minimum_force_torques(s, 1.0).safety, last) << "rg " << ratio;
        last = minimum_force_torques(s, 1.0).safety;
      }
    }
  }
}

TEST(BuildControl, ControllersTheOperatingModeCannotCarryAreRefused) {
  const std::vector<std::pair<std::vector<Override>, std::string>> cases = {
      {{{"control.clamping", "safety-factor"}, {"operation.secondary_sheave", "position"}}, "operation.secondary_sheave"},
      {slip({{"operation.secondary_load", "speed"}}), "operation.secondary_load"},
      {slip({{"control.maximum_clamping_force", "3000"}}), "control.maximum_clamping_force"},
      {slip({{"control.slip.closed_loop_bandwidth", "10"}}), "control.slip.closed_loop_bandwidth"},
      {slip({{"control.sample_time", "0.05"}}), "control.sample_time"},
      // mu_eff = 0.074 - 0.5 (0.19 - 0.025) < 0 on the reference curve: no torque to hold there.
      {slip({{"control.slip.setpoint", "0.19"}}), "control.slip.setpoint"},
      {slip({{"control.slip.step", "-0.03"}}), "control.slip.step"},
      // The reference's light secondary (0.02 kg m^2): on the falling branch at 80 N m the open loop
      // runs away at m F0 |M_nu| = 0.064 x 9,500 x 0.5, about 300 1/s, faster than a 20 Hz actuator.
      {{{"control.clamping", "slip"}}, "control.actuator_bandwidth"}};
  for (const auto& [sets, key] : cases) {
    try {
      model(sets);
      ADD_FAILURE() << key << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(std::string(e.what()).find("(allowed: "), std::string::npos) << "nothing allowed named: " << e.what();
    }
  }
  // 7 Hz: 2 x 0.8 x 7 Hz = 11.2 Hz is within 3/4 of 20 Hz, and so is it with the falling branch's
  // a = 17 1/s of the heavy secondary added: accepted.
  EXPECT_NO_THROW(model(slip({{"control.slip.closed_loop_bandwidth", "7"}})));
  // The light secondary with an actuator fast enough for it: (300 + 2 x 0.8 x 25) / 0.75 rad/s, 73 Hz.
  EXPECT_NO_THROW(model({{"control.clamping", "slip"}, {"control.actuator_bandwidth", "80"}}));
}

TEST(BuildControl, BadValuesExitWithTheKeyAndTheRange) {
  const auto r = test::run_pushbelt("run --out /tmp/pushbelt_refused --set control.clamping=pid");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("control.clamping"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("fixed, safety-factor, slip"), std::string::npos) << r.err;
  const auto s = test::run_pushbelt("run --out /tmp/pushbelt_refused --set control.slip.setpoint=0.5");
  EXPECT_EQ(s.status, 2);
  EXPECT_NE(s.err.find("control.slip.setpoint"), std::string::npos) << s.err;
}

}  // namespace
}  // namespace pushbelt
