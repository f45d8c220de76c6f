// The slip-control experiment's plan and its measurements, against series with known answers: a
// first-order and an underdamped second-order step response (10-90 % rise time tau ln 9, overshoot
// exp(-pi zeta / sqrt(1 - zeta^2))), a Gaussian slip peak and its analytic return into the band,
// eq 4.1 on constant belt powers and eq 4.5's pump by hand.
#include "sim/run/slip_control_experiment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>

#include "sim/core/input_error.hpp"
#include "sim/scenario/scenario.hpp"

namespace pushbelt {
namespace {

std::vector<double> times(double t0, double t1, double dt) {
  std::vector<double> t;
  for (long k = 0; t0 + k * dt <= t1 + 1e-12; ++k) t.push_back(t0 + k * dt);
  return t;
}

TEST(SlipControlExperiment, FullPlanIsEveryRatioTorqueAndStrategyWithTheEventsAtMed) {
  // Three strategies: eq 5.3 with S_f 1.3, eq 5.1's 30 N m margin, and slip control.
  const SlipControlPlan plan = full_slip_control_plan();
  const std::vector<SlipControlCase> cases = slip_control_cases(plan);
  EXPECT_EQ(cases.size(), 3u * 4u * 3u + 1u);
  std::set<std::string> ids;
  int shocks = 0, steps = 0;
  for (const SlipControlCase& c : cases) {
    ids.insert(c.id);
    shocks += c.shock;
    steps += c.step;
    if (c.shock) {
      EXPECT_EQ(c.ratio.name, "med");
      EXPECT_EQ(c.torque, plan.shock_torque);
    }
    if (c.step) {
      EXPECT_EQ(c.strategy, strategy_slip);
    }
    EXPECT_DOUBLE_EQ(c.end_time, c.shock ? plan.shock_end : c.step ? plan.step_end : plan.hold_end);
    // The thesis's setpoints: 3 % in LOW, 1.5 % in OD.
    if (c.ratio.name == "low") {
      EXPECT_DOUBLE_EQ(c.ratio.setpoint, 0.03);
    }
    if (c.ratio.name == "od") {
      EXPECT_DOUBLE_EQ(c.ratio.setpoint, 0.015);
    }
  }
  EXPECT_EQ(ids.size(), cases.size());
  EXPECT_EQ(shocks, 2);  // safety factor and slip control
  EXPECT_EQ(steps, 1);
  // The CK2's minimum: 0.66 MPa on 124 cm^2.
  EXPECT_NEAR(plan.minimum_clamping_force, 8184, 1e-9);
  EXPECT_EQ(slip_control_cases(quick_slip_control_plan(load_scenario(std::nullopt))).size(), 2u);  // the two shocks
}

// The plan's times are the operating clock's; on a zero-load scenario that clock starts after the
// free phase, so every case runs the phase's cap longer, and its resolved scenario says so. The
// phase measures rs0 at the actuator's minimum force too (two stages, two caps), or at the
// scenario's own second force.
TEST(SlipControlExperiment, ZeroLoadScenarioGivesEveryCaseThePhasesCapOnTop) {
  const SlipControlPlan plan = full_slip_control_plan();
  const std::vector<Override> zero_load = {{"operation.slip_reference", "zero-load"}, {"operation.zero_load.max_time", "0.15"}};
  std::vector<Override> own_force = zero_load;
  own_force.push_back({"operation.zero_load.second_clamping_force", "12000"});
  // The researcher's keys, then the case's (as the experiment resolves a case).
  const auto resolve = [](std::vector<Override> sets, const SlipControlCase& c) {
    sets.insert(sets.end(), c.sets.begin(), c.sets.end());
    return load_scenario(std::nullopt, sets);
  };
  for (const SlipControlCase& planned : slip_control_cases(plan)) {
    SlipControlCase plain = planned, phased = planned, own = planned;
    add_zero_load_phase(resolve({}, plain), plain);  // slip against rg: unchanged
    EXPECT_EQ(plain.end_time, planned.end_time) << planned.id;
    add_zero_load_phase(resolve(zero_load, phased), phased);
    EXPECT_NEAR(phased.end_time, planned.end_time + 2 * 0.15, 1e-12) << planned.id;
    const Scenario s = resolve(zero_load, phased);
    EXPECT_NEAR(s.simulation.end_time, phased.end_time, 1e-12) << planned.id;
    EXPECT_EQ(s.operation.zero_load_second_force, plan.minimum_clamping_force) << planned.id;
    // The events keep their operating-clock times: the phase moves them in the run, not in the plan.
    EXPECT_NEAR(s.control.slip_step_time, plan.hold_end, 1e-12) << planned.id;
    // A second force of the scenario's own stays.
    add_zero_load_phase(resolve(own_force, own), own);
    const Scenario s_own = resolve(own_force, own);
    EXPECT_EQ(s_own.operation.zero_load_second_force, 12000.0) << planned.id;
    EXPECT_NEAR(s_own.simulation.end_time, planned.end_time + 2 * 0.15, 1e-12) << planned.id;
  }
}

TEST(SlipControlExperiment, APartOfThePlanKeepsItsCaseIdsAndItsEventsOnlyAtTheirTorque) {
  const SlipControlPlan full = full_slip_control_plan();
  std::set<std::string> ids;
  for (const SlipControlCase& c : slip_control_cases(full)) ids.insert(c.id);
  // Low torque at every ratio: three strategies each, no shock and no step (they are at 80 N m).
  const std::vector<SlipControlCase> low = slip_control_cases(select_slip_control_cases(full, {}, {20}));
  EXPECT_EQ(low.size(), 3u * 3u);
  for (const SlipControlCase& c : low) {
    EXPECT_TRUE(ids.count(c.id)) << c.id;  // resumes into the whole plan's directory
    EXPECT_FALSE(c.shock || c.step) << c.id;
    EXPECT_DOUBLE_EQ(c.torque, 20);
  }
  // MED at 80 N m: its three strategies, two of them with the shock, and the step run.
  const std::vector<SlipControlCase> med = slip_control_cases(select_slip_control_cases(full, {"med"}, {80}));
  EXPECT_EQ(med.size(), 3u + 1u);
  int shocks = 0, steps = 0;
  for (const SlipControlCase& c : med) {
    EXPECT_TRUE(ids.count(c.id)) << c.id;
    shocks += c.shock;
    steps += c.step;
  }
  EXPECT_EQ(shocks, 2);
  EXPECT_EQ(steps, 1);
  // The named ratios come in the plan's order, whatever the order given.
  const SlipControlPlan two = select_slip_control_cases(full, {"od", "low"}, {});
  ASSERT_EQ(two.ratios.size(), 2u);
  EXPECT_EQ(two.ratios[0].name, "low");
  EXPECT_EQ(two.ratios[1].name, "od");
  EXPECT_EQ(two.torques, full.torques);
  EXPECT_THROW(select_slip_control_cases(full, {"high"}, {}), InputError);
  EXPECT_THROW(select_slip_control_cases(full, {}, {0.0}), InputError);
  EXPECT_THROW(select_slip_control_cases(full, {}, {std::nan("")}), InputError);
  // Two torques of one case id (whole N m) would run into one directory.
  EXPECT_THROW(select_slip_control_cases(full, {}, {20, 20}), InputError);
  EXPECT_THROW(select_slip_control_cases(full, {}, {20, 20.2}), InputError);
  EXPECT_EQ(slip_control_cases(select_slip_control_cases(full, {"low"}, {12.5, 20})).size(), 2u * 3u);
}

TEST(SlipControlExperiment, StepRiseTimeAndOvershootOfKnownResponses) {
  const double t_step = 0.3, step = 0.005, base = 0.02, tau = 0.02;
  const std::vector<double> t = times(0.2, 0.6, 1e-4);
  std::vector<double> first(t.size()), second(t.size());
  const double zeta = 0.5, wn = 60, wd = wn * std::sqrt(1 - zeta * zeta);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double s = std::max(0.0, t[i] - t_step);
    first[i] = base + step * (1 - std::exp(-s / tau));
    second[i] = base + step * (1 - std::exp(-zeta * wn * s) * (std::cos(wd * s) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * s)));
  }
  const StepMeasurement a = measure_step(t, first, t_step, step);
  EXPECT_NEAR(a.rise_time, tau * std::log(9.0), 2e-5);
  EXPECT_NEAR(a.overshoot, 0.0, 1e-12);
  EXPECT_NEAR(a.before, base, 1e-15);
  EXPECT_NEAR(a.after, base + step, 1e-7);
  const StepMeasurement b = measure_step(t, second, t_step, step);
  EXPECT_NEAR(b.overshoot, std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta)), 2e-4);
  // A downward step is measured the same way.
  std::vector<double> down(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) down[i] = 2 * base - first[i];
  EXPECT_NEAR(measure_step(t, down, t_step, -step).rise_time, tau * std::log(9.0), 2e-5);
}

