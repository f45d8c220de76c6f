// The pulley stage's torque shock (operation.torque_shock.*, thesis fig 5.5): the raised-cosine
// pulse's shape and impulse, the load the secondary motor then applies, and what a shock beyond the
// belt's torque capacity does to the slip under a fixed clamping force.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/engine/belt_assembly.hpp"
#include "sim/engine/measurement.hpp"
#include "sim/engine/stages.hpp"
#include "sim/engine/step.hpp"
#include "tests/support/scenes.hpp"

namespace pushbelt {
namespace {

TEST(TorqueShock, RaisedCosinePulseHasItsPeakAndImpulse) {
  PulleyModel pm;
  pm.shock_factor = 4.0;
  pm.shock_start = 0.1;
  pm.shock_duration = 0.02;
  EXPECT_EQ(torque_shock(pm, 0.0999), 1.0);
  EXPECT_EQ(torque_shock(pm, 0.1201), 1.0);
  EXPECT_NEAR(torque_shock(pm, 0.11), 4.0, 1e-12);
  EXPECT_NEAR(torque_shock(pm, 0.105), 2.5, 1e-12);  // a quarter in: half way up
  // The extra impulse is (factor - 1) times half the duration: the pulse's mean is one half.
  double extra = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) extra += (torque_shock(pm, 0.09 + 0.04 * (i + 0.5) / n) - 1.0) * 0.04 / n;
  EXPECT_NEAR(extra, 3.0 * 0.01, 1e-9);
  pm.shock_factor = 1.0;
  EXPECT_EQ(torque_shock(pm, 0.11), 1.0);
}

// A loaded belt at MED and 80 N m under the scenario's 20 kN, with and without a shock to three
// times the load (240 N m on the primary side, above the capacity 2 mu Fs Rp / cos(beta) of about
// 200 N m): during the shock the motor brakes with three times the load, and the slip runs away.
TEST(TorqueShock, ShockBeyondTheCapacityMakesTheBeltSlip) {
  double slip[2] = {0, 0};
  for (int with = 0; with < 2; ++with) {
    const Model m = scenes::reference_model({{"simulation.ramp_time", "0"},
                                             {"operation.primary_torque", "80"},
                                             {"operation.load_damping", "0"},
                                             {"operation.torque_shock.factor", with ? "3" : "1"},
                                             {"operation.torque_shock.start_time", "0.0005"},
                                             {"operation.torque_shock.duration", "0.008"}});
    Data d = make_data(m);
    assemble_belt(m, d);
    while (d.time < 0.0045) step(m, d);  // the peak at 4.5 ms
    EXPECT_NEAR(d.pulley[secondary].drive_torque, -(with ? 3.0 : 1.0) * 80.0, 0.01 * 80.0);
    while (d.time < 0.0075) step(m, d);
    slip[with] = measure(m, d).slip;
  }
  EXPECT_GT(slip[1], slip[0] + 0.02) << "no-shock slip " << slip[0] << ", with the shock " << slip[1];
}

}  // namespace
}  // namespace pushbelt
