#include "sim/run/slip_control_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pulleys/efficiency_model.hpp"
#include "sim/core/excerpt.hpp"
#include "sim/core/hdf5_file.hpp"
#include "sim/core/input_error.hpp"
#include "sim/core/number_text.hpp"
#include "sim/run/run_files.hpp"
#include "sim/scenario/reduced_scenario.hpp"

namespace pushbelt {
namespace {

// The torque's part of a case id: T080.
std::string torque_id(double T) {
  char id[24];
  std::snprintf(id, sizeof id, "T%03.0f", T);
  return id;
}

// Mean of v over the samples with t0 <= time <= t1.
double window_mean(const std::vector<double>& time, const std::vector<double>& v, double t0, double t1) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] < t0 || time[i] > t1) continue;
    sum += v[i];
    ++n;
  }
  return n ? sum / n : std::nan("");
}

// The first time after `from` at which y reaches `level` (rising), interpolated; NaN when never.
double first_crossing(const std::vector<double>& time, const std::vector<double>& y, double from, double level) {
  for (std::size_t i = 1; i < time.size(); ++i) {
    if (time[i] <= from || y[i] < level) continue;
    if (y[i - 1] >= level || time[i - 1] < from) return time[i];
    return time[i - 1] + (level - y[i - 1]) / (y[i] - y[i - 1]) * (time[i] - time[i - 1]);
  }
  return std::nan("");
}

constexpr double before_window = 0.05;  // the mean before an event and at a run's end [s]

}  // namespace

SlipControlPlan full_slip_control_plan() {
  SlipControlPlan p;
  // The thesis's setpoints: its CK2's best efficiency, 3 % in LOW to 1.5 % in OD (7.3).
  p.ratios = {{"low", 0.45, 0.03}, {"med", 1.0, 0.02}, {"od", 2.25, 0.015}};
  p.torques = {20, 50, 80, 120};
  p.strategies = {{strategy_safety_factor, "safety-factor", p.safety_factor, 0.0},
                  {strategy_safety_torque, "safety-factor", 1.0, 30.0},
                  {strategy_slip, "slip", 1.0, 0.0}};
  return p;
}

SlipControlPlan quick_slip_control_plan(const Scenario& s) {
  SlipControlPlan p = full_slip_control_plan();
  p.quick = true;
  p.ratios = {{"med", 1.0, 0.02}};
  p.torques = {p.shock_torque};
  p.step_run = false;
  p.strategies = {p.strategies.front(), p.strategies.back()};
  p.common = three_layer_rings(s, 60);
  return p;
}

SlipControlPlan select_slip_control_cases(SlipControlPlan plan, const std::vector<std::string>& ratio_names,
                                          const std::vector<double>& torques) {
  if (!ratio_names.empty()) {
    std::string known;
    for (const SlipControlRatio& r : plan.ratios) known += (known.empty() ? "" : ", ") + r.name;
    std::vector<SlipControlRatio> kept;
    for (const std::string& name : ratio_names) {
      const auto it = std::find_if(plan.ratios.begin(), plan.ratios.end(), [&](const SlipControlRatio& r) { return r.name == name; });
      if (it == plan.ratios.end()) throw InputError("--ratios", 0, excerpt(name), "is not a ratio of this plan", known);
    }
    for (const SlipControlRatio& r : plan.ratios) {
      if (std::find(ratio_names.begin(), ratio_names.end(), r.name) != ratio_names.end()) kept.push_back(r);
    }
    plan.ratios = kept;
  }
  if (!torques.empty()) {
    std::vector<std::string> ids;  // a case's id names its torque in whole N m: two torques, two ids
    for (double T : torques) {
      if (!(std::isfinite(T) && T > 0 && T <= 1000)) {
        throw InputError("--torques", 0, short_number(T), "is not a primary torque of the plan", "0 < value <= 1000 N m");
      }
      const std::string id = torque_id(T);
      if (std::find(ids.begin(), ids.end(), id) != ids.end()) {
        throw InputError("--torques", 0, short_number(T), "gives the case id " + id + " of another torque given",
                         "torques that differ in whole N m, each once");
      }
      ids.push_back(id);
    }
    plan.torques = torques;
  }
  return plan;
}

