// `pushbelt reduced ...`: the reduced (lumped) variator models of the thesis as CSV tables.
// This file: the command group and the belt-model tables (psi, distribution, traction); the
// variator-level models (shift, slip-dynamics, efficiency) are in cmd_reduced_dynamics.cpp.
#include <cmath>
#include <memory>
#include <string>

#include "belt/play_slip_model.hpp"
#include "sim/cli/reduced_common.hpp"
#include "sim/core/input_error.hpp"

namespace pushbelt {
namespace {

std::string describe_run(BeltModelKind kind, const RunVariant& v, double rg) {
  std::string s = belt_model_name(kind) + " model";
  if (kind == BeltModelKind::continuous) s += " with " + v.overrides.friction.value_or(v.scenario.friction.block_pulley.model) + " friction";
  char buf[96];
  std::snprintf(buf, sizeof buf, " at rg = %g, Fs = %g N", rg, secondary_clamping_force(v.scenario, v.overrides));
  return s + buf + (v.label.empty() ? "" : " (sweep value " + v.label + ")");
}

std::string tau_text(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", t);
  return buf;
}

// The tau that is the requested tau's bound, for messages.
const char* tau_option(double tau) { return tau >= 0 ? "--tau-max" : "--tau-min"; }

[[noreturn]] void unreachable(BeltModelKind kind, const RunVariant& v, double rg, const UnreachableTorque& u) {
  bad_option(tau_option(u.tau), "tau = " + tau_text(u.tau) + " is beyond what the " + describe_run(kind, v, rg) + " transmits",
             std::string("reachable: tau ") + (u.tau >= 0 ? "<= " : ">= ") + tau_text(u.limit));
}

// What a belt-model table needs before its rows: the model, the sweep's runs, the ratios, and the
// columns: the group columns (ratio, sweep) in front, `extra` for the pushbelt model at the end.
struct BeltTable {
  BeltModelKind kind;
  std::vector<RunVariant> variants;
  std::vector<double> ratios;
  std::string sweep;
  std::vector<std::string> groups;
  CsvTable table;

  BeltTable(const BeltModelArgs& a, const std::vector<std::string>& columns, const std::vector<std::string>& extra)
      : kind(a.model_kind()),
        variants(a.variants()),
        ratios(a.ratio_list(variants.front().scenario)),
        sweep(a.sweep_name()),
        groups(group_columns(ratios.size(), sweep)),
        table(with_columns(columns, kind == BeltModelKind::pushbelt ? extra : std::vector<std::string>{})) {}

  // A row's group cells for ratio rg of run v.
  std::vector<CsvCell> row(double rg, const RunVariant& v) const { return group_cells(ratios.size(), sweep, rg, v.label); }

