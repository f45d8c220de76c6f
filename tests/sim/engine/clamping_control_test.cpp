// The clamping controller on the element level (sim/engine/clamping_control.cpp): the fixed force
// stays the scenario's, a controller takes over only when the load ramp ends, the safety strategy
// drives the actuator along its exact first-order lag to eq 5.3 with the measured Psi, and the
// slip PI asks for more force when the measured slip is above its setpoint.
#include <gtest/gtest.h>

#include <cmath>

#include "belt/belt_path.hpp"
#include "sim/engine/belt_assembly.hpp"
#include "sim/engine/step.hpp"
#include "tests/support/scenes.hpp"

namespace pushbelt {
namespace {

using scenes::reference_model;

// Steps until time t (at least one step).
void run_to(const Model& m, Data& d, double t) {
  do step(m, d);
  while (d.time < t);
}

TEST(ClampingControl, FixedForceIsTheScenarios) {
  const Model m = reference_model({{"simulation.ramp_time", "0"}, {"operation.primary_torque", "80"}});
  Data d = scenes::loaded_belt(m, 400);
  EXPECT_EQ(d.pulley[secondary].clamping_force_applied, 20000.0);
  EXPECT_EQ(d.control.engaged, 0.0);
}

TEST(ClampingControl, SafetyFactorFollowsEquation5_3ThroughTheActuatorLag) {
  // A fast actuator and sampling so that a short run shows the lag; Tp 80 N m at MED.
  const Model m = reference_model({{"simulation.ramp_time", "0.0005"},
                                   {"operation.primary_torque", "80"},
                                   {"control.clamping", "safety-factor"},
                                   {"control.sample_time", "2e-5"},
                                   {"control.actuator_bandwidth", "400"},
                                   {"control.slip.filter_time", "0"}});
  Data d = make_data(m);
  assemble_belt(m, d);
  run_to(m, d, 0.0005 - 2 * m.opt.dt);
  EXPECT_EQ(d.control.engaged, 0.0);  // the ramp holds the scenario's force
  EXPECT_EQ(d.pulley[secondary].clamping_force_applied, 20000.0);
  run_to(m, d, 0.0005 + m.opt.dt);
  ASSERT_EQ(d.control.engaged, 1.0);

  // Eq 5.3 by hand: mu_max is the top of the scenario's traction curve, 0.05 + 1.6 x 0.015 = 0.074,
  // Rp the held MED radius; min(Psi, 1) from the forces the belt puts on the two sheaves.
  const BeltPath path = belt_path_for_ratio(m.dims, 1.0);
  const double cos_beta = std::cos(m.dims.wedge_angle);
  const double F_min = 1.3 * 80.0 * cos_beta / (2.0 * 0.074 * path.Rp);
  const double wa = 2 * M_PI * 400, lag = std::exp(-wa * m.opt.dt);
  // Every step: the command is eq 5.3 at the last sample's Psi, and the actuator moves by
  // (1 - exp(-wa dt)) of its distance to the command.
  for (int k = 0; k < 600; ++k) {
    const double before = d.control.force;
    step(m, d);
    const double target = F_min / std::min(d.control.psi, 1.0);
    ASSERT_NEAR(d.control.command, target, 1e-6 * target) << "step " << k;
    ASSERT_NEAR(d.control.force, target + (before - target) * lag, 1e-9 * target) << "step " << k;
  }
  // After 600 steps (0.43 ms, wa t = 1.1) the force has come down from 20 kN towards eq 5.3,
  // which is below it for any Psi the belt shows here, and never below F_min.
  EXPECT_LT(d.pulley[secondary].clamping_force_applied, 19000.0);
  EXPECT_GT(d.pulley[secondary].clamping_force_applied, F_min);
}

TEST(ClampingControl, SafetyTorqueAddsAnAbsoluteMarginToTheCapacity) {
  // Eq 5.1 (S_f 1, T_sf 30 N m): the command carries Tp + 30 N m, at any Psi the belt shows.
  const Model m = reference_model({{"simulation.ramp_time", "0.0002"},
                                   {"operation.primary_torque", "20"},
                                   {"control.clamping", "safety-factor"},
                                   {"control.safety_factor", "1"},
                                   {"control.safety_torque", "30"},
                                   {"control.sample_time", "2e-5"},
                                   {"control.actuator_bandwidth", "400"},
                                   {"control.slip.filter_time", "0"}});
  Data d = make_data(m);
  assemble_belt(m, d);
  run_to(m, d, 0.0002 + m.opt.dt);
  ASSERT_EQ(d.control.engaged, 1.0);
  const BeltPath path = belt_path_for_ratio(m.dims, 1.0);
  const double F_min = (20.0 + 30.0) * std::cos(m.dims.wedge_angle) / (2.0 * 0.074 * path.Rp);
  for (int k = 0; k < 100; ++k) {
    step(m, d);
    ASSERT_NEAR(d.control.command, std::max(F_min / std::min(d.control.psi, 1.0), m.control.min_force), 1e-6 * F_min) << "step " << k;
  }
}

TEST(ClampingControl, SlipAboveTheSetpointAsksForMoreForce) {
  // Right after assembly the slip is whatever the belt's settling makes it; with the setpoint far
  // below it (negative error: less force) and far above it (more force) the command moves apart.
  double command[2] = {0, 0};
  const char* setpoints[2] = {"0.1", "0.0001"};
  for (int i = 0; i < 2; ++i) {
    const Model m = reference_model({{"simulation.ramp_time", "0"},
                                     {"operation.primary_torque", "80"},
                                     {"control.clamping", "slip"},
                                     {"variator.secondary.shaft_inertia", "0.35"},
                                     {"control.actuator_bandwidth", "40"},
                                     {"control.sample_time", "2e-5"},
                                     {"control.slip.setpoint", setpoints[i]}});
    Data d = scenes::loaded_belt(m, 600);
    ASSERT_EQ(d.control.engaged, 1.0);
    EXPECT_GT(d.control.ki, 0.0);
    command[i] = d.control.command;
  }
  EXPECT_LT(command[0], 20000.0);  // setpoint 10 %: the slip is below it, less force
  EXPECT_GT(command[1], 20000.0);  // setpoint 0.01 %: above it, more force
}

}  // namespace
}  // namespace pushbelt
