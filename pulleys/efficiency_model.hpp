// Variator efficiency from a torque loss and the slip (thesis 4.1, eqs 4.1-4.6), the hydraulic pump
// loss (4.5) and the safety-factor clamping strategy (5.1-5.5).
//
//   eta = Ts ws / (Tp wp)                                          (4.1)
//   Ts = Tp / rg - Tloss,  ws = (1 - nu) rg wp                     (4.2, 4.3 with nu of 3.3)
//   eta = (1 - rg Tloss / Tp)(1 - nu)                              (4.4)
//   Tloss = (1 - eta / (1 - nu)) Tp / rg                           (4.6; the thesis prints it without
//                                                                   the 1/rg, which 4.4 needs)
//   pump    P_h = w_h (c_fl p_l + T_fr)                            (4.5; the printed "+ T_fr" adds a
//                                                                   torque to a power: T_fr turns at w_h)
//   safety  T_min = T_sf + |T| (5.1)  or  T_min = S_f |T| (5.2)
//           F_min = T_min cos(beta) / (2 mu_max Rp)                (5.3 from 3.1; the printed
//                                                                   "T_min Rp cos(beta) / (2 mu_max)" is not a force)
//           Fp = max(F_min, Psi F_min),  Fs = max(F_min, F_min / Psi)   (5.4, 5.5)
// The torque loss model is the thesis's finding of fig 4.4: independent of slip, growing with the
// clamping force and the speed: Tloss = T_0 + c_F Fs + c_w wp (coefficients fitted per variator).
#pragma once

#include <optional>
#include <string_view>

namespace pushbelt {

// Efficiency of eq 4.4 and its inverse 4.6.
double variator_efficiency(double rg, double Tp, double Tloss, double nu);
double torque_loss_from_efficiency(double rg, double Tp, double eta, double nu);

struct TorqueLossParams {
  double constant = 0;         // T_0 [N m]
  double per_clamping = 0;     // c_F [N m / N]
  double per_speed = 0;        // c_w [N m s / rad]
};
double torque_loss(const TorqueLossParams& p, double Fs, double wp);

struct PumpParams {
  double displacement = 0;     // c_fl, flow per radian of the pump shaft [m^3/rad]
  double friction_torque = 0;  // T_fr [N m]
  double speed_ratio = 1;      // w_h / wp [-]
};
// Line pressure [Pa]: the larger of the two cylinder pressures the pump must supply.
double line_pressure(double Fp, double Fs, double primary_area, double secondary_area);
double pump_power(const PumpParams& p, double wp, double line_pressure);  // [W]

enum class SafetyStrategy { factor, torque };
std::string_view safety_strategy_name(SafetyStrategy s);
std::optional<SafetyStrategy> safety_strategy_from_name(std::string_view name);

// Torque capacity the strategy asks for at input torque T (5.1 or 5.2) [N m].
double required_torque_capacity(SafetyStrategy s, double safety_factor, double safety_torque, double T);
// Smallest clamping force for torque capacity T_min (5.3) [N].
double minimum_clamping_force(double T_min, double Rp, double wedge_angle, double mu_max);

struct ClampingForces {
  double Fp = 0, Fs = 0;
};
// Clamping forces of the strategy (5.4, 5.5): the smaller one is F_min, their ratio Psi.
ClampingForces safety_clamping_forces(double F_min, double psi);

// The efficiency account of one operating point.
struct EfficiencyPoint {
  double Tp = 0, Ts = 0, Tloss = 0;
  double nu = 0, eta = 0;
  double pump_power = 0;   // [W]
  double eta_system = 0;   // Ts ws / (Tp wp + P_h): the pump's power counted as input
};
EfficiencyPoint efficiency_point(double rg, double Tp, double nu, double wp, double Tloss, double pump_power_w);

}  // namespace pushbelt