TEST(SlipControlExperiment, ShockPeakAndTheReturnIntoTheBand) {
  const std::vector<double> t = times(0.3, 0.55, 1e-4);
  std::vector<double> slip(t.size());
  const double centre = 0.42, width = 0.005;
  for (std::size_t i = 0; i < t.size(); ++i) slip[i] = 0.02 + 0.03 * std::exp(-std::pow((t[i] - centre) / width, 2));
  const ShockMeasurement m = measure_shock(t, slip, 0.4, 0.42, 0.02, 0.003);
  EXPECT_NEAR(m.peak, 0.05, 1e-12);
  EXPECT_NEAR(m.peak_time, centre, 1e-9);
  EXPECT_NEAR(m.before, 0.02, 1e-9);  // the Gaussian's tail before the pulse: 3e-9 at its start
  ASSERT_TRUE(m.recovery_time.has_value());
  // 0.03 exp(-x^2) = 0.003 at x = sqrt(ln 10), after the pulse's end at the peak.
  EXPECT_NEAR(*m.recovery_time, width * std::sqrt(std::log(10.0)), 1.5e-4);
  // A slip that stays away from the target has not recovered.
  for (double& s : slip) s += 0.01;
  EXPECT_FALSE(measure_shock(t, slip, 0.4, 0.42, 0.02, 0.003).recovery_time.has_value());
}

