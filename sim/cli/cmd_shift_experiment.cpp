// `pushbelt shift-experiment`: the creep-mode shift measurements of thesis figs 2.20-2.21 in the
// element-level simulator (sim/run/shift_experiment.hpp), written to a directory: one file per
// finished shift under cases/ (a rerun skips them), shift.csv with every shift, summary.json with
// the fitted CMM gain, its R2, the speed-doubling factor and the clamping-force effect, and plots
// of d(rg)/dt against Fp/Fs and ln(Fp/Fs).
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "sim/cli/cli.hpp"
#include "sim/cli/reduced_common.hpp"
#include "sim/core/json.hpp"
#include "sim/core/input_error.hpp"
#include "sim/run/shift_experiment.hpp"

namespace pushbelt {
namespace {

namespace fs = std::filesystem;

struct ShiftOptions {
  ScenarioArgs scenario;
  std::string out;
  bool quick = false;
  int jobs = 1;
};

const char* case_columns = "ratio,Fs,wp,offset,psi_held,Fp_applied,force_ratio,ln_force_ratio,rate,rate_error,rg_start,rg_end,slip";

std::string case_file(const fs::path& dir, const ShiftCondition& c, double offset) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "_offset%+.3f.csv", offset);
  return (dir / "cases" / (c.name() + buf)).string();
}

void write_case(const std::string& path, const ShiftMeasurement& s) {
  const std::string temp = path + ".part";
  {
    std::ofstream f(temp);
    if (!f) throw std::runtime_error("cannot write " + temp);
    f.precision(17);
    f << case_columns << "\n"
      << s.condition.ratio << "," << s.condition.Fs << "," << s.condition.wp << "," << s.offset << "," << s.psi_held << ","
      << s.Fp_applied << "," << s.force_ratio << "," << std::log(s.force_ratio) << "," << s.rate << "," << s.rate_error << ","
      << s.rg_start << "," << s.rg_end << "," << s.slip << "\n";
  }
  fs::rename(temp, path);  // a case file is whole or absent
}

// A finished case, or nothing when its file is missing or unreadable (then it is run again).
std::optional<ShiftMeasurement> read_case(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  try {
    const CsvColumns c = CsvColumns::read(path, CsvShortRow::is_error);
    if (c.rows() != 1 || c.header() != split_list(case_columns)) return std::nullopt;
    auto v = [&](const char* column) { return c.finite_numbers(column)[0]; };
    ShiftMeasurement s;
    s.condition = {v("ratio"), v("Fs"), v("wp")};
    s.offset = v("offset");
    s.psi_held = v("psi_held");
    s.Fp_applied = v("Fp_applied");
    s.force_ratio = v("force_ratio");
    s.rate = v("rate");
    s.rate_error = v("rate_error");
    s.rg_start = v("rg_start");
    s.rg_end = v("rg_end");
    s.slip = v("slip");
    return s;
  } catch (const InputError&) {
    return std::nullopt;  // unreadable: the case is run again
  }
}

std::string config_label(const ShiftCondition& c) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "Fs %.0f kN wp %.0f", c.Fs / 1000, c.wp);
  return buf;
}

// The Ide (2.50) and Shafai (2.52-2.53) gains with Psi where the shifts cross zero, as summary
// fields: kappa_ide [1/N] and c_r [N s/m] (Shafai's rate has no wp, so one c_r cannot follow a
// rate that doubles with the speed: its R2 over both speeds says how much that matters).
void other_laws(JsonWriter& j, const std::vector<ShiftMeasurement>& zero, const VariatorDims& dims) {
  const ShiftFit ide = fit_shift_law(zero, ShiftLaw::ide, dims), shafai = fit_shift_law(zero, ShiftLaw::shafai, dims);
  j.field("ide_kappa_psi_zero_shift", ide.gain).field("ide_r2_psi_zero_shift", ide.r2);
  if (shafai.gain != 0) j.field("shafai_damping_psi_zero_shift", 1.0 / shafai.gain);
  j.field("shafai_r2_psi_zero_shift", shafai.r2);
}

