// Reading back what a run wrote to summary.json (sim/run/run_files owns its fields): the facts the
// runners and the validation need, and whether the run finished writing it at all.
#pragma once

#include <optional>
#include <string>

namespace pushbelt {

// The facts of summary.json the runners and the validation use (SI).
struct RunSummary {
  std::string status;      // steady, end_time, diverged
  std::string diagnosis;   // for diverged runs
  double sim_time = 0, wall_time = 0, steady_since = -1;
  int blocks = 0;
  double play = 0, block_mass = 0;
  double energy_balance_error = 0;
  double Fs = 0;  // the run's own average (the validation forms its own from the time series)
  // Where the operating clock starts (docs/sheaves.md, "The zero-load ratio"): 0 for slip against
  // rg, the end of the zero-load phase for slip against rs0, NaN when that phase never ended.
  double operating_clock_start = 0;
};

// The summary of a finished run: nullopt when summary.json is missing or incomplete (a run that
// was interrupted while writing it), which the resume logic treats as not run.
std::optional<RunSummary> read_run_summary(const std::string& path);

}  // namespace pushbelt
