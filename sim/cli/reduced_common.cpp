#include "sim/cli/reduced_common.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>

#include "sim/core/input_error.hpp"
#include "sim/scenario/schema.hpp"

namespace pushbelt {
namespace {

constexpr int max_points = 100000;

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace




namespace {

std::string join(const std::vector<std::string>& v, char sep) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : std::string(1, sep)) + s;
  return out;
}

}  // namespace



void OutputArgs::add_to(CLI::App* app) {
  app->add_option("--out", out, "CSV file to write (default: standard output)");
  app->add_option("--plot", plot, "Also draw the curves into this PNG file (needs python3-matplotlib)");
}

void OutputArgs::write(const CsvTable& table, const PlotSpec& spec) const {
  const std::string text = table.text();
  std::string csv_path = out;
  if (out.empty()) {
    std::cout << text;
    std::cout.flush();
  } else {
    std::ofstream f(out);
    if (!f) bad_option("--out", "cannot write '" + out + "'", "a writable file path");
    f << text;
  }
  if (plot.empty()) return;
  // The plot reads a CSV file: without --out, a temporary copy.
  std::string temp;
  if (csv_path.empty()) {
    char name[] = "/tmp/pushbelt_plot_XXXXXX";
    const int fd = mkstemp(name);
    if (fd < 0) throw std::runtime_error("plot: cannot create a temporary file");
    close(fd);
    temp = csv_path = name;
    std::ofstream(temp) << text;
  }
  const std::string script = project_script("plot_csv.py", "PUSHBELT_PLOT_SCRIPT");
  const std::string python = plot_python();
  if (!std::filesystem::exists(script)) {
    if (!temp.empty()) std::remove(temp.c_str());
    throw std::runtime_error("plot: the plot script " + script + " is missing (set PUSHBELT_PLOT_SCRIPT); the CSV was written");
  }
  std::string cmd = shell_quote(python) + " " + shell_quote(script) + " " + shell_quote(csv_path) + " " + shell_quote(plot) +
                    " --x " + shell_quote(spec.x) + " --y " + shell_quote(spec.y);
  if (!spec.groups.empty()) cmd += " --group " + shell_quote(join(spec.groups, ','));
  if (!spec.title.empty()) cmd += " --title " + shell_quote(spec.title);
  cmd += " 1>&2";
  const int status = std::system(cmd.c_str());
  if (!temp.empty()) std::remove(temp.c_str());
  if (status != 0) {
    throw std::runtime_error("plot: " + python + " " + script + " failed (is python3-matplotlib installed for " + python +
                             "? set PUSHBELT_PYTHON to another interpreter); the CSV was written");
  }
}


std::vector<double> parse_number_list(const std::string& option, const std::string& text) {
  std::vector<double> out;
  for (const std::string& item : split_list(text)) {
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || errno != 0 || end != item.c_str() + item.size() || !std::isfinite(v)) {
      bad_option(option, "'" + item + "' is not a number", "comma-separated numbers, e.g. 0.45,1,2.25");
    }
    out.push_back(v);
  }
  if (out.empty()) bad_option(option, "empty list", "comma-separated numbers, e.g. 0.45,1,2.25");
  return out;
}

void check_ratios(const Scenario& s, const std::vector<double>& ratios) {
  const RatioRange r = ratio_limits(s.variator_dims());
  for (double rg : ratios) {
    if (!(rg >= r.min && rg <= r.max)) {
      bad_option("--ratio", format_number(rg) + " is outside the reachable range of this variator",
                 format_number(r.min) + " <= value <= " + format_number(r.max));
    }
  }
}

void BeltModelArgs::add_to(CLI::App* app) {
  scenario.add_to(app);
  output.add_to(app);
  app->add_option("--model", model, "Belt model: continuous (thesis 2.2.1) or pushbelt (2.2.2)")->capture_default_str();
  app->add_option("--friction", friction,
                  "Friction law of the continuous model: coulomb|static|viscous|viscoplastic|stribeck|continuous-stribeck; "
                  "its parameters are friction.block_pulley.* (the thesis fit used coulomb)")
      ->capture_default_str();
  app->add_option("--gamma", gamma, "Slip angle gamma [rad] at every ratio (default: the model's fitted value)");
  app->add_option("--mu", mu, "Block-pulley friction: mu of the continuous model, mu2 of the pushbelt model");
  app->add_option("--mu1", mu1, "Band-block friction mu1 of the pushbelt model (>= 0)");
  app->add_option("--ratio", ratios, "Geometric ratio(s) rg, comma-separated (default operation.ratio)");
  app->add_option("--sweep", sweep,
                  "One curve per value: NAME=v1,v2,... with NAME one of gamma [rad], mu, mu1, friction, fs [N], or a "
                  "scenario key");
}

BeltModelKind BeltModelArgs::model_kind() const {
  const std::optional<BeltModelKind> k = belt_model_from_name(model);
  if (!k) bad_option("--model", "unknown model '" + model + "'", "continuous, pushbelt");
  return *k;
}

std::string BeltModelArgs::sweep_name() const {
  if (sweep.empty()) return {};
  return sweep.substr(0, sweep.find('='));
}

