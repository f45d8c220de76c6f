// A run of the element-level simulator: assembly, time stepping with the health check, sampling,
// steady-state detection and the output files of a run directory:
//   summary.json     the steady-state averages and the run's facts (SI)
//   timeseries.csv   one row per sample interval, written as the run goes (kept if it diverges)
//   blocks.csv       every block at the end
//   rings.csv        every ring node at the end, with the tension of the segment that starts there
//   wrap.csv         distributions along the belt, averaged over the steady state
//   scenario.yaml    the resolved scenario of the run
#pragma once

#include <csignal>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "sim/engine/data.hpp"
#include "sim/engine/measurement.hpp"
#include "sim/engine/model.hpp"
#include "sim/engine/ring_follow.hpp"
#include "sim/run/results_file.hpp"

namespace pushbelt {

// A run's length, known before its first step (the header `pushbelt run` prints).
struct RunPlan {
  double dt = 0;
  long steps_per_sample = 1;
  long total_steps = 0;
  double eta_seconds = 0;  // estimated from the cost of one force evaluation
};
RunPlan plan_run(const Model& m);

// Most steps a run may take: more is a scenario whose critical step collapsed (a stiffness or mass
// far out of scale), which would never finish.
inline constexpr double max_run_steps = 1e9;
// Throws InputError when the run could not finish: a step that is not a positive finite number, or
// more than max_run_steps steps. `pushbelt scenario` checks the same, so it refuses what run would.
void check_run_plan(const Model& m);

// |slip| averaged over the last window above which a run ends with status "runaway".
inline constexpr double runaway_slip = 0.5;

struct RunConfig {
  std::string out_dir;          // empty: write nothing (tests)
  bool progress = false;        // progress bar on stderr
  std::string scenario_yaml;    // resolved scenario text for scenario.yaml
  int frame_every = 0;          // call on_frame every N samples (0: never)
  std::function<void(const Model&, const Data&, int frame)> on_frame;
  // Called once before the first step.
  std::function<void(const RunPlan&)> on_start;
  // Called after every sample with its measurement (the row timeseries.csv gets), before the
  // steady-state stop: a front end (the Python module) keeps the series or checks for a signal.
  std::function<void(const Model&, const Data&, const Sample&)> on_sample;
  // Set (to the signal number) by a signal handler: the run ends after the current step with
  // status "interrupted" and writes its files (sim/run/interrupt.hpp).
  const volatile std::sig_atomic_t* interrupt = nullptr;
  // Seconds of simulated time between checkpoints to out_dir/checkpoint.bin (0: none; an
  // interrupted run writes one anyway). Rounded to whole steps.
  double checkpoint_every = 0;
  // Go on from out_dir/checkpoint.bin (sim/run/checkpoint_file.hpp) instead of from d: d must be
  // made for the Model of out_dir/scenario.yaml, whose text is scenario_yaml. timeseries.csv is cut
  // to the rows the checkpoint covers and appended to, so the folder ends as the run's would have
  // without the break. Throws InputError naming the file when the checkpoint is refused.
  bool resume = false;
  // results.h5 (and results.xmf) beside the other files: its history records and the contacts they
  // hold. A resumed run takes them from its checkpoint.
  bool write_results = true;
  HistoryOptions history;
};

struct RunReport {
  // "steady", "end_time" (not steady when it ended), "diverged", "runaway" (ended with |slip|
  // above runaway_slip), "interrupted" (a signal)
  std::string status;
  std::string diagnosis;   // for "diverged": the step, the body or quantity, a hint; for the others why
  Sample average;          // steady-state average (or the last window)
  Sample last;             // the last sample
  double wall_time = 0;
  double steady_since = -1;
  double steady_drift = 1;  // largest relative spread of the last three window means (1 before three)
  int samples = 0;
  long long diverged_at_step = -1;
  int interrupted_by = 0;  // the signal number of an interrupted run
  std::vector<std::pair<std::string, int>> rows_left_out;  // end-file rows with a non-finite cell
  RingFollow ring_follow;  // over the samples of the averages (sim/engine/ring_follow.hpp)
  std::string source;            // summary.json's "scenario": the Model's source when the run started
  int checkpoints = 0;           // checkpoint files written
  double checkpoint_seconds = 0; // wall time they took
  long long checkpoint_bytes = 0;  // size of the last one
  std::string wrap_csv;          // the text of wrap.csv: the distributions along the belt (also without out_dir)
};

// Runs from the assembled state in d (assemble_belt, where its energy books start; or, with
// config.resume, the checkpoint's) until end_time (or steady, when asked) and writes the
// outputs, summary.json last. A diverging run stops with a diagnosis; what was written stays, and
// d and the end files show its last healthy sample. Throws WriteError when an output cannot be
// written (the run stops; there is no summary.json then).
RunReport run_simulation(const Model& m, Data& d, const RunConfig& config);

// summary.json text of a report.
std::string summary_json(const Model& m, const Data& d, const RunReport& r);

// blocks.csv and rings.csv text of the current state.
std::string blocks_csv(const Model& m, const Data& d);
std::string rings_csv(const Model& m, const Data& d);

// The column of the first cell of a CSV row that is a number but not finite (empty: none).
std::string first_non_finite_cell(const std::string& row, const std::vector<std::string>& columns);
// The CSV text without its data rows that hold a non-finite cell; `dropped` counts them.
std::string drop_non_finite_rows(const std::string& csv, const std::vector<std::string>& columns, int& dropped);

}  // namespace pushbelt
