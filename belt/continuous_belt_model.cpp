#include "belt/continuous_belt_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "pulleys/root_finding.hpp"

namespace pushbelt {
namespace {

// A set-valued law at v = 0 is evaluated just off zero in the sliding direction: the limit of
// the sliding friction, which is what the belt feels at the start of the active arc.
constexpr double onset_speed = 1e-12;      // [m/s]
constexpr double slowest_entry_speed = 1e-30;  // [m/s], start of the entry-speed search
constexpr double fastest_entry_speed = 1e3;    // [m/s], gross sliding; beyond it there is no micro-slip

int even_steps(double fraction, int steps) {
  int n = int(std::ceil(steps * fraction));
  n = std::max(n, 2);
  return n + (n % 2);
}

// The largest friction coefficient a law can reach, for the self-locking check.
double largest_coefficient(const FrictionLaw& law) {
  switch (law.model) {
    case FrictionModel::stribeck:
    case FrictionModel::continuous_stribeck: return std::max(law.mu, law.mu_static);
    case FrictionModel::viscous: return 0;  // no coefficient: the force does not grow with q_N
    default: return law.mu;
  }
}

}  // namespace

ContinuousBeltModel::ContinuousBeltModel(const ContinuousBeltParams& params, double ratio)
    : p_(params), path_(belt_path_for_ratio(params.dims, ratio)) {
  if (!(p_.axial_stiffness > 0)) throw std::invalid_argument("continuous belt: axial stiffness AE must be > 0");
  if (!(p_.contact_length > 0)) throw std::invalid_argument("continuous belt: contact length must be > 0");
  if (!(p_.primary_speed > 0)) throw std::invalid_argument("continuous belt: primary speed must be > 0");
  if (!(p_.law.mu > 0)) throw std::invalid_argument("continuous belt: friction coefficient must be > 0");
  if (p_.steps < 8) throw std::invalid_argument("continuous belt: at least 8 integration steps");
  // Radial balance needs sin(beta) > |mu| sin(gamma) cos(beta): otherwise the friction pulls the
  // belt into the groove without limit (self-locking wedge).
  const double beta = p_.dims.wedge_angle;
  if (largest_coefficient(p_.law) * std::sin(std::fabs(p_.slip_angle)) * std::cos(beta) >= std::sin(beta)) {
    throw std::invalid_argument("continuous belt: mu sin(gamma) >= tan(beta), the belt would lock in the groove");
  }
  set_valued_ = is_set_valued(p_.law.model);
  belt_speed_ = p_.primary_speed * path_.Rp;
}

double ContinuousBeltModel::sliding_speed(double dS, double v_entry, int sigma) const {
  double v = v_entry + belt_speed_ * dS / p_.axial_stiffness;
  if (set_valued_ && std::fabs(v) < onset_speed) v = sigma * onset_speed;
  return v;
}

// Solves the radial balance S = 2R (q_N sin(beta) - |w(q_N)| sin(gamma) cos(beta)) for q_N. For
// laws whose coefficient does not depend on the normal force, two fixed-point steps are exact;
// otherwise (viscous, visco-plastic) Brent on the residual, which grows with q_N because the
// self-locking check keeps |mu| sin(gamma) cos(beta) below sin(beta).
ContinuousBeltModel::Contact ContinuousBeltModel::contact(double R, double S, double v) const {
  const double beta = p_.dims.wedge_angle, de = p_.contact_length;
  const double sb = std::sin(beta);
  const double q0 = S / (2.0 * R * sb);
  auto w_of = [&](double q) { return friction_force(p_.law, v, q * de) / de; };
  if (p_.slip_angle == 0.0) return {q0, w_of(q0)};
  const double sg = std::sin(p_.slip_angle) * std::cos(beta);
  double q = q0;
  for (int i = 0; i < 3; ++i) {
    const double mu = friction_coefficient(p_.law, v, q * de);
    const double q1 = S / (2.0 * R * (sb - std::fabs(mu) * sg));
    if (std::fabs(q1 - q) <= 1e-15 * q1) return {q1, w_of(q1)};
    q = q1;
  }
  auto residual = [&](double x) { return 2.0 * R * (x * sb - std::fabs(w_of(x)) * sg) - S; };
  // The root lies above q0 for gamma > 0 (the friction pulls the belt inward), below for gamma < 0.
  double lo = q0, hi = q0;
  for (int i = 0; i < 200 && residual(hi) <= 0; ++i) hi *= 2.0;
  for (int i = 0; i < 200 && residual(lo) > 0; ++i) lo *= 0.5;
  const std::optional<double> root = find_root(residual, lo, hi, {1e-12 * q0});
  const double qn = root.value_or(hi);
  return {qn, w_of(qn)};
}

double ContinuousBeltModel::integrate(const Arc& a, double S_in, int sigma, double theta_start, double v_entry,
                                      ArcProfile* out) const {
  const double beta = p_.dims.wedge_angle;
  const double cg = std::cos(p_.slip_angle), sg = std::sin(p_.slip_angle);
  auto record = [&](double th, double dS, bool sliding) {
    const double S = S_in + dS;
    if (!sliding) {
      out->push(th, S, 0, S / (2.0 * std::sin(beta)), 0, 0);
      return;
    }
    const Contact c = contact(a.radius, S, sliding_speed(dS, v_entry, sigma));
    out->push(th, S, 0, c.qn * a.radius, -c.w * a.radius * cg, -std::fabs(c.w) * a.radius * sg);
  };
  if (out) {
    *out = ArcProfile{};
    out->radius = a.radius;
    out->wrap = a.wrap;
    out->inactive_arc = theta_start;
    if (theta_start > 0) {
      const int n = even_steps(theta_start / a.wrap, p_.steps);
      for (int i = 0; i <= n; ++i) record(theta_start * i / n, 0.0, false);
      out->end_segment();
    }
  }
  const double length = a.wrap - theta_start;
  if (length <= 0) return 0.0;
  const int n = even_steps(length / a.wrap, p_.steps);
  const double h = length / n;
  // The tension change dS is the state, so a tiny entry sliding speed is not lost against S_in.
  auto rate = [&](double dS) {
    const Contact c = contact(a.radius, S_in + dS, sliding_speed(dS, v_entry, sigma));
    return 2.0 * a.radius * c.w * cg;
  };
  double dS = 0.0;
  if (out) record(theta_start, 0.0, true);  // a new segment: the friction switches on here
  for (int i = 0; i < n; ++i) {
    const double k1 = rate(dS), k2 = rate(dS + 0.5 * h * k1), k3 = rate(dS + 0.5 * h * k2), k4 = rate(dS + h * k3);
    dS += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    // A slack belt (S <= 0) or a runaway tension means more than this arc can reach; the value
    // stays finite and grows the earlier it happens, so the shooting can still bracket its root.
    if (!std::isfinite(dS) || S_in + dS <= 0) return sigma * S_in * (2.0 + double(n - i) / n) * (set_valued_ ? 1.0 : 1e6);
    if (out) record(theta_start + (i + 1) * h, dS, true);
  }
  if (out) out->end_segment();
  return dS;
}

double ContinuousBeltModel::reach_with_entry_speed(const Arc& a, double S_in, int sigma, double log_v) const {
  const double r = std::fabs(integrate(a, S_in, sigma, 0.0, sigma * std::exp(log_v), nullptr));
  return std::isfinite(r) ? r : std::numeric_limits<double>::infinity();
}

// Walks up in log(v_e) from a crawl: the reach grows with v_e until the friction law's peak
// (Stribeck) or without bound (viscous). The first crossing of the target is the micro-slip root.
std::optional<double> ContinuousBeltModel::entry_speed_for(const Arc& a, double S_in, int sigma, double target) const {
  auto reach = [&](double lv) { return reach_with_entry_speed(a, S_in, sigma, lv); };
  double lv = std::log(slowest_entry_speed), r = reach(lv);
  // A very steep law (large viscous damping) may overshoot even at a crawl: walk down first.
  while (r >= target && lv > std::log(1e-300)) r = reach(lv -= std::log(1e6));
  double lv_prev = lv, r_prev = 0, lv_prev2 = lv;
  while (r < target) {
    if (r < r_prev) {
      // Past the peak: the peak lies in [lv_prev2, lv]; a root exists only below it.
      const double lv_peak = golden_section_max(reach, lv_prev2, lv, 1e-6);
      if (reach(lv_peak) < target) return std::nullopt;
      return find_root([&](double x) { return reach(x) - target; }, lv_prev2, lv_peak, {1e-13});
    }
    if (lv > std::log(fastest_entry_speed)) return std::nullopt;
    lv_prev2 = lv_prev;
    lv_prev = lv;
    r_prev = r;
    const double jump = r > 0 ? std::log(target / r) : std::log(1e3);
    lv += std::clamp(jump, std::log(2.0), std::log(1e3));
    r = reach(lv);
  }
  if (lv == lv_prev) return lv;
  return find_root([&](double x) { return reach(x) - target; }, lv_prev, r_prev - target, lv, r - target, {1e-13});
}

double ContinuousBeltModel::single_valued_capacity(const Arc& a, double S_in, int sigma) const {
  auto reach = [&](double lv) { return reach_with_entry_speed(a, S_in, sigma, lv); };
  double lv = std::log(slowest_entry_speed), r = reach(lv);
  double lv_prev = lv, lv_prev2 = lv, r_prev = -1;
  while (r >= r_prev && lv <= std::log(fastest_entry_speed)) {
    lv_prev2 = lv_prev;
    lv_prev = lv;
    r_prev = r;
    lv += std::log(4.0);
    r = reach(lv);
  }
  if (r >= r_prev) return r;  // still rising at gross sliding (viscous): the capacity is that reach
  return reach(golden_section_max(reach, lv_prev2, lv, 1e-6));
}

double ContinuousBeltModel::arc_capacity(bool primary, double S_in, int sigma) const {
  const Arc a = arc(primary);
  if (!set_valued_) return single_valued_capacity(a, S_in, sigma);
  return std::fabs(integrate(a, S_in, sigma, 0.0, 0.0, nullptr));
}

std::optional<ArcProfile> ContinuousBeltModel::solve_arc(bool primary, double S_in, double S_out) const {
  const Arc a = arc(primary);
  const double target = std::fabs(S_out - S_in);
  const int sigma = S_out >= S_in ? 1 : -1;
  ArcProfile out;
  if (target <= 1e-14 * std::max(S_in, S_out)) {
    integrate(a, S_in, sigma, a.wrap, 0.0, &out);  // no active arc: constant tension
    return out;
  }
  if (set_valued_) {
    auto reach = [&](double th) { return std::fabs(integrate(a, S_in, sigma, th, 0.0, nullptr)) - target; };
    const double r0 = reach(0.0);
    if (r0 < -1e-12 * target) return std::nullopt;
    const std::optional<double> th = find_root(reach, 0.0, std::max(r0, 0.0), a.wrap, -target, {1e-14});
    if (!th) return std::nullopt;
    integrate(a, S_in, sigma, *th, 0.0, &out);
    return out;
  }
  const std::optional<double> lv = entry_speed_for(a, S_in, sigma, target);
  if (!lv) return std::nullopt;
  integrate(a, S_in, sigma, 0.0, sigma * std::exp(*lv), &out);
  // Without a stick zone, the inactive arc is where the tension has changed by less than 0.1 %
  // of its total change: the part of the wrap that carries no torque.
  out.inactive_arc = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (std::fabs(out.tension[i] - S_in) > 1e-3 * target) break;
    out.inactive_arc = out.theta[i];
  }
  return out;
}

