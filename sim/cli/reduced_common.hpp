// What the `pushbelt reduced ...` subcommands share: CSV tables in SI units (to --out or stdout,
// never a non-finite number), the optional --plot through scripts/plot_csv.py, value lists
// ("0.45,1,2.25"), the parameter sweep (--sweep NAME=v1,v2,...) and the belt-model options.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "sim/cli/cli.hpp"
#include "sim/core/csv.hpp"
#include "sim/core/tools.hpp"
#include "sim/scenario/reduced_scenario.hpp"

namespace pushbelt {

// How the plot shows a table: y over x, one line per distinct value of the group columns.
struct PlotSpec {
  std::string x, y;
  std::vector<std::string> groups;
  std::string title;
};

struct OutputArgs {
  std::string out;   // CSV file; empty: stdout
  std::string plot;  // PNG file; empty: no plot

  void add_to(CLI::App* app);
  // Writes the CSV, then the plot. A plot that cannot be made (script or matplotlib missing)
  // raises std::runtime_error after the CSV is written.
  void write(const CsvTable& table, const PlotSpec& plot) const;
};

// "0.45,1,2.25" -> numbers; bad_option naming `option` for anything else.
std::vector<double> parse_number_list(const std::string& option, const std::string& text);

// Every ratio within the scenario's reachable range, else bad_option("--ratio").
void check_ratios(const Scenario& s, const std::vector<double>& ratios);

// One run of a sweep: its label (empty without a sweep), scenario and model overrides.
struct RunVariant {
  std::string label;
  Scenario scenario;
  ReducedOverrides overrides;
};

// The options every belt-model subcommand shares.
struct BeltModelArgs {
  ScenarioArgs scenario;
  OutputArgs output;
  std::string model = "pushbelt";
  std::string friction = "coulomb";  // the thesis fitted the continuous model with Coulomb friction
  std::optional<double> gamma, mu, mu1;
  std::string ratios;  // list; empty: operation.ratio
  std::string sweep;   // NAME=v1,v2,...

  void add_to(CLI::App* app);
  // The model, the run variants of the sweep (one without), the ratios; all checked.
  BeltModelKind model_kind() const;
  std::vector<RunVariant> variants() const;
  std::vector<double> ratio_list(const Scenario& s) const;
  // Name of the sweep column, empty without a sweep.
  std::string sweep_name() const;
};

// Group columns for a table of several ratios and sweep values: "ratio" when there is more than
// one ratio, the sweep name when sweeping.
std::vector<std::string> group_columns(std::size_t n_ratios, const std::string& sweep_name);
std::vector<CsvCell> group_cells(std::size_t n_ratios, const std::string& sweep_name, double ratio, const std::string& label);

// The shared range options of a tau sweep.
struct TauRange {
  double min = -1, max = 1;
  int points = 41;
  void add_to(CLI::App* app, double default_min, double default_max);
  std::vector<double> values() const;  // checked: -1 <= min <= max <= 1, 2 <= points
};

// The variator-level subcommands (shift, slip-dynamics, efficiency; cmd_reduced_dynamics.cpp),
// added to the `reduced` group.
void add_reduced_dynamics_commands(CLI::App* reduced, std::vector<Command>& subcommands);

// The slip controller's design and predicted step response (cmd_reduced_control.cpp).
void add_reduced_control_commands(CLI::App* reduced, std::vector<Command>& subcommands);

}  // namespace pushbelt