TEST(SlipControlExperiment, SmoothingKeepsARampAndRemovesAnAlternation) {
  std::vector<double> ramp, alternating;
  for (int i = 0; i < 100; ++i) {
    ramp.push_back(0.5 * i);
    alternating.push_back(i % 2 ? 1.0 : -1.0);
  }
  const std::vector<double> r = smoothed(ramp, 20), a = smoothed(alternating, 20);
  for (int i = 10; i < 90; ++i) {
    EXPECT_NEAR(r[i], ramp[i], 1e-12);
    EXPECT_LE(std::fabs(a[i]), 1.0 / 21 + 1e-12);  // 21 samples: one left over
  }
}

TEST(SlipControlExperiment, HoldMeansBeltPowersAndThePump) {
  Scenario s = load_scenario(std::nullopt);
  s.control.minimum_clamping_force = 8000;
  const double Tp = 80, wp = 300, Ts = 78, ws = 294, Fp = 12000, Fs = 10000;
  const double Pin = Tp * wp, eta = Ts * ws / Pin;
  std::ostringstream csv;
  csv << "time,slip,clamping_force_s,Tp,Ts,omega_p,omega_s,Fp,Fs\n";
  csv.precision(17);
  for (double t : times(0.2, 0.45, 1e-4)) {
    // A ripple of 5 ms period: every 10 ms window holds two whole periods.
    const double slip = 0.02 + 0.001 * std::sin(2 * M_PI * t / 0.005);
    const double force = t < 0.3 ? 8000 : 10000;  // at the minimum for the first 50 ms of the window
    csv << t << "," << slip << "," << force << "," << Tp << "," << Ts << "," << wp << "," << ws << "," << Fp << "," << Fs << "\n";
  }
  const CsvColumns ts = CsvColumns::parse(csv.str(), "timeseries.csv");
  const HoldMeasurement h = measure_hold(ts, s, 0.25, 0.4);
  EXPECT_NEAR(h.slip, 0.02, 2e-5);
  EXPECT_NEAR(h.slip_low, 0.02, 1.5e-4);
  EXPECT_NEAR(h.slip_high, 0.02, 1.5e-4);
  EXPECT_NEAR(h.efficiency, eta, 1e-12);
  EXPECT_NEAR(h.at_minimum_force, 0.05 / 0.15, 0.01);
  // Eq 4.5 by hand: the line pressure is the larger cylinder pressure.
  const double p_line = std::max(Fp / s.variator.primary.cylinder_area, Fs / s.variator.secondary.cylinder_area);
  const double Ph = s.reduced.pump.speed_ratio * s.operation.primary_speed * (s.reduced.pump.displacement * p_line + s.reduced.pump.friction_torque);
  EXPECT_NEAR(h.pump_power, Ph, 1e-9 * Ph);
  EXPECT_NEAR(h.efficiency_with_pump, eta * Pin / (Pin + Ph), 1e-12);
  // A series that does not reach the window is refused, naming the file.
  EXPECT_THROW(measure_hold(ts, s, 0.5, 0.6), InputError);
}

}  // namespace
}  // namespace pushbelt
