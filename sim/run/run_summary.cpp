#include "sim/run/run_summary.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "sim/run/run_files.hpp"

namespace pushbelt {

namespace rf = run_files;

std::optional<RunSummary> read_run_summary(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);  // JSON is YAML
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
  // The last field written is the stage timers: without it the file was cut short.
  if (!root.IsMap() || !root[rf::key::status] || !root[rf::key::wall_time] || !root[rf::key::stage_seconds]) return std::nullopt;
  try {
    RunSummary s;
    s.status = root[rf::key::status].as<std::string>();
    if (root[rf::key::diagnosis]) s.diagnosis = root[rf::key::diagnosis].as<std::string>();
    s.sim_time = root[rf::key::sim_time].as<double>();
    s.wall_time = root[rf::key::wall_time].as<double>();
    s.steady_since = root[rf::key::steady_since].as<double>();
    s.blocks = root[rf::key::blocks].as<int>();
    s.play = root[rf::key::play].as<double>();
    s.block_mass = root[rf::key::block_mass].as<double>();
    // A run that diverged (or took no sample) leaves its averages out: NaN here, never a number.
    const bool averages = !root[rf::key::averages_left_out];
    const double none = std::nan("");
    s.energy_balance_error = averages ? root[rf::key::energy_balance_error].as<double>() : none;
    s.Fs = averages ? root[rf::key::Fs].as<double>() : none;
    if (root["slip_reference"] && root["slip_reference"].as<std::string>() == "zero-load") {
      const YAML::Node z = root["zero_load"];
      const bool ended = z && z["measured"] && z["measured"].as<bool>() && z["end_time"] && !z["end_time"].IsNull();
      s.operating_clock_start = ended ? z["end_time"].as<double>() : none;
    }
    return s;
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

}  // namespace pushbelt
