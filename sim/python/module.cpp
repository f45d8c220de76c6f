// The Python module `pushbelt` (docs/python.md): the module itself, its errors and
// pushbelt.Scenario; run (run_binding.cpp), Simulation (simulation_binding.cpp) and the reduced
// models (reduced_binding.cpp) add themselves.
#include <pybind11/stl.h>

#include <cmath>
#include <variant>

#include "sim/python/binding_common.hpp"
#include "sim/core/input_error.hpp"
#include "sim/scenario/schema.hpp"

namespace pushbelt::python {
namespace {

// A key's value as a scenario file would write it (file units: degrees for *_deg keys), so what
// s[key] returns can go back into an overrides dict unchanged. None for a number left to "auto".
py::object key_value(ScenarioSource& src, const std::string& key) {
  const KeySpec* k = find_key(key);
  if (!k) {
    const std::string hint = suggest_key(key);
    throw InputError("pushbelt.Scenario", 0, key, "unknown key" + (hint.empty() ? std::string() : "; did you mean '" + hint + "'?"),
                     "the keys listed in docs/scenario.md");
  }
  Scenario& s = src.scenario;
  return std::visit(
      [&](const auto& field) -> py::object {
        using F = std::decay_t<decltype(field)>;
        if constexpr (std::is_same_v<F, RealField>) {
          return py::float_(field(s) / k->to_si);
        } else if constexpr (std::is_same_v<F, IntField>) {
          return py::int_(field(s));
        } else if constexpr (std::is_same_v<F, TextField>) {
          return py::str(field(s));
        } else if constexpr (std::is_same_v<F, BoolField>) {
          return py::bool_(field(s));
        } else {
          const std::optional<double>& v = field(s);
          return v ? py::object(py::float_(*v / k->to_si)) : py::object(py::none());
        }
      },
      k->field);
}

py::dict overrides_dict(const ScenarioSource& s) {
  py::dict d;
  for (const Override& o : s.overrides) d[py::str(o.key)] = o.value;
  return d;
}

}  // namespace

// pushbelt.Scenario: a checked scenario to hand to run(), Simulation() and the reduced models, and
// to read keys from (what `pushbelt scenario` prints).
void bind_scenario(py::module_& m) {
  py::class_<ScenarioSource>(m, "Scenario",
                             "A scenario: the embedded P811 reference, overlaid with a YAML file (when given) and the overrides "
                             "dict, every key checked against the schema (docs/scenario.md).")
      .def(py::init([](const py::object& scenario, const py::object& overrides) { return scenario_from(scenario, overrides); }),
           py::arg("scenario") = py::none(), py::arg("overrides") = py::none(),
           "scenario: None (the embedded reference), a file path, or a Scenario to extend; overrides: dict of key to value "
           "(str, bool, int, float or None), applied as `--set key=value` in this order.")
      .def_property_readonly("file", [](const ScenarioSource& s) { return s.file; }, "The scenario file, None for the reference.")
      .def_property_readonly("source", [](const ScenarioSource& s) { return s.scenario.source; },
                             "Where it came from: the file path or '<reference>' (summary.json's scenario).")
      .def_property_readonly("overrides", &overrides_dict, "The overrides, as the texts --set would carry.")
      .def_property_readonly("yaml", &ScenarioSource::yaml, "The resolved scenario: every key, its value and where it came from.")
      .def("keys", [](const ScenarioSource&) {
        py::list l;
        for (const KeySpec& k : scenario_schema()) l.append(k.path);
        return l;
      }, "Every key of the schema, in the order of docs/scenario.md.")
      .def("__getitem__", &key_value, py::arg("key"), "A key's value in file units (degrees for *_deg keys); None for 'auto'.")
      .def("__contains__", [](const ScenarioSource&, const std::string& key) { return find_key(key) != nullptr; })
      .def("__repr__", [](const ScenarioSource& s) {
        return "<pushbelt.Scenario " + s.scenario.source + (s.overrides.empty() ? "" : " + " + std::to_string(s.overrides.size()) + " overrides") + ">";
      });
  m.def("reference_scenario_text", [] { return std::string(reference_scenario_text()); },
        "The text of the embedded reference scenario (assets/scenarios/p811.yaml).");
}

}  // namespace pushbelt::python

PYBIND11_MODULE(pushbelt, m) {
  using namespace pushbelt::python;
  m.doc() =
      "pushbelt: the element-level (discrete-element) simulator of the metal pushbelt CVT and its reduced models. "
      "SI units throughout; see docs/python.md.";
  m.attr("__version__") = PUSHBELT_VERSION;
  // numpy first: every array the module returns is one.
  py::module_::import("numpy");
  register_errors(m);
  bind_scenario(m);
  bind_run(m);
  bind_simulation(m);
  bind_reduced(m);
}
