// Shift models of the variator (thesis 2.3.3, eqs 2.50-2.55): the rate of change of the geometric
// ratio rg under clamping forces Fp, Fs at primary speed wp, relative to the clamping force ratio
// Psi at which the variator holds its ratio (2.32).
//   Ide     d(rg)/dt = wp kappa_ide Fs (Fp/Fs - Psi)                                  (2.50)
//   Shafai  c_r dxp/dt = Fs (Fp/Fs - Psi), xp = 2 (Rp - Rmp) tan(beta), so
//           d(rg)/dt = Fs (Fp/Fs - Psi) / (2 c_r tan(beta) dRp/drg)                     (2.52-2.53)
//   CMM     d(rg)/dt = kappa_cmm wp (ln(Fp/Fs) - ln Psi)                              (2.54)
// Shafai's inertia term m_r d2xp/dt2 (2.51) is dropped as the thesis does. The thesis's 2.53
// prints (1 - rg) / (c_r Rs tan(beta)); differentiating 2.3 with B.1 gives the form above, which at
// phi = 0 is (1 + rg) / (2 c_r Rs tan(beta)). The CMM gain may follow the clamping force,
// kappa_cmm = kappa0 (Fs / F_ref)^n, as thesis fig 2.21 suggests (doubling Fs raises the shift speed
// far less than twice); n = 0 is the plain model.
// Taylor expansion (2.55, re-derived): ln(x) - ln(Psi) = (x - Psi)/Psi - (x - Psi)^2 / (2 Psi^2) + ...,
// so CMM is Ide to first order with kappa_ide Fs = kappa_cmm / Psi.
#pragma once

#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "pulleys/variator_geometry.hpp"

namespace pushbelt {

enum class ShiftLaw { ide, shafai, cmm };
std::string_view shift_law_name(ShiftLaw law);
std::optional<ShiftLaw> shift_law_from_name(std::string_view name);

struct ShiftParams {
  double ide_gain = 0;              // kappa_ide [1/N]
  double shafai_damping = 0;        // c_r [N s/m]
  double cmm_gain = 0;              // kappa0 [-]
  double cmm_force_exponent = 0;    // n [-]
  double cmm_reference_force = 1;   // F_ref [N]
};

// What the belt models give the variator-level models: Psi at torque ratio tau and ratio rg, and
// the torque capacity per unit secondary clamping force, Tmax/Fs [m], in direction +1 or -1.
struct ClampingBalance {
  std::function<double(double tau, double rg)> psi;
  std::function<double(double rg, int direction)> capacity_per_force;

  // tau of eq 2.36 for primary torque Tp at clamping force Fs, clamped to [-1, 1].
  double torque_ratio(double Tp, double Fs, double rg) const;
};

// The three laws as d(rg)/dt [1/s]. Fp, Fs > 0, psi > 0.
double ide_shift_rate(double kappa, double wp, double Fp, double Fs, double psi);
double shafai_shift_rate(double damping, const VariatorDims& dims, double rg, double Fp, double Fs, double psi);
double cmm_shift_rate(const ShiftParams& p, double wp, double Fp, double Fs, double psi);
double shift_rate(ShiftLaw law, const ShiftParams& p, const VariatorDims& dims, double rg, double Fp, double Fs, double wp,
                  double psi);

// One point of a schedule: the inputs at time t, linear in between.
struct ShiftInput {
  double t = 0;
  double Fp = 0, Fs = 0;  // [N]
  double wp = 0;          // [rad/s]
  double Tp = 0;          // [N m], sets tau and so Psi
};

struct ShiftSample {
  double t = 0, rg = 0, rate = 0;
  ShiftInput input;
  double tau = 0, psi = 0;
  bool at_limit = false;  // rg held at the end of its range (the sheave at its stop)
};

// The schedule's inputs at time t (held constant outside it). The schedule must be sorted in t.
ShiftInput interpolate_schedule(const std::vector<ShiftInput>& schedule, double t);

// rg(t) from rg0 over [0, t_end] with classical Runge-Kutta steps of dt, rg held within the ratio
// limits of `dims` (a sheave at its stop).
// Psi follows the torque ratio at each instant. Samples every `output_every` steps and at the end.
std::vector<ShiftSample> integrate_shift(ShiftLaw law, const ShiftParams& p, const VariatorDims& dims,
                                         const ClampingBalance& balance, const std::vector<ShiftInput>& schedule, double rg0,
                                         double t_end, double dt, int output_every = 1);

}  // namespace pushbelt
