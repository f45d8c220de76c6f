// Case 1, Psi(tau) at LOW, MED, OD (thesis figs 2.12, 2.19), and what every case shares: reading
// a point's results, the model families that set the tolerances.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "sim/core/csv.hpp"
#include "sim/core/tools.hpp"
#include "sim/scenario/reduced_scenario.hpp"
#include "sim/validation/cases.hpp"
#include "sim/validation/family.hpp"

namespace pushbelt {

namespace fs = std::filesystem;

namespace {

// Least-squares slope of a column over time from `from` on, times `period`, over its mean.
double drift_per_revolution(const CsvColumns& ts, const std::string& column, double from, double period) {
  const std::vector<double> t = ts.numbers("time"), y = ts.numbers(column);
  double n = 0, st = 0, sy = 0, stt = 0, sty = 0;
  for (std::size_t i = 0; i < t.size() && i < y.size(); ++i) {
    if (t[i] < from || !std::isfinite(y[i])) continue;
    n += 1;
    st += t[i];
    sy += y[i];
    stt += t[i] * t[i];
    sty += t[i] * y[i];
  }
  const double var = stt - st * st / std::max(n, 1.0);
  if (n < 3 || var <= 0 || sy == 0) return std::nan("");
  const double slope = (sty - st * sy / n) / var;
  return slope * period / (sy / n);
}

}  // namespace

PointResult read_point_result(const Scenario& s, const OperatingPoint& p, const std::string& dir) {
  PointResult r;
  r.point = &p;
  r.scenario = s;
  r.dir = dir;
  r.summary = read_run_summary((fs::path(dir) / "summary.json").string());
  r.status = r.summary ? r.summary->status : "missing";
  const fs::path ts = fs::path(dir) / "timeseries.csv";
  if (r.summary && fs::exists(ts)) {
    try {
      const BeltPath path = belt_path_for_ratio(s.variator_dims(), p.ratio);
      const CsvColumns columns = CsvColumns::read(ts.string());
      const double from = std::max(p.ramp_time, r.summary->sim_time - p.average_length);
      if (columns.rows() > 0) r.averages = average_time_series(columns, from, path.Rs, std::cos(s.variator.wedge_angle));
      if (r.averages) r.fp_drift_per_revolution = drift_per_revolution(columns, "Fp", from, p.revolution_time);
    } catch (const std::exception& e) {
      r.averages.reset();  // an unreadable time series: the point counts as without data
      r.unreadable = e.what();
    }
  }
  const fs::path wrap = fs::path(dir) / "wrap.csv";
  if (r.summary && fs::exists(wrap)) {
    try {
      r.wrap = CsvColumns::read(wrap.string());
      check_wrap_segments(*r.wrap, wrap.string());
    } catch (const std::exception& e) {
      r.wrap.reset();  // compared without its distributions
      r.unreadable += (r.unreadable.empty() ? "" : "; ") + std::string(e.what());
    }
  }
  return r;
}

std::string ValidationContext::case_dir(const std::string& name) const {
  const fs::path d = fs::path(out_dir) / name;
  fs::create_directories(d);
  return d.string();
}

double belt_mass_per_length(const Scenario& s, const RunSummary& summary) {
  const auto& r = s.belt.rings;
  const double rings = 2.0 * r.layers * r.thickness * r.width * r.density;
  return summary.blocks * summary.block_mass / s.belt.length + rings;
}

std::string table_row(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const std::string& c : cells) out += " " + c + " |";
  return out + "\n";
}

std::string status_note(const PointResult& r) {
  std::string note = "no result";
  if (r.status == "steady") note = "steady";
  else if (r.status == "end_time") note = "not steady at the cap";
  else if (r.status == "diverged") note = "diverged: " + (r.summary ? r.summary->diagnosis : std::string());
  else if (r.status == "runaway") note = "ran away (|slip| above 50 %): not at its torque";
  else if (r.status == "not run") note = "not run (--report-only)";
  if (!r.unreadable.empty()) note += "; left out, unreadable: " + r.unreadable;
  return note;
}

