#include "sim/validation/report.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "sim/core/csv.hpp"
#include "sim/core/tools.hpp"

namespace pushbelt {
namespace {

const char* mode_name(PointMode m) { return m == PointMode::torque ? "torque (Psi)" : "speed (traction)"; }

std::string runs_table(const ValidationContext& c, const ReportFacts& f) {
  std::string out =
      "| run | mode | ratio | wp [rad/s] | tau / slip | status | simulated [s] | wall [s] | |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const RunOutcome& o : f.runs) {
    const OperatingPoint* p = c.plan->find(o.id);
    if (!p) continue;
    const PointResult& r = c.result(*p);
    const std::string setting = p->mode == PointMode::torque ? "tau " + format_value(p->tau) : "nu " + format_value(100 * p->slip) + " %";
    out += table_row({"`" + o.id + "`", mode_name(p->mode), format_value(p->ratio), format_value(p->primary_speed), setting, status_note(r),
                      r.summary ? format_value(r.summary->sim_time) : "-", r.summary ? format_value(r.summary->wall_time) : "-",
                      o.reused ? "finished before" : ""});
  }
  return out;
}

// Why the tolerances have their sizes: what the reduced models leave out that the element level has.
const char* tolerance_text =
    "Every check compares the element level with a reduced model at the operating point the run measured (its Tp, Fs, speeds). "
    "A tolerance is never a fitted number: it is the spread of the reduced model over what it leaves open or out, plus three "
    "standard errors of the element-level time average (batch means over the averaging stretch, so correlated samples do not "
    "shrink it). What the thesis's models leave out, and how each enters:\n\n"
    "- **Friction level.** The element level uses the Stribeck law of friction.block_pulley: between its static value at small "
    "sliding speeds (micro-slip, the inactive arcs) and its sliding value in gross slip. The pushbelt model has one Coulomb mu2 "
    "(the thesis's fit). The family spans mu2 from the sliding to the static coefficient.\n"
    "- **Slip angle.** gamma is fitted per ratio in the thesis (to a real belt); at the element level it comes out of the contact "
    "mechanics (radial sliding of the blocks in the groove). The family spans gamma from 0 to the largest fitted value at every ratio.\n"
    "- **Ring-block slip details.** The pushbelt model puts the band slip on the pulley with the smaller wrap with a fixed tension ratio "
    "e^(+-mu1 wrap); the element level lets every layer slide on its neighbour and on the saddles. The band-slip section measures it; "
    "the faster/slower choice is not folded into the tolerances, it is the question.\n"
    "- **Centrifugal forces.** The belt's m' v^2 adds to the band tension everywhere (the bands carry the blocks' centrifugal load); "
    "it cancels from Psi at given Tp and Fs (both sheaves see the same shift of the net pull) and from the macro-slip capacity, but "
    "not from S(theta) (added to the model's S) or from the band stretch (added to the play-slip band's upper end).\n"
    "- **Elasticity.** Penalty contacts and elastic rings: the block stack shortens under compression and the bands stretch; both "
    "add to the play (upper end of the play-slip band). The play of the element-level belt is its play at the assembly tension S0, "
    "so the band stretch of eq 3.4 counts from S0 there.\n"
    "- **Inertia and dynamics.** The runs are averaged over their last stretch, after the first revolution; a run that is still "
    "drifting or oscillating shows it as a larger standard error (and \"not steady at the cap\" in the runs table).\n";

const char* model_reading =
    "A metric ending in `max_dev_over_tol` is the largest |element level - model| / tolerance over its points (passes at <= 1); "
    "`max_abs_diff` and `rms_diff` are the plain differences, reported for comparison across versions. Metrics without a tolerance "
    "are reported, with the reason in metrics.json.\n";

}  // namespace

ReportSection render_section(const ValidationContext& c, const std::string& binary, std::vector<std::string>& problems) {
  ReportSection sec;
  sec.heading = "Renders of element-level runs";
  sec.markdown =
      "The simulated state at the end of a run (`pushbelt render RUN_DIR --field compression`): blocks coloured by their compression to "
      "the next block, ring layers drawn round them. Positive torque: the lower strand pushes (the pushing-belt regime of the thesis); "
      "the upper strand is slack.\n\n";
  const std::string dir = c.case_dir("renders");
  int drawn = 0;
  for (const char* ratio : {"med", "low"}) {
    // The psi run at this ratio with tau nearest +0.5 that gave a result.
    const OperatingPoint* best = nullptr;
    for (const OperatingPoint* p : c.plan->points_of(ValidationCase::psi)) {
      if (ratio_name(p->ratio) != ratio || p->tau <= 0 || !c.result(*p).usable()) continue;
      if (!best || std::fabs(p->tau - 0.5) < std::fabs(best->tau - 0.5)) best = p;
    }
    if (!best) continue;
    const std::string png = (std::filesystem::path(dir) / (best->id + "_compression.png")).string();
    const std::string cmd = shell_quote(binary) + " render " + shell_quote(c.result(*best).dir) + " --out " + shell_quote(png) +
                            " --field compression --camera side --width 1200 --height 700 > /dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0 || !std::filesystem::exists(png)) {
      problems.push_back("the render of " + best->id + " failed (" + binary + " render)");
      continue;
    }
    sec.markdown += "![" + best->id + ": block compression](renders/" + best->id + "_compression.png)\n\n`" + best->id + "` (rg " +
                    format_value(best->ratio) + ", tau " + format_value(best->tau) + ", " + status_note(c.result(*best)) + ")\n\n";
    ++drawn;
  }
  if (drawn == 0) sec.markdown += "No run of the Psi case gave a result to render.\n";
  return sec;
}

