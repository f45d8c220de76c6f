// What the bindings of the Python module share (docs/python.md): the scenario argument every
// function takes (None, a path, or a pushbelt.Scenario) with its overrides dict, turned into the
// same Overrides `--set key=value` makes; the project's InputError as a Python exception; CSV text
// and measurements as dicts of numpy arrays; and Ctrl-C seen from a loop that runs without the GIL.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <chrono>
#include <csignal>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/engine/measurement.hpp"
#include "sim/scenario/scenario.hpp"

namespace pushbelt::python {

namespace py = pybind11;

// A loaded scenario: where it came from (the file, or none for the embedded reference), the
// overrides on top, and the checked Scenario. pushbelt.Scenario in Python.
struct ScenarioSource {
  std::optional<std::string> file;
  std::vector<Override> overrides;
  Scenario scenario;

  // The resolved scenario text (what scenario.yaml of a run holds).
  std::string yaml() const { return resolved_scenario_yaml(file, overrides); }
};

// The `scenario` and `overrides` arguments of every function: None (the embedded reference), a
// path (str or os.PathLike), or a pushbelt.Scenario, whose overrides come first. Loads and checks;
// InputError for bad keys and values (ValueError in Python), FileNotFoundError for a missing file.
ScenarioSource scenario_from(const py::object& scenario, const py::object& overrides);
// The overrides dict as --set overrides: values may be str, bool, int, float or None.
std::vector<Override> overrides_from(const py::object& overrides);

// Registers the exception types and translators (pushbelt.InputError derives from ValueError).
void register_errors(py::module_& m);

// Raises pushbelt.InputError for a bad argument of `function` ("pushbelt.psi"): the project's
// InputError text, with the argument as the key.
[[noreturn]] void bad_argument(const std::string& function, const std::string& argument, const std::string& problem,
                               const std::string& allowed);

// A CSV text (a run's wrap.csv) as a dict: one numpy float array per numeric column, a list of str
// for a column that holds text (segment names).
py::dict csv_columns_dict(const std::string& text, const std::string& what);

// Every field of a Sample by name, SI (sim/engine/measurement.hpp).
py::dict sample_dict(const Sample& s);

// One numpy float64 array that owns a copy of `values`.
py::array_t<double> to_array(const std::vector<double>& values);

// Ctrl-C for a loop that runs without the GIL: every `period` of wall time, poll() takes the GIL
// and runs Python's signal handlers (PyErr_CheckSignals). When one raises (KeyboardInterrupt), the
// exception is kept and flag() reads non-zero, which RunConfig::interrupt points to; after the loop
// (GIL held again) rethrow() raises it in Python. Only the main thread sees signals (Python's rule).
class SignalWatch {
 public:
  explicit SignalWatch(double period_seconds = 0.1);
  // Without the GIL. True once a handler raised.
  bool poll();
  const volatile std::sig_atomic_t* flag() const { return &flag_; }
  bool raised() const { return flag_ != 0; }
  // With the GIL: raises the kept exception (after setting `attach` as its `result` attribute when given).
  [[noreturn]] void rethrow(const py::object& attach = py::none());

 private:
  std::chrono::steady_clock::time_point next_;
  std::chrono::duration<double> period_;
  volatile std::sig_atomic_t flag_ = 0;
  std::unique_ptr<py::error_already_set> pending_;
};

// The parts of the module (one file each), added by module.cpp.
void bind_scenario(py::module_& m);
void bind_run(py::module_& m);
void bind_simulation(py::module_& m);
void bind_reduced(py::module_& m);

}  // namespace pushbelt::python
