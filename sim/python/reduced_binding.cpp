// The reduced (lumped) models from Python: pushbelt.psi, distribution, traction and shift compute
// what `pushbelt reduced psi|distribution|traction|shift` tabulate (sim/cli/cmd_reduced*.cpp), from
// the same model parameters (sim/scenario/reduced_scenario.hpp), one ratio per call, as numpy
// arrays. Arguments are checked as the command line checks its options; an error names the
// Python argument (pushbelt.InputError, a ValueError).
#include <pybind11/stl.h>

#include <cmath>
#include <map>
#include <numbers>

#include "contact/friction.hpp"
#include "sim/core/input_error.hpp"
#include "sim/python/binding_common.hpp"
#include "sim/scenario/reduced_scenario.hpp"

namespace pushbelt::python {
namespace {

std::string text_of(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

py::list str_list(const std::vector<std::string>& v) {
  py::list l;
  for (const std::string& s : v) l.append(s);
  return l;
}

BeltModelKind model_kind(const char* fn, const std::string& model) {
  const std::optional<BeltModelKind> k = belt_model_from_name(model);
  if (!k) bad_argument(fn, "model", "unknown model '" + model + "'", "continuous, pushbelt");
  return *k;
}

// The operating ratio: `ratio`, or operation.ratio; within the variator's reachable range.
double checked_ratio(const char* fn, const Scenario& s, const std::optional<double>& ratio) {
  const double rg = ratio.value_or(s.operation.ratio);
  const RatioRange r = ratio_limits(s.variator_dims());
  if (!(rg >= r.min && rg <= r.max)) {
    bad_argument(fn, "ratio", text_of(rg) + " is outside the reachable range of this variator", text_of(r.min) + " <= value <= " + text_of(r.max));
  }
  return rg;
}

// The belt model of a call: its kind, the scenario, the ratio and the per-run choices (the
// options --friction, --gamma, --mu, --mu1 of `pushbelt reduced`), checked as reduced_common.cpp checks them.
struct BeltCall {
  const char* fn;
  BeltModelKind kind;
  ScenarioSource src;
  double rg;
  ReducedOverrides o;

  BeltCall(const char* function, const py::object& scenario, const py::object& overrides, const std::string& model,
           const std::string& friction, std::optional<double> gamma, std::optional<double> mu, std::optional<double> mu1,
           std::optional<double> ratio)
      : fn(function), kind(model_kind(function, model)), src(scenario_from(scenario, overrides)), rg(checked_ratio(function, src.scenario, ratio)) {
    if (!friction_model_from_name(friction)) {
      bad_argument(fn, "friction", "unknown friction law '" + friction + "'", "coulomb, static, viscous, viscoplastic, stribeck, continuous-stribeck");
    }
    if (kind == BeltModelKind::pushbelt && friction != "coulomb") {
      bad_argument(fn, "friction", "the pushbelt model uses Coulomb friction (thesis 2.2.2)", "'coulomb', or model='continuous'");
    }
    o.friction = friction;
    if (gamma) {
      if (!(std::fabs(*gamma) < std::numbers::pi / 2)) bad_argument(fn, "gamma", text_of(*gamma) + " rad is out of range", "-1.5708 < value < 1.5708 rad");
      o.slip_angle = gamma;
    }
    if (mu) {
      if (!(*mu > 0)) bad_argument(fn, "mu", text_of(*mu) + " is out of range", "value > 0");
      o.mu = mu;
    }
    if (mu1) {
      if (kind != BeltModelKind::pushbelt) bad_argument(fn, "mu1", "mu1 belongs to the pushbelt model", "model='pushbelt'");
      if (!(*mu1 >= 0)) bad_argument(fn, "mu1", text_of(*mu1) + " is out of range", "value >= 0");
      o.mu1 = mu1;
    }
  }

  const Scenario& s() const { return src.scenario; }
  PsiSolver solver() const { return belt_solver(s(), kind, rg, o); }
  double Fs() const { return secondary_clamping_force(s(), o); }
  std::string describe() const { return belt_model_name(kind) + " model at rg = " + text_of(rg) + ", Fs = " + text_of(Fs()) + " N"; }
};

std::vector<double> tau_values(const char* fn, double lo, double hi, int points) {
  if (!(lo >= -1 && lo <= 1)) bad_argument(fn, "tau_min", text_of(lo) + " is out of range", "-1 <= value <= 1");
  if (!(hi >= -1 && hi <= 1)) bad_argument(fn, "tau_max", text_of(hi) + " is out of range", "-1 <= value <= 1");
  if (!(lo <= hi)) bad_argument(fn, "tau_min", "above tau_max", "value <= tau_max");
  if (points < 2 || points > 100000) bad_argument(fn, "points", std::to_string(points) + " is out of range", "2 <= value <= 100000");
  return linspace(lo, hi, points);
}

// ---------------------------------------------------------------------------------------------
// psi: Psi = Fp/Fs over tau (thesis figs 2.8a-2.12, 2.15-2.19), `pushbelt reduced psi`.
py::dict psi(const py::object& scenario, const py::object& overrides, const std::string& model, const std::string& friction,
             std::optional<double> gamma, std::optional<double> mu, std::optional<double> mu1, std::optional<double> ratio,
             double tau_min, double tau_max, int points) {
  const BeltCall c("pushbelt.psi", scenario, overrides, model, friction, gamma, mu, mu1, ratio);
  const std::vector<double> taus = tau_values(c.fn, tau_min, tau_max, points);
  PsiCurve curve;
  {
    py::gil_scoped_release nogil;
    curve = psi_curve(c.solver(), c.Fs(), taus);
  }
  if (const auto& u = curve.unreachable) {
    bad_argument(c.fn, u->tau >= 0 ? "tau_max" : "tau_min", "tau = " + text_of(u->tau) + " is beyond what the " + c.describe() + " transmits",
                 std::string("reachable: tau ") + (u->tau >= 0 ? "<= " : ">= ") + text_of(u->limit));
  }
  std::vector<double> tau, psi_v, Fp, Fs, Tp, T0;
  std::vector<std::string> regime;
  for (const PsiPoint& p : curve.points) {
    tau.push_back(p.tau);
    psi_v.push_back(p.forces.psi);
    Fp.push_back(p.forces.Fp);
    Fs.push_back(p.forces.Fs);
    Tp.push_back(p.forces.Tp);
    T0.push_back(p.forces.T0);
    regime.push_back(p.forces.regime);
  }
  py::dict out;
  out["tau"] = to_array(tau);
  out["psi"] = to_array(psi_v);
  out["Fp"] = to_array(Fp);
  out["Fs"] = to_array(Fs);
  out["Tp"] = to_array(Tp);
  if (c.kind == BeltModelKind::pushbelt) {
    out["regime"] = str_list(regime);
    out["T0"] = to_array(T0);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// distribution: tension, compression and normal force along both wraps at one tau (figs 2.8b-d,
// 2.9b-d, 2.14), `pushbelt reduced distribution`.
py::dict arc_dict(const ArcProfile& arc) {
  std::vector<double> dP(arc.size());
  for (std::size_t i = 0; i < arc.size(); ++i) dP[i] = -2.0 * arc.friction_tangential[i];
  py::dict d;
  d["theta"] = to_array(arc.theta);
  d["S"] = to_array(arc.tension);
  d["Q"] = to_array(arc.compression);
  d["qN"] = to_array(normal_force_per_length(arc));
  d["dFn_dtheta"] = to_array(arc.normal);
  d["dP_dtheta"] = to_array(dP);
  d["radius"] = arc.radius;
  d["wrap"] = arc.wrap;
  return d;
}

py::dict distribution(const py::object& scenario, const py::object& overrides, const std::string& model, const std::string& friction,
                      std::optional<double> gamma, std::optional<double> mu, std::optional<double> mu1, std::optional<double> ratio,
                      double tau) {
  const BeltCall c("pushbelt.distribution", scenario, overrides, model, friction, gamma, mu, mu1, ratio);
  if (!(tau >= -1 && tau <= 1)) bad_argument(c.fn, "tau", text_of(tau) + " is out of range", "-1 <= value <= 1");
  std::optional<VariatorForces> f;
  {
    py::gil_scoped_release nogil;
    const PsiSolver solver = c.solver();
    const double Fs = c.Fs();
    f = solver.solve(tau * solver.reference_torque(Fs, tau >= 0 ? 1 : -1), Fs);
  }
  if (!f) bad_argument(c.fn, "tau", "tau = " + text_of(tau) + " is beyond what the " + c.describe() + " transmits", "a smaller |tau|");
  py::dict out;
  out["primary"] = arc_dict(f->primary);
  out["secondary"] = arc_dict(f->secondary);
  out["Tp"] = f->Tp;
  out["Ts"] = f->Ts;
  out["Fp"] = f->Fp;
  out["Fs"] = f->Fs;
  out["psi"] = f->psi;
  if (c.kind == BeltModelKind::pushbelt) out["regime"] = f->regime;
  return out;
}

// ---------------------------------------------------------------------------------------------
// traction: slip from the play between the blocks and the traction coefficient over tau (thesis
// 3.1-3.7, figs 3.1, 3.6), `pushbelt reduced traction`.
py::dict traction(const py::object& scenario, const py::object& overrides, const std::string& model, const std::string& friction,
                  std::optional<double> gamma, std::optional<double> mu, std::optional<double> mu1, std::optional<double> ratio,
                  double tau_min, double tau_max, int points) {
  const BeltCall c("pushbelt.traction", scenario, overrides, model, friction, gamma, mu, mu1, ratio);
  const std::vector<double> taus = tau_values(c.fn, tau_min, tau_max, points);
  const Scenario& s = c.s();
  std::vector<std::optional<TractionPoint>> points_at(taus.size());
  std::string why;
  bool failed = false;
  double failed_tau = 0, reachable = 0;
  double nu_zero = 0;
  {
    py::gil_scoped_release nogil;
    const PlaySlipParams pp = play_slip_params(s);
    const BeltPath path = belt_path_for_ratio(s.variator_dims(), c.rg);
    const PsiSolver solver = c.solver();
    const double Fs = c.Fs();
    // Slip relative to the unloaded belt: what a slip estimate from the zero-load ratio reads (3.26-3.28).
    const auto zero = traction_point(s, solver, pp, path, Fs, 0.0);
    nu_zero = zero ? zero->slip.slip : 0.0;
    for (std::size_t i = 0; i < taus.size(); ++i) {
      points_at[i] = traction_point(s, solver, pp, path, Fs, taus[i], &why);
      if (!points_at[i]) {
        // The last tau with micro-slip, by bisection from the unloaded belt.
        double ok = 0, bad = taus[i];
        for (int k = 0; k < 20; ++k) ((traction_point(s, solver, pp, path, Fs, 0.5 * (ok + bad)) ? ok : bad) = 0.5 * (ok + bad));
        failed = true;
        failed_tau = taus[i];
        reachable = ok;
        break;
      }
    }
  }
  if (failed) {
    bad_argument(c.fn, failed_tau >= 0 ? "tau_max" : "tau_min", "tau = " + text_of(failed_tau) + ": " + why + " (" + c.describe() + ")",
                 std::string(failed_tau >= 0 ? "tau <= " : "tau >= ") + text_of(reachable));
  }
  std::vector<double> nu, nu_zl, mu_eff, Tp, Fp, Fs, gap, dL;
  std::vector<std::string> regime;
  for (const auto& p : points_at) {
    nu.push_back(p->slip.slip);
    nu_zl.push_back(1.0 - (1.0 - p->slip.slip) / (1.0 - nu_zero));
    mu_eff.push_back(p->slip.traction);
    Tp.push_back(p->forces.Tp);
    Fp.push_back(p->forces.Fp);
    Fs.push_back(p->forces.Fs);
    gap.push_back(p->slip.gap_arc);
    dL.push_back(p->slip.belt_lengthening);
    regime.push_back(p->forces.regime);
  }
  py::dict out;
  out["tau"] = to_array(taus);
  out["nu"] = to_array(nu);
  out["nu_zero_load"] = to_array(nu_zl);
  out["mu_eff"] = to_array(mu_eff);
  out["Tp"] = to_array(Tp);
  out["Fp"] = to_array(Fp);
  out["Fs"] = to_array(Fs);
  out["gap_arc"] = to_array(gap);
  out["belt_lengthening"] = to_array(dL);
  if (c.kind == BeltModelKind::pushbelt) out["regime"] = str_list(regime);
  return out;
}

// ---------------------------------------------------------------------------------------------
// shift: the shift laws of Ide, Shafai and CMM (thesis 2.3), `pushbelt reduced shift`: d(rg)/dt
// over Fp/Fs, or with transient=True rg(t) under constant Fp/Fs or a schedule of inputs.
std::vector<ShiftLaw> laws_of(const char* fn, const std::string& name) {
  if (name == "all") return {ShiftLaw::ide, ShiftLaw::shafai, ShiftLaw::cmm};
  const std::optional<ShiftLaw> l = shift_law_from_name(name);
  if (!l) bad_argument(fn, "law", "unknown shift law '" + name + "'", "ide, shafai, cmm, all");
  return {*l};
}

// A schedule given as a dict of arrays t, Fp, Fs, wp, Tp (SI), t increasing.
std::vector<ShiftInput> schedule_from(const char* fn, const py::dict& d) {
  std::map<std::string, std::vector<double>> c;
  for (const char* k : {"t", "Fp", "Fs", "wp", "Tp"}) {
    if (!d.contains(k)) bad_argument(fn, "schedule", std::string("no column '") + k + "'", "a dict of arrays t, Fp, Fs, wp, Tp");
    c[k] = d[k].cast<std::vector<double>>();
  }
  const std::size_t n = c["t"].size();
  for (const auto& [k, v] : c) {
    if (v.size() != n) bad_argument(fn, "schedule", "column '" + k + "' has " + std::to_string(v.size()) + " values, t has " + std::to_string(n), "columns of one length");
  }
  if (n == 0) bad_argument(fn, "schedule", "no rows", "at least one row");
  std::vector<ShiftInput> out;
  for (std::size_t k = 0; k < n; ++k) {
    const std::string row = "row " + std::to_string(k);
    for (const auto& [name, v] : c) {
      if (!std::isfinite(v[k])) bad_argument(fn, "schedule", row + ": " + name + " is not finite", "finite numbers");
    }
    if (!(c["Fp"][k] > 0) || !(c["Fs"][k] > 0) || !(c["wp"][k] >= 0)) bad_argument(fn, "schedule", row + ": Fp, Fs must be > 0, wp >= 0", "Fp > 0, Fs > 0, wp >= 0");
    if (!out.empty() && !(c["t"][k] > out.back().t)) bad_argument(fn, "schedule", row + ": times must increase", "increasing t");
    out.push_back({c["t"][k], c["Fp"][k], c["Fs"][k], c["wp"][k], c["Tp"][k]});
  }
  return out;
}

py::dict shift(const py::object& scenario, const py::object& overrides, const std::string& model, const std::string& law,
               std::optional<double> ratio, double fp_fs_min, double fp_fs_max, int points, std::optional<double> tau, bool transient,
               std::optional<double> fp_fs, const py::object& schedule, double duration, double dt, std::optional<double> rg0, int every) {
  const char* fn = "pushbelt.shift";
  const BeltModelKind kind = model_kind(fn, model);
  const ScenarioSource src = scenario_from(scenario, overrides);
  const Scenario& s = src.scenario;
  const std::vector<ShiftLaw> laws = laws_of(fn, law);
  const ShiftParams sp = shift_params(s);
  const VariatorDims dims = s.variator_dims();
  const double Fs = s.operation.secondary_clamping_force, wp = s.operation.primary_speed;
  if (tau && !(*tau >= -1 && *tau <= 1)) bad_argument(fn, "tau", text_of(*tau) + " is out of range", "-1 <= value <= 1");
  // Psi and the torque capacity from the belt model's Psi table, the continuous model with its
  // thesis fit (Coulomb), as `pushbelt reduced shift` does.
  auto balance_of = [&] {
    ReducedOverrides o;
    o.friction = "coulomb";
    py::gil_scoped_release nogil;
    return clamping_balance_map(s, kind, o).balance();
  };

  if (!transient) {
    const double rg = checked_ratio(fn, s, ratio);
    if (!(fp_fs_min > 0) || !(fp_fs_min < 100)) bad_argument(fn, "fp_fs_min", text_of(fp_fs_min) + " is out of range", "0 < value < 100");
    if (!(fp_fs_max > fp_fs_min) || !(fp_fs_max <= 100)) bad_argument(fn, "fp_fs_max", text_of(fp_fs_max) + " is out of range", text_of(fp_fs_min) + " < value <= 100");
    if (points < 2 || points > 100000) bad_argument(fn, "points", std::to_string(points) + " is out of range", "2 <= value <= 100000");
    const std::vector<double> ratios = linspace(fp_fs_min, fp_fs_max, points);
    const ClampingBalance balance = balance_of();
    const double t = tau.value_or(balance.torque_ratio(s.operation.primary_torque, Fs, rg));
    const double psi_v = balance.psi(t, rg);
    py::dict rates;
    for (ShiftLaw l : laws) {
      std::vector<double> r;
      for (double x : ratios) r.push_back(shift_rate(l, sp, dims, rg, x * Fs, Fs, wp, psi_v));
      rates[py::str(std::string(shift_law_name(l)))] = to_array(r);
    }
    py::dict out;
    out["fp_fs"] = to_array(ratios);
    out["tau"] = t;
    out["psi"] = psi_v;
    out["drg_dt"] = rates;
    return out;
  }

  if (!(duration > 0)) bad_argument(fn, "duration", text_of(duration) + " is out of range", "value > 0 s");
  if (!(dt > 0) || !(dt <= duration)) bad_argument(fn, "dt", text_of(dt) + " is out of range", "0 < value <= duration");
  if (duration / dt > 1e7) bad_argument(fn, "dt", "more than 1e7 steps", "dt >= duration / 1e7");
  if (every < 1) bad_argument(fn, "every", std::to_string(every) + " is out of range", "value >= 1");
  std::vector<ShiftInput> inputs;
  if (!schedule.is_none()) {
    if (fp_fs) bad_argument(fn, "fp_fs", "give either fp_fs or schedule", "one of them");
    if (!py::isinstance<py::dict>(schedule)) bad_argument(fn, "schedule", "not a dict", "a dict of arrays t, Fp, Fs, wp, Tp");
    inputs = schedule_from(fn, schedule.cast<py::dict>());
  } else {
    const double r = fp_fs.value_or(1.0);
    if (!(r > 0)) bad_argument(fn, "fp_fs", text_of(r) + " is out of range", "value > 0");
    inputs = {{0.0, r * Fs, Fs, wp, s.operation.primary_torque}};
  }
  const double r0 = rg0.value_or(s.operation.ratio);
  const RatioRange lim = ratio_limits(dims);
  if (!(r0 >= lim.min && r0 <= lim.max)) bad_argument(fn, "rg0", text_of(r0) + " is outside the reachable range", text_of(lim.min) + " <= value <= " + text_of(lim.max));
  const ClampingBalance balance = balance_of();
  py::dict out;
  for (ShiftLaw l : laws) {
    std::vector<ShiftSample> xs;
    {
      py::gil_scoped_release nogil;
      xs = integrate_shift(l, sp, dims, balance, inputs, r0, duration, dt, every);
    }
    std::vector<double> t, rg, rate, Fp, Fs_v, wp_v, Tp, tau_v, psi_v;
    py::array_t<bool> at_limit(py::ssize_t(xs.size()));
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const ShiftSample& x = xs[i];
      t.push_back(x.t);
      rg.push_back(x.rg);
      rate.push_back(x.rate);
      Fp.push_back(x.input.Fp);
      Fs_v.push_back(x.input.Fs);
      wp_v.push_back(x.input.wp);
      Tp.push_back(x.input.Tp);
      tau_v.push_back(x.tau);
      psi_v.push_back(x.psi);
      at_limit.mutable_at(i) = x.at_limit;
    }
    py::dict d;
    d["t"] = to_array(t);
    d["rg"] = to_array(rg);
    d["drg_dt"] = to_array(rate);
    d["Fp"] = to_array(Fp);
    d["Fs"] = to_array(Fs_v);
    d["wp"] = to_array(wp_v);
    d["Tp"] = to_array(Tp);
    d["tau"] = to_array(tau_v);
    d["psi"] = to_array(psi_v);
    d["at_limit"] = at_limit;
    out[py::str(std::string(shift_law_name(l)))] = d;
  }
  return out;
}

}  // namespace

void bind_reduced(py::module_& m) {
  const char* belt_args =
      "scenario: None (embedded reference), a YAML path or a pushbelt.Scenario; overrides: dict of scenario keys to values;\n"
      "model: 'pushbelt' (thesis 2.2.2) or 'continuous' (2.2.1); friction: the continuous model's law (coulomb, static,\n"
      "viscous, viscoplastic, stribeck, continuous-stribeck; the pushbelt model takes coulomb only); gamma: slip angle [rad]\n"
      "(default: the model's fit); mu: block-pulley friction (mu2 of the pushbelt model); mu1: band-block friction of the\n"
      "pushbelt model; ratio: geometric ratio rg (default operation.ratio).\n";
  m.def("psi", &psi, py::arg("scenario") = py::none(), py::arg("overrides") = py::none(), py::kw_only(), py::arg("model") = "pushbelt",
        py::arg("friction") = "coulomb", py::arg("gamma") = py::none(), py::arg("mu") = py::none(), py::arg("mu1") = py::none(),
        py::arg("ratio") = py::none(), py::arg("tau_min") = -1.0, py::arg("tau_max") = 1.0, py::arg("points") = 41,
        (std::string("Psi = Fp/Fs over the torque ratio tau = Tp/Tmax, as `pushbelt reduced psi`.\n\n") + belt_args +
         "tau_min, tau_max, points: the tau values (linspace).\n"
         "Returns a dict of arrays (points,): tau, psi, Fp [N], Fs [N], Tp [N m]; pushbelt model also regime (list of str), T0 [N m].")
            .c_str());
  m.def("distribution", &distribution, py::arg("scenario") = py::none(), py::arg("overrides") = py::none(), py::kw_only(),
        py::arg("model") = "pushbelt", py::arg("friction") = "coulomb", py::arg("gamma") = py::none(), py::arg("mu") = py::none(),
        py::arg("mu1") = py::none(), py::arg("ratio") = py::none(), py::arg("tau") = 0.5,
        (std::string("Tension, compression and normal force along both wraps at one tau, as `pushbelt reduced distribution`.\n\n") +
         belt_args +
         "tau: the torque ratio.\n"
         "Returns {'primary': arc, 'secondary': arc, 'Tp', 'Ts', 'Fp', 'Fs', 'psi'[, 'regime']}; each arc a dict of arrays over the\n"
         "wrap: theta [rad], S [N], Q [N], qN [N/m], dFn_dtheta [N/rad], dP_dtheta [N/rad], and radius [m], wrap [rad].")
            .c_str());
  m.def("traction", &traction, py::arg("scenario") = py::none(), py::arg("overrides") = py::none(), py::kw_only(),
        py::arg("model") = "pushbelt", py::arg("friction") = "coulomb", py::arg("gamma") = py::none(), py::arg("mu") = py::none(),
        py::arg("mu1") = py::none(), py::arg("ratio") = py::none(), py::arg("tau_min") = 0.0, py::arg("tau_max") = 0.95,
        py::arg("points") = 41,
        (std::string("Slip from the play between the blocks and the traction coefficient, as `pushbelt reduced traction`.\n\n") +
         belt_args +
         "tau_min, tau_max, points: the tau values.\n"
         "Returns a dict of arrays (points,): tau, nu, nu_zero_load, mu_eff, Tp [N m], Fp [N], Fs [N], gap_arc [rad],\n"
         "belt_lengthening [m]; pushbelt model also regime (list of str).")
            .c_str());
  m.def("shift", &shift, py::arg("scenario") = py::none(), py::arg("overrides") = py::none(), py::kw_only(), py::arg("model") = "pushbelt",
        py::arg("law") = "all", py::arg("ratio") = py::none(), py::arg("fp_fs_min") = 0.3, py::arg("fp_fs_max") = 1.8,
        py::arg("points") = 31, py::arg("tau") = py::none(), py::arg("transient") = false, py::arg("fp_fs") = py::none(),
        py::arg("schedule") = py::none(), py::arg("duration") = 1.0, py::arg("dt") = 1e-3, py::arg("rg0") = py::none(),
        py::arg("every") = 10,
        "The shift laws of Ide, Shafai and CMM (thesis 2.3), as `pushbelt reduced shift`; Psi from the belt model's Psi table.\n\n"
        "model: belt model behind Psi; law: ide, shafai, cmm or all.\n"
        "Rate table (transient=False): ratio, fp_fs_min, fp_fs_max, points, tau (default: operation.primary_torque at the\n"
        "scenario's Fs). Returns {'fp_fs': (points,), 'tau': float, 'psi': float, 'drg_dt': {law: (points,) [1/s]}}.\n"
        "Transient (transient=True): rg(t) from rg0 (default operation.ratio) for duration [s] with Runge-Kutta step dt [s],\n"
        "every N-th step kept, under a constant fp_fs (Fs, wp, Tp from the scenario) or a schedule (dict of arrays t, Fp, Fs,\n"
        "wp, Tp; SI; linear in between). Returns {law: {t, rg, drg_dt, Fp, Fs, wp, Tp, tau, psi, at_limit (bool)}}.");
}

}  // namespace pushbelt::python
