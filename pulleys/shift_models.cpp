#include "pulleys/shift_models.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pushbelt {

std::string_view shift_law_name(ShiftLaw law) {
  switch (law) {
    case ShiftLaw::ide: return "ide";
    case ShiftLaw::shafai: return "shafai";
    case ShiftLaw::cmm: return "cmm";
  }
  return "?";
}

std::optional<ShiftLaw> shift_law_from_name(std::string_view name) {
  for (ShiftLaw l : {ShiftLaw::ide, ShiftLaw::shafai, ShiftLaw::cmm}) {
    if (shift_law_name(l) == name) return l;
  }
  return std::nullopt;
}

double ClampingBalance::torque_ratio(double Tp, double Fs, double rg) const {
  const double cap = capacity_per_force(rg, Tp >= 0 ? 1 : -1) * Fs;
  return std::clamp(Tp / cap, -1.0, 1.0);
}

double ide_shift_rate(double kappa, double wp, double Fp, double Fs, double psi) { return wp * kappa * (Fp - psi * Fs); }

double shafai_shift_rate(double damping, const VariatorDims& dims, double rg, double Fp, double Fs, double psi) {
  const double dxp_drg = 2.0 * std::tan(dims.wedge_angle) * radius_derivatives(dims, rg).dRp;
  return (Fp - psi * Fs) / (damping * dxp_drg);
}

double cmm_shift_rate(const ShiftParams& p, double wp, double Fp, double Fs, double psi) {
  const double kappa = p.cmm_gain * std::pow(Fs / p.cmm_reference_force, p.cmm_force_exponent);
  return kappa * wp * (std::log(Fp / Fs) - std::log(psi));
}

double shift_rate(ShiftLaw law, const ShiftParams& p, const VariatorDims& dims, double rg, double Fp, double Fs, double wp,
                  double psi) {
  if (!(Fp > 0) || !(Fs > 0) || !(psi > 0)) throw std::invalid_argument("shift rate: clamping forces and Psi must be > 0");
  switch (law) {
    case ShiftLaw::ide: return ide_shift_rate(p.ide_gain, wp, Fp, Fs, psi);
    case ShiftLaw::shafai: return shafai_shift_rate(p.shafai_damping, dims, rg, Fp, Fs, psi);
    case ShiftLaw::cmm: return cmm_shift_rate(p, wp, Fp, Fs, psi);
  }
  return 0.0;
}

ShiftInput interpolate_schedule(const std::vector<ShiftInput>& s, double t) {
  if (s.empty()) throw std::invalid_argument("shift schedule: no points");
  if (t <= s.front().t) return s.front();
  if (t >= s.back().t) return s.back();
  const auto it = std::upper_bound(s.begin(), s.end(), t, [](double x, const ShiftInput& in) { return x < in.t; });
  const ShiftInput& b = *it;
  const ShiftInput& a = *(it - 1);
  const double f = (t - a.t) / (b.t - a.t);
  auto lerp = [f](double x, double y) { return x + f * (y - x); };
  return {t, lerp(a.Fp, b.Fp), lerp(a.Fs, b.Fs), lerp(a.wp, b.wp), lerp(a.Tp, b.Tp)};
}

std::vector<ShiftSample> integrate_shift(ShiftLaw law, const ShiftParams& p, const VariatorDims& dims,
                                         const ClampingBalance& balance, const std::vector<ShiftInput>& schedule, double rg0,
                                         double t_end, double dt, int output_every) {
  if (!(dt > 0) || !(t_end > 0)) throw std::invalid_argument("shift integration: dt and t_end must be > 0");
  for (std::size_t i = 1; i < schedule.size(); ++i) {
    if (!(schedule[i].t > schedule[i - 1].t)) throw std::invalid_argument("shift schedule: times must increase");
  }
  const RatioRange limits = ratio_limits(dims);
  // The rate at (t, rg), zero where the ratio sits at a stop and the law pushes it further.
  auto sample = [&](double t, double rg) {
    ShiftSample s;
    s.t = t;
    s.rg = rg;
    s.input = interpolate_schedule(schedule, t);
    s.tau = balance.torque_ratio(s.input.Tp, s.input.Fs, rg);
    s.psi = balance.psi(s.tau, rg);
    s.rate = shift_rate(law, p, dims, rg, s.input.Fp, s.input.Fs, s.input.wp, s.psi);
    if ((rg <= limits.min && s.rate < 0) || (rg >= limits.max && s.rate > 0)) {
      s.rate = 0;
      s.at_limit = true;
    }
    return s;
  };
  auto clamp = [&](double rg) { return std::clamp(rg, limits.min, limits.max); };
  std::vector<ShiftSample> out;
  double rg = clamp(rg0);
  const long steps = std::max(1L, long(std::ceil(t_end / dt - 1e-9)));
  const double h = t_end / double(steps);
  out.push_back(sample(0.0, rg));
  for (long i = 0; i < steps; ++i) {
    const double t = i * h;
    const double k1 = sample(t, rg).rate;
    const double k2 = sample(t + 0.5 * h, clamp(rg + 0.5 * h * k1)).rate;
    const double k3 = sample(t + 0.5 * h, clamp(rg + 0.5 * h * k2)).rate;
    const double k4 = sample(t + h, clamp(rg + h * k3)).rate;
    rg = clamp(rg + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
    if ((i + 1) % std::max(1, output_every) == 0 || i + 1 == steps) out.push_back(sample((i + 1) * h, rg));
  }
  return out;
}

}  // namespace pushbelt
