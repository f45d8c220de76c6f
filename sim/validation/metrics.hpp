// The numbers of a validation: differences between the element-level simulator and a reduced
// model at the same operating points, each written to metrics.json so reports can be compared
// across versions. Pure functions on plain vectors, tested on inputs with known answers.
//
// A metric is checked when it has a tolerance (its value must lie within [lower, upper]) and only
// reported otherwise; every tolerance carries the physical reason it has the size it has.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace pushbelt {

// Largest and root-mean-square difference a - b over paired values.
struct DifferenceStats {
  double max_abs = 0;    // largest |a - b|
  double rms = 0;        // sqrt(mean (a - b)^2)
  double mean = 0;       // mean of a - b (the bias)
  int count = 0;
};
DifferenceStats difference_stats(const std::vector<double>& a, const std::vector<double>& b);

// Linear interpolation of y(x) at xq, x strictly increasing; constant beyond the ends.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xq);

// Mean of the values and the standard error of that mean from batch means: the series is cut
// into `batches` consecutive batches, so correlation between neighbouring samples (a time series)
// does not make the error look smaller than it is. Fewer than 2 batches' worth of samples: the
// error is the spread of the values (a conservative bound).
struct MeanWithError {
  double mean = 0;
  double standard_error = 0;
  int count = 0;
};
MeanWithError batch_mean(const std::vector<double>& values, int batches = 5);

// Standard error of a ratio a/b of two means with their errors (first-order propagation,
// correlation neglected: an upper bound when a and b move together, as Fp and Fs do).
double ratio_standard_error(const MeanWithError& a, const MeanWithError& b);

// The element level with one effect switched off (a validation of the same scenario and plan with
// --set overrides of its own, read with --ablation): what a failed check becomes without the effect a reduced model
// neglects. A failed check whose ablated value passes the same tolerance is a reduced-model
// simplification; any other failed check is a failure (docs/validation.md).
struct Ablation {
  std::string dir;        // the ablation's validation directory
  std::string switches;   // its --set overrides, "key=value, ..." (what was switched off)
  double value = 0;       // the same metric there (NaN: the ablation has no number for it)
};

struct Metric {
  Metric() = default;
  Metric(std::string k, double v, std::string u, std::optional<double> lo, std::optional<double> hi, std::string why)
      : key(std::move(k)), value(v), unit(std::move(u)), lower(lo), upper(hi), reason(std::move(why)) {}

  std::string key;        // dotted name, e.g. "psi.low.pushbelt.max_abs_diff"
  double value = 0;
  std::string unit;       // "-" for dimensionless
  std::optional<double> lower, upper;  // the check: lower <= value <= upper (either may be absent)
  std::string reason;     // why the tolerance has this size, or why the metric is not checked
  // For a failed check: the cause the runs measured (report.md has the evidence). A diagnosis
  // says where to look; it does not excuse the failure.
  std::string diagnosis;
  std::vector<Ablation> ablations;  // for a failed check: the ablations that have this metric

  bool checked() const { return lower.has_value() || upper.has_value(); }
  bool passed() const;    // true for an unchecked metric
  bool within(double v) const;  // v lies inside this metric's tolerance (false for NaN)
  bool diagnosed() const { return !passed() && !diagnosis.empty(); }
  // Failed here, but an ablation brings the element level back within the tolerance.
  bool simplification() const;
  bool failed() const { return !passed() && !simplification(); }
  // "reported" (unchecked), "pass", "simplification" or "fail".
  std::string status() const;
};

// What a validation ran: its scenario file ("" for the embedded reference), its plan and its own
// --set overrides ("key=value").
struct ValidationIdentity {
  std::optional<std::string> scenario;
  std::optional<bool> quick;
  std::optional<std::string> start;  // how the torque points started: "warm" or "cold" (--start)
  std::vector<std::string> overrides;
};

// The metrics of one validation, in the order they were added.
class MetricSet {
 public:
  void add(Metric m);
  const std::vector<Metric>& all() const { return metrics_; }
  const Metric* find(const std::string& key) const;
  int checked_count() const;
  int passed_count() const;          // checked and within tolerance
  int simplification_count() const;  // failed, with an ablation that passes
  int failed_count() const;          // failed without such an ablation: these fail the validation
  int diagnosed_count() const;       // of the failed ones, those with a measured cause
  // Attaches the diagnosis to every failed check whose key starts with `prefix`; returns how many.
  int diagnose(const std::string& prefix, const std::string& diagnosis);
  // Attaches the ablation's value of every failed check it also has; returns how many.
  int add_ablation(const std::string& dir, const std::string& switches, const std::map<std::string, double>& values);
  // metrics.json: {"checked", "passed", "simplifications", "failed", "diagnosed", "scenario" and
  // "quick" when given, "overrides": [...], "metrics": {key: {value, unit, lower, upper, checked,
  // passed, status, reason, diagnosis, ablations: [{dir, switches, value, passes}]}}}. The identity
  // says what the validation ran, so that the file can serve as another validation's ablation.
  std::string json(const ValidationIdentity& identity = {}) const;
  // A Markdown table of the metrics whose key starts with `prefix` (all for an empty prefix).
  std::string markdown_table(const std::string& prefix = "") const;

 private:
  std::vector<Metric> metrics_;
};

// What an ablation's metrics.json holds: what it ran and the value of every metric that has one. InputError naming --ablation when the file is missing or not a validation's.
struct AblationMetrics {
  ValidationIdentity identity;  // scenario, quick and start always set
  std::map<std::string, double> values;
};
AblationMetrics read_ablation_metrics(const std::string& dir);

// The tolerance column of the report's tables: "a .. b", "<= b", ">= a" or "reported".
std::string tolerance_label(const Metric& m);
// The result column of the report's tables for a checked metric.
std::string result_label(const Metric& m);

// |deviation| / tolerance, 0 for no deviation (even at zero tolerance), infinite for a deviation
// where the tolerance is zero.
double deviation_over_tolerance(double deviation, double tolerance);

// The checked metric "largest deviation over tolerance" (passes at <= 1) of a set of points, or a
// reported one saying there was nothing to compare when the set is empty.
Metric largest_deviation(const std::string& key, const std::vector<double>& deviations, const std::string& reason);

// Number formatting shared by the tables of the report: 4 significant digits, SI.
std::string format_value(double v);

}  // namespace pushbelt