double radial_friction_use(const WrapProfile& w, double mu_static) {
  double inward = 0, normal = 0;
  for (std::size_t i = 0; i < w.theta.size(); ++i) {
    inward -= w.friction_radial[i] * w.samples[i];
    normal += w.flank_normal_force[i] * w.samples[i];
  }
  return normal > 0 ? inward / (mu_static * normal) : 0.0;
}

double wedge_factor(double use, double mu_static, double wedge_angle) {
  // In-plane radial friction over normal force; the measured radial friction is its component
  // along the block's radial axis, cos(beta) of it.
  const double x = use * mu_static / std::cos(wedge_angle);
  const double sb = std::sin(wedge_angle), cb = std::cos(wedge_angle);
  return (cb + x * sb) / (sb - x * cb) * (sb / cb);
}

double wrap_angle(const WrapProfile& w) {
  // Bins of equal width, their centres from the entry: the wrap ends half a bin past the last.
  return w.theta.size() < 2 ? std::nan("") : w.theta.back() + 0.5 * (w.theta[1] - w.theta[0]);
}

double radial_load_per_radian(const WrapProfile& w, double wedge_angle) {
  const double wrap = wrap_angle(w);
  if (!(wrap > 0)) return std::nan("");
  double radial = 0;
  for (std::size_t i = 0; i < w.theta.size(); ++i)
    radial += (w.flank_normal_force[i] * std::sin(wedge_angle) + w.friction_radial[i]) * w.samples[i];
  return radial / wrap;
}

double radial_balance_factor(const WrapProfile& w, double centrifugal, double wedge_angle, double axial_force) {
  if (w.theta.size() < 2) return std::nan("");
  // Bins of equal width: the midpoint rule.
  const double width = w.theta[1] - w.theta[0];
  double integral = 0;
  for (std::size_t i = 0; i < w.theta.size(); ++i) integral += (w.band_tension[i] - w.compression[i] - centrifugal) * width;
  return integral > 0 ? 2.0 * std::tan(wedge_angle) * axial_force / integral : std::nan("");
}

double spiral(const WrapProfile& w) { return w.radial_position.empty() ? std::nan("") : w.radial_position.back() - w.radial_position.front(); }

namespace {

constexpr int curve_points = 37;  // model curves over tau in [-0.9, 0.9], step 0.05

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << text;
}

// Without torque no tangential friction acts, and with the radial friction gone each pulley's
// clamping force carries the band tension over its wrap: Psi(0) = alpha_p / alpha_s. The bounds are
// issue 14's acceptance of the element level as a reference: 3 % in rigid grooves, 5 % on
// deflecting sheaves (their spiral running leaves some radial friction at zero torque), and Psi =
// 1.00 +- 0.02 at MED, where the two pulleys are the same; plus 3 standard errors of the run's
// average. The run is the plan's point set to Tp = 0 (its measured tau, from the losses, is given).
struct ZeroTorquePoint {
  double psi = std::nan(""), error = 0, tau = 0;  // the run's Psi, its standard error, its measured tau
  double from_wraps = std::nan(""), load_ratio = std::nan(""), wedge_ratio = std::nan("");  // from wrap.csv
};

// alpha_p / alpha_s at a ratio of the scenario's variator: Psi(0) of a belt without radial friction.
double wrap_ratio_at(const Scenario& s, double ratio) {
  const BeltPath path = belt_path_for_ratio(s.variator_dims(), ratio);
  return path.wrap_primary / path.wrap_secondary;
}

