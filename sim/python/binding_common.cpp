#include "sim/python/binding_common.hpp"

#include <filesystem>

#include "sim/core/csv.hpp"
#include "sim/core/input_error.hpp"
#include "sim/core/output_file.hpp"

namespace pushbelt::python {
namespace {

// A scenario file that is not there: FileNotFoundError in Python, with the loader's own text.
class MissingFile : public InputError {
 public:
  explicit MissingFile(const InputError& e) : InputError(e) {}
};

// pushbelt.InputError, set once by register_errors.
PyObject* input_error_type = nullptr;

// A Python value of the overrides dict as the text `--set key=value` would carry. Floats go as
// repr() (the shortest text that reads back to the same double), bools as YAML's true/false.
std::string override_text(const std::string& key, const py::handle& value) {
  if (value.is_none()) return "null";
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  // Numbers through a plain int or float first (a numpy scalar's own repr may name its type).
  const py::object v = py::reinterpret_borrow<py::object>(value);
  if (py::isinstance<py::int_>(value) || py::hasattr(value, "__index__")) return py::repr(py::int_(v)).cast<std::string>();
  if (py::isinstance<py::float_>(value) || py::hasattr(value, "__float__")) return py::repr(py::float_(v)).cast<std::string>();
  throw InputError("overrides", 0, key, "a value of type " + py::str(py::type::of(value).attr("__name__")).cast<std::string>(),
                   "a number, a string, a bool or None");
}

std::optional<std::string> path_from(const py::object& scenario) {
  if (scenario.is_none()) return std::nullopt;
  if (py::isinstance<py::str>(scenario)) return scenario.cast<std::string>();
  // os.PathLike (pathlib.Path): its text through os.fspath.
  const py::object fspath = py::module_::import("os").attr("fspath");
  try {
    return py::str(fspath(scenario)).cast<std::string>();
  } catch (const py::error_already_set&) {
    throw InputError("scenario", 0, "", "a value of type " + py::str(py::type::of(scenario).attr("__name__")).cast<std::string>(),
                     "None (the embedded reference), a file path or a pushbelt.Scenario");
  }
}

}  // namespace

std::vector<Override> overrides_from(const py::object& overrides) {
  std::vector<Override> out;
  if (overrides.is_none()) return out;
  if (!py::isinstance<py::dict>(overrides)) {
    throw InputError("overrides", 0, "", "not a dict", "a dict of scenario keys to values, e.g. {'simulation.end_time': 0.005}");
  }
  for (const auto& [k, v] : overrides.cast<py::dict>()) {
    if (!py::isinstance<py::str>(k)) throw InputError("overrides", 0, py::repr(k).cast<std::string>(), "a key that is not a str", "keys as in docs/scenario.md");
    const std::string key = k.cast<std::string>();
    out.push_back({key, override_text(key, v)});
  }
  return out;
}

ScenarioSource scenario_from(const py::object& scenario, const py::object& overrides) {
  ScenarioSource s;
  if (py::isinstance<ScenarioSource>(scenario)) {
    const ScenarioSource& base = scenario.cast<const ScenarioSource&>();
    s.file = base.file;
    s.overrides = base.overrides;
  } else {
    s.file = path_from(scenario);
  }
  for (Override& o : overrides_from(overrides)) s.overrides.push_back(std::move(o));
  try {
    s.scenario = load_scenario(s.file, s.overrides);
  } catch (const InputError& e) {
    std::error_code ec;
    if (s.file && e.file() == *s.file && !std::filesystem::exists(*s.file, ec)) throw MissingFile(e);
    throw;
  }
  return s;
}

void register_errors(py::module_& m) {
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  input_error_type = input_error.ptr();
  input_error.doc() =
      "Bad input (a scenario key, a value out of range, an argument): the project's InputError text, naming the file, the "
      "key and what is allowed. Attributes file, line, key. Derives from ValueError.";
  // Most recently registered translators run first: the missing file before the general case.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const MissingFile& e) {
      // The project's text alone (OSError's errno and filename would wrap it in "[Errno 2] ...: 'path'").
      PyErr_SetString(PyExc_FileNotFoundError, e.what());
    } catch (const InputError& e) {
      py::object err = py::reinterpret_borrow<py::object>(input_error_type)(e.what());
      err.attr("file") = e.file();
      err.attr("line") = e.line();
      err.attr("key") = e.key();
      PyErr_SetObject(input_error_type, err.ptr());
    } catch (const WriteError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
}

void bad_argument(const std::string& function, const std::string& argument, const std::string& problem, const std::string& allowed) {
  throw InputError(function, 0, argument, problem, allowed);
}

py::array_t<double> to_array(const std::vector<double>& values) {
  py::array_t<double> a(py::ssize_t(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

py::dict csv_columns_dict(const std::string& text, const std::string& what) {
  const CsvColumns c = CsvColumns::parse(text, what);
  py::dict out;
  for (const std::string& name : c.header()) {
    const std::vector<std::string>& cells = c.text(name);
    std::vector<double> numbers(cells.size());
    bool numeric = true;
    for (std::size_t i = 0; i < cells.size() && numeric; ++i) numeric = parse_csv_number(cells[i], numbers[i]);
    if (numeric) {
      out[py::str(name)] = to_array(numbers);
    } else {
      py::list l;
      for (const std::string& s : cells) l.append(s);
      out[py::str(name)] = l;
    }
  }
  return out;
}

py::dict sample_dict(const Sample& s) {
  py::dict d;
  d["time"] = s.time;
  d["Tp"] = s.Tp;
  d["Ts"] = s.Ts;
  d["Fp"] = s.Fp;
  d["Fs"] = s.Fs;
  d["omega_p"] = s.omega_p;
  d["omega_s"] = s.omega_s;
  d["ratio_geometric"] = s.ratio_geometric;
  d["ratio_speed"] = s.ratio_speed;
  d["ratio_reference"] = slip_reference_ratio(s);
  d["slip"] = s.slip;
  d["traction"] = s.traction;
  d["psi"] = s.psi;
  d["efficiency"] = s.efficiency;
  d["band_tension"] = s.band_tension;
  d["Rs"] = s.Rs;
  d["Rp_sheave"] = s.Rp_sheave;
  d["Rs_sheave"] = s.Rs_sheave;
  d["power_p"] = s.power_p;
  d["power_s"] = s.power_s;
  d["compression_lower"] = s.compression_lower;
  d["compression_upper"] = s.compression_upper;
  d["input_work"] = s.input_work;
  d["output_work"] = s.output_work;
  d["dissipated"] = s.dissipated;
  d["stored"] = s.stored;
  d["energy_balance_error"] = s.energy_balance_error;
  return d;
}

SignalWatch::SignalWatch(double period_seconds)
    : next_(std::chrono::steady_clock::now()), period_(period_seconds) {}

bool SignalWatch::poll() {
  if (flag_ != 0) return true;
  const auto now = std::chrono::steady_clock::now();
  if (now < next_) return false;
  next_ = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(period_);
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) {
    pending_ = std::make_unique<py::error_already_set>();  // fetches and clears the error
    flag_ = SIGINT;
  }
  return flag_ != 0;
}

void SignalWatch::rethrow(const py::object& attach) {
  if (!pending_) throw std::logic_error("SignalWatch::rethrow without a pending exception");
  if (!attach.is_none()) {
    try {
      pending_->value().attr("result") = attach;
    } catch (const py::error_already_set&) {
      // An exception type without attributes: raised as it came.
    }
  }
  py::error_already_set e = std::move(*pending_);
  pending_.reset();
  throw e;
}

}  // namespace pushbelt::python
