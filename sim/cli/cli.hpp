// The `pushbelt` command line: one executable, one subcommand per task. Each subcommand lives in
// its own file (sim/cmd_*.cpp, or the folder that owns the physics) and is listed in cli.cpp.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace pushbelt {

// A registered subcommand: its CLI11 node and what to run when it was chosen. `run` returns the
// exit status; it may throw InputError (exit 2) or any std::exception (exit 1).
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

// The options every scenario-driven command shares: an optional scenario file and --set overrides.
struct ScenarioArgs {
  std::string file;
  std::vector<std::string> sets;

  void add_to(CLI::App* app);
  std::optional<std::string> file_or_reference() const;
  std::vector<Override> overrides() const;
  Scenario load() const;
};

// Raises InputError for a command-line value outside its range ("--ratio", "0 < value").
[[noreturn]] void bad_option(const std::string& option, const std::string& problem, const std::string& allowed);

// The --out directory of a command that runs cases (`what`: "the validation"), created and proven
// writable before any run starts; InputError otherwise.
void prepare_output_directory(const std::string& out, const std::string& what);

int cli_main(int argc, char** argv);

// Subcommands (one file each).
Command add_geometry_command(CLI::App& parent);
Command add_scenario_command(CLI::App& parent);
Command add_run_command(CLI::App& parent);
Command add_reduced_command(CLI::App& parent);
Command add_shift_experiment_command(CLI::App& parent);
Command add_validate_command(CLI::App& parent);
Command add_render_command(CLI::App& parent);
Command add_mesh_command(CLI::App& parent);
Command add_sweep_command(CLI::App& parent);
Command add_experiment_command(CLI::App& parent);

}  // namespace pushbelt