void add_zero_torque_check(ValidationContext& c, const NamedRatio& r, const ZeroTorquePoint& z) {
  const auto& [psi, error, tau, from_wraps, load_ratio, wedge_ratio] = z;
  const Scenario& s = *c.scenario;
  const double wrap_ratio = wrap_ratio_at(s, r.ratio);
  const bool rigid = s.variator.primary.sheave.model == "none" && s.variator.secondary.sheave.model == "none";
  const double bound = r.name == "med" ? 0.02 : rigid ? 0.03 : 0.05;
  const double tol = bound + 3.0 * error / wrap_ratio;
  const std::string key = "psi." + r.name + ".zero_torque_over_wrap_ratio";
  if (!std::isfinite(psi)) {  // no usable run at Tp = 0 (diverged or not run): nothing to check, never a pass
    c.metrics.add({key, std::nan(""), "-", {}, {}, "nothing to compare: no usable run at Tp = 0"});
    return;
  }
  c.metrics.add({key, psi / wrap_ratio - 1.0, "-", -tol, tol,
                 "Psi(0) / (alpha_p / alpha_s) - 1 at the point set to Tp = 0 (measured tau " + format_value(tau) + ", alpha_p / alpha_s " +
                     format_value(wrap_ratio) + "): without torque each sheave carries the band tension over its wrap; bound " +
                     format_value(bound) + (r.name == "med" ? " (MED, the two pulleys alike)" : rigid ? " (rigid grooves)" : " (deflecting sheaves)") +
                     " plus 3 standard errors"});
  // Where Psi(0) went: the wraps' own decomposition accounts for the deviation when it lands nearer
  // the element level's Psi than half the deviation from the wrap ratio.
  if (!(std::isfinite(from_wraps) && std::isfinite(load_ratio) && std::isfinite(wedge_ratio))) return;
  if (std::fabs(from_wraps - psi) > 0.5 * std::fabs(psi - wrap_ratio)) return;
  const bool wedge_larger = std::fabs(std::log(wedge_ratio)) >= std::fabs(std::log(load_ratio));
  c.metrics.diagnose(key, "Psi(0) = " + format_value(psi) + " against alpha_p / alpha_s = " + format_value(wrap_ratio) +
                              ". From wrap.csv: the sheaves' radial load per radian, primary over secondary, is " + format_value(load_ratio) +
                              " (1 for one band tension and no block compression on the arcs) and the ratio of the wedge factors of the "
                              "radial friction " + format_value(wedge_ratio) + " (1 without radial friction); the wrap ratio times both is " +
                              format_value(from_wraps) + ". The larger factor is the " +
                              (wedge_larger ? std::string("radial friction the blocks hold in the grooves")
                                            : std::string("difference of the radial loads (block compression on one arc)")) +
                              ". Spiral, radial friction use and compression per point: the Psi table.");
}

// Where the largest deviation from the pushbelt model is its zero-torque point, and there the
// model's own Psi(0) fails the fit-free check that the element level passes: the model lies
// further off alpha_p / alpha_s than the zero-torque check's bound, and the element level within
// it (so on the wrap ratio's side of the model). The deviation at that point is then the model's
// distance from the wrap ratio, and the cause is measured when every other point is within its
// tolerance.
struct ZeroTorqueModels {
  double pushbelt = std::nan(""), stack = std::nan(""), tolerance = std::nan("");
};
void diagnose_zero_torque_offset(ValidationContext& c, const NamedRatio& r, const std::string& key, const std::vector<double>& ratio_to_tol,
                                 std::size_t zero_index, const ZeroTorqueModels& zero) {
  const double zero_pb = zero.pushbelt, zero_tol = zero.tolerance;
  const Metric* dev = c.metrics.find(key + ".pushbelt.max_dev_over_tol");
  const Metric* anchor = c.metrics.find(key + ".zero_torque_over_wrap_ratio");
  if (!dev || dev->passed() || dev->diagnosed() || !anchor || !anchor->checked() || !anchor->passed()) return;
  if (zero_index >= ratio_to_tol.size() || !std::isfinite(zero_pb) || !(zero_tol > 0)) return;
  const double wrap_ratio = wrap_ratio_at(*c.scenario, r.ratio);
  const double anchor_band = anchor->upper.value_or(0.0) * wrap_ratio;
  if (!(std::fabs(zero_pb - wrap_ratio) > anchor_band)) return;
  double others = 0;
  for (std::size_t i = 0; i < ratio_to_tol.size(); ++i) {
    if (i != zero_index) others = std::max(others, ratio_to_tol[i]);
  }
  if (!(others <= 1.0)) return;
  c.metrics.diagnose(key + ".pushbelt.max_dev_over_tol",
                     "the zero-torque point, where the two references part: the pushbelt model's Psi(0) is " + format_value(zero_pb) +
                         ", off alpha_p / alpha_s = " + format_value(wrap_ratio) + " by " + format_value(std::fabs(zero_pb - wrap_ratio)) +
                         ", beyond the zero-torque check's bound (" + format_value(anchor_band) + "; this check's tolerance there is " +
                         format_value(zero_tol) + "), which the element level passes (" + format_value(anchor->value) +
                         "): the model fails the fit-free anchor that the element level meets. The model's inactive arcs keep the band friction on the sheaves' static "
                         "friction; with it relaxed (the `stack` line) its Psi(0) is " + format_value(zero.stack) +
                         ". Every other point is within " + format_value(others) + " of its tolerance");
}

