// `pushbelt experiment slip-control [SCENARIO] --out DIR`: the slip-control experiment of thesis
// ch. 7 on the element level (sim/run/slip_control_experiment.hpp, docs/control.md). Every case is
// a run under DIR/runs/<id> through the case runner, so the experiment resumes, runs --jobs cases
// at a time and spreads them over MPI ranks (`mpirun -n N pushbelt experiment slip-control ...`).
// Rank 0 then reads the runs back and writes efficiency.csv, shock.csv, shock_series.csv,
// fv_passes.csv, step.csv, summary.json and slip_control.png.
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

#include "sim/cli/cli.hpp"
#include "sim/cli/mpi_session.hpp"
#include "sim/core/csv.hpp"
#include "sim/core/input_error.hpp"
#include "sim/core/json.hpp"
#include "sim/core/output_file.hpp"
#include "sim/core/tools.hpp"
#include "sim/run/case_runner.hpp"
#include "sim/run/run_files.hpp"
#include "sim/run/run_summary.hpp"
#include "sim/run/slip_control_experiment.hpp"
#include "sim/scenario/build_model.hpp"

namespace pushbelt {
namespace {

namespace fs = std::filesystem;

constexpr int exit_case_failed = 1;
constexpr double hold_band = 0.003;  // the issue's +-0.3 % of slip

struct ExperimentOptions {
  ScenarioArgs scenario;
  std::string out;
  bool quick = false;
  std::vector<std::string> ratios;  // a part of the plan: these ratios, these torques
  std::vector<double> torques;
  std::optional<int> jobs;
};

// A finished case's resolved scenario and time series (nothing when the run left none). The plan's
// times count on the operating clock, which starts at `clock` of the run's time (the end of a
// zero-load phase; 0 for slip against rg): the windows are the plan's plus `clock`, and the tables
// write the operating clock's time.
struct CaseData {
  const SlipControlCase* c = nullptr;
  Scenario scenario;
  std::optional<CsvColumns> ts;
  std::string dir;
  double clock = 0;
};

// Every case's scenario resolves and its controller is accepted before any run starts; a zero-load
// scenario's cases get the phase's cap on top of their end.
void resolve_cases(const ExperimentOptions& o, std::vector<SlipControlCase>& cases) {
  for (SlipControlCase& c : cases) {
    std::vector<Override> sets = o.scenario.overrides();
    sets.insert(sets.end(), c.sets.begin(), c.sets.end());
    const Scenario s = load_scenario(o.scenario.file_or_reference(), sets);
    Model m;
    try {
      build_clamping_control(s, m);
    } catch (const InputError& e) {
      throw InputError("experiment slip-control", 0, c.id, e.what());
    }
    add_zero_load_phase(s, c);
  }
}

std::vector<double> column(const CaseData& d, const char* name) { return d.ts->finite_numbers(name); }

// The case's time on the operating clock.
std::vector<double> operating_time(const CaseData& d) {
  std::vector<double> t = column(d, run_files::ts::time);
  for (double& x : t) x -= d.clock;
  return t;
}

// The hold window's means of a case, on its operating clock.
HoldMeasurement hold_of(const CaseData& d, const SlipControlPlan& plan) {
  return measure_hold(*d.ts, d.scenario, d.clock + plan.hold_start, d.clock + plan.hold_end);
}

void write_table(const fs::path& path, const CsvTable& t) { atomic_write_file(path.string(), t.text()); }

// Efficiency against torque, per ratio and strategy, and slip control's gain over each baseline.
void efficiency_outputs(const fs::path& dir, const SlipControlPlan& plan, const std::map<std::string, CaseData>& data, JsonWriter& j) {
  CsvTable table({"ratio_name", "ratio", "torque", "strategy", "setpoint", "slip", "slip_low", "slip_high", "efficiency",
                  "efficiency_with_pump", "pump_power", "Tp", "Ts", "Fp", "Fs", "at_minimum_force", "minimum_force_torque"});
  CsvTable gains({"ratio_name", "torque", "baseline", "efficiency_baseline", "efficiency_slip", "gain", "relative_gain",
                  "gain_with_pump", "Fs_baseline", "Fs_slip"});
  j.key("efficiency").begin_array();
  for (const SlipControlRatio& r : plan.ratios) {
    for (double T : plan.torques) {
      std::map<std::string, HoldMeasurement> by;
      std::map<std::string, double> at_minimum_below;  // the torque below which the strategy sits at the minimum force
      for (const ClampingStrategy& st : plan.strategies) {
        for (const auto& [id, d] : data) {
          if (d.c->step || d.c->ratio.name != r.name || d.c->torque != T || d.c->strategy != st.name || !d.ts) continue;
          const HoldMeasurement h = hold_of(d, plan);
          const MinimumForceTorques below = minimum_force_torques(d.scenario, h.Fp / h.Fs);  // at the measured Psi
          const double T_min = st.name == strategy_slip ? below.slip : below.safety;
          by[st.name] = h;
          at_minimum_below[st.name] = T_min;
          table.add({r.name, r.ratio, T, st.name, r.setpoint, h.slip, h.slip_low, h.slip_high, h.efficiency, h.efficiency_with_pump,
                     h.pump_power, h.Tp, h.Ts, h.Fp, h.Fs, h.at_minimum_force, T_min});
        }
      }
      if (!by.count(strategy_slip) || by.size() < 2) continue;
      j.begin_object().field("ratio", r.name).field("torque", T).field("setpoint", r.setpoint);
      j.key("strategies").begin_object();
      for (const auto& [name, h] : by) {
        j.key(name).begin_object().field("slip", h.slip).field("slip_low", h.slip_low).field("slip_high", h.slip_high);
        j.field("efficiency", h.efficiency).field("efficiency_with_pump", h.efficiency_with_pump).field("Fs", h.Fs).field("Fp", h.Fp);
        j.field("at_minimum_force", h.at_minimum_force).field("minimum_force_torque", at_minimum_below[name]).end_object();
      }
      j.end_object().end_object();
      const HoldMeasurement& sl = by[strategy_slip];
      std::printf("  %-3s %5.0f N m: slip control %.3f %% (10 ms band %.3f-%.3f %%), Fs %.0f N (at the minimum below %.0f N m), "
                  "efficiency %.4f\n", r.name.c_str(), T, 100 * sl.slip, 100 * sl.slip_low, 100 * sl.slip_high, sl.Fs,
                  at_minimum_below[strategy_slip], sl.efficiency);
      for (const auto& [name, b] : by) {
        if (name == strategy_slip) continue;
        gains.add({r.name, T, name, b.efficiency, sl.efficiency, sl.efficiency - b.efficiency, sl.efficiency / b.efficiency - 1,
                   sl.efficiency_with_pump - b.efficiency_with_pump, b.Fs, sl.Fs});
        std::printf("      against %-13s: slip %.3f %%, Fs %.0f N (at the minimum below %.0f N m), efficiency %.4f: gain %+.4f (with pump %+.4f)\n",
                    name.c_str(), 100 * b.slip, b.Fs, at_minimum_below[name], b.efficiency, sl.efficiency - b.efficiency,
                    sl.efficiency_with_pump - b.efficiency_with_pump);
      }
    }
  }
  j.end_array();
  write_table(dir / "efficiency.csv", table);
  write_table(dir / "efficiency_gain.csv", gains);
}

// The shock: peak slip, recovery and the F-v passes, per strategy.
void shock_outputs(const fs::path& dir, const SlipControlPlan& plan, const std::map<std::string, CaseData>& data, JsonWriter& j) {
  CsvTable table({"strategy", "torque", "factor", "slip_before", "peak_slip", "peak_time", "final_slip", "recovered", "recovery_time",
                  "passes", "passes_beyond_boundary", "peak_boundary_use", "passes_before", "passes_beyond_boundary_before",
                  "peak_boundary_use_before", "boundary_power"});
  CsvTable series({"strategy", "time", "slip", "Ts", "clamping_force_s"});
  CsvTable passes({"strategy", "block", "pulley", "entry_time", "exit_time", "peak_normal_force", "slip_at_peak_force", "peak_slip_speed",
                   "force_at_peak_slip", "boundary_use"});
  const double t0 = plan.hold_end, t1 = plan.hold_end + plan.shock_duration;
  j.key("shock").begin_array();
  for (const auto& [id, d] : data) {
    if (!d.c->shock || !d.ts) continue;
    const std::vector<double> time = operating_time(d), slip = smoothed(column(d, run_files::ts::slip), 20);
    const std::vector<double> Ts = column(d, run_files::ts::Ts), F = column(d, run_files::ts::clamping_force_s);
    const bool slip_ctrl = d.c->strategy == strategy_slip;
    const double before = hold_of(d, plan).slip;
    const ShockMeasurement m = measure_shock(time, slip, t0, t1, slip_ctrl ? d.c->ratio.setpoint : before, hold_band);
    for (std::size_t i = 0; i < time.size(); ++i) {
      if (time[i] >= t0 - 0.05) series.add({d.c->strategy, time[i], slip[i], Ts[i], F[i]});
    }
    const double P = d.scenario.wear.fv_boundary_power;
    int beyond = 0, count = 0;
    double use = 0;
    const std::string h5 = (fs::path(d.dir) / run_files::results).string();
    for (const FvPass& p : fv_passes(h5, d.clock + t0, d.clock + t1 + plan.fv_after_shock, P)) {
      passes.add({d.c->strategy, double(p.block), double(p.pulley), p.entry_time - d.clock, p.exit_time - d.clock, p.peak_force,
                  p.slip_at_peak_force, p.peak_slip,
                  p.force_at_peak_slip, p.boundary_use});
      beyond += p.boundary_use > 1 ? 1 : 0;
      ++count;
      use = std::max(use, p.boundary_use);
    }
    // The same window's length before the shock: the passes that cross the boundary anyway (the
    // blocks wedging into and leaving the grooves at small forces and high slip speeds).
    const double window = t1 + plan.fv_after_shock - t0;
    int beyond_before = 0, count_before = 0;
    double use_before = 0;
    for (const FvPass& p : fv_passes(h5, d.clock + t0 - window, d.clock + t0, P)) {
      beyond_before += p.boundary_use > 1 ? 1 : 0;
      ++count_before;
      use_before = std::max(use_before, p.boundary_use);
    }
    table.add({d.c->strategy, d.c->torque, plan.shock_factor, m.before, m.peak, m.peak_time, m.final_slip,
               m.recovery_time ? 1.0 : 0.0, m.recovery_time.value_or(-1.0), double(count), double(beyond), use, double(count_before),
               double(beyond_before), use_before, P});
    j.begin_object().field("strategy", d.c->strategy).field("slip_before", m.before).field("peak_slip", m.peak).field("peak_time", m.peak_time);
    j.field("final_slip", m.final_slip).field("recovered", bool(m.recovery_time));
    if (m.recovery_time) j.field("recovery_time", *m.recovery_time);
    j.field("passes", count).field("passes_beyond_boundary", beyond).field("peak_boundary_use", use).field("boundary_power", P);
    j.field("passes_before", count_before).field("passes_beyond_boundary_before", beyond_before).field("peak_boundary_use_before", use_before);
    j.end_object();
    std::printf("  shock x%.1f at %.0f N m, %s: slip %.3f %% -> peak %.3f %% at %.3f s, end %.3f %% (%s); %d passes, %d beyond F v = %.0f W "
                "(peak %.2f; before the shock %d of %d, peak %.2f)\n",
                plan.shock_factor, d.c->torque, d.c->strategy.c_str(), 100 * m.before, 100 * m.peak, m.peak_time, 100 * m.final_slip,
                m.recovery_time ? "recovered" : "not recovered", count, beyond, P, use, beyond_before, count_before, use_before);
  }
  j.end_array();
  write_table(dir / "shock.csv", table);
  write_table(dir / "shock_series.csv", series);
  write_table(dir / "fv_passes.csv", passes);
}

// The setpoint step against the linearised loop's prediction at the same point: on the reduced
// traction curve's plant, and on the plant of the element level's own traction slope, measured
// between the steady states before and after the step (the same gains: the design's).
void step_outputs(const fs::path& dir, const SlipControlPlan& plan, const std::map<std::string, CaseData>& data, JsonWriter& j) {
  CsvTable series({"time", "slip", "normalised"});
  for (const auto& [id, d] : data) {
    if (!d.c->step || !d.ts) continue;
    const std::vector<double> time = operating_time(d), slip = smoothed(column(d, run_files::ts::slip), 20);
    const std::vector<double> traction = column(d, run_files::ts::traction);
    const StepMeasurement m = measure_step(time, slip, plan.hold_end, plan.setpoint_step);
    const StepMeasurement mu = measure_step(time, traction, plan.hold_end, 1.0);  // its before and after means
    const double set = d.c->ratio.setpoint;
    const SlipControlDesign pred = slip_control_design(d.scenario, set);
    const TractionAt element{mu.before, (mu.after - mu.before) / (m.after - m.before)};
    const SlipControlDesign own = slip_control_design(d.scenario, set, element);
    for (std::size_t i = 0; i < time.size(); ++i) {
      if (time[i] >= plan.hold_end - 0.05) series.add({time[i], slip[i], (slip[i] - m.before) / plan.setpoint_step});
    }
    j.key("step").begin_object().field("case", d.c->id).field("setpoint", set).field("step", plan.setpoint_step);
    j.field("slip_before", m.before).field("slip_after", m.after).field("rise_time", m.rise_time).field("overshoot", m.overshoot);
    j.field("predicted_rise_time", pred.response.rise_time).field("predicted_overshoot", pred.response.overshoot);
    j.field("predicted_settling_time", pred.response.settling_time).field("plant_a", pred.on_curve.a).field("kp", pred.gains.kp);
    j.field("ki", pred.gains.ki).field("curve_slope", pred.slope).field("design_slope", pred.design_slope);
    j.field("element_traction", element.mu).field("element_slope", element.slope).field("element_plant_a", own.on_curve.a);
    j.field("element_plant_rise_time", own.response.rise_time).field("element_plant_overshoot", own.response.overshoot).end_object();
    std::printf("  step %+.2f %% at %.0f N m: rise %.1f ms, overshoot %.0f %% (slip %.3f -> %.3f %%); linear loop on the reduced curve "
                "(slope %.3g): rise %.1f ms, overshoot %.0f %%; on the element's slope %.3g: rise %.1f ms, overshoot %.0f %%\n",
                100 * plan.setpoint_step, d.c->torque, 1e3 * m.rise_time, 100 * m.overshoot, 100 * m.before, 100 * m.after, pred.slope,
                1e3 * pred.response.rise_time, 100 * pred.response.overshoot, element.slope, 1e3 * own.response.rise_time,
                100 * own.response.overshoot);
  }
  write_table(dir / "step.csv", series);
}

int experiment_command(const ExperimentOptions& o) {
  if (o.out.empty()) bad_option("--out", "the experiment needs an output directory", "a writable directory path");
  if (o.jobs && (*o.jobs < 1 || *o.jobs > 256)) bad_option("--jobs", std::to_string(*o.jobs) + " is out of range", "1 <= value <= 256");
  const Scenario s = o.scenario.load();  // bad input stops here, before anything runs
  const SlipControlPlan plan = select_slip_control_cases(o.quick ? quick_slip_control_plan(s) : full_slip_control_plan(), o.ratios, o.torques);
  std::vector<SlipControlCase> cases = slip_control_cases(plan);
  resolve_cases(o, cases);
  prepare_output_directory(o.out, "the slip-control experiment");
  const MpiSession mpi;
  const fs::path dir = o.out, runs = dir / "runs";

  RunnerConfig rc;
  rc.binary = current_executable();
  rc.scenario_file = o.scenario.file_or_reference();
  rc.user_sets = o.scenario.overrides();
  rc.runs_dir = runs.string();
  rc.jobs = o.jobs.value_or(mpi.size() > 1 ? 1 : std::max(1, omp_get_num_procs()));
  rc.label = "experiment slip-control" + mpi.label();
  std::vector<RunRequest> requests;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (int(i % std::size_t(mpi.size())) == mpi.rank()) requests.push_back({cases[i].id, cases[i].sets, cases[i].end_time});
  }
  int status = 0;
  for (const RunOutcome& r : run_points(rc, requests, std::cerr)) {
    if (r.status.empty() || r.status == "diverged") status = std::max(status, exit_case_failed);
  }
  mpi.barrier();
  if (mpi.rank() == 0) {
    try {
      std::map<std::string, CaseData> data;
      for (const SlipControlCase& c : cases) {
        CaseData d;
        d.c = &c;
        d.dir = (runs / c.id).string();
        std::vector<Override> sets = rc.user_sets;
        sets.insert(sets.end(), c.sets.begin(), c.sets.end());
        d.scenario = load_scenario(rc.scenario_file, sets);
        // A case that did not finish, or diverged, is left out of the tables (the runner has said why).
        const fs::path ts = fs::path(d.dir) / run_files::timeseries;
        const std::optional<RunSummary> summary = read_run_summary((fs::path(d.dir) / run_files::summary).string());
        if (summary && summary->status != "diverged" && !std::isfinite(summary->operating_clock_start)) {
          std::fprintf(stderr, "pushbelt experiment slip-control: case %s left out: its zero-load phase did not end, so its operating "
                       "clock never started\n", c.id.c_str());
          status = std::max(status, exit_case_failed);
        } else if (summary && summary->status != "diverged" && fs::exists(ts)) {
          try {
            d.clock = summary->operating_clock_start;
            d.ts = CsvColumns::read(ts.string());
            hold_of(d, plan);  // reaches the window
          } catch (const InputError& e) {
            std::fprintf(stderr, "pushbelt experiment slip-control: case %s left out: %s\n", c.id.c_str(), e.what());
            d.ts.reset();
            status = std::max(status, exit_case_failed);
          }
        } else {
          std::fprintf(stderr, "pushbelt experiment slip-control: case %s left out: %s\n", c.id.c_str(),
                       summary ? "it diverged" : "it has no finished run");
        }
        data.emplace(c.id, std::move(d));
      }
      std::printf("pushbelt experiment slip-control: %zu cases in %s\n", cases.size(), o.out.c_str());
      JsonWriter j;
      j.begin_object().field("quick", plan.quick).field("primary_speed", plan.primary_speed).field("safety_factor", plan.safety_factor);
      j.key("baselines").begin_array();
      for (const ClampingStrategy& st : plan.strategies) {
        if (st.name == strategy_slip) continue;
        j.begin_object().field("name", st.name).field("safety_factor", st.safety_factor).field("safety_torque", st.safety_torque).end_object();
      }
      j.end_array();
      j.field("minimum_clamping_force", plan.minimum_clamping_force).field("hold_start", plan.hold_start).field("hold_end", plan.hold_end);
      j.field("shock_torque", plan.shock_torque).field("shock_factor", plan.shock_factor).field("shock_duration", plan.shock_duration);
      efficiency_outputs(dir, plan, data, j);
      shock_outputs(dir, plan, data, j);
      step_outputs(dir, plan, data, j);
      j.end_object();
      atomic_write_file((dir / "summary.json").string(), j.str());
      const std::string script = project_script("validation_plots.py", "PUSHBELT_VALIDATION_PLOT_SCRIPT");
      const std::string cmd = shell_quote(plot_python()) + " " + shell_quote(script) + " slip_control " + shell_quote(dir.string()) + " 1>&2";
      if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "pushbelt experiment slip-control: the plot failed (%s)\n", cmd.c_str());
      std::printf("  written: %s/{efficiency.csv,efficiency_gain.csv,shock.csv,shock_series.csv,fv_passes.csv,step.csv,summary.json,slip_control.png}\n",
                  o.out.c_str());
    } catch (const WriteError& e) {
      std::cerr << "pushbelt: error: " << e.what() << "\n";
      status = std::max(status, exit_write_failed);
    } catch (const std::exception& e) {
      // Caught here, not thrown: the other ranks wait for rank 0's status.
      std::cerr << "pushbelt: failed: " << e.what() << "\n";
      status = std::max(status, exit_case_failed);
    }
  }
  return mpi.worst(status);
}

}  // namespace

