// DIR/checkpoint.bin: the whole state of a run at one step, so `pushbelt run --resume DIR` goes on
// from it and ends bit for bit where the uninterrupted run ends. The file:
//   8 bytes   magic "PBCKPT\r\n" (a text-mode copy or a truncated header shows)
//   8 bytes   format version (checkpoint_version), little-endian like every word below
//   8 bytes   FNV-1a 64 of DIR/scenario.yaml's text: a checkpoint of another scenario is refused
//   8 bytes   payload length
//   8 bytes   FNV-1a 64 of the payload: a damaged file is refused
//   payload   the run loop's state (RunLoopState), then Data, the steady-state windows and the two
//             distributions (sim/engine/checkpoint.hpp), fixed-width little-endian raw bits
// It is written whole or not at all (sim/core/output_file.hpp).
#pragma once

#include <cstdint>
#include <string>

#include "sim/engine/data.hpp"
#include "sim/engine/measurement.hpp"
#include "sim/engine/ring_follow.hpp"

namespace pushbelt {

// Bump when the payload's layout changes: an older file is then refused, not misread.
inline constexpr std::uint64_t checkpoint_version = 5;

// What the run loop (sim/run/run.cpp) keeps between steps besides Data and the measurements.
struct RunLoopState {
  long long next_step = 1;         // the loop counter of the next step (1 at the start)
  int samples = 0;                 // samples taken (rows of timeseries.csv below the header)
  Sample last;                     // the last sample
  int frame = 0;                   // frames handed to on_frame
  long long timeseries_bytes = 0;  // length of timeseries.csv holding those rows
  double wall_time = 0;            // wall seconds spent up to the checkpoint
  std::string source;              // the Model's source when the run started (summary.json's "scenario")
};

// The pieces a checkpoint holds, by reference: written from them, or read into them (`data` made
// for the run's Model, the measurements constructed for it).
struct CheckpointParts {
  RunLoopState& loop;
  Data& data;
  SteadyState& steady;
  Distributions& steady_dist;
  Distributions& tail_dist;
  RingFollowMeter& steady_follow;
  RingFollowMeter& tail_follow;
  std::string& results;  // results.h5's recorders (ResultsFile::save_state; empty without the file)
};

// Writes `path` atomically; throws WriteError.
void write_checkpoint(const std::string& path, const std::string& scenario_yaml, const CheckpointParts& parts);

// Reads `path` into `parts`. Throws InputError naming the file when it is missing, not a
// checkpoint, of another format version, of another scenario than `scenario_yaml`, or damaged.
void read_checkpoint(const std::string& path, const std::string& scenario_yaml, const CheckpointParts& parts);

}  // namespace pushbelt
