#include "sim/run/shift_experiment.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "pulleys/shift_models.hpp"
#include "sim/core/number_text.hpp"
#include "sim/engine/belt_assembly.hpp"
#include "sim/engine/measurement.hpp"
#include "sim/engine/model.hpp"
#include "sim/scenario/build_model.hpp"
#include "sim/engine/step.hpp"

namespace pushbelt {
namespace {

// Steps the model for `duration`, handing every sample (at simulation.sample_interval) to `take`;
// a diverging run throws with its diagnosis.
void advance(const Model& m, Data& d, double duration, const std::string& what, const std::function<void(const Sample&)>& take) {
  const long steps = std::lround(duration / m.opt.dt);
  const long every = std::max(1L, std::lround(m.opt.sample_interval / m.opt.dt));
  for (long k = 1; k <= steps; ++k) {
    step(m, d);
    if (k % 100 == 0 || k % every == 0) {
      if (const std::string why = check_health(m, d); !why.empty()) {
        throw std::runtime_error(what + ": diverged at t = " + short_number(d.time) + " s: " + why);
      }
    }
    if (k % every == 0) take(measure(m, d));
  }
}

struct Line {
  double slope = 0, intercept = 0, slope_error = 0;
};

// Least squares y = a + b x.
Line fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = double(x.size());
  if (n < 3) throw std::runtime_error("shift experiment: too few samples to fit a rate");
  double sx = 0, sy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
  }
  const double mx = sx / n, my = sy / n;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  Line l;
  l.slope = sxy / sxx;
  l.intercept = my - l.slope * mx;
  double ss = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - l.intercept - l.slope * x[i];
    ss += r * r;
  }
  l.slope_error = std::sqrt(ss / (n - 2) / sxx);
  return l;
}

}  // namespace

std::string ShiftCondition::name() const {
  char buf[64];
  std::snprintf(buf, sizeof buf, "rg%.2f_Fs%.0f_wp%.0f", ratio, Fs, wp);
  return buf;
}

ShiftPlan full_shift_plan() {
  ShiftPlan p;
  const std::pair<double, double> force_speed[3] = {{20000, 100}, {30000, 100}, {20000, 200}};
  // Ratio by ratio, so an experiment cut short has all three configurations of the ratios it ran.
  for (double rg : {1.0, 0.6, 1.8, 0.8, 1.4}) {
    for (const auto& [Fs, wp] : force_speed) p.conditions.push_back({rg, Fs, wp});
  }
  p.offsets = {-0.3, -0.15, 0.15, 0.3};
  return p;
}

ShiftPlan quick_shift_plan() {
  ShiftPlan p;
  p.conditions = {{1.0, 20000, 100}, {1.0, 30000, 100}, {1.0, 20000, 200}};
  p.offsets = {-0.25, 0.25};
  p.settle_travel = 0.5;
  p.shift_travel = 0.12;
  return p;
}

ShiftConditionResult run_shift_condition(const std::optional<std::string>& scenario_file, const std::vector<Override>& overrides,
                                         const ShiftCondition& c, const ShiftPlan& plan, const std::vector<double>& offsets,
                                         const ShiftHooks& hooks) {
  auto log = [&](const std::string& line) {
    if (hooks.log) hooks.log(line);
  };
  std::vector<Override> held_sets = overrides;
  for (const Override& o : std::vector<Override>{{"operation.ratio", exact_number(c.ratio)},
                                                 {"operation.secondary_clamping_force", exact_number(c.Fs)},
                                                 {"operation.primary_speed", exact_number(c.wp)},
                                                 {"operation.primary_torque", exact_number(plan.primary_torque)},
                                                 {"operation.primary_drive", "speed"},
                                                 {"operation.secondary_load", "torque"},
                                                 {"operation.primary_sheave", "position"},
                                                 {"operation.secondary_sheave", "force"},
                                                 {"simulation.threads", "1"}}) {
    held_sets.push_back(o);
  }
  const Model held_model = build_model(load_scenario(scenario_file, held_sets));
  Data d = make_data(held_model);
  assemble_belt(held_model, d);

  // Run-in at the held ratio; Psi from the last third.
  ShiftConditionResult out;
  out.condition = c;
  const double belt_speed = c.wp * held_model.path.Rp;
  const double settle = plan.settle_travel / belt_speed;
  double n = 0;
  advance(held_model, d, settle, c.name() + " (held ratio)", [&](const Sample& s) {
    if (hooks.on_held_sample) hooks.on_held_sample(held_model, d);
    if (s.time < 2.0 / 3.0 * settle) return;
    out.held.Fp += s.Fp;
    out.held.Fs += s.Fs;
    out.held.slip += s.slip;
    out.held.Tp += s.Tp;
    n += 1;
  });
  out.held.Fp /= n;
  out.held.Fs /= n;
  out.held.slip /= n;
  out.held.Tp /= n;
  out.held.psi = out.held.Fp / out.held.Fs;
  log(c.name() + ": held ratio, Psi = " + short_number(out.held.psi) + ", slip " + short_number(out.held.slip));

  // Each shift from the run-in state, the primary now force-controlled.
  const double duration = plan.shift_travel / belt_speed;
  for (double offset : offsets) {
    ShiftMeasurement r;
    r.condition = c;
    r.offset = offset;
    r.psi_held = out.held.psi;
    r.Fp_applied = out.held.psi * c.Fs * std::exp(offset);
    r.force_ratio = r.Fp_applied / c.Fs;
    std::vector<Override> sets = held_sets;
    sets.push_back({"operation.primary_sheave", "force"});
    sets.push_back({"operation.primary_clamping_force", exact_number(r.Fp_applied)});
    const Model m = build_model(load_scenario(scenario_file, sets));
    if (m.opt.dt != held_model.opt.dt) throw std::logic_error("shift experiment: the time step changed with the sheave control");
    Data ds = d;
    const double t0 = ds.time;
    std::vector<double> t, rg;
    double slip = 0;
    r.rg_start = measure(m, ds).ratio_geometric;
    advance(m, ds, duration, c.name() + " shift " + short_number(offset), [&](const Sample& s) {
      r.rg_end = s.ratio_geometric;
      if (s.time - t0 < plan.fit_from * duration) return;
      t.push_back(s.time - t0);
      rg.push_back(s.ratio_geometric);
      slip += s.slip;
    });
    const Line line = fit_line(t, rg);
    r.rate = line.slope;
    r.rate_error = line.slope_error;
    r.slip = slip / double(t.size());
    log(c.name() + ": ln(Fp/Fs) - ln Psi = " + short_number(offset) + ", d(rg)/dt = " + short_number(r.rate) + " 1/s");
    if (hooks.on_shift) hooks.on_shift(r);
    out.shifts.push_back(r);
  }
  return out;
}