std::vector<SlipControlCase> slip_control_cases(const SlipControlPlan& plan) {
  auto make = [&](const SlipControlRatio& r, double T, const ClampingStrategy& strategy, bool shock, bool step) {
    SlipControlCase c;
    c.ratio = r;
    c.torque = T;
    c.strategy = strategy.name;
    c.shock = shock;
    c.step = step;
    c.end_time = shock ? plan.shock_end : step ? plan.step_end : plan.hold_end;
    c.id = r.name + "_" + torque_id(T) + "_" + c.strategy + (step ? "_step" : "");
    c.sets = plan.common;
    for (const Override& o : std::vector<Override>{{"operation.ratio", exact_number(r.ratio)},
                                                   {"operation.primary_speed", exact_number(plan.primary_speed)},
                                                   {"operation.primary_torque", exact_number(T)},
                                                   {"operation.primary_drive", "speed"},
                                                   {"operation.secondary_load", "torque"},
                                                   {"operation.primary_sheave", "position"},
                                                   {"operation.secondary_sheave", "force"},
                                                   {"control.clamping", strategy.clamping},
                                                   {"control.safety_factor", exact_number(strategy.safety_factor)},
                                                   {"control.safety_torque", exact_number(strategy.safety_torque)},
                                                   {"control.minimum_clamping_force", exact_number(plan.minimum_clamping_force)},
                                                   {"control.slip.setpoint", exact_number(r.setpoint)},
                                                   {"control.slip.step", exact_number(step ? plan.setpoint_step : 0.0)},
                                                   {"control.slip.step_time", exact_number(plan.hold_end)},
                                                   {"operation.torque_shock.factor", exact_number(shock ? plan.shock_factor : 1.0)},
                                                   {"operation.torque_shock.start_time", exact_number(plan.hold_end)},
                                                   {"operation.torque_shock.duration", exact_number(plan.shock_duration)},
                                                   {"simulation.ramp_time", exact_number(plan.ramp_time)},
                                                   {"simulation.end_time", exact_number(c.end_time)},
                                                   {"simulation.stop_at_steady_state", "false"},
                                                   {"simulation.threads", "1"}}) {
      c.sets.push_back(o);
    }
    return c;
  };
  std::vector<SlipControlCase> out;
  for (const SlipControlRatio& r : plan.ratios) {
    const bool events = r.name == "med";
    for (double T : plan.torques) {
      for (const ClampingStrategy& st : plan.strategies) {
        out.push_back(make(r, T, st, events && T == plan.shock_torque && st.name != strategy_safety_torque, false));
      }
    }
    // The step belongs to the plan's step torque: a part without that torque has no step run.
    const bool step_torque = std::find(plan.torques.begin(), plan.torques.end(), plan.step_torque) != plan.torques.end();
    if (events && plan.step_run && step_torque) {
      for (const ClampingStrategy& st : plan.strategies) {
        if (st.name == strategy_slip) out.push_back(make(r, plan.step_torque, st, false, true));
      }
    }
  }
  return out;
}

void add_zero_load_phase(const Scenario& s, SlipControlCase& c) {
  if (s.operation.slip_reference != "zero-load") return;
  // Both strategies move Fs far below the phase's force, down to the actuator's minimum: rs0 is
  // measured there too, unless the scenario names its own second force (eq 3.29's table along Fs).
  double second = s.operation.zero_load_second_force;
  const double F_min = s.control.minimum_clamping_force;
  if (second == 0 && F_min <= 0.9 * s.operation.secondary_clamping_force) {
    second = F_min;
    c.sets.push_back({"operation.zero_load.second_clamping_force", exact_number(F_min)});
  }
  c.end_time += zero_load_phase_cap(s, second);
  for (Override& o : c.sets) {
    if (o.key == "simulation.end_time") o.value = exact_number(c.end_time);
  }
}

HoldMeasurement measure_hold(const CsvColumns& ts, const Scenario& s, double t0, double t1) {
  namespace c = run_files::ts;
  const std::vector<double> time = ts.finite_numbers(c::time), slip = ts.finite_numbers(c::slip);
  const std::vector<double> force = ts.finite_numbers(c::clamping_force_s);
  int n = 0;
  for (double t : time) n += t >= t0 && t <= t1 ? 1 : 0;
  if (n < 20) {
    throw InputError(ts.what(), 0, c::time,
                     "has " + std::to_string(n) + " samples in the hold window " + short_number(t0) + "-" + short_number(t1) + " s",
                     "at least 20 (a run that reached " + short_number(t1) + " s)");
  }
  HoldMeasurement h;
  h.slip = window_mean(time, slip, t0, t1);
  h.Tp = window_mean(time, ts.finite_numbers(c::Tp), t0, t1);
  h.Ts = window_mean(time, ts.finite_numbers(c::Ts), t0, t1);
  h.Fp = window_mean(time, ts.finite_numbers(c::Fp), t0, t1);
  h.Fs = window_mean(time, ts.finite_numbers(c::Fs), t0, t1);
  // The belt's powers on the pulleys, not the shafts' work: a secondary of 0.35 kg m^2 whose slip
  // drifts by 0.03 % over the window gives back 60 W of kinetic energy, 0.25 % of the power.
  const std::vector<double> Tp = ts.finite_numbers(c::Tp), Ts = ts.finite_numbers(c::Ts);
  const std::vector<double> wp = ts.finite_numbers(c::omega_p), ws = ts.finite_numbers(c::omega_s);
  std::vector<double> Pp(time.size()), Ps(time.size());
  for (std::size_t i = 0; i < time.size(); ++i) {
    Pp[i] = Tp[i] * wp[i];
    Ps[i] = Ts[i] * ws[i];
  }
  const double input = window_mean(time, Pp, t0, t1);
  h.efficiency = input > 0 ? window_mean(time, Ps, t0, t1) / input : std::nan("");
  // The hold's band: means over consecutive 10 ms windows.
  h.slip_low = h.slip_high = h.slip;
  for (double a = t0; a + 0.01 <= t1 + 1e-12; a += 0.01) {
    const double m = window_mean(time, slip, a, a + 0.01);
    h.slip_low = std::min(h.slip_low, m);
    h.slip_high = std::max(h.slip_high, m);
  }
  int at_min = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] >= t0 && time[i] <= t1 && force[i] <= s.control.minimum_clamping_force * (1 + 1e-9)) ++at_min;
  }
  h.at_minimum_force = double(at_min) / n;
  const double p_line = line_pressure(h.Fp, h.Fs, s.variator.primary.cylinder_area, s.variator.secondary.cylinder_area);
  h.pump_power = pump_power(pump_params(s), s.operation.primary_speed, p_line);
  h.efficiency_with_pump = input > 0 ? h.efficiency * input / (input + h.pump_power) : std::nan("");
  return h;
}

