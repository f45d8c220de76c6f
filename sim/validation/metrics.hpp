// The numbers of a validation: differences between the element-level simulator and a reduced
// model at the same operating points, each written to metrics.json so reports can be compared
// across versions. Pure functions on plain vectors, tested on inputs with known answers.
//
// A metric is checked when it has a tolerance (its value must lie within [lower, upper]) and only
// reported otherwise; every tolerance carries the physical reason it has the size it has.
#pragma once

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

struct Metric {
  Metric() = default;
  Metric(std::string k, double v, std::string u, std::optional<double> lo, std::optional<double> hi, std::string why)
      : key(std::move(k)), value(v), unit(std::move(u)), lower(lo), upper(hi), reason(std::move(why)) {}

  std::string key;        // dotted name, e.g. "psi.low.pushbelt.max_abs_diff"
  double value = 0;
  std::string unit;       // "-" for dimensionless
  std::optional<double> lower, upper;  // the check: lower <= value <= upper (either may be absent)
  std::string reason;     // why the tolerance has this size, or why the metric is not checked
  std::string explanation;  // for a failed check whose cause is known: the modelling difference (report.md has the evidence)

  bool checked() const { return lower.has_value() || upper.has_value(); }
  bool passed() const;    // true for an unchecked metric
  bool explained() const { return !passed() && !explanation.empty(); }
};

// The metrics of one validation, in the order they were added.
class MetricSet {
 public:
  void add(Metric m);
  const std::vector<Metric>& all() const { return metrics_; }
  const Metric* find(const std::string& key) const;
  int checked_count() const;
  int failed_count() const;
  int unexplained_count() const;  // failed checks without a known cause: these fail the validation
  // Attaches `explanation` to every failed check whose key starts with `prefix`; returns how many.
  int explain(const std::string& prefix, const std::string& explanation);
  // metrics.json: {"checked": n, "failed": n, "unexplained": n, "metrics": {key: {value, unit, lower, upper,
  // checked, passed, reason, explanation}}}
  std::string json() const;
  // A Markdown table of the metrics whose key starts with `prefix` (all for an empty prefix).
  std::string markdown_table(const std::string& prefix = "") const;

 private:
  std::vector<Metric> metrics_;
};

// |deviation| / tolerance, 0 for no deviation (even at zero tolerance), infinite for a deviation
// where the tolerance is zero.
double deviation_over_tolerance(double deviation, double tolerance);

// The checked metric "largest deviation over tolerance" (passes at <= 1) of a set of points, or a
// reported one saying there was nothing to compare when the set is empty.
Metric largest_deviation(const std::string& key, const std::vector<double>& deviations, const std::string& reason);

// Number formatting shared by the tables of the report: 4 significant digits, SI.
std::string format_value(double v);

}  // namespace pushbelt