ShiftFit fit_shift_law(const std::vector<ShiftMeasurement>& shifts, ShiftLaw law, const VariatorDims& dims) {
  ShiftFit f;
  ShiftParams unit;
  unit.cmm_gain = 1.0;
  unit.ide_gain = 1.0;
  unit.shafai_damping = 1.0;  // the fitted gain is then 1 / c_r
  double sxx = 0, sxy = 0, sy = 0;
  std::vector<double> x;
  for (const ShiftMeasurement& s : shifts) {
    const ShiftCondition& c = s.condition;
    x.push_back(shift_rate(law, unit, dims, c.ratio, s.Fp_applied, c.Fs, c.wp, s.psi_held));
    sxx += x.back() * x.back();
    sxy += x.back() * s.rate;
    sy += s.rate;
  }
  f.points = int(shifts.size());
  if (f.points == 0 || !(sxx > 0)) return f;
  f.gain = sxy / sxx;
  const double mean = sy / f.points;
  double ss_res = 0, ss_tot = 0;
  for (std::size_t i = 0; i < shifts.size(); ++i) {
    ss_res += (shifts[i].rate - f.gain * x[i]) * (shifts[i].rate - f.gain * x[i]);
    ss_tot += (shifts[i].rate - mean) * (shifts[i].rate - mean);
  }
  f.r2 = ss_tot > 0 ? 1.0 - ss_res / ss_tot : 0.0;
  return f;
}

ShiftFit fit_cmm(const std::vector<ShiftMeasurement>& shifts) { return fit_shift_law(shifts, ShiftLaw::cmm, VariatorDims{}); }

double ShiftSlope::psi_zero_crossing() const { return std::exp(-intercept / slope); }

ShiftSlope shift_slope(const std::vector<ShiftMeasurement>& shifts) {
  std::vector<double> x, y;
  for (const ShiftMeasurement& s : shifts) {
    x.push_back(std::log(s.force_ratio));
    y.push_back(s.rate);
  }
  ShiftSlope out;
  if (x.size() < 2) return out;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i] / double(x.size());
    my += y[i] / double(x.size());
  }
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  out.slope = sxy / sxx;
  out.intercept = my - out.slope * mx;
  return out;
}

std::vector<ShiftMeasurement> with_zero_crossing_psi(const std::vector<ShiftMeasurement>& shifts) {
  std::map<std::string, std::vector<ShiftMeasurement>> by_condition;
  for (const ShiftMeasurement& s : shifts) by_condition[s.condition.name()].push_back(s);
  std::vector<ShiftMeasurement> out = shifts;
  for (ShiftMeasurement& s : out) {
    const auto& group = by_condition[s.condition.name()];
    const ShiftSlope sl = shift_slope(group);
    if (group.size() >= 2 && sl.slope != 0) s.psi_held = sl.psi_zero_crossing();
  }
  return out;
}

std::optional<double> slope_ratio(const std::vector<ShiftMeasurement>& shifts,
                                  const std::function<bool(const ShiftCondition&)>& a,
                                  const std::function<bool(const ShiftCondition&)>& b) {
  std::map<double, std::vector<ShiftMeasurement>> by_ratio_a, by_ratio_b;
  for (const ShiftMeasurement& s : shifts) {
    if (a(s.condition)) by_ratio_a[s.condition.ratio].push_back(s);
    if (b(s.condition)) by_ratio_b[s.condition.ratio].push_back(s);
  }
  double sum = 0;
  int n = 0;
  for (const auto& [ratio, group] : by_ratio_a) {
    const auto other = by_ratio_b.find(ratio);
    if (other == by_ratio_b.end()) continue;
    const double sa = shift_slope(group).slope, sb = shift_slope(other->second).slope;
    if (sa == 0) continue;
    sum += sb / sa;
    ++n;
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

}  // namespace pushbelt
