// The zero-load phase of a held-slip run (sim/engine/zero_load.cpp, thesis eq 3.26-3.28): the
// window logic against speeds whose ratio is known in closed form, and a run of the reference belt
// whose secondary runs free, then holds its slip against the ratio it measured.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "sim/engine/belt_assembly.hpp"
#include "sim/engine/measurement.hpp"
#include "sim/engine/stages.hpp"
#include "sim/engine/step.hpp"
#include "tests/support/scenes.hpp"

namespace pushbelt {
namespace {

Model window_model(double max_time) {
  Model m;
  m.opt.dt = 1e-4;
  m.opt.average_window = 0.01;
  m.opt.ratio = 2.25;
  m.opt.zero_load_reference = true;
  m.opt.zero_load_max_time = max_time;
  m.opt.zero_load_tolerance = 3e-4;
  return m;
}

// Steps the phase with shaft speeds wp(t), ws(t) until it ends or t_end.
template <class Speeds>
void run_phase(const Model& m, Data& d, Speeds speeds, double t_end) {
  while (zero_load_phase(m, d) && d.time < t_end) {
    const auto [wp, ws] = speeds(d.time);
    d.pulley[primary].omega = wp;
    d.pulley[secondary].omega = ws;
    update_zero_load(m, d);
    d.time += m.opt.dt;
  }
}

TEST(ZeroLoad, SteadySpeedsEndThePhaseAfterThreeWindowsWithTheirRatio) {
  const Model m = window_model(1.0);
  Data d;
  d.pulley[secondary].speed_error_integral = 5.0;
  EXPECT_TRUE(zero_load_phase(m, d));
  EXPECT_EQ(held_slip_reference(m, d), 2.25);  // rg until measured
  // The primary's speed ripples at the block passing frequency; the ratio stays 2.19.
  run_phase(m, d, [](double t) {
    const double wp = 150.0 * (1.0 + 0.01 * std::sin(2 * M_PI * 900 * t));
    return std::pair{wp, 2.19 * wp};
  }, 1.0);
  EXPECT_FALSE(zero_load_phase(m, d));
  EXPECT_NEAR(d.zero_load.ratio, 2.19, 1e-12);
  EXPECT_EQ(held_slip_reference(m, d), d.zero_load.ratio);
  EXPECT_EQ(d.zero_load.settled, 1);
  EXPECT_LT(d.zero_load.spread, 1e-12);
  EXPECT_NEAR(d.zero_load.end_time, 0.03, 1.5 * m.opt.dt);
  EXPECT_EQ(d.pulley[secondary].speed_error_integral, 0);  // the speed PI starts afresh
}

// A ratio that falls by 5 % per second never agrees within 3e-4 over three 10 ms windows (their
// means are 0.5e-3 of the ratio apart each): the phase runs to its cap and ends unsettled, with
// the spread and the mean of the last three windows (the middle window's centre, 15 ms before the
// cap, for a linear ratio).
TEST(ZeroLoad, DriftingRatioRunsToTheCapAndEndsUnsettled) {
  const Model m = window_model(0.1);
  Data d;
  const auto ratio = [](double t) { return 2.2 * (1.0 - 0.05 * t); };
  run_phase(m, d, [&](double t) { return std::pair{150.0, 150.0 * ratio(t + 0.5 * 1e-4)}; }, 1.0);
  EXPECT_FALSE(zero_load_phase(m, d));
  EXPECT_EQ(d.zero_load.settled, 0);
  EXPECT_NEAR(d.zero_load.end_time, 0.1, 1.5 * m.opt.dt);
  EXPECT_NEAR(d.zero_load.ratio, ratio(0.1 - 0.015), 1e-9);
  EXPECT_NEAR(d.zero_load.spread, 2 * 0.01 * 0.05 / (1.0 - 0.05 * 0.085), 1e-6);
}

// With a second clamping force the phase measures rs0 there first, the secondary's actuator giving
// that force, then at the scenario's force over fresh windows; rs0 is then the line through the two
// (eq 3.29) at the actuator's force of the moment, beyond the two forces too.
TEST(ZeroLoad, SecondForceStageComesFirstAndTheLineThroughBothGivesRs0) {
  Model m = window_model(1.0);
  m.pulley[secondary].clamping_force = 20000;
  m.opt.zero_load_second_force = 10000;
  Data d;
  double stage_switch = -1;
  while (zero_load_phase(m, d) && d.time < 1.0) {
    const bool first = zero_load_at_second_force(m, d);
    EXPECT_EQ(secondary_clamping_force(m, d), first ? 10000.0 : 20000.0) << "at t = " << d.time;
    d.pulley[primary].omega = 150;
    d.pulley[secondary].omega = 150 * (first ? 0.995 : 0.990);  // less deflection at the smaller force
    update_zero_load(m, d);
    if (first && !zero_load_at_second_force(m, d)) stage_switch = d.time + m.opt.dt;
    d.time += m.opt.dt;
  }
  ASSERT_FALSE(zero_load_phase(m, d));
  EXPECT_NEAR(stage_switch, 0.03, 1.5 * m.opt.dt);
  EXPECT_NEAR(d.zero_load.end_time, 0.06, 3 * m.opt.dt);  // three fresh windows after the switch
  EXPECT_NEAR(d.zero_load.ratio_second, 0.995, 1e-12);
  EXPECT_NEAR(d.zero_load.ratio, 0.990, 1e-12);
  EXPECT_EQ(d.zero_load.settled_second, 1);
  EXPECT_NEAR(zero_load_ratio_at(m, d, 20000), 0.990, 1e-12);
  EXPECT_NEAR(zero_load_ratio_at(m, d, 10000), 0.995, 1e-12);
  EXPECT_NEAR(zero_load_ratio_at(m, d, 15000), 0.9925, 1e-12);
  EXPECT_NEAR(zero_load_ratio_at(m, d, 5000), 0.9975, 1e-12);  // extrapolated: deflection is linear in force
  d.pulley[secondary].clamping_force_applied = 12500;
  EXPECT_NEAR(zero_load_ratio(m, d), 0.99375, 1e-12);
  EXPECT_EQ(held_slip_reference(m, d), zero_load_ratio(m, d));
}

// The belt is assembled for the force its secondary gets first: with a second force, the sheave is
// closed onto the blocks for that force (the flank compression that carries it), not the scenario's.
TEST(ZeroLoad, BeltIsAssembledForTheSecondForceItStartsAt) {
  const std::vector<Override> phase = {{"operation.secondary_load", "speed"}, {"operation.slip_reference", "zero-load"}};
  std::vector<Override> second = phase;
  second.push_back({"operation.zero_load.second_clamping_force", "10000"});
  const Model m1 = scenes::reference_model(phase), m2 = scenes::reference_model(second);
  Data d1 = make_data(m1), d2 = make_data(m2);
  assemble_belt(m1, d1);
  assemble_belt(m2, d2);
  EXPECT_EQ(d1.pulley[secondary].clamping_force_applied, 20000.0);
  EXPECT_EQ(d2.pulley[secondary].clamping_force_applied, 10000.0);
  // The pre-closure is linear in the force: half the force, half the sheave's travel past c_target.
  const double travel1 = d1.pulley[secondary].c - m1.pulley[secondary].c_target;
  const double travel2 = d2.pulley[secondary].c - m2.pulley[secondary].c_target;
  EXPECT_NE(travel1, 0.0);
  EXPECT_NEAR(travel2, 0.5 * travel1, 1e-12 * std::fabs(travel1));
}

// Each stage has its own cap: a ratio that never settles ends the first stage at the cap and the
// phase at twice the cap.
TEST(ZeroLoad, EachStageRunsToItsOwnCap) {
  Model m = window_model(0.1);
  m.pulley[secondary].clamping_force = 20000;
  m.opt.zero_load_second_force = 10000;
  Data d;
  run_phase(m, d, [](double t) { return std::pair{150.0, 150.0 * 2.2 * (1.0 - 0.05 * t)}; }, 1.0);
  EXPECT_FALSE(zero_load_phase(m, d));
  EXPECT_NEAR(d.zero_load.stage_start, 0.1, 1.5 * m.opt.dt);
  EXPECT_NEAR(d.zero_load.end_time, 0.2, 3 * m.opt.dt);
  EXPECT_EQ(d.zero_load.settled_second, 0);
  EXPECT_EQ(d.zero_load.settled, 0);
  EXPECT_GT(d.zero_load.ratio_second, d.zero_load.ratio);  // the first stage saw the earlier, larger ratio
}

// The reference belt at MED, its secondary speed-controlled to 1 % of slip against rs0: while the
// phase lasts the secondary motor gives no torque at all; then rs0 is the ratio of the integrated
// shaft speeds over the phase's last three windows (integrated here, independently), and the
// secondary follows (1 - slip) rs0 wp, and the sample's slip counts from rs0.
TEST(ZeroLoad, ReferenceBeltRunsFreeThenHoldsItsSlipAgainstTheRatioItMeasured) {
  const double window = 0.002;
  const Model m = scenes::reference_model({{"operation.secondary_load", "speed"},
                                           {"operation.slip", "0.01"},
                                           {"operation.slip_reference", "zero-load"},
                                           {"operation.zero_load.max_time", "0.006"},
                                           {"simulation.average_window", "0.002"},
                                           {"simulation.ramp_time", "0"}});
  Data d = make_data(m);
  assemble_belt(m, d);
  // The shaft speeds of every step, summed per window of the phase (a window closes when the
  // phase's count of windows goes up).
  std::vector<double> window_ratio;
  double ws_sum = 0, wp_sum = 0;
  while (zero_load_phase(m, d)) {
    const double windows = d.zero_load.windows;
    ws_sum += d.pulley[secondary].omega;
    wp_sum += d.pulley[primary].omega;
    step(m, d);
    EXPECT_EQ(d.pulley[secondary].drive_torque, 0.0) << "at t = " << d.time;
    if (d.zero_load.windows != windows) {
      window_ratio.push_back(ws_sum / wp_sum);
      ws_sum = wp_sum = 0;
    }
    ASSERT_LT(d.time, 0.01) << "the phase outlived its cap";
  }
  ASSERT_GE(window_ratio.size(), 3u);
  EXPECT_GE(d.zero_load.end_time, 3 * window - 2 * m.opt.dt);
  EXPECT_LE(d.zero_load.end_time, 0.006 + 2 * m.opt.dt);
  const std::size_t k = window_ratio.size();
  EXPECT_NEAR(d.zero_load.ratio, (window_ratio[k - 1] + window_ratio[k - 2] + window_ratio[k - 3]) / 3.0, 1e-9);
  // The speed PI's integral is the integral of (1 - slip) rs0 wp - ws since the phase ended: the
  // held slip counts from rs0 (rg and rs0 differ by far more than the 1e-9 asked here).
  double expected_integral = 0;
  while (d.time < d.zero_load.end_time + 0.005) {
    expected_integral += (0.99 * d.zero_load.ratio * d.pulley[primary].omega - d.pulley[secondary].omega) * m.opt.dt;
    step(m, d);
  }
  EXPECT_NEAR(d.pulley[secondary].speed_error_integral, expected_integral, 1e-9 * m.pulley[secondary].speed_target);
  EXPECT_GT(std::fabs(d.zero_load.ratio - m.opt.ratio), 1e-6);
  EXPECT_LT(d.pulley[secondary].drive_torque, 0.0);  // the load brakes the secondary to the slip
  const Sample s = measure(m, d);
  EXPECT_EQ(s.ratio_zero_load, d.zero_load.ratio);
  EXPECT_EQ(slip_reference_ratio(s), d.zero_load.ratio);
  EXPECT_NEAR(s.slip, 1.0 - s.ratio_speed / d.zero_load.ratio, 1e-12);
}

// A torque-loaded run with the phase is the same run begun later: the secondary is free until rs0
// is measured, then the load ramp starts from zero on the operating clock (half way up after half
// the ramp: the raised cosine's middle), and the sample's slip counts from rs0.
TEST(ZeroLoad, TorqueRunBeginsItsLoadRampWhenThePhaseEnds) {
  const Model m = scenes::reference_model({{"operation.primary_torque", "80"},
                                           {"operation.load_damping", "0"},
                                           {"operation.slip_reference", "zero-load"},
                                           {"operation.zero_load.max_time", "0.006"},
                                           {"simulation.average_window", "0.002"},
                                           {"simulation.ramp_time", "0.002"}});
  Data d = make_data(m);
  assemble_belt(m, d);
  while (zero_load_phase(m, d)) {
    EXPECT_EQ(operating_time(m, d), -std::numeric_limits<double>::infinity());
    step(m, d);
    ASSERT_EQ(d.pulley[secondary].drive_torque, 0.0) << "at t = " << d.time;
    ASSERT_LT(d.time, 0.01) << "the phase outlived its cap";
  }
  const double end = d.zero_load.end_time;
  EXPECT_NEAR(operating_time(m, d), d.time - end, 1e-15);
  while (d.time < end + 0.001 - 0.5 * m.opt.dt) step(m, d);
  // The step's torque was set at its start, d.time - dt on the operating clock.
  const double clock = d.time - m.opt.dt - end;
  EXPECT_NEAR(d.pulley[secondary].drive_torque, -80.0 * load_ramp(m, clock), 1e-9);
  EXPECT_NEAR(load_ramp(m, clock), 0.5, 0.01);
  const Sample s = measure(m, d);
  EXPECT_EQ(slip_reference_ratio(s), d.zero_load.ratio);
}

}  // namespace
}  // namespace pushbelt
