// pushbelt.run(): the element-level run of `pushbelt run`, from Python. The run loop is
// run_simulation (sim/run/run.hpp) with the GIL released; its samples are kept through
// RunConfig::on_sample, so the series come back without reading timeseries.csv, and Ctrl-C ends
// the run cleanly (status "interrupted") before KeyboardInterrupt is raised in Python.
#include <pybind11/stl.h>

#include <cmath>
#include <functional>
#include <map>

#include "sim/core/input_error.hpp"
#include "sim/engine/belt_assembly.hpp"
#include "sim/python/binding_common.hpp"
#include "sim/run/run.hpp"
#include "sim/run/run_directory.hpp"
#include "sim/run/run_files.hpp"
#include "sim/scenario/build_model.hpp"

namespace pushbelt::python {
namespace {

// What run() returns: summary.json as a dict, the series and the distributions as numpy arrays.
struct RunResult {
  py::dict summary, series, distributions;
  std::string status, diagnosis;
  py::object out = py::none();
  py::object scenario = py::none();
  double wall_time = 0;
  int samples = 0;
};

// The value of each timeseries.csv column (sim/run/run_files.hpp owns the names and their order;
// sim/run/run.cpp writes the same quantities into the file).
using Column = std::function<double(const Sample&, const Data&)>;

const std::map<std::string, Column>& column_values() {
  namespace ts = run_files::ts;
  static const std::map<std::string, Column> c = [] {
    std::map<std::string, Column> v = {
        {ts::time, [](const Sample& s, const Data&) { return s.time; }},
        {ts::Tp, [](const Sample& s, const Data&) { return s.Tp; }},
        {ts::Ts, [](const Sample& s, const Data&) { return s.Ts; }},
        {ts::Fp, [](const Sample& s, const Data&) { return s.Fp; }},
        {ts::Fs, [](const Sample& s, const Data&) { return s.Fs; }},
        {ts::omega_p, [](const Sample& s, const Data&) { return s.omega_p; }},
        {ts::omega_s, [](const Sample& s, const Data&) { return s.omega_s; }},
        {ts::ratio_geometric, [](const Sample& s, const Data&) { return s.ratio_geometric; }},
        {ts::ratio_speed, [](const Sample& s, const Data&) { return s.ratio_speed; }},
        {ts::ratio_reference, [](const Sample& s, const Data&) { return slip_reference_ratio(s); }},
        {ts::slip, [](const Sample& s, const Data&) { return s.slip; }},
        {ts::traction, [](const Sample& s, const Data&) { return s.traction; }},
        {ts::psi, [](const Sample& s, const Data&) { return s.psi; }},
        {ts::efficiency, [](const Sample& s, const Data&) { return s.efficiency; }},
        {ts::band_tension, [](const Sample& s, const Data&) { return s.band_tension; }},
        {ts::compression_lower, [](const Sample& s, const Data&) { return s.compression_lower; }},
        {ts::compression_upper, [](const Sample& s, const Data&) { return s.compression_upper; }},
        {ts::drive_torque_p, [](const Sample&, const Data& d) { return d.pulley[primary].drive_torque; }},
        {ts::drive_torque_s, [](const Sample&, const Data& d) { return d.pulley[secondary].drive_torque; }},
        {ts::input_work, [](const Sample& s, const Data&) { return s.input_work; }},
        {ts::output_work, [](const Sample& s, const Data&) { return s.output_work; }},
        {ts::dissipated, [](const Sample& s, const Data&) { return s.dissipated; }},
        {ts::stored, [](const Sample& s, const Data&) { return s.stored; }},
        {ts::energy_balance_error, [](const Sample& s, const Data&) { return s.energy_balance_error; }},
        {ts::Rp_sheave, [](const Sample& s, const Data&) { return s.Rp_sheave; }},
        {ts::Rs_sheave, [](const Sample& s, const Data&) { return s.Rs_sheave; }},
        {ts::clamping_force_s, [](const Sample&, const Data& d) { return d.pulley[secondary].clamping_force_applied; }},
        {ts::control_slip, [](const Sample& s, const Data& d) { return control_slip(d, s); }},
    };
    const std::string p = ts::dissipated_prefix;
    v[p + "block_pulley"] = [](const Sample&, const Data& d) { return d.energy.dissipated_block_pulley; };
    v[p + "block_block"] = [](const Sample&, const Data& d) { return d.energy.dissipated_block_block; };
    v[p + "block_ring"] = [](const Sample&, const Data& d) { return d.energy.dissipated_block_ring; };
    v[p + "ring_ring"] = [](const Sample&, const Data& d) { return d.energy.dissipated_ring_ring; };
    v[p + "ring_damping"] = [](const Sample&, const Data& d) { return d.energy.dissipated_ring_damping; };
    v[p + "sheave_damping"] = [](const Sample&, const Data& d) { return d.energy.dissipated_sheave_damping; };
    v[p + "sheave_deflection"] = [](const Sample&, const Data& d) { return d.energy.dissipated_sheave_deflection; };
    return v;
  }();
  return c;
}

// The getters in the order of timeseries_columns(); a column added there without a getter here is
// a bug of the module, found by the first run (and by tests/python).
std::vector<Column> series_columns() {
  std::vector<Column> out;
  for (const std::string& name : run_files::timeseries_columns()) {
    const auto it = column_values().find(name);
    if (it == column_values().end()) throw std::logic_error("pushbelt.run: no value for the timeseries column '" + name + "'");
    out.push_back(it->second);
  }
  return out;
}

RunResult run(const py::object& scenario, const py::object& overrides, const py::object& out, bool progress, bool force,
              const py::object& threads, double checkpoint_every) {
  const char* fn = "pushbelt.run";
  ScenarioSource src = scenario_from(scenario, overrides);
  // The arguments `pushbelt run` takes as options, checked as it checks them.
  if (!threads.is_none()) {
    const int n = threads.cast<int>();
    if (n < 0 || n > 256) bad_argument(fn, "threads", std::to_string(n) + " is out of range", "0 <= value <= 256 (0: one per core)");
    src.overrides.push_back({"simulation.threads", std::to_string(n)});
    src.scenario = load_scenario(src.file, src.overrides);
  }
  if (checkpoint_every < 0 || !std::isfinite(checkpoint_every)) {
    bad_argument(fn, "checkpoint_every", "must be a positive number of seconds", "value > 0 [s of simulated time], or 0 for none");
  }
  std::string out_dir;
  if (!out.is_none()) out_dir = py::str(py::module_::import("os").attr("fspath")(out)).cast<std::string>();
  if (checkpoint_every > 0 && out_dir.empty()) bad_argument(fn, "checkpoint_every", "checkpoints need a run directory", "out=DIR with checkpoint_every");

  // The scenario and everything the run needs of it before the folder is touched, as `pushbelt run` does.
  const Model m = build_model(src.scenario);
  check_run_plan(m);
  RunConfig cfg;
  if (!out_dir.empty()) {
    cfg.scenario_yaml = src.yaml();
    prepare_run_directory(out_dir, cfg.scenario_yaml, force, "out");
  }
  cfg.out_dir = out_dir;
  cfg.progress = progress;
  cfg.checkpoint_every = checkpoint_every;

  const std::vector<Column> columns = series_columns();
  std::vector<std::vector<double>> series(columns.size());
  SignalWatch watch;
  cfg.interrupt = watch.flag();
  cfg.on_sample = [&](const Model&, const Data& d, const Sample& s) {
    for (std::size_t c = 0; c < columns.size(); ++c) series[c].push_back(columns[c](s, d));
    watch.poll();
  };

  Data d = make_data(m);
  RunReport report;
  {
    py::gil_scoped_release nogil;
    assemble_belt(m, d);
    report = run_simulation(m, d, cfg);
  }

  RunResult r;
  r.summary = py::module_::import("json").attr("loads")(summary_json(m, d, report));
  for (std::size_t c = 0; c < columns.size(); ++c) r.series[py::str(run_files::timeseries_columns()[c])] = to_array(series[c]);
  r.distributions = csv_columns_dict(report.wrap_csv, run_files::wrap);
  r.status = report.status;
  r.diagnosis = report.diagnosis;
  r.wall_time = report.wall_time;
  r.samples = report.samples;
  if (!out_dir.empty()) r.out = py::str(out_dir);
  r.scenario = py::cast(std::move(src));
  if (watch.raised()) watch.rethrow(py::cast(std::move(r)));
  return r;
}

}  // namespace

void bind_run(py::module_& m) {
  py::class_<RunResult>(m, "RunResult", "What pushbelt.run() returns: the run's summary, series and distributions.")
      .def_readonly("summary", &RunResult::summary, "summary.json as a dict (the same keys and values; SI).")
      .def_readonly("series", &RunResult::series,
                    "One numpy float64 array (samples,) per timeseries.csv column, one row per simulation.sample_interval.")
      .def_readonly("distributions", &RunResult::distributions,
                    "wrap.csv by column: numpy float64 arrays (rows,), text columns (segment) as lists of str.")
      .def_readonly("status", &RunResult::status, "steady, end_time, diverged, runaway or interrupted.")
      .def_readonly("diagnosis", &RunResult::diagnosis, "Why the run ended as it did (empty for an ordinary end).")
      .def_readonly("out", &RunResult::out, "The run directory written, or None.")
      .def_readonly("scenario", &RunResult::scenario, "The pushbelt.Scenario that ran.")
      .def_readonly("wall_time", &RunResult::wall_time, "Wall time of the run [s].")
      .def_readonly("samples", &RunResult::samples, "Samples taken (the length of every series array).")
      .def("__repr__", [](const RunResult& r) {
        return "<pushbelt.RunResult status=" + r.status + ", " + std::to_string(r.samples) + " samples>";
      });

  m.def("run", &run, py::arg("scenario") = py::none(), py::arg("overrides") = py::none(), py::arg("out") = py::none(),
        py::arg("progress") = false, py::kw_only(), py::arg("force") = false, py::arg("threads") = py::none(),
        py::arg("checkpoint_every") = 0.0,
        "Runs the element-level simulation of a scenario as `pushbelt run` does and returns a RunResult.\n\n"
        "scenario: None (embedded reference), a YAML path or a pushbelt.Scenario; overrides: dict of scenario keys to values;\n"
        "out: a run directory to write (summary.json, timeseries.csv, ... as `pushbelt run --out`), None for none;\n"
        "progress: the progress bar on stderr; force: replace the run files of a folder that holds another scenario's run;\n"
        "threads: OpenMP threads (0: one per core); checkpoint_every: simulated seconds between checkpoints (needs out).\n"
        "Ctrl-C ends the run after the current step (status 'interrupted', its files written) and raises KeyboardInterrupt,\n"
        "whose `result` attribute holds the RunResult of the part that ran.");
}

}  // namespace pushbelt::python