// A lossless model does not say whether its torque is the input's or the output's; the element
// level loses some of Tp on the way (the belt's own friction), so Ts rg falls short of Tp. Near
// tau 0 the loss is all there is (at MED 0.48 N m in, -0.08 N m out), the model's Psi rises
// steeply from the origin (1.25 per unit tau at MED), and its tolerance there is nearly nil: the
// model's own value is then uncertain by more than the tolerance. The deviation is that ambiguity
// when every point lies within its tolerance of the model's values between the two torques.
void diagnose_loss_torque(ValidationContext& c, const std::string& key, const std::vector<double>& loss_band_to_tol, std::size_t points) {
  const Metric* dev = c.metrics.find(key + ".pushbelt.max_dev_over_tol");
  double worst = 0;
  for (double x : loss_band_to_tol) worst = std::max(worst, x);
  c.metrics.add({key + ".pushbelt_loss_band.max_dev_over_tol", loss_band_to_tol.size() == points ? worst : std::nan(""), "-", {}, {},
                 "reported: as pushbelt.max_dev_over_tol, against the pushbelt model's values between the run's input torque Tp and "
                 "its output torque Ts rg (0 inside that band)"});
  if (!dev || dev->passed() || dev->diagnosed() || loss_band_to_tol.size() != points || !(worst <= 1.0)) return;
  c.metrics.diagnose(key + ".pushbelt.max_dev_over_tol",
                     "the loss torque: the lossless model evaluated at the run's input torque Tp or at its output torque Ts rg (the "
                     "element level's own friction takes the difference) gives values that differ by more than the tolerance where "
                     "the model rises steeply from tau 0; every point lies within " + format_value(worst) +
                         " of its tolerance of the model's values between the two torques");
}

}  // namespace

