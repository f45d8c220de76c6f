// GCC 12 reports a false maybe-uninitialized inside Eigen's AVX-512 kernels for 3x3 matrices.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "pulleys/slip_dynamics.hpp"

#include "pulleys/slip_control.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pushbelt {

double belt_torque(const SlipDynamicsParams& p, double nu, double rg, double Fp, double Fs) {
  const double Rp = belt_path_for_ratio(p.dims, rg).Rp;
  return 2.0 * p.traction.mu(nu) * std::min(Fp, Fs) * Rp / std::cos(p.dims.wedge_angle);
}

double clamping_ratio_at(const SlipDynamicsParams& p, double nu, double rg, double Fp, double Fs) {
  const double tau = p.balance.torque_ratio(belt_torque(p, nu, rg, Fp, Fs), Fs, rg);
  return p.balance.psi(tau, rg);
}

SlipState slip_dynamics_rate(const SlipDynamicsParams& p, const SlipState& x, const SlipInput& u, const SlipDisturbance& w) {
  const double wp = x[0], nu = x[1], rg = x[2];
  const double Fp = u[0], Fs = u[1];
  const double Tp = belt_torque(p, nu, rg, Fp, Fs);
  const double Ts = Tp / rg;
  const double dwp = (w[0] - Tp) / p.primary_inertia;
  const double dws = (Ts - w[1]) / p.secondary_inertia;
  double drg = 0.0;
  if (p.shift_gain != 0.0) drg = p.shift_gain * wp * (std::log(Fp / Fs) - std::log(clamping_ratio_at(p, nu, rg, Fp, Fs)));
  const double dnu = ((1.0 - nu) * (rg * dwp + wp * drg) - dws) / (rg * wp);
  return {dwp, dnu, drg};
}

// Psi depends on the torque, and the torque on Psi through min(Fp, Fs) when Psi < 1: a fixed point
// that converges in a few steps because Psi changes slowly with tau.
StationaryPoint stationary_point_at_slip(const SlipDynamicsParams& p, double nu0, double wp0, double rg0, double Fs0) {
  if (!(Fs0 > 0) || !(wp0 > 0)) throw std::invalid_argument("stationary point: Fs and wp must be > 0");
  StationaryPoint s;
  double psi = 1.0;
  for (int i = 0; i < 100; ++i) {
    const double next = clamping_ratio_at(p, nu0, rg0, psi * Fs0, Fs0);
    const bool done = std::fabs(next - psi) <= 1e-14 * next;
    psi = next;
    if (done) break;
  }
  s.psi0 = psi;
  s.u0 = {psi * Fs0, Fs0};
  s.F0 = std::min(s.u0[0], s.u0[1]);
  const double Tp0 = belt_torque(p, nu0, rg0, s.u0[0], s.u0[1]);
  s.x0 = {wp0, nu0, rg0};
  s.w0 = {Tp0, Tp0 / rg0};
  s.mu0 = p.traction.mu(nu0);
  s.M_nu = p.traction.slope(nu0);
  return s;
}

std::optional<StationaryPoint> stationary_point_at_torque(const SlipDynamicsParams& p, double Te0, double wp0, double rg0,
                                                          double Fs0, std::string* why) {
  // The slip grows with the torque on the micro-slip branch; walk it by bisection on nu in
  // [0, peak slip], each trial a stationary point at that slip.
  const double nu_peak = p.traction.peak_slip();
  auto torque_at = [&](double nu) { return stationary_point_at_slip(p, nu, wp0, rg0, Fs0).w0[0]; };
  const double T_peak = torque_at(nu_peak);
  if (std::fabs(Te0) > std::fabs(T_peak)) {
    if (why) *why = "the torque exceeds the largest the traction curve carries at this clamping force (" + std::to_string(T_peak) + " N m)";
    return std::nullopt;
  }
  double lo = 0, hi = Te0 >= 0 ? nu_peak : -nu_peak;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::fabs(torque_at(mid)) < std::fabs(Te0) ? lo : hi) = mid;
  }
  return stationary_point_at_slip(p, 0.5 * (lo + hi), wp0, rg0, Fs0);
}

// Central differences with steps scaled to each variable; the piecewise-linear traction is smooth
// within a piece, which a step of 1e-7 in slip stays inside except at a knee.
Linearisation linearise(const SlipDynamicsParams& p, const StationaryPoint& s) {
  Linearisation lin;
  auto f = [&](const SlipState& x, const SlipInput& u, const SlipDisturbance& w) { return slip_dynamics_rate(p, x, u, w); };
  const Eigen::Vector3d hx(1e-6 * std::max(1.0, std::fabs(s.x0[0])), 1e-8, 1e-7);
  for (int j = 0; j < 3; ++j) {
    SlipState a = s.x0, b = s.x0;
    a[j] += hx[j];
    b[j] -= hx[j];
    lin.A.col(j) = (f(a, s.u0, s.w0) - f(b, s.u0, s.w0)) / (2.0 * hx[j]);
  }
  for (int j = 0; j < 2; ++j) {
    const double hu = 1e-6 * std::max(1.0, std::fabs(s.u0[j]));
    SlipInput a = s.u0, b = s.u0;
    a[j] += hu;
    b[j] -= hu;
    lin.B.col(j) = (f(s.x0, a, s.w0) - f(s.x0, b, s.w0)) / (2.0 * hu);
    const double hw = 1e-6 * std::max(1.0, std::fabs(s.w0[j]));
    SlipDisturbance c = s.w0, d = s.w0;
    c[j] += hw;
    d[j] -= hw;
    lin.L.col(j) = (f(s.x0, s.u0, c) - f(s.x0, s.u0, d)) / (2.0 * hw);
  }
  return lin;
}

Eigen::Vector3cd eigenvalues(const Eigen::Matrix3d& A) { return Eigen::EigenSolver<Eigen::Matrix3d>(A, false).eigenvalues(); }

namespace {

// How fast a torque change moves the slip at the point (pulleys/slip_control.hpp).
double mobility_at(const SlipDynamicsParams& p, const StationaryPoint& s) {
  const double wp = s.x0[0], nu = s.x0[1], rg = s.x0[2];
  const double Rs = belt_path_for_ratio(p.dims, rg).Rs;
  return slip_mobility(Rs, rg, nu, wp, 1.0 / p.primary_inertia, 1.0 / p.secondary_inertia, std::cos(p.dims.wedge_angle));
}

}  // namespace

double quasi_static_slip_eigenvalue(const SlipDynamicsParams& p, const StationaryPoint& s) {
  return -mobility_at(p, s) * s.F0 * s.M_nu;
}

double controlled_slip_eigenvalue(const SlipDynamicsParams& p, const StationaryPoint& s, double K) {
  return -mobility_at(p, s) * (s.F0 * s.M_nu + s.mu0 * K);
}

double minimum_stabilising_gain(const StationaryPoint& s) {
  if (s.M_nu > 0) return 0.0;
  return -s.F0 * s.M_nu / s.mu0;
}

}  // namespace pushbelt
