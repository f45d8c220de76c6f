// report.md and its plots: the sections of the cases, the runs behind them, the checks, why each
// tolerance has its size, and each failed check with its measured cause and its ablations; plots drawn by
// scripts/validation_plots.py (matplotlib of /usr/bin/python3 or PUSHBELT_PYTHON).
#pragma once

#include <string>
#include <vector>

#include "sim/validation/cases.hpp"
#include "sim/run/case_runner.hpp"

namespace pushbelt {

// Renders of the simulated state at the end of a few Psi runs (MED and LOW near tau 0.5), drawn by
// `binary render RUN_DIR` into DIR/renders/; a failed render is a problem (a warning), not a failure.
ReportSection render_section(const ValidationContext& c, const std::string& binary, std::vector<std::string>& problems);

// Draws the plot of every section that has one; returns the problems (a missing matplotlib is a
// warning in the report, not a failed validation).
std::vector<std::string> draw_plots(const std::vector<ReportSection>& sections);

struct ReportFacts {
  std::string scenario_source;
  bool quick = false;
  int jobs = 1;
  double wall_time = 0;     // of this invocation [s]
  std::string started;      // local date and time
  std::vector<RunOutcome> runs;
  std::vector<std::string> warnings;
};

std::string report_markdown(const ValidationContext& c, const std::vector<ReportSection>& sections, const ReportFacts& facts);

}  // namespace pushbelt
