#include "sim/validation/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "sim/core/input_error.hpp"
#include "sim/core/json.hpp"

namespace pushbelt {

DifferenceStats difference_stats(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("difference_stats: unequal lengths");
  DifferenceStats s;
  s.count = int(a.size());
  if (a.empty()) return s;
  double sum = 0, sum2 = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = a[i] - b[i];
    s.max_abs = std::max(s.max_abs, std::fabs(d));
    sum += d;
    sum2 += d * d;
  }
  s.mean = sum / s.count;
  s.rms = std::sqrt(sum2 / s.count);
  return s;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  if (x.empty() || x.size() != y.size()) throw std::invalid_argument("interpolate: empty or unequal tables");
  if (xq <= x.front()) return y.front();
  if (xq >= x.back()) return y.back();
  const auto hi = std::upper_bound(x.begin(), x.end(), xq);
  const std::size_t i = std::size_t(hi - x.begin());
  const double t = (xq - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + t * (y[i] - y[i - 1]);
}

MeanWithError batch_mean(const std::vector<double>& values, int batches) {
  MeanWithError r;
  r.count = int(values.size());
  if (values.empty()) return r;
  double sum = 0;
  for (double v : values) sum += v;
  r.mean = sum / r.count;
  if (r.count < 2) return r;
  // Too few samples for batches of at least two: the spread of the samples themselves.
  if (batches < 2 || r.count < 2 * batches) {
    double ss = 0;
    for (double v : values) ss += (v - r.mean) * (v - r.mean);
    r.standard_error = std::sqrt(ss / (r.count - 1));
    return r;
  }
  const int per = r.count / batches;
  double ss = 0;
  for (int b = 0; b < batches; ++b) {
    double m = 0;
    for (int i = 0; i < per; ++i) m += values[std::size_t(b * per + i)];
    m /= per;
    ss += (m - r.mean) * (m - r.mean);
  }
  r.standard_error = std::sqrt(ss / (batches - 1) / batches);
  return r;
}

double ratio_standard_error(const MeanWithError& a, const MeanWithError& b) {
  if (b.mean == 0) return 0;
  const double q = a.mean / b.mean;
  const double ra = a.mean != 0 ? a.standard_error / a.mean : 0.0;
  const double rb = b.standard_error / b.mean;
  return std::fabs(q) * std::sqrt(ra * ra + rb * rb);
}

double deviation_over_tolerance(double deviation, double tolerance) {
  if (deviation == 0) return 0.0;
  if (!(tolerance > 0)) return std::numeric_limits<double>::infinity();
  return std::fabs(deviation) / tolerance;
}

Metric largest_deviation(const std::string& key, const std::vector<double>& deviations, const std::string& reason) {
  if (deviations.empty()) return {key, std::nan(""), "-", {}, {}, "nothing to compare: no usable point in the model's range"};
  return {key, *std::max_element(deviations.begin(), deviations.end()), "-", {}, 1.0, reason};
}

bool Metric::within(double v) const {
  if (!std::isfinite(v)) return false;
  if (lower && v < *lower) return false;
  if (upper && v > *upper) return false;
  return true;
}

bool Metric::passed() const { return checked() ? within(value) : true; }

bool Metric::simplification() const {
  if (passed()) return false;
  return std::any_of(ablations.begin(), ablations.end(), [&](const Ablation& a) { return within(a.value); });
}

std::string Metric::status() const {
  if (!checked()) return "reported";
  return passed() ? "pass" : simplification() ? "simplification" : "fail";
}

std::string tolerance_label(const Metric& m) {
  if (m.lower && m.upper) return format_value(*m.lower) + " .. " + format_value(*m.upper);
  if (m.upper) return "<= " + format_value(*m.upper);
  if (m.lower) return ">= " + format_value(*m.lower);
  return "reported";
}

std::string result_label(const Metric& m) {
  if (!m.checked()) return "-";
  if (m.passed()) return "pass";
  if (m.simplification()) return "simplification (ablation within tolerance)";
  return m.diagnosed() ? "**FAIL** (cause measured)" : "**FAIL**";
}

void MetricSet::add(Metric m) {
  if (find(m.key)) throw std::logic_error("metric '" + m.key + "' added twice");
  metrics_.push_back(std::move(m));
}

const Metric* MetricSet::find(const std::string& key) const {
  for (const Metric& m : metrics_) {
    if (m.key == key) return &m;
  }
  return nullptr;
}

int MetricSet::checked_count() const {
  return int(std::count_if(metrics_.begin(), metrics_.end(), [](const Metric& m) { return m.checked(); }));
}

int MetricSet::passed_count() const {
  return int(std::count_if(metrics_.begin(), metrics_.end(), [](const Metric& m) { return m.checked() && m.passed(); }));
}

int MetricSet::simplification_count() const {
  return int(std::count_if(metrics_.begin(), metrics_.end(), [](const Metric& m) { return m.simplification(); }));
}

int MetricSet::failed_count() const {
  return int(std::count_if(metrics_.begin(), metrics_.end(), [](const Metric& m) { return m.failed(); }));
}

int MetricSet::diagnosed_count() const {
  return int(std::count_if(metrics_.begin(), metrics_.end(), [](const Metric& m) { return m.failed() && m.diagnosed(); }));
}

int MetricSet::diagnose(const std::string& prefix, const std::string& diagnosis) {
  int n = 0;
  for (Metric& m : metrics_) {
    if (m.key.rfind(prefix, 0) == 0 && !m.passed()) {
      m.diagnosis = diagnosis;
      ++n;
    }
  }
  return n;
}

int MetricSet::add_ablation(const std::string& dir, const std::string& switches, const std::map<std::string, double>& values) {
  int n = 0;
  for (Metric& m : metrics_) {
    if (m.passed()) continue;
    const auto it = values.find(m.key);
    if (it == values.end()) continue;
    m.ablations.push_back({dir, switches, it->second});
    ++n;
  }
  return n;
}

std::string MetricSet::json(const ValidationIdentity& identity) const {
  JsonWriter j;
  j.begin_object();
  j.field("checked", checked_count()).field("passed", passed_count()).field("simplifications", simplification_count());
  j.field("failed", failed_count()).field("diagnosed", diagnosed_count());
  if (identity.scenario) j.field("scenario", *identity.scenario);
  if (identity.quick) j.field("quick", *identity.quick);
  if (identity.start) j.field("start", *identity.start);
  j.key("overrides").begin_array();
  for (const std::string& o : identity.overrides) j.value(o);
  j.end_array();
  j.key("metrics").begin_object();
  for (const Metric& m : metrics_) {
    j.key(m.key).begin_object();
    // A comparison without data (a diverged run) keeps its key, with the value left out.
    if (std::isfinite(m.value)) j.field("value", m.value);
    j.field("unit", m.unit);
    if (m.lower) j.field("lower", *m.lower);
    if (m.upper) j.field("upper", *m.upper);
    j.field("checked", m.checked()).field("passed", m.passed()).field("status", m.status());
    if (!m.reason.empty()) j.field("reason", m.reason);
    if (!m.diagnosis.empty()) j.field("diagnosis", m.diagnosis);
    if (!m.ablations.empty()) {
      j.key("ablations").begin_array();
      for (const Ablation& a : m.ablations) {
        j.begin_object().field("dir", a.dir).field("switches", a.switches);
        if (std::isfinite(a.value)) j.field("value", a.value);
        j.field("passes", m.within(a.value)).end_object();
      }
      j.end_array();
    }
    j.end_object();
  }
  j.end_object();
  j.end_object();
  return j.str();
}

AblationMetrics read_ablation_metrics(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / "metrics.json").string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);  // JSON is YAML
  } catch (const YAML::Exception& e) {
    throw InputError(path, 0, "--ablation", "cannot be read as a validation's metrics.json (" + std::string(e.what()) + ")",
                     "the --out directory of a finished `pushbelt validate`");
  }
  if (!root.IsMap() || !root["metrics"] || !root["metrics"].IsMap() || !root["overrides"] || !root["overrides"].IsSequence() ||
      !root["scenario"] || !root["quick"] || !root["start"])
    throw InputError(path, 0, "--ablation", "has no metrics, overrides, scenario, plan or start",
                     "the metrics.json of a `pushbelt validate` of this version");
  AblationMetrics a;
  try {
    for (const YAML::Node& o : root["overrides"]) a.identity.overrides.push_back(o.as<std::string>());
    a.identity.scenario = root["scenario"].as<std::string>();
    a.identity.quick = root["quick"].as<bool>();
    a.identity.start = root["start"].as<std::string>();
    for (const auto& kv : root["metrics"]) {
      const YAML::Node v = kv.second["value"];
      a.values[kv.first.as<std::string>()] = v ? v.as<double>() : std::nan("");
    }
  } catch (const YAML::Exception& e) {
    throw InputError(path, 0, "--ablation", "has a field of the wrong type (" + std::string(e.what()) + ")",
                     "the metrics.json of a `pushbelt validate` of this version");
  }
  return a;
}

std::string format_value(double v) {
  if (!std::isfinite(v)) return "n/a";
  char buf[32];
  // Four significant digits; large values (forces, powers) whole, without an exponent.
  if (std::fabs(v) >= 1e3 && std::fabs(v) < 1e9) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.4g", v);
  }
  return buf;
}

std::string MetricSet::markdown_table(const std::string& prefix) const {
  std::string out = "| metric | value | unit | tolerance | result |\n|---|---|---|---|---|\n";
  for (const Metric& m : metrics_) {
    if (m.key.rfind(prefix, 0) != 0) continue;
    out += "| `" + m.key + "` | " + format_value(m.value) + " | " + m.unit + " | " + tolerance_label(m) + " | " + result_label(m) + " |\n";
  }
  return out;
}

}  // namespace pushbelt