 private:
  std::vector<std::string> with_columns(const std::vector<std::string>& columns, const std::vector<std::string>& extra) const {
    std::vector<std::string> c = groups;
    c.insert(c.end(), columns.begin(), columns.end());
    c.insert(c.end(), extra.begin(), extra.end());
    return c;
  }
};

// ---------------------------------------------------------------------------------------------
// psi: Psi = Fp/Fs over the torque ratio (thesis figs 2.8a-2.12, 2.15-2.19).
struct PsiArgs {
  BeltModelArgs belt;
  TauRange tau;
};

int run_psi(const PsiArgs& a) {
  BeltTable t(a.belt, {"tau", "psi", "Fp", "Fs", "Tp"}, {"regime", "T0"});
  const std::vector<double> taus = a.tau.values();
  for (const RunVariant& v : t.variants) {
    check_ratios(v.scenario, t.ratios);
    for (double rg : t.ratios) {
      const PsiSolver solver = belt_solver(v.scenario, t.kind, rg, v.overrides);
      const PsiCurve curve = psi_curve(solver, secondary_clamping_force(v.scenario, v.overrides), taus);
      if (curve.unreachable) unreachable(t.kind, v, rg, *curve.unreachable);
      for (const PsiPoint& p : curve.points) {
        std::vector<CsvCell> row = t.row(rg, v);
        row.insert(row.end(), {p.tau, p.forces.psi, p.forces.Fp, p.forces.Fs, p.forces.Tp});
        if (t.kind == BeltModelKind::pushbelt) row.insert(row.end(), {p.forces.regime, p.forces.T0});
        t.table.add(row);
      }
    }
  }
  a.belt.output.write(t.table, {"tau", "psi", t.groups, "Psi = Fp/Fs, " + belt_model_name(t.kind) + " model"});
  return 0;
}

// ---------------------------------------------------------------------------------------------
// distribution: S, Q, q_N along both wraps at one torque ratio (figs 2.8b-d, 2.9b-d, 2.14).
struct DistributionArgs {
  BeltModelArgs belt;
  double tau = 0.5;
};

VariatorForces forces_at(BeltModelKind kind, const RunVariant& v, double rg, double tau) {
  const PsiSolver solver = belt_solver(v.scenario, kind, rg, v.overrides);
  const double Fs = secondary_clamping_force(v.scenario, v.overrides);
  const std::optional<VariatorForces> f = solver.solve(tau * solver.reference_torque(Fs, tau >= 0 ? 1 : -1), Fs);
  if (!f) bad_option("--tau", "tau = " + tau_text(tau) + " is beyond what the " + describe_run(kind, v, rg) + " transmits", "a smaller |tau|");
  return *f;
}

int run_distribution(const DistributionArgs& a) {
  if (!(a.tau >= -1 && a.tau <= 1)) bad_option("--tau", tau_text(a.tau) + " is out of range", "-1 <= value <= 1");
  BeltTable t(a.belt, {"pulley", "theta", "S", "Q", "qN", "dFn_dtheta", "dP_dtheta"}, {});
  for (const RunVariant& v : t.variants) {
    check_ratios(v.scenario, t.ratios);
    for (double rg : t.ratios) {
      const VariatorForces f = forces_at(t.kind, v, rg, a.tau);
      for (const ArcProfile* arc : {&f.primary, &f.secondary}) {
        const std::vector<double> qn = normal_force_per_length(*arc);
        for (std::size_t i = 0; i < arc->size(); ++i) {
          std::vector<CsvCell> row = t.row(rg, v);
          row.insert(row.end(), {std::string(arc == &f.primary ? "primary" : "secondary"), arc->theta[i], arc->tension[i],
                                 arc->compression[i], qn[i], arc->normal[i], -2.0 * arc->friction_tangential[i]});
          t.table.add(row);
        }
      }
    }
  }
  std::vector<std::string> groups = t.groups;
  groups.push_back("pulley");
  a.belt.output.write(t.table, {"theta", "qN", groups, "normal force per unit length, " + belt_model_name(t.kind) + " model"});
  return 0;
}

// ---------------------------------------------------------------------------------------------
// traction: slip from the play between the blocks, traction coefficient (3.1-3.7, figs 3.1, 3.6).
struct TractionArgs {
  BeltModelArgs belt;
  TauRange tau;
};

int run_traction(const TractionArgs& a) {
  BeltTable t(a.belt, {"tau", "nu", "nu_zero_load", "mu_eff", "Tp", "Fp", "Fs", "gap_arc", "belt_lengthening"}, {"regime"});
  const BeltModelKind kind = t.kind;
  const std::vector<double> taus = a.tau.values();
  for (const RunVariant& v : t.variants) {
    check_ratios(v.scenario, t.ratios);
    const Scenario& s = v.scenario;
    const PlaySlipParams pp = play_slip_params(s);
    for (double rg : t.ratios) {
      const BeltPath path = belt_path_for_ratio(s.variator_dims(), rg);
      const PsiSolver solver = belt_solver(s, kind, rg, v.overrides);
      const double Fs = secondary_clamping_force(s, v.overrides);
      auto slip_at = [&](double tau, std::string* why) { return traction_point(s, solver, pp, path, Fs, tau, why); };
      // Slip relative to the unloaded belt: what a slip estimate from the zero-load ratio reads (3.26-3.28).
      const auto zero = slip_at(0.0, nullptr);
      const double nu_zero = zero ? zero->slip.slip : 0.0;
      for (double tau : taus) {
        std::string why;
        const auto point = slip_at(tau, &why);
        if (!point) {
          // The last tau with micro-slip, by bisection from the unloaded belt.
          double ok = 0, bad = tau;
          for (int i = 0; i < 20; ++i) ((slip_at(0.5 * (ok + bad), nullptr) ? ok : bad) = 0.5 * (ok + bad));
          bad_option(tau_option(tau), "tau = " + tau_text(tau) + ": " + why + " (" + describe_run(kind, v, rg) + ")",
                     std::string(tau >= 0 ? "tau <= " : "tau >= ") + tau_text(ok));
        }
        const VariatorForces& f = point->forces;
        const PlaySlipPoint& p = point->slip;
        std::vector<CsvCell> row = t.row(rg, v);
        row.insert(row.end(), {tau, p.slip, 1.0 - (1.0 - p.slip) / (1.0 - nu_zero), p.traction, f.Tp, f.Fp, f.Fs, p.gap_arc,
                               p.belt_lengthening});
        if (kind == BeltModelKind::pushbelt) row.push_back(f.regime);
        t.table.add(row);
      }
    }
  }
  a.belt.output.write(t.table, {"nu", "mu_eff", t.groups, "traction curve (play-slip model), " + belt_model_name(kind) + " model"});
  return 0;
}

}  // namespace

Command add_reduced_command(CLI::App& parent) {
  CLI::App* app = parent.add_subcommand("reduced", "Reduced (lumped) variator models of the thesis as CSV (docs/reduced_models.md)");
  // At most one model; none is reported by run() with the list (CLI11 would only say "required").
  app->require_subcommand(0, 1);
  std::vector<Command> subs;

  auto psi = std::make_shared<PsiArgs>();
  CLI::App* p = app->add_subcommand("psi", "Clamping force ratio Psi = Fp/Fs over the torque ratio tau (thesis 2.2)");
  psi->belt.add_to(p);
  psi->tau.add_to(p, -1.0, 1.0);
  subs.push_back({p, [psi] { return run_psi(*psi); }});

  auto dist = std::make_shared<DistributionArgs>();
  CLI::App* d = app->add_subcommand("distribution", "Tension, compression and normal force along both wraps at one tau");
  dist->belt.add_to(d);
  d->add_option("--tau", dist->tau, "Torque ratio tau = Tp/Tmax")->capture_default_str();
  subs.push_back({d, [dist] { return run_distribution(*dist); }});

  auto tr = std::make_shared<TractionArgs>();
  CLI::App* t = app->add_subcommand("traction", "Slip from the play in the belt and traction mu_eff (thesis 3.1)");
  tr->belt.add_to(t);
  tr->tau.add_to(t, 0.0, 0.95);
  subs.push_back({t, [tr] { return run_traction(*tr); }});

  add_reduced_dynamics_commands(app, subs);
  add_reduced_control_commands(app, subs);
  return {app, [subs] {
            std::string names;
            for (const Command& c : subs) {
              if (c.app->parsed()) return c.run();
              names += (names.empty() ? "" : ", ") + c.app->get_name();
            }
            bad_option("reduced", "which model? a subcommand is missing", names);
          }};
}

}  // namespace pushbelt