void write_outputs(const fs::path& dir, const std::vector<ShiftMeasurement>& all, const VariatorDims& dims) {
  CsvTable table({"ratio", "config", "Fs", "wp", "offset", "psi_held", "Fp_applied", "force_ratio", "ln_force_ratio", "rate",
                  "rate_error", "rg_start", "rg_end", "slip"});
  for (const ShiftMeasurement& s : all) {
    table.add({s.condition.ratio, config_label(s.condition), s.condition.Fs, s.condition.wp, s.offset, s.psi_held, s.Fp_applied,
               s.force_ratio, std::log(s.force_ratio), s.rate, s.rate_error, s.rg_start, s.rg_end, s.slip});
  }
  const ShiftFit fit = fit_cmm(all), fit_zero = fit_cmm(with_zero_crossing_psi(all));
  const auto speed = slope_ratio(all, [](const ShiftCondition& c) { return c.Fs == 20000 && c.wp == 100; },
                                 [](const ShiftCondition& c) { return c.Fs == 20000 && c.wp == 200; });
  const auto force = slope_ratio(all, [](const ShiftCondition& c) { return c.Fs == 20000 && c.wp == 100; },
                                 [](const ShiftCondition& c) { return c.Fs == 30000 && c.wp == 100; });

  JsonWriter j;
  j.begin_object();
  j.field("shifts", fit.points).field("cmm_kappa", fit.gain).field("cmm_r2", fit.r2);
  j.field("cmm_kappa_psi_zero_shift", fit_zero.gain).field("cmm_r2_psi_zero_shift", fit_zero.r2);
  other_laws(j, with_zero_crossing_psi(all), dims);
  if (speed) j.field("speed_doubling_factor", *speed);
  if (force) j.field("clamping_force_factor_30_over_20kN", *force);
  // The CMM gain per ratio (the thesis's kappa is one number; here it grows with rg).
  std::map<double, std::vector<ShiftMeasurement>> by_ratio;
  for (const ShiftMeasurement& s : all) by_ratio[s.condition.ratio].push_back(s);
  j.key("cmm_by_ratio").begin_array();
  for (const auto& [ratio, group] : by_ratio) {
    const ShiftFit held = fit_cmm(group), zero = fit_cmm(with_zero_crossing_psi(group));
    j.begin_object().field("ratio", ratio).field("shifts", held.points).field("cmm_kappa", held.gain).field("cmm_r2", held.r2);
    j.field("cmm_kappa_psi_zero_shift", zero.gain).field("cmm_r2_psi_zero_shift", zero.r2);
    other_laws(j, with_zero_crossing_psi(group), dims);
    j.end_object();
  }
  j.end_array();
  j.key("conditions").begin_array();
  std::map<std::string, std::vector<ShiftMeasurement>> by_condition;
  for (const ShiftMeasurement& s : all) by_condition[s.condition.name()].push_back(s);
  for (const auto& [name, group] : by_condition) {
    const ShiftSlope sl = shift_slope(group);
    j.begin_object().field("condition", name).field("ratio", group[0].condition.ratio).field("Fs", group[0].condition.Fs);
    j.field("wp", group[0].condition.wp).field("psi_held", group[0].psi_held).field("rate_slope_per_ln_force_ratio", sl.slope);
    if (group.size() >= 2 && sl.slope != 0) j.field("psi_zero_crossing", sl.psi_zero_crossing());
    j.end_object();
  }
  j.end_array();
  j.end_object();
  std::ofstream(dir / "summary.json") << j.str();

  std::printf("pushbelt shift-experiment: %d shifts in %s\n", fit.points, dir.string().c_str());
  std::printf("  CMM fit (eq 2.54), Psi of the held ratio: kappa %.5g, R2 %.4f\n", fit.gain, fit.r2);
  std::printf("  CMM fit, Psi where the shifts cross zero:  kappa %.5g, R2 %.4f\n", fit_zero.gain, fit_zero.r2);
  if (speed) std::printf("  speed doubling (wp 200 over 100 rad/s): shift rate x %.3f\n", *speed);
  if (force) std::printf("  clamping force (Fs 30 over 20 kN): shift rate x %.3f\n", *force);
  const std::vector<ShiftMeasurement> zero_all = with_zero_crossing_psi(all);
  const ShiftFit ide = fit_shift_law(zero_all, ShiftLaw::ide, dims), shafai = fit_shift_law(zero_all, ShiftLaw::shafai, dims);
  std::printf("  Ide fit (eq 2.50): kappa %.5g 1/N, R2 %.4f; Shafai fit (eq 2.52): c_r %.5g N s/m, R2 %.4f\n", ide.gain, ide.r2,
              shafai.gain != 0 ? 1.0 / shafai.gain : 0.0, shafai.r2);
  for (const auto& [ratio, group] : by_ratio) {
    const ShiftFit zero = fit_cmm(with_zero_crossing_psi(group));
    std::printf("  rg %.2f: kappa %.5g, R2 %.4f (Psi where its shifts cross zero)\n", ratio, zero.gain, zero.r2);
  }

  OutputArgs csv_and_plot;
  csv_and_plot.out = (dir / "shift.csv").string();
  for (const auto& [x, png] : {std::pair{"force_ratio", "shift_rate_vs_force_ratio.png"}, std::pair{"ln_force_ratio", "shift_rate_vs_ln_force_ratio.png"}}) {
    csv_and_plot.plot = (dir / png).string();
    try {
      csv_and_plot.write(table, PlotSpec{x, "rate", {"ratio", "config"}, "d(rg)/dt against " + std::string(x)});
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "pushbelt shift-experiment: %s\n", e.what());
    }
  }
  std::printf("  written: %s/{shift.csv,summary.json,shift_rate_vs_force_ratio.png,shift_rate_vs_ln_force_ratio.png}\n",
              dir.string().c_str());
}

