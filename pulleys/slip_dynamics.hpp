// Dynamic variator slip model (thesis 3.2, eqs 3.8-3.25) and its stability (5.6-5.9).
//
// Two shafts (inertias Je with driving torque Te, Js with load torque Td) joined by the variator:
//   Je dwp/dt = Te - Tp                                              (3.8, losses neglected)
//   Js dws/dt = Ts - Td,  Ts = Tp / rg                                (3.9; the thesis's 3.10/3.23
//                                                                      write rg Tp, see DESIGN.md)
//   d(rg)/dt  = kappa wp (ln(Fp/Fs) - ln Psi)                          (3.11, the CMM law)
//   Tp = 2 mu(nu) min(Fp, Fs) Rp(rg) / cos(beta)                      (3.10)
// With ws = (1 - nu) rg wp the slip replaces ws as a state (3.17): states x = [wp, nu, rg], inputs
// u = [Fp, Fs], disturbances w = [Te, Td]:
//   dnu/dt = ((1 - nu)(rg dwp/dt + wp d(rg)/dt) - dws/dt) / (rg wp).
// Psi comes from a belt model at the torque ratio tau = Tp / Tmax(Fs).
//
// Quasi-static eigenvalue (5.7, re-derived without dropping nu0): with wp and rg frozen the slip
// obeys d(dnu)/dt = lambda dnu with
//   lambda = -(2 Rs F0 M_nu / (cos(beta) wp0)) (1/(rg0 Js) + (1 - nu0) rg0 / Je),
// which for nu0 << 1 is the thesis's -2 Rs0 F0 M_nu / (Jt0 cos(beta) wp0), Jt0 = (rg0/Je + 1/(Js rg0))^-1.
// A proportional controller F = F0 + K (nu - nu0) on the smaller clamping force adds mu0 K to
// F0 M_nu (5.8; the printed 5.8 has Rp(rg0) in the denominator where Rs belongs in the numerator),
// so the slip is stable when K mu0 > -F0 M_nu (5.9, with M0 there standing for mu0 at small nu0).
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>

#include "pulleys/shift_models.hpp"
#include "pulleys/traction_curve.hpp"
#include "pulleys/variator_geometry.hpp"

namespace pushbelt {

struct SlipDynamicsParams {
  VariatorDims dims;
  double primary_inertia = 0;    // Je [kg m^2]
  double secondary_inertia = 0;  // Js [kg m^2]
  double shift_gain = 0;         // kappa of 3.11 [-]; 0 freezes the ratio
  TractionCurve traction{{0.02}, {4.0, 0.0}};
  ClampingBalance balance;
};

using SlipState = Eigen::Vector3d;   // [wp, nu, rg]
using SlipInput = Eigen::Vector2d;   // [Fp, Fs]
using SlipDisturbance = Eigen::Vector2d;  // [Te, Td]

// Primary torque of eq 3.10 [N m].
double belt_torque(const SlipDynamicsParams& p, double nu, double rg, double Fp, double Fs);

// Psi at the state (tau from the belt torque at Fs).
double clamping_ratio_at(const SlipDynamicsParams& p, double nu, double rg, double Fp, double Fs);

// dx/dt of 3.21.
SlipState slip_dynamics_rate(const SlipDynamicsParams& p, const SlipState& x, const SlipInput& u, const SlipDisturbance& w);

struct StationaryPoint {
  SlipState x0;
  SlipInput u0;
  SlipDisturbance w0;
  double mu0 = 0, M_nu = 0, psi0 = 0, F0 = 0;  // F0 = min(Fp0, Fs0)
};

// Stationary point (3.22-3.24) at slip nu0, primary speed wp0, ratio rg0 and secondary clamping force
// Fs0: Fp0 = Psi Fs0 (Psi and the torque solved together), Te0 = Tp0, Td0 = Ts0 = Tp0 / rg0.
StationaryPoint stationary_point_at_slip(const SlipDynamicsParams& p, double nu0, double wp0, double rg0, double Fs0);

// The same given the driving torque Te0 instead of the slip: nu0 on the micro-slip branch; nullopt
// (with `why`) when Te0 exceeds what the traction curve carries at Fs0.
std::optional<StationaryPoint> stationary_point_at_torque(const SlipDynamicsParams& p, double Te0, double wp0, double rg0,
                                                          double Fs0, std::string* why = nullptr);

// Linearisation 3.25 by central differences: A0 = df/dx, B0 = df/du, L0 = df/dw at the point.
struct Linearisation {
  Eigen::Matrix3d A;
  Eigen::Matrix<double, 3, 2> B;
  Eigen::Matrix<double, 3, 2> L;
};
Linearisation linearise(const SlipDynamicsParams& p, const StationaryPoint& s);

// Eigenvalues of A0 (complex in general).
Eigen::Vector3cd eigenvalues(const Eigen::Matrix3d& A);

// Closed-form quasi-static slip eigenvalue (5.7 as re-derived above) [1/s].
double quasi_static_slip_eigenvalue(const SlipDynamicsParams& p, const StationaryPoint& s);

// The same with the proportional controller of gain K [N per unit slip] (5.8).
double controlled_slip_eigenvalue(const SlipDynamicsParams& p, const StationaryPoint& s, double K);

// Smallest gain K that makes the slip eigenvalue negative (5.9); 0 where the open loop is stable.
double minimum_stabilising_gain(const StationaryPoint& s);

}  // namespace pushbelt
