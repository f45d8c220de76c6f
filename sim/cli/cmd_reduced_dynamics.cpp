// `pushbelt reduced shift|slip-dynamics|efficiency`: the variator-level reduced models (pulleys/)
// with Psi and the torque capacity from a belt model's Psi table.
#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <memory>
#include <sstream>

#include "belt/psi_map.hpp"
#include "pulleys/efficiency_model.hpp"
#include "pulleys/shift_models.hpp"
#include "pulleys/slip_dynamics.hpp"
#include "sim/cli/reduced_common.hpp"
#include "sim/core/input_error.hpp"

namespace pushbelt {
namespace {

std::string text_of(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Options of the variator-level commands: scenario, output, the belt model behind Psi, ratios.
struct VariatorArgs {
  ScenarioArgs scenario;
  OutputArgs output;
  std::string model = "pushbelt";
  std::string ratios;

  void add_to(CLI::App* app) {
    scenario.add_to(app);
    output.add_to(app);
    app->add_option("--model", model, "Belt model that gives Psi and the torque capacity: continuous or pushbelt")->capture_default_str();
    app->add_option("--ratio", ratios, "Geometric ratio(s) rg, comma-separated (default operation.ratio)");
  }
  BeltModelKind kind() const {
    const std::optional<BeltModelKind> k = belt_model_from_name(model);
    if (!k) bad_option("--model", "unknown model '" + model + "'", "continuous, pushbelt");
    return *k;
  }
  std::vector<double> ratio_list(const Scenario& s) const {
    const std::vector<double> r = ratios.empty() ? std::vector<double>{s.operation.ratio} : parse_number_list("--ratio", ratios);
    check_ratios(s, r);
    return r;
  }
  // The continuous model's Psi table uses its thesis fit (Coulomb), as `reduced psi` does by default.
  ClampingBalance balance(const Scenario& s) const {
    ReducedOverrides o;
    o.friction = "coulomb";
    return clamping_balance_map(s, kind(), o).balance();
  }
};

std::vector<double> checked_range(const char* lo_name, double lo, const char* hi_name, double hi, int points, double lo_bound,
                                  bool lo_open, double hi_bound) {
  const bool lo_ok = lo_open ? lo > lo_bound : lo >= lo_bound;
  if (!lo_ok || !(lo < hi_bound)) bad_option(lo_name, text_of(lo) + " is out of range", text_of(lo_bound) + (lo_open ? " < " : " <= ") + "value < " + text_of(hi_bound));
  if (!(hi > lo) || !(hi <= hi_bound)) bad_option(hi_name, text_of(hi) + " is out of range", text_of(lo) + " < value <= " + text_of(hi_bound));
  if (points < 2 || points > 100000) bad_option("--points", std::to_string(points) + " is out of range", "2 <= value <= 100000");
  return linspace(lo, hi, points);
}

// The slip values of a table: --nu-min, --nu-max, --points.
struct SlipRange {
  double min = 0, max = 0;
  int points = 0;
  void add_to(CLI::App* app, double lo, double hi, int n) {
    min = lo;
    max = hi;
    points = n;
    app->add_option("--nu-min", min, "Smallest slip")->capture_default_str();
    app->add_option("--nu-max", max, "Largest slip")->capture_default_str();
    app->add_option("--points", points, "Number of values")->capture_default_str();
  }
  std::vector<double> values() const { return checked_range("--nu-min", min, "--nu-max", max, points, 0.0, true, 1.0); }
};

// ---------------------------------------------------------------------------------------------
// shift: d(rg)/dt over Fp/Fs (thesis fig 2.20), or rg(t) under a schedule of inputs.
struct ShiftArgs {
  VariatorArgs common;
  std::string law = "all";
  double fp_fs_min = 0.3, fp_fs_max = 1.8;
  int points = 31;
  std::optional<double> tau;
  bool transient = false;
  std::optional<double> fp_fs;
  std::string schedule;
  double duration = 1.0, dt = 1e-3;
  std::optional<double> rg0;
  int every = 10;
};

std::vector<ShiftLaw> laws_of(const std::string& name) {
  if (name == "all") return {ShiftLaw::ide, ShiftLaw::shafai, ShiftLaw::cmm};
  const std::optional<ShiftLaw> l = shift_law_from_name(name);
  if (!l) bad_option("--law", "unknown shift law '" + name + "'", "ide, shafai, cmm, all");
  return {*l};
}

// A schedule file: CSV with the header t,Fp,Fs,wp,Tp and rows in increasing t, SI units.
std::vector<ShiftInput> read_schedule(const std::string& path) {
  CsvColumns c;
  try {
    c = CsvColumns::read(path, CsvShortRow::is_error);
  } catch (const InputError& e) {
    bad_option("--schedule", e.what(), "a CSV file with columns t,Fp,Fs,wp,Tp");
  }
  for (const char* column : {"t", "Fp", "Fs", "wp", "Tp"}) {
    if (!c.has(column)) bad_option("--schedule", path + ": no column '" + column + "'", "a CSV file with columns t,Fp,Fs,wp,Tp");
  }
  const std::vector<double> t = c.finite_numbers("t"), Fp = c.finite_numbers("Fp"), Fs = c.finite_numbers("Fs"),
                            wp = c.finite_numbers("wp"), Tp = c.finite_numbers("Tp");
  std::vector<ShiftInput> out;
  for (std::size_t k = 0; k < c.rows(); ++k) {
    const std::string where = path + ":" + std::to_string(c.line_of(k));
    if (!(Fp[k] > 0) || !(Fs[k] > 0) || !(wp[k] >= 0)) bad_option("--schedule", where + ": Fp, Fs must be > 0, wp >= 0", "Fp > 0, Fs > 0, wp >= 0");
    if (!out.empty() && !(t[k] > out.back().t)) bad_option("--schedule", where + ": times must increase", "increasing t");
    out.push_back({t[k], Fp[k], Fs[k], wp[k], Tp[k]});
  }
  if (out.empty()) bad_option("--schedule", path + ": no rows", "at least one row");
  return out;
}

int run_shift(const ShiftArgs& a) {
  const Scenario s = a.common.scenario.load();
  const std::vector<ShiftLaw> laws = laws_of(a.law);
  const ShiftParams sp = shift_params(s);
  const VariatorDims dims = s.variator_dims();
  const double Fs = s.operation.secondary_clamping_force, wp = s.operation.primary_speed;
  if (a.tau && !(*a.tau >= -1 && *a.tau <= 1)) bad_option("--tau", text_of(*a.tau) + " is out of range", "-1 <= value <= 1");
  const ClampingBalance balance = a.common.balance(s);

  if (!a.transient) {
    const std::vector<double> ratios = a.common.ratio_list(s);
    const std::vector<double> fp_fs = checked_range("--fp-fs-min", a.fp_fs_min, "--fp-fs-max", a.fp_fs_max, a.points, 0.0, true, 100.0);
    CsvTable table({"ratio", "law", "fp_fs", "tau", "psi", "drg_dt"});
    for (double rg : ratios) {
      const double tau = a.tau.value_or(balance.torque_ratio(s.operation.primary_torque, Fs, rg));
      const double psi = balance.psi(tau, rg);
      for (ShiftLaw law : laws) {
        for (double r : fp_fs) table.add({rg, std::string(shift_law_name(law)), r, tau, psi, shift_rate(law, sp, dims, rg, r * Fs, Fs, wp, psi)});
      }
    }
    a.common.output.write(table, {"fp_fs", "drg_dt", {"ratio", "law"}, "shift rate d(rg)/dt"});
    return 0;
  }

  if (!(a.duration > 0)) bad_option("--duration", text_of(a.duration) + " is out of range", "value > 0 s");
  if (!(a.dt > 0) || !(a.dt <= a.duration)) bad_option("--dt", text_of(a.dt) + " is out of range", "0 < value <= --duration");
  if (a.duration / a.dt > 1e7) bad_option("--dt", "more than 1e7 steps", "--dt >= --duration / 1e7");
  if (a.every < 1) bad_option("--every", std::to_string(a.every) + " is out of range", "value >= 1");
  std::vector<ShiftInput> schedule;
  if (!a.schedule.empty()) {
    if (a.fp_fs) bad_option("--fp-fs", "give either --fp-fs or --schedule", "one of them");
    schedule = read_schedule(a.schedule);
  } else {
    const double r = a.fp_fs.value_or(1.0);
    if (!(r > 0)) bad_option("--fp-fs", text_of(r) + " is out of range", "value > 0");
    schedule = {{0.0, r * Fs, Fs, wp, s.operation.primary_torque}};
  }
  const double rg0 = a.rg0.value_or(s.operation.ratio);
  const RatioRange lim = ratio_limits(dims);
  if (!(rg0 >= lim.min && rg0 <= lim.max)) bad_option("--rg0", text_of(rg0) + " is outside the reachable range", text_of(lim.min) + " <= value <= " + text_of(lim.max));
  CsvTable table({"law", "t", "rg", "drg_dt", "Fp", "Fs", "wp", "Tp", "tau", "psi", "at_limit"});
  for (ShiftLaw law : laws) {
    for (const ShiftSample& x : integrate_shift(law, sp, dims, balance, schedule, rg0, a.duration, a.dt, a.every)) {
      table.add({std::string(shift_law_name(law)), x.t, x.rg, x.rate, x.input.Fp, x.input.Fs, x.input.wp, x.input.Tp, x.tau, x.psi,
                 std::string(x.at_limit ? "1" : "0")});
    }
  }
  a.common.output.write(table, {"t", "rg", {"law"}, "ratio response rg(t)"});
  return 0;
}

// ---------------------------------------------------------------------------------------------
// slip-dynamics: stationary points along the traction curve, their linearisation and stability.
struct SlipArgs {
  VariatorArgs common;
  SlipRange nu;
  std::optional<double> gain;
};

int run_slip_dynamics(const SlipArgs& a) {
  const Scenario s = a.common.scenario.load();
  const std::vector<double> ratios = a.common.ratio_list(s);
  const std::vector<double> nus = a.nu.values();
  const SlipDynamicsParams full = slip_dynamics_params(s, a.common.balance(s));
  SlipDynamicsParams frozen = full;  // quasi-static: the ratio held (5.7)
  frozen.shift_gain = 0.0;
  std::vector<std::string> cols = {"ratio", "nu", "mu", "M_nu", "Te", "Td", "Fp", "Fs", "lambda_5_7", "lambda_jacobian",
                                   "eig1_re", "eig1_im", "eig2_re", "eig2_im", "eig3_re", "eig3_im", "stable", "K_min"};
  if (a.gain) cols.push_back("lambda_controlled");
  CsvTable table(cols);
  for (double rg : ratios) {
    for (double nu : nus) {
      const StationaryPoint p = stationary_point_at_slip(full, nu, s.operation.primary_speed, rg, s.operation.secondary_clamping_force);
      const double lambda = quasi_static_slip_eigenvalue(frozen, p);
      const double lambda_num = linearise(frozen, p).A(1, 1);
      Eigen::Vector3cd e = eigenvalues(linearise(full, p).A);
      std::sort(e.data(), e.data() + 3, [](auto x, auto y) { return x.real() > y.real(); });
      std::vector<CsvCell> row = {rg, nu, p.mu0, p.M_nu, p.w0[0], p.w0[1], p.u0[0], p.u0[1], lambda, lambda_num};
      for (int i = 0; i < 3; ++i) row.insert(row.end(), {e[i].real(), e[i].imag()});
      row.insert(row.end(), {std::string(lambda_num < 0 ? "1" : "0"), minimum_stabilising_gain(p)});
      if (a.gain) row.push_back(controlled_slip_eigenvalue(frozen, p, *a.gain));
      table.add(row);
    }
  }
  a.common.output.write(table, {"nu", "lambda_5_7", {"ratio"}, "slip eigenvalue over the traction curve"});
  return 0;
}

// ---------------------------------------------------------------------------------------------
// efficiency: eta over slip (figs 4.1, 4.6) or over the safety margin (fig 5.1), with pump loss.
struct EfficiencyArgs {
  VariatorArgs common;
  std::string versus = "slip";
  SlipRange nu;  // its --points also counts the margins
  std::optional<double> margin_min, margin_max;
};

int run_efficiency(const EfficiencyArgs& a) {
  const Scenario s = a.common.scenario.load();
  const std::vector<double> ratios = a.common.ratio_list(s);
  const ClampingBalance balance = a.common.balance(s);
  const SlipDynamicsParams sd = slip_dynamics_params(s, balance);
  const TorqueLossParams tl = torque_loss_params(s);
  const PumpParams pump = pump_params(s);
  const double wp = s.operation.primary_speed, beta = s.variator.wedge_angle;
  const double Ap = s.variator.primary.cylinder_area, As = s.variator.secondary.cylinder_area;
  if (!(wp > 0)) throw InputError("scenario", 0, "operation.primary_speed", "efficiency needs a turning variator", "value > 0 rad/s");

  if (a.versus == "slip") {
    const std::vector<double> nus = a.nu.values();
    CsvTable table({"ratio", "nu", "mu", "Tp", "Ts", "Tloss", "eta", "Fp", "Fs", "pump_power", "eta_system"});
    for (double rg : ratios) {
      for (double nu : nus) {
        const double Fs = s.operation.secondary_clamping_force;
        const StationaryPoint p = stationary_point_at_slip(sd, nu, wp, rg, Fs);
        const double Tloss = torque_loss(tl, Fs, wp);
        const double Ph = pump_power(pump, wp, line_pressure(p.u0[0], p.u0[1], Ap, As));
        const EfficiencyPoint e = efficiency_point(rg, p.w0[0], nu, wp, Tloss, Ph);
        table.add({rg, nu, p.mu0, e.Tp, e.Ts, e.Tloss, e.eta, p.u0[0], p.u0[1], e.pump_power, e.eta_system});
      }
    }
    a.common.output.write(table, {"nu", "eta", {"ratio"}, "variator efficiency over slip"});
    return 0;
  }
  if (a.versus != "margin") bad_option("--versus", "unknown '" + a.versus + "'", "slip, margin");

  // Safety clamping: the margin is S_f (strategy factor) or T_sf [N m] (strategy torque).
  const SafetyStrategy strategy = safety_strategy(s);
  const bool factor = strategy == SafetyStrategy::factor;
  const double T = s.operation.primary_torque;
  if (T == 0) throw InputError("scenario", 0, "operation.primary_torque", "efficiency needs an input torque", "value != 0 N m");
  const std::vector<double> margins = checked_range("--margin-min", a.margin_min.value_or(factor ? 1.0 : 0.0), "--margin-max",
                                                    a.margin_max.value_or(factor ? 3.0 : 100.0), a.nu.points, factor ? 1.0 : 0.0, false, 1e6);
  const double mu_max = sd.traction.peak_mu();
  CsvTable table({"ratio", "margin", "Tmin", "Fmin", "Fp", "Fs", "mu", "nu", "Tp", "Ts", "Tloss", "eta", "pump_power", "eta_system"});
  for (double rg : ratios) {
    const BeltPath path = belt_path_for_ratio(s.variator_dims(), rg);
    for (double m : margins) {
      const double T_min = required_torque_capacity(strategy, m, m, T);
      const double F_min = minimum_clamping_force(T_min, path.Rp, beta, mu_max);
      // Psi depends on tau = T / Tmax(Fs) and Fs on Psi: a fixed point, quick because Psi varies slowly.
      double psi = 1.0;
      ClampingForces F{};
      for (int i = 0; i < 100; ++i) {
        F = safety_clamping_forces(F_min, psi);
        const double next = balance.psi(balance.torque_ratio(T, F.Fs, rg), rg);
        const bool done = std::fabs(next - psi) <= 1e-13 * next;
        psi = next;
        if (done) break;
      }
      F = safety_clamping_forces(F_min, psi);
      const double mu = std::fabs(T) * std::cos(beta) / (2.0 * std::min(F.Fp, F.Fs) * path.Rp);
      const std::optional<double> nu = sd.traction.micro_slip_for(mu);
      if (!nu) bad_option("--margin-min", "margin " + text_of(m) + " leaves no micro-slip operating point", "a larger margin");
      const double Tp = T >= 0 ? T : -T;
      const EfficiencyPoint e = efficiency_point(rg, Tp, *nu, wp, torque_loss(tl, F.Fs, wp),
                                                 pump_power(pump, wp, line_pressure(F.Fp, F.Fs, Ap, As)));
      table.add({rg, m, T_min, F_min, F.Fp, F.Fs, mu, *nu, e.Tp, e.Ts, e.Tloss, e.eta, e.pump_power, e.eta_system});
    }
  }
  a.common.output.write(table, {"margin", "eta_system", {"ratio"}, "efficiency over the safety margin"});
  return 0;
}

}  // namespace

void add_reduced_dynamics_commands(CLI::App* reduced, std::vector<Command>& subs) {
  auto sh = std::make_shared<ShiftArgs>();
  CLI::App* s = reduced->add_subcommand("shift", "Shift laws of Ide, Shafai and CMM: d(rg)/dt, or rg(t) with --transient (thesis 2.3)");
  sh->common.add_to(s);
  s->add_option("--law", sh->law, "ide, shafai, cmm or all")->capture_default_str();
  s->add_option("--fp-fs-min", sh->fp_fs_min, "Smallest clamping force ratio Fp/Fs of the rate table")->capture_default_str();
  s->add_option("--fp-fs-max", sh->fp_fs_max, "Largest Fp/Fs")->capture_default_str();
  s->add_option("--points", sh->points, "Number of Fp/Fs values")->capture_default_str();
  s->add_option("--tau", sh->tau, "Torque ratio that sets Psi (default: operation.primary_torque at the scenario's Fs)");
  s->add_flag("--transient", sh->transient, "Integrate rg(t) instead of tabulating the rate");
  s->add_option("--fp-fs", sh->fp_fs, "Transient: constant Fp/Fs applied at t = 0 (Fs, wp, Tp from the scenario)");
  s->add_option("--schedule", sh->schedule, "Transient: CSV of inputs over time, columns t,Fp,Fs,wp,Tp (SI), linear in between");
  s->add_option("--duration", sh->duration, "Transient: simulated time [s]")->capture_default_str();
  s->add_option("--dt", sh->dt, "Transient: Runge-Kutta step [s]")->capture_default_str();
  s->add_option("--rg0", sh->rg0, "Transient: initial ratio (default operation.ratio)");
  s->add_option("--every", sh->every, "Transient: write every N-th step")->capture_default_str();
  subs.push_back({s, [sh] { return run_shift(*sh); }});

  auto sl = std::make_shared<SlipArgs>();
  CLI::App* d = reduced->add_subcommand("slip-dynamics", "Stationary points, linearisation and slip stability along the traction curve (thesis 3.2, 5.4)");
  sl->common.add_to(d);
  sl->nu.add_to(d, 0.001, 0.05, 50);
  d->add_option("--gain", sl->gain, "Proportional slip-control gain K [N per unit slip]: adds the closed-loop eigenvalue (5.8)");
  subs.push_back({d, [sl] { return run_slip_dynamics(*sl); }});

  auto ef = std::make_shared<EfficiencyArgs>();
  CLI::App* e = reduced->add_subcommand("efficiency", "Variator efficiency with torque loss, slip and pump loss; safety clamping (thesis 4, 5.2)");
  ef->common.add_to(e);
  e->add_option("--versus", ef->versus, "slip (figs 4.1, 4.6) or margin (safety factor or torque, fig 5.1)")->capture_default_str();
  ef->nu.add_to(e, 0.0005, 0.06, 60);
  e->add_option("--margin-min", ef->margin_min, "Smallest safety margin (default 1, or 0 N m for the torque strategy)");
  e->add_option("--margin-max", ef->margin_max, "Largest safety margin (default 3, or 100 N m)");
  subs.push_back({e, [ef] { return run_efficiency(*ef); }});
}

}  // namespace pushbelt
