// The output folder of a run, made ready before the first step. A run never mixes its files with
// another run's: a folder that holds anything but a run of the same scenario (the same resolved
// scenario.yaml text) is refused unless forced, and the files a run writes (run_files.hpp) are
// removed first, summary.json before any other, so a run killed later never leaves the summary of
// an earlier run beside its scenario.yaml. Nothing is written through a symlink.
#pragma once

#include <string>

namespace pushbelt {

// Creates `dir` when needed, checks it as above, removes the stale run files and writes
// scenario.yaml. Throws InputError naming `option` (the command-line option that gave the folder)
// when the folder cannot be used or written: that is bad input, found before the run starts.
void prepare_run_directory(const std::string& dir, const std::string& scenario_yaml, bool force, const std::string& option = "--out");

}  // namespace pushbelt