int shift_command(const ShiftOptions& o) {
  if (o.out.empty()) bad_option("--out", "the experiment needs an output directory", "a writable directory path");
  if (o.jobs < 1 || o.jobs > 64) bad_option("--jobs", "out of range", "1 <= value <= 64");
  const Scenario s = o.scenario.load();  // bad input stops here, before anything runs
  if (s.variator.primary.sheave.model == "none" && s.variator.secondary.sheave.model == "none") {
    std::fprintf(stderr, "pushbelt shift-experiment: both pulleys have rigid sheaves (variator.*.sheave.model: none): "
                         "expect no creep-mode shifting\n");
  }
  const fs::path dir = o.out;
  std::error_code ec;
  fs::create_directories(dir / "cases", ec);
  if (ec) bad_option("--out", "cannot create the directory '" + o.out + "'", "a writable directory path");

  const ShiftPlan plan = o.quick ? quick_shift_plan() : full_shift_plan();
  // What is left to run, per condition.
  std::vector<std::pair<ShiftCondition, std::vector<double>>> todo;
  for (const ShiftCondition& c : plan.conditions) {
    std::vector<double> missing;
    for (double offset : plan.offsets) {
      if (!read_case(case_file(dir, c, offset))) missing.push_back(offset);
    }
    if (!missing.empty()) todo.emplace_back(c, missing);
  }
  std::fprintf(stderr, "pushbelt shift-experiment: %zu of %zu conditions to run, %d at a time\n", todo.size(),
               plan.conditions.size(), o.jobs);

  // Conditions in parallel, each single-threaded (the step's own parallel region nests inactive).
  omp_set_max_active_levels(1);
  std::vector<std::string> failures(todo.size());
  const auto file = o.scenario.file_or_reference();
  const auto sets = o.scenario.overrides();
#pragma omp parallel for schedule(dynamic, 1) num_threads(o.jobs)
  for (int i = 0; i < int(todo.size()); ++i) {
    const auto& [c, offsets] = todo[i];
    try {
      ShiftHooks hooks;
      hooks.log = [](const std::string& line) {
#pragma omp critical(shift_log)
        std::fprintf(stderr, "  %s\n", line.c_str());
      };
      hooks.on_shift = [&](const ShiftMeasurement& m) { write_case(case_file(dir, c, m.offset), m); };
      run_shift_condition(file, sets, c, plan, offsets, hooks);
    } catch (const std::exception& e) {
      failures[i] = e.what();
    }
  }
  int failed = 0;
  for (const std::string& f : failures) {
    if (f.empty()) continue;
    std::fprintf(stderr, "pushbelt shift-experiment: %s\n", f.c_str());
    ++failed;
  }

  std::vector<ShiftMeasurement> all;
  for (const ShiftCondition& c : plan.conditions) {
    for (double offset : plan.offsets) {
      if (auto m = read_case(case_file(dir, c, offset))) all.push_back(*m);
    }
  }
  write_outputs(dir, all, s.variator_dims());
  return failed ? 1 : 0;
}

}  // namespace

Command add_shift_experiment_command(CLI::App& parent) {
  auto o = std::make_shared<ShiftOptions>();
  CLI::App* app = parent.add_subcommand(
      "shift-experiment", "Creep-mode shift rates d(rg)/dt against Fp/Fs in the element-level simulator (thesis figs 2.20-2.21)");
  o->scenario.add_to(app);
  app->add_option("--out", o->out, "Output directory (cases/, shift.csv, summary.json, plots); finished cases are kept")->required();
  app->add_flag("--quick", o->quick, "Medium ratio only, two force ratios per condition, shorter phases");
  app->add_option("--jobs", o->jobs, "Conditions run side by side, each on one thread (default 1)");
  return {app, [o] { return shift_command(*o); }};
}

}  // namespace pushbelt