std::optional<VariatorForces> ContinuousBeltModel::assemble(double S_b, double S_a) const {
  std::optional<ArcProfile> prim = solve_arc(true, S_b, S_a);
  if (!prim) return std::nullopt;
  std::optional<ArcProfile> sec = solve_arc(false, S_a, S_b);
  if (!sec) return std::nullopt;
  VariatorForces f;
  f.ratio = path_.ratio;
  f.tension_b = S_b;
  f.tension_a = S_a;
  f.primary = std::move(*prim);
  f.secondary = std::move(*sec);
  finish_forces(f, p_.dims.wedge_angle);
  return f;
}

std::optional<VariatorForces> ContinuousBeltModel::solve(double Tp, double Fs) const {
  if (!(Fs > 0) || !std::isfinite(Tp)) return std::nullopt;
  const double dS = std::fabs(Tp) / path_.Rp;
  const int dir = Tp >= 0 ? 1 : -1;
  // Strand tensions from the slack tension: the driving pulley takes the tight strand in.
  auto strands = [&](double S_low) { return dir > 0 ? std::pair{S_low + dS, S_low} : std::pair{S_low, S_low + dS}; };
  auto secondary_force = [&](double S_low) -> std::optional<double> {
    auto [S_b, S_a] = strands(S_low);
    std::optional<ArcProfile> sec = solve_arc(false, S_a, S_b);
    if (!sec) return std::nullopt;
    return clamping_force(*sec, p_.dims.wedge_angle);
  };
  // Free belt, no torque: one constant-tension solution scaled to Fs.
  if (dS == 0.0) {
    const double per_newton = *secondary_force(1.0);
    return assemble(Fs / per_newton, Fs / per_newton);
  }
  // The clamping force grows with the slack tension, and so does what both pulleys can carry. A
  // level at which the secondary cannot carry dS counts as too low; the root is then either the
  // operating point or the edge of feasibility, which the final check rejects.
  auto residual = [&](double s) { return secondary_force(s).value_or(-1.0) - Fs; };
  double hi = Fs * 2.0 * std::tan(p_.dims.wedge_angle) / path_.wrap_secondary;
  double r_hi = residual(hi);
  for (int i = 0; i < 200 && r_hi < 0; ++i) r_hi = residual(hi *= 2.0);
  // Still above Fs with a slack tension 1e-12 of the estimate: Tp needs more clamping than Fs.
  double lo = hi, r_lo = r_hi;
  for (int i = 0; i < 40 && r_lo >= 0; ++i) r_lo = residual(lo *= 0.5);
  if (r_hi < 0 || r_lo >= 0) return std::nullopt;
  const std::optional<double> S_low = find_root(residual, lo, r_lo, hi, r_hi, {1e-14 * hi});
  if (!S_low) return std::nullopt;
  auto [S_b, S_a] = strands(*S_low);
  std::optional<VariatorForces> f = assemble(S_b, S_a);
  if (!f || std::fabs(f->Fs - Fs) > 1e-9 * Fs) return std::nullopt;
  return f;
}