std::vector<double> smoothed(const std::vector<double>& v, int width) {
  const int half = std::max(0, width / 2);
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::size_t a = i >= std::size_t(half) ? i - half : 0, b = std::min(v.size() - 1, i + half);
    double sum = 0;
    for (std::size_t k = a; k <= b; ++k) sum += v[k];
    out[i] = sum / double(b - a + 1);
  }
  return out;
}

StepMeasurement measure_step(const std::vector<double>& time, const std::vector<double>& slip, double t_step, double step) {
  StepMeasurement m;
  m.before = window_mean(time, slip, t_step - before_window, t_step);
  m.after = window_mean(time, slip, time.back() - before_window, time.back());
  std::vector<double> y(slip.size());
  for (std::size_t i = 0; i < slip.size(); ++i) y[i] = (slip[i] - m.before) / step;
  const double t10 = first_crossing(time, y, t_step, 0.1), t90 = first_crossing(time, y, t_step, 0.9);
  m.rise_time = t90 - t10;
  double peak = -1e300;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] > t_step) peak = std::max(peak, y[i]);
  }
  m.overshoot = std::max(0.0, peak - 1.0);
  return m;
}

ShockMeasurement measure_shock(const std::vector<double>& time, const std::vector<double>& slip, double t_start, double t_end,
                               double target, double band) {
  ShockMeasurement m;
  m.before = window_mean(time, slip, t_start - before_window, t_start);
  m.final_slip = window_mean(time, slip, time.back() - before_window, time.back());
  m.peak = -1e300;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] < t_start || slip[i] <= m.peak) continue;
    m.peak = slip[i];
    m.peak_time = time[i];
  }
  // The last sample outside the band; recovered when the series ends inside it.
  std::optional<std::size_t> last_out;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] >= t_start && std::fabs(slip[i] - target) > band) last_out = i;
  }
  if (!last_out) {
    m.recovery_time = 0.0;
  } else if (*last_out + 1 < time.size()) {
    m.recovery_time = std::max(0.0, time[*last_out + 1] - t_end);
  }
  return m;
}

std::vector<FvPass> fv_passes(const std::string& results_h5, double t0, double t1, double boundary_power) {
  const H5File f = H5File::open(results_h5, false);
  const std::string g = "/wear/passes/";
  const std::vector<int> block = f.read_ints(g + "block"), pulley = f.read_ints(g + "pulley");
  const std::vector<double> entry = f.read_doubles(g + "entry_time"), exit = f.read_doubles(g + "exit_time");
  const std::vector<double> peak_force = f.read_doubles(g + "peak_normal_force"), slip_at = f.read_doubles(g + "slip_at_peak_force");
  const std::vector<double> peak_slip = f.read_doubles(g + "peak_slip_speed"), force_at = f.read_doubles(g + "force_at_peak_slip");
  std::vector<FvPass> out;
  for (std::size_t i = 0; i < block.size(); ++i) {
    if (exit[i] < t0 || entry[i] > t1) continue;
    FvPass p;
    p.block = block[i];
    p.pulley = pulley[i];
    p.entry_time = entry[i];
    p.exit_time = exit[i];
    p.peak_force = peak_force[i];
    p.slip_at_peak_force = slip_at[i];
    p.peak_slip = peak_slip[i];
    p.force_at_peak_slip = force_at[i];
    p.boundary_use = std::max(p.peak_force * p.slip_at_peak_force, p.peak_slip * p.force_at_peak_slip) / boundary_power;
    out.push_back(p);
  }
  return out;
}

}  // namespace pushbelt
