// A run of the element-level simulator: assembly, time stepping with the health check, sampling,
// steady-state detection and the output files of a run directory:
//   summary.json     the steady-state averages and the run's facts (SI)
//   timeseries.csv   one row per sample interval, written as the run goes (kept if it diverges)
//   blocks.csv       every block at the end
//   rings.csv        every ring node at the end, with the tension of the segment that starts there
//   wrap.csv         distributions along the belt, averaged over the steady state
//   scenario.yaml    the resolved scenario of the run
#pragma once

#include <functional>
#include <string>

#include "sim/engine/data.hpp"
#include "sim/engine/measurement.hpp"
#include "sim/engine/model.hpp"

namespace pushbelt {

struct RunConfig {
  std::string out_dir;          // empty: write nothing (tests)
  bool progress = false;        // progress bar on stderr
  std::string scenario_yaml;    // resolved scenario text for scenario.yaml
  int frame_every = 0;          // call on_frame every N samples (0: never)
  std::function<void(const Model&, const Data&, int frame)> on_frame;
};

struct RunReport {
  std::string status;      // "steady", "end_time" (not steady when it ended), "diverged"
  std::string diagnosis;   // for "diverged": what, where
  Sample average;          // steady-state average (or the last window)
  Sample last;             // the last sample
  double wall_time = 0;
  double steady_since = -1;
  int samples = 0;
};

// Runs from the assembled state in d until end_time (or steady, when asked) and writes the
// outputs. A diverging run stops with a diagnosis; what was written stays.
RunReport run_simulation(const Model& m, Data& d, const RunConfig& config);

// summary.json text of a report.
std::string summary_json(const Model& m, const Data& d, const RunReport& r);

// blocks.csv and rings.csv text of the current state.
std::string blocks_csv(const Model& m, const Data& d);
std::string rings_csv(const Model& m, const Data& d);

}  // namespace pushbelt