ReportSection validate_psi(ValidationContext& c) {
  const Scenario& s = *c.scenario;
  const std::string dir = c.case_dir("psi");
  const double Fs_nominal = s.operation.secondary_clamping_force;
  CsvTable curves({"ratio_name", "ratio", "model", "tau", "psi"});
  CsvTable points({"ratio_name", "ratio", "id", "status", "tau", "Tp", "Fs", "psi", "psi_error", "psi_pushbelt", "psi_pushbelt_slower",
                   "psi_continuous", "tolerance", "slip", "compression_lower", "compression_upper", "radial_friction_use_primary",
                   "radial_friction_use_secondary", "psi_pushbelt_wedged", "psi_pushbelt_stack", "radial_load_ratio",
                   "psi_from_wrap", "spiral_primary", "spiral_secondary"});
  std::string rows;

  for (const NamedRatio& r : validation_ratios()) {
    const ModelFamily family = pushbelt_family(s, r.ratio);
    const PsiSolver slower = pushbelt_with_band_slip(s, r.ratio, "slower");
    const PsiSolver continuous = belt_solver(s, BeltModelKind::continuous, r.ratio);
    const PsiSolver stack = pushbelt_with_inactive_arc(s, r.ratio, "stack");
    const std::vector<std::pair<std::string, const PsiSolver*>> models = {
        {"pushbelt", &family.fit}, {"pushbelt_slower", &slower}, {"pushbelt_stack", &stack}, {"continuous", &continuous}};
    for (const auto& [name, solver] : models) {
      const PsiCurve curve = psi_curve(*solver, Fs_nominal, linspace(-0.9, 0.9, curve_points));
      for (const PsiPoint& p : curve.points) curves.add({r.name, r.ratio, name, p.tau, p.forces.psi});
    }

    double positive_diff = std::nan("");  // largest |Psi_dem - Psi_pushbelt| over tau in [0, 0.8]
    std::string positive_missing;         // a planned point of that range without a usable run
    auto miss_positive = [&](const OperatingPoint& p, const std::string& why) {
      if (p.tau >= 0 && p.tau <= 0.8 && positive_missing.empty()) positive_missing = p.id + " (" + why + ")";
    };
    std::vector<double> dem, pushbelt, cont, slow, stack_to_tol, ratio_to_tol, use_p, use_s, wedged_to_tol, wedged, dem_w, pb_w;
    std::vector<double> load_ratios, spirals_p, spirals_s;
    std::vector<double> loss_band_to_tol;  // per point: off the model's values between the input's and the output's torque, over the tolerance
    ZeroTorquePoint zero;
    ZeroTorqueModels zero_models;              // the models and the tolerance at the Tp = 0 point
    std::size_t zero_index = std::size_t(-1);  // that point's place in ratio_to_tol
    const double mu_s = std::max(s.friction.block_pulley.mu, s.friction.block_pulley.mu_static);
    for (const OperatingPoint* p : c.plan->points_of(ValidationCase::psi)) {
      if (p->ratio != r.ratio) continue;
      const PointResult& res = c.result(*p);
      // A run that ran away slides at whatever torque its friction gives, not at the point's: no Psi of it.
      if (!res.usable() || res.status == "runaway") {
        rows += table_row({r.name, format_value(p->tau), "-", "-", "-", "-", "-", "-", "-", "-", status_note(res)});
        miss_positive(*p, status_note(res));
        continue;
      }
      const RunAverages& a = *res.averages;
      const double Tp = a.Tp.mean, Fs = a.Fs.mean;
      const double tau = Tp / family.fit.reference_torque(Fs, Tp >= 0 ? 1 : -1);
      // A point that carries much less (or more) than its planned torque leaves its part of the
      // positive range unlooked at: more than a quarter of the capacity off (a frictionless
      // ablation's torque points carry none).
      if (std::fabs(tau - p->tau) > 0.25) miss_positive(*p, "measured tau " + format_value(tau) + ": not at its torque");
      const double psi_pb = psi_at(family.fit, Tp, Fs), psi_slow = psi_at(slower, Tp, Fs), psi_cont = psi_at(continuous, Tp, Fs);
      const double psi_stack = psi_at(stack, Tp, Fs);
      const double tol = family_spread(family, [&](const PsiSolver& m) { return psi_at(m, Tp, Fs); }) + 3.0 * a.psi_error;
      if (std::isfinite(psi_stack)) stack_to_tol.push_back(deviation_over_tolerance(a.psi - psi_stack, tol));
      // How much of the sheaves' static friction the blocks use radially inward: the wedging of the blocks in the groove.
      const double wp = res.wrap ? radial_friction_use(wrap_profile(*res.wrap, "primary"), mu_s) : std::nan("");
      const double ws = res.wrap ? radial_friction_use(wrap_profile(*res.wrap, "secondary"), mu_s) : std::nan("");
      if (std::isfinite(wp)) use_p.push_back(wp);
      if (std::isfinite(ws)) use_s.push_back(ws);
      // The pushbelt model without radial friction (mu2 = mu, gamma = 0), its axial forces scaled by
      // the wedge factors the run measured on each pulley: what the measured wedging alone does.
      const double beta = s.variator.wedge_angle;
      const double wedge_ratio = std::isfinite(wp) && std::isfinite(ws) ? wedge_factor(wp, mu_s, beta) / wedge_factor(ws, mu_s, beta) : std::nan("");
      const double psi_wedged = psi_at(family.variants.front(), Tp, Fs) * wedge_ratio;
      // Psi from the wraps alone: the wrap ratio, times the ratio of the radial loads per radian the
      // sheaves carry (1 for a belt of one tension on both), times the ratio of the wedge factors.
      // Where Psi(0) leaves the wrap ratio, this says which of the two moved it.
      double load_ratio = std::nan(""), psi_from_wrap = std::nan(""), spiral_p = std::nan(""), spiral_s = std::nan("");
      if (res.wrap) {
        const WrapProfile wrap_p = wrap_profile(*res.wrap, "primary"), wrap_s = wrap_profile(*res.wrap, "secondary");
        load_ratio = radial_load_per_radian(wrap_p, beta) / radial_load_per_radian(wrap_s, beta);
        psi_from_wrap = wrap_angle(wrap_p) / wrap_angle(wrap_s) * load_ratio * wedge_ratio;
        spiral_p = spiral(wrap_p);
        spiral_s = spiral(wrap_s);
        if (std::isfinite(load_ratio)) load_ratios.push_back(load_ratio);
        if (std::isfinite(spiral_p)) spirals_p.push_back(spiral_p);
        if (std::isfinite(spiral_s)) spirals_s.push_back(spiral_s);
      }
      if (p->tau == 0) {
        zero = {a.psi, a.psi_error, tau, psi_from_wrap, load_ratio, wedge_ratio};
      }
      if (std::isfinite(psi_wedged) && std::isfinite(psi_pb)) {
        wedged_to_tol.push_back(deviation_over_tolerance(a.psi - psi_wedged, tol));
        wedged.push_back(psi_wedged);
        dem_w.push_back(a.psi);
        pb_w.push_back(psi_pb);
      }
      points.add({r.name, r.ratio, p->id, res.status, tau, Tp, Fs, a.psi, a.psi_error, cell(psi_pb), cell(psi_slow),
                  cell(psi_cont), tol, a.slip, a.compression_lower.mean, a.compression_upper.mean, cell(wp), cell(ws), cell(psi_wedged),
                  cell(psi_stack), cell(load_ratio), cell(psi_from_wrap), cell(spiral_p), cell(spiral_s)});
      rows += table_row({r.name, format_value(tau), format_value(a.psi) + " ± " + format_value(a.psi_error), format_value(psi_pb),
                         format_value(psi_slow), format_value(psi_stack), format_value(psi_cont), format_value(tol), format_value(wp) + " / " + format_value(ws),
                         format_value(psi_wedged), format_value(load_ratio), format_value(psi_from_wrap),
                         format_value(spiral_p * 1e6) + " / " + format_value(spiral_s * 1e6), status_note(res)});
      if (std::isfinite(psi_pb)) {
        dem.push_back(a.psi);
        pushbelt.push_back(psi_pb);
        if (p->tau == 0) {
          zero_index = ratio_to_tol.size();
          zero_models = {psi_pb, psi_stack, tol};
        }
        ratio_to_tol.push_back(deviation_over_tolerance(a.psi - psi_pb, tol));
        const double psi_out = psi_at(family.fit, a.Ts.mean * r.ratio, Fs);
        const double band_lo = std::fmin(psi_pb, psi_out), band_hi = std::fmax(psi_pb, psi_out);
        const double off_band = a.psi < band_lo ? a.psi - band_lo : a.psi > band_hi ? a.psi - band_hi : 0.0;
        if (std::isfinite(psi_out)) loss_band_to_tol.push_back(deviation_over_tolerance(off_band, tol));
        if (tau >= -0.01 && tau <= 0.8) {
          const double diff = std::fabs(a.psi - psi_pb);
          positive_diff = std::isnan(positive_diff) ? diff : std::max(positive_diff, diff);
        }
      }
      if (std::isfinite(psi_cont)) cont.push_back(psi_cont);
      if (std::isfinite(psi_slow)) slow.push_back(psi_slow);
    }
    const std::string key = "psi." + r.name;
    if (dem.empty()) {  // no usable run at this ratio: no numbers (never a difference of 0)
      c.metrics.add(largest_deviation(key + ".pushbelt.max_dev_over_tol", {}, ""));
      continue;
    }
    const DifferenceStats pb = difference_stats(dem, pushbelt);
    c.metrics.add({key + ".pushbelt.max_abs_diff", pb.max_abs, "-", {}, {}, "largest |Psi_dem - Psi_pushbelt| over tau"});
    c.metrics.add({key + ".pushbelt.rms_diff", pb.rms, "-", {}, {}, "RMS of Psi_dem - Psi_pushbelt over tau"});
    c.metrics.add(largest_deviation(key + ".pushbelt.max_dev_over_tol", ratio_to_tol,
                                    "per point: the pushbelt model's spread over mu2 in [mu, mu_static] and gamma in [0, the largest fitted "
                                    "gamma], plus 3 standard errors of the element-level average"));
    if (cont.size() == dem.size()) {
      const DifferenceStats ct = difference_stats(dem, cont);
      c.metrics.add({key + ".continuous.max_abs_diff", ct.max_abs, "-", {}, {},
                     "reported: the continuous model is a belt without blocks, fitted to measurements (mu 0.1, gamma 0.8)"});
      c.metrics.add({key + ".continuous.rms_diff", ct.rms, "-", {}, {}, "reported"});
    }
    auto mean_of = [](const std::vector<double>& v) {
      double sum = 0;
      for (double x : v) sum += x;
      return v.empty() ? std::nan("") : sum / double(v.size());
    };
    c.metrics.add({key + ".radial_friction_use.primary", mean_of(use_p), "-", {}, {},
                   "reported: inward radial flank friction over mu_static times the normal force on the primary wrap (the blocks' "
                   "wedging; 0 in the reduced models, 1 at the friction limit), mean over the points"});
    c.metrics.add({key + ".radial_friction_use.secondary", mean_of(use_s), "-", {}, {}, "reported: the same on the secondary"});
    c.metrics.add({key + ".radial_load_ratio", mean_of(load_ratios), "-", {}, {},
                   "reported: the radial load per radian the primary's sheaves carry over the secondary's (flank normal force times "
                   "sin beta plus the radial friction, from wrap.csv), mean over the points; 1 for a belt of one tension on both, less "
                   "where the block stack is compressed on the primary's arc"});
    c.metrics.add({key + ".spiral.primary", mean_of(spirals_p), "m", {}, {},
                   "reported: the running radius at the primary's exit minus at its entry, mean over the points (0 on rigid sheaves "
                   "without slip; the spiral of deflecting sheaves)"});
    c.metrics.add({key + ".spiral.secondary", mean_of(spirals_s), "m", {}, {}, "reported: the same on the secondary"});
    const Metric wedged_dev = largest_deviation(key + ".pushbelt_wedged.max_dev_over_tol", wedged_to_tol,
                                                "reported: as pushbelt.max_dev_over_tol, against the pushbelt model without radial friction "
                                                "whose axial forces are scaled by the wedge factors the run measured on each pulley");
    c.metrics.add({wedged_dev.key, wedged_dev.value, wedged_dev.unit, {}, {}, wedged_dev.reason});
    const double rms_pb = difference_stats(dem_w, pb_w).rms, rms_wedged = difference_stats(dem_w, wedged).rms;
    c.metrics.add({key + ".pushbelt_wedged.rms_diff", rms_wedged, "-", {}, {}, "reported: RMS of Psi_dem - Psi_pushbelt_wedged over tau"});
    // The disagreement is the wedging when the measured wedge factors remove at least half of it.
    const Metric* checked = c.metrics.find(key + ".pushbelt.max_dev_over_tol");
    if (checked && !checked->passed() && !dem_w.empty() && dem_w.size() == dem.size() && rms_wedged <= 0.5 * rms_pb) {
      c.metrics.diagnose(key + ".pushbelt.max_dev_over_tol",
                        "the blocks' radial friction in the groove (wedging), which the pushbelt model has only through its slip angle: "
                        "the runs measured a radial friction use of " + format_value(mean_of(use_p)) + " (primary) and " +
                            format_value(mean_of(use_s)) + " (secondary) of mu_static N, inward positive, mean over the points. The "
                            "model without radial friction with its axial forces scaled by these measured wedge factors is within RMS " +
                            format_value(rms_wedged) + " of the element level against " + format_value(rms_pb) +
                            " for the pushbelt model (largest deviation " + format_value(wedged_dev.value) +
                            " of the tolerance); the rest is what the wedge factor leaves out: the radial loads per radian "
                            "themselves differ (primary over secondary " + format_value(mean_of(load_ratios)) + ", mean over the points).");
    }
    add_zero_torque_check(c, r, zero);
    diagnose_zero_torque_offset(c, r, key, ratio_to_tol, zero_index, zero_models);
    diagnose_loss_torque(c, key, loss_band_to_tol, ratio_to_tol.size());
    // The physics issue's criterion over positive torque: the element level within 0.10 of the
    // thesis's fitted pushbelt model, a fixed bound (not the model family's spread).
    const std::string positive_key = key + ".pushbelt.max_abs_diff_positive_torque";
    // Over the whole range or not at all: a check over fewer points than planned would pass where it
    // did not look (and an ablation that loses its torque points would seem to pass it).
    if (!positive_missing.empty()) {
      c.metrics.add({positive_key, std::nan(""), "-", {}, {}, "nothing to compare: no usable run at " + positive_missing});
    } else if (std::isnan(positive_diff)) {
      c.metrics.add({positive_key, positive_diff, "-", {}, {}, "nothing to compare: no usable run with tau from 0 to 0.8"});
    } else {
      c.metrics.add({positive_key, positive_diff, "-", {}, 0.10,
                     "largest |Psi_dem - Psi_pushbelt| over the points with tau from 0 to 0.8, against the thesis's fitted pushbelt "
                     "model (mu2 and mu1 of the scenario, the fitted gamma of the ratio): the bound 0.10 of issue 14, for the torque range "
                     "where the thesis calls its fit a close match of the measurements"});
      // The same runs, the same disagreement: where the wedging accounts for max_dev_over_tol, it
      // accounts for this one too.
      const Metric* dev = c.metrics.find(key + ".pushbelt.max_dev_over_tol");
      if (dev && dev->diagnosed()) c.metrics.diagnose(positive_key, "as " + dev->key + ": " + dev->diagnosis);
    }
    const Metric stack_dev = largest_deviation(key + ".pushbelt_stack.max_dev_over_tol", stack_to_tol,
                                               "reported: as pushbelt.max_dev_over_tol, against the pushbelt model whose inactive arcs put the "
                                               "band friction into the block stack (reduced.pushbelt.inactive_arc: stack)");
    c.metrics.add({stack_dev.key, stack_dev.value, stack_dev.unit, {}, {}, stack_dev.reason});
    if (slow.size() == dem.size()) {
      const DifferenceStats sl = difference_stats(dem, slow);
      c.metrics.add({key + ".pushbelt_slower.rms_diff", sl.rms, "-", {}, {}, "reported: the pushbelt model with the bands slower on the slipping pulley"});
    }
  }
  write_text(dir + "/psi_models.csv", curves.text());
  write_text(dir + "/psi_points.csv", points.text());

  ReportSection sec;
  sec.heading = "1. Clamping force ratio Psi(tau) (thesis figs 2.12, 2.19)";
  sec.plot_kind = "psi";
  sec.plot_dir = dir;
  sec.markdown =
      "Ratio held (primary sheave in position), secondary clamping force " + format_value(Fs_nominal) +
      " N, primary speed-controlled, secondary load torque Tp / rg. tau = Tp / Tmax with Tmax the pushbelt model's torque capacity at "
      "the run's measured Fs in the direction of Tp (Coulomb friction with mu2 = friction.block_pulley.mu, eq 2.35). Each reduced model "
      "is evaluated at the torque and clamping force the run measured. Lines: the pushbelt model (bands faster on the slipping pulley, "
      "the default), the pushbelt model with the bands slower, the pushbelt model with the band friction of the inactive arcs in the "
      "block stack (`stack`: the sheave friction of sticking blocks relaxed, as the element level's creeping contact relaxes it), the "
      "continuous belt model (thesis fit); markers: element level with 3 standard errors.\n\n![Psi over tau](psi/psi.png)\n\n"
      "| ratio | tau | Psi element level | pushbelt | pushbelt (slower) | pushbelt (stack) | continuous | tolerance | radial friction use p / s | "
      "pushbelt, measured wedging | radial load p / s | Psi from the wraps | spiral p / s [um] | run |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n" +
      rows +
      "\n\"Psi from the wraps\" is the wrap ratio times the ratio of the radial loads per radian on the sheaves times the ratio of the "
      "wedge factors, all from wrap.csv: it should land near the element level's Psi, and where Psi(0) leaves alpha_p / alpha_s it shows "
      "which factor moved it. The spiral is the running radius at a wrap's exit minus at its entry.\n\n" +
      c.metrics.markdown_table("psi.") +
      "\nTables: `psi/psi_points.csv` (element level and models at each run), `psi/psi_models.csv` (model curves).\n";
  return sec;
}

}  // namespace pushbelt