Command add_experiment_command(CLI::App& parent) {
  auto o = std::make_shared<ExperimentOptions>();
  CLI::App* group = parent.add_subcommand("experiment", "Element-level experiments of the thesis, each a set of resumable runs");
  group->require_subcommand(1);
  CLI::App* app = group->add_subcommand(
      "slip-control", "Slip control against safety-factor clamping: efficiency against torque, a torque shock, a setpoint step (thesis ch. 7)");
  o->scenario.add_to(app);
  app->add_option("--out", o->out, "Output directory: runs/<case>, the tables, summary.json and slip_control.png (resumed when present)")->required();
  app->add_flag("--quick", o->quick, "MED at 80 N m only: the hold and the shock under both strategies, 3 ring layers of 60 nodes (the CI version)");
  app->add_option("--ratios", o->ratios, "Only these of the plan's ratios, comma-separated (low, med, od)")->delimiter(',');
  app->add_option("--torques", o->torques, "These primary torques [N m] in place of the plan's 20,50,80,120, comma-separated")->delimiter(',');
  app->add_option("--jobs", o->jobs, "Runs at a time on this machine (per MPI rank), one thread each (default: one per core; 1 per rank under mpirun)");
  // One experiment so far; `experiment` alone is a parse error naming the subcommand it needs.
  return {group, [o] { return experiment_command(*o); }};
}

}  // namespace pushbelt