std::vector<std::string> draw_plots(const std::vector<ReportSection>& sections) {
  std::vector<std::string> problems;
  const std::string script = project_script("validation_plots.py", "PUSHBELT_VALIDATION_PLOT_SCRIPT");
  if (!std::filesystem::exists(script)) return {"plot script " + script + " is missing: no plots"};
  for (const ReportSection& s : sections) {
    if (s.plot_kind.empty()) continue;
    const std::string cmd = shell_quote(plot_python()) + " " + shell_quote(script) + " " + shell_quote(s.plot_kind) + " " + shell_quote(s.plot_dir) + " 1>&2";
    if (std::system(cmd.c_str()) != 0) problems.push_back("the " + s.plot_kind + " plot failed (" + plot_python() + " " + script + ")");
  }
  return problems;
}

std::string report_markdown(const ValidationContext& c, const std::vector<ReportSection>& sections, const ReportFacts& f) {
  const MetricSet& m = c.metrics;
  int reused = 0;
  for (const RunOutcome& o : f.runs) reused += o.reused ? 1 : 0;
  std::string out = "# pushbelt validation: element level against the reduced models\n\n";
  out += "Scenario `" + f.scenario_source + "`, " + (f.quick ? "**quick** plan (CI: fewer points, shorter runs, 3 ring layers of 60 nodes per pack)"
                                                              : "full plan") +
         "; started " + f.started + ", " + format_value(f.wall_time) + " s wall time with " + std::to_string(f.jobs) + " run(s) at a time; " +
         std::to_string(f.runs.size()) + " element-level runs (" + std::to_string(reused) + " finished before).\n\n";
  out += "**Checks: " + std::to_string(m.passed_count()) + " of " + std::to_string(m.checked_count()) + " pass; " +
         std::to_string(m.simplification_count()) + " are reduced-model simplifications (an ablation brings the element level back within " +
         "the tolerance); " + std::to_string(m.failed_count()) + " fail (" + std::to_string(m.diagnosed_count()) +
         " of them with a measured cause, which says where to look, not that the check may fail).** " +
         "All numbers are in `metrics.json`; the physics of the element level is in docs/element_model.md, the reduced models in "
         "docs/reduced_models.md, this report's method in docs/validation.md.\n\n";
  for (const std::string& w : f.warnings) out += "> warning: " + w + "\n";
  if (!f.warnings.empty()) out += "\n";

  out += "## Checked metrics\n\n";
  std::string checked = "| metric | value | tolerance | result |\n|---|---|---|---|\n";
  for (const Metric& x : m.all()) {
    if (!x.checked()) continue;
    checked += table_row({"`" + x.key + "`", format_value(x.value), tolerance_label(x), result_label(x)});
  }
  out += checked + "\n" + model_reading + "\n";
  if (m.failed_count() + m.simplification_count() > 0) {
    out += "## Disagreements beyond tolerance\n\n";
    for (const Metric& x : m.all()) {
      if (x.passed()) continue;
      out += "- `" + x.key + "` = " + format_value(x.value) + ", " + (x.simplification() ? "a reduced-model simplification" : "**a failure**") +
             ". " + (x.diagnosed() ? "Measured cause: " + x.diagnosis : std::string("No measured cause: a bug until shown otherwise.")) + "\n";
      for (const Ablation& a : x.ablations)
        out += "  - ablation `" + a.dir + "` (" + (a.switches.empty() ? std::string("no overrides") : a.switches) + "): " + format_value(a.value) +
               (x.within(a.value) ? ", within the tolerance" : ", still outside the tolerance") + "\n";
    }
    out += "\n";
  }

  for (const ReportSection& s : sections) out += "## " + s.heading + "\n\n" + s.markdown + "\n";

  out += "## Tolerances: what the reduced models leave out\n\n" + std::string(tolerance_text) + "\n";
  out += "## Runs\n\nEach run directory is `runs/<run>/` (summary.json, timeseries.csv, wrap.csv, ...; docs/element_model.md). "
         "Runs average over their last stretch (after the load ramp, at least one belt revolution in).\n\n" +
         runs_table(c, f);
  return out;
}

}  // namespace pushbelt