// With slack tension S_low the driven pulley limits dS to its capacity from S_low; the driving
// pulley, whose entry tension S_low + dS grows with dS, to the root of cap(S_low + dS) = dS.
double ContinuousBeltModel::tension_difference_capacity(double S_low, int dir) const {
  const double driven = arc_capacity(dir < 0, S_low, 1);
  auto drive_margin = [&](double dS) { return arc_capacity(dir > 0, S_low + dS, -1) - dS; };
  if (drive_margin(driven) >= 0) return driven;
  return find_root(drive_margin, 0.0, driven, {1e-13 * driven}).value_or(0.0);
}

double ContinuousBeltModel::torque_capacity(double Fs, int dir) const {
  auto force_at_capacity = [&](double S_low) {
    const double dS = tension_difference_capacity(S_low, dir) * (1.0 - 1e-10);
    const double S_b = dir > 0 ? S_low + dS : S_low, S_a = dir > 0 ? S_low : S_low + dS;
    std::optional<ArcProfile> sec = solve_arc(false, S_a, S_b);
    return sec ? clamping_force(*sec, p_.dims.wedge_angle) : 0.0;
  };
  double hi = Fs * 2.0 * std::tan(p_.dims.wedge_angle) / path_.wrap_secondary;
  double lo = hi;
  for (int i = 0; i < 200 && force_at_capacity(hi) < Fs; ++i) hi *= 2.0;
  for (int i = 0; i < 200 && force_at_capacity(lo) > Fs; ++i) lo *= 0.5;
  const double S_low = find_root([&](double s) { return force_at_capacity(s) - Fs; }, lo, hi, {1e-12 * hi}).value_or(lo);
  // 1e-9 below the edge, so that solve() at the capacity (tau = +-1) stays on the feasible side
  // of the root finders' tolerances.
  return tension_difference_capacity(S_low, dir) * path_.Rp * (1.0 - 1e-9);
}

double ContinuousBeltModel::reference_torque(double Fs, int dir) const {
  if (p_.law.model == FrictionModel::coulomb) return torque_capacity(Fs, dir);
  ContinuousBeltParams coulomb = p_;
  coulomb.law.model = FrictionModel::coulomb;
  return ContinuousBeltModel(coulomb, path_.ratio).torque_capacity(Fs, dir);
}

PsiSolver ContinuousBeltModel::psi_solver() const {
  return {[this](double Tp, double Fs) { return solve(Tp, Fs); },
          [this](double Fs, int dir) { return reference_torque(Fs, dir); }};
}

}  // namespace pushbelt
