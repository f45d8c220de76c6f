#include "pulleys/efficiency_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pushbelt {

double variator_efficiency(double rg, double Tp, double Tloss, double nu) {
  if (!(Tp != 0)) throw std::invalid_argument("efficiency: no input torque, no efficiency");
  return (1.0 - rg * Tloss / Tp) * (1.0 - nu);
}

double torque_loss_from_efficiency(double rg, double Tp, double eta, double nu) {
  if (!(nu < 1)) throw std::invalid_argument("torque loss: slip must be below 1");
  return (1.0 - eta / (1.0 - nu)) * Tp / rg;
}

double torque_loss(const TorqueLossParams& p, double Fs, double wp) { return p.constant + p.per_clamping * Fs + p.per_speed * wp; }

double line_pressure(double Fp, double Fs, double Ap, double As) { return std::max(Fp / Ap, Fs / As); }

double pump_power(const PumpParams& p, double wp, double pl) {
  const double wh = p.speed_ratio * wp;
  return wh * (p.displacement * pl + p.friction_torque);
}

std::string_view safety_strategy_name(SafetyStrategy s) { return s == SafetyStrategy::factor ? "factor" : "torque"; }

std::optional<SafetyStrategy> safety_strategy_from_name(std::string_view name) {
  if (name == "factor") return SafetyStrategy::factor;
  if (name == "torque") return SafetyStrategy::torque;
  return std::nullopt;
}

double required_torque_capacity(SafetyStrategy s, double Sf, double Tsf, double T) {
  return s == SafetyStrategy::factor ? Sf * std::fabs(T) : Tsf + std::fabs(T);
}

double minimum_clamping_force(double T_min, double Rp, double beta, double mu_max) {
  if (!(mu_max > 0) || !(Rp > 0)) throw std::invalid_argument("minimum clamping force: mu_max and Rp must be > 0");
  return T_min * std::cos(beta) / (2.0 * mu_max * Rp);
}

ClampingForces safety_clamping_forces(double F_min, double psi) {
  return {std::max(F_min, psi * F_min), std::max(F_min, F_min / psi)};
}

EfficiencyPoint efficiency_point(double rg, double Tp, double nu, double wp, double Tloss, double P_h) {
  EfficiencyPoint e;
  e.Tp = Tp;
  e.nu = nu;
  e.Tloss = Tloss;
  e.Ts = Tp / rg - Tloss;
  e.eta = variator_efficiency(rg, Tp, Tloss, nu);
  e.pump_power = P_h;
  const double P_in = Tp * wp;
  e.eta_system = e.eta * P_in / (P_in + P_h);
  return e;
}

}  // namespace pushbelt