namespace {

// Checks one override value and stores it; `what` names its source in messages.
void set_override(ReducedOverrides& o, BeltModelKind kind, const std::string& name, const std::string& value, const std::string& what) {
  if (name == "friction") {
    if (!friction_model_from_name(value)) {
      bad_option(what, "unknown friction law '" + value + "'", "coulomb, static, viscous, viscoplastic, stribeck, continuous-stribeck");
    }
    if (kind == BeltModelKind::pushbelt && value != "coulomb") {
      bad_option(what, "the pushbelt model uses Coulomb friction (thesis 2.2.2)", "coulomb, or --model continuous");
    }
    o.friction = value;
    return;
  }
  const double v = parse_number_list(what, value).at(0);
  if (name == "gamma") {
    if (!(std::fabs(v) < std::numbers::pi / 2)) bad_option(what, "gamma " + value + " rad is out of range", "-1.5708 < value < 1.5708 rad");
    o.slip_angle = v;
  } else if (name == "mu") {
    if (!(v > 0)) bad_option(what, "mu " + value + " is out of range", "value > 0");
    o.mu = v;
  } else if (name == "mu1") {
    if (kind != BeltModelKind::pushbelt) bad_option(what, "mu1 belongs to the pushbelt model", "--model pushbelt");
    if (!(v >= 0)) bad_option(what, "mu1 " + value + " is out of range", "value >= 0");
    o.mu1 = v;
  } else if (name == "fs") {
    if (!(v > 0)) bad_option(what, "clamping force " + value + " N is out of range", "value > 0 N");
    o.clamping_force = v;
  }
}

}  // namespace

std::vector<RunVariant> BeltModelArgs::variants() const {
  const BeltModelKind kind = model_kind();
  ReducedOverrides base;
  if (!friction.empty()) set_override(base, kind, "friction", friction, "--friction");
  if (gamma) set_override(base, kind, "gamma", format_number(*gamma), "--gamma");
  if (mu) set_override(base, kind, "mu", format_number(*mu), "--mu");
  if (mu1) set_override(base, kind, "mu1", format_number(*mu1), "--mu1");
  if (sweep.empty()) return {{"", scenario.load(), base}};

  const auto eq = sweep.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == sweep.size()) {
    bad_option("--sweep", "expected NAME=v1,v2,...", "e.g. gamma=0,0.04,0.08 or friction.block_ring.mu=0.01,0.03");
  }
  const std::string name = sweep.substr(0, eq);
  const std::vector<std::string> values = split_list(sweep.substr(eq + 1));
  const bool cli_name = name == "gamma" || name == "mu" || name == "mu1" || name == "friction" || name == "fs";
  if (!cli_name && find_key(name) == nullptr) {
    bad_option("--sweep", "unknown sweep parameter '" + name + "'", "gamma, mu, mu1, friction, fs, or a scenario key");
  }
  std::vector<RunVariant> out;
  for (const std::string& v : values) {
    RunVariant r{v, {}, base};
    if (cli_name) {
      set_override(r.overrides, kind, name, v, "--sweep " + name);
      r.scenario = scenario.load();
    } else {
      std::vector<Override> sets = scenario.overrides();
      sets.push_back({name, v});
      r.scenario = load_scenario(scenario.file_or_reference(), sets);
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<double> BeltModelArgs::ratio_list(const Scenario& s) const {
  const std::vector<double> r = ratios.empty() ? std::vector<double>{s.operation.ratio} : parse_number_list("--ratio", ratios);
  check_ratios(s, r);
  return r;
}

std::vector<std::string> group_columns(std::size_t n_ratios, const std::string& sweep_name) {
  std::vector<std::string> g;
  if (n_ratios > 1) g.push_back("ratio");
  if (!sweep_name.empty()) g.push_back(sweep_name);
  return g;
}

std::vector<CsvCell> group_cells(std::size_t n_ratios, const std::string& sweep_name, double ratio, const std::string& label) {
  std::vector<CsvCell> c;
  if (n_ratios > 1) c.push_back(ratio);
  if (!sweep_name.empty()) c.push_back(label);
  return c;
}

void TauRange::add_to(CLI::App* app, double default_min, double default_max) {
  min = default_min;
  max = default_max;
  app->add_option("--tau-min", min, "Smallest torque ratio tau = Tp/Tmax (eq 2.36)")->capture_default_str();
  app->add_option("--tau-max", max, "Largest torque ratio")->capture_default_str();
  app->add_option("--points", points, "Number of torque ratios")->capture_default_str();
}

std::vector<double> TauRange::values() const {
  if (!(min >= -1 && min <= 1)) bad_option("--tau-min", format_number(min) + " is out of range", "-1 <= value <= 1");
  if (!(max >= -1 && max <= 1)) bad_option("--tau-max", format_number(max) + " is out of range", "-1 <= value <= 1");
  if (!(min <= max)) bad_option("--tau-min", "above --tau-max", "value <= --tau-max");
  if (points < 2 || points > max_points) bad_option("--points", std::to_string(points) + " is out of range", "2 <= value <= 100000");
  return linspace(min, max, points);
}

}  // namespace pushbelt
