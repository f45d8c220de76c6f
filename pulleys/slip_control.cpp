// GCC 12 reports a false maybe-uninitialized inside Eigen's AVX-512 kernels for 3x3 matrices.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "pulleys/slip_control.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pushbelt {

double slip_mobility(double Rs, double rg, double nu, double wp, double inv_Je, double inv_Js, double cos_beta) {
  if (!(Rs > 0) || !(rg > 0) || !(wp > 0) || !(cos_beta > 0)) throw std::invalid_argument("slip mobility: Rs, rg, wp and cos(beta) must be > 0");
  return 2.0 * Rs * (inv_Js / rg + (1.0 - nu) * rg * inv_Je) / (cos_beta * wp);
}

SlipPlant slip_plant(double mobility, double F0, double mu0, double M_nu, double force_share) {
  return {-mobility * F0 * M_nu, -mobility * mu0 * force_share};
}

SlipPlant scheduled_plant(const SlipSchedulePoint& p, double nu, double mu, double M_nu, double F_min, double F_max) {
  if (!(mu > 0) || !(p.Rp > 0)) throw std::invalid_argument("slip schedule: mu and Rp must be > 0");
  const double F0 = std::clamp(std::fabs(p.torque) * p.cos_beta / (2.0 * mu * p.Rp), F_min, F_max);
  const double m = slip_mobility(p.Rs, p.rg, nu, std::max(std::fabs(p.wp), 1.0), p.inv_Je, p.inv_Js, p.cos_beta);
  return slip_plant(m, F0, mu, M_nu, std::min(p.psi, 1.0));
}

PiGains place_slip_poles(const SlipPlant& plant, double wc, double zeta, double wa) {
  if (!(plant.b < 0)) throw std::invalid_argument("slip PI: the plant must lose slip with more force (b < 0)");
  if (!(wc > 0) || !(zeta > 0) || !(wa > 0)) throw std::invalid_argument("slip PI: wc, zeta and wa must be > 0");
  const double g = -plant.b, a = plant.a;
  PiGains k;
  // The s^2 coefficient wa - a is the poles' sum and no gain moves it: an actuator too slow for
  // an unstable plant leaves the pair less damping (never a real pole slower than wa / 4).
  k.real_pole = wa - a - 2.0 * zeta * wc;
  k.damping = zeta;
  if (k.real_pole < 0.25 * wa) {
    k.real_pole = 0.25 * wa;
    k.damping = std::max(0.0, (wa - a - k.real_pole) / (2.0 * wc));
  }
  const double p3 = k.real_pole, z = k.damping;
  // (s + p3)(s^2 + 2 z wc s + wc^2) against s^3 + (wa - a) s^2 + wa (g Kp - a) s + wa g Ki.
  k.kp = ((2.0 * z * wc * p3 + wc * wc) / wa + a) / g;
  k.ki = p3 * wc * wc / (wa * g);
  // A fast stable plant (deep micro-slip: wa |a| above the placed s coefficient) would need a
  // negative proportional part, which feeds the slip back the wrong way on a plant that is not
  // the model. Without it the integral alone puts a real pole at -wc, the loop's slowest: the
  // cubic vanishes at s = -wc for wa g Ki = wc (wc^2 - (wa - a) wc - wa a).
  if (k.kp < 0) {
    const double c0 = wc * (wc * wc - (wa - a) * wc - wa * a);
    if (c0 > 0) {
      k.kp = 0;
      k.ki = c0 / (wa * g);
      k.real_pole = wc;
      k.damping = 1;
    } else {
      k.kp = 0;  // a small zeta asked of a fast plant: keep the pair's integral gain
    }
  }
  return k;
}

StepResponse setpoint_step_response(const SlipPlant& plant, const PiGains& g, double wa) {
  // x = [dnu, F, I] for a unit step of the setpoint r: the error is dnu - 1.
  const auto rate = [&](const std::array<double, 3>& x) -> std::array<double, 3> {
    const double e = x[0] - 1.0;
    return {plant.a * x[0] + plant.b * x[1], wa * (g.kp * e + x[2] - x[1]), g.ki * e};
  };
  // The time scales from the closed loop's poles: a step well inside the fastest, a run over
  // many time constants of the slowest.
  Eigen::Matrix3d M;
  M << plant.a, plant.b, 0.0, wa * g.kp, -wa, wa, g.ki, 0.0, 0.0;
  const Eigen::Vector3cd poles = Eigen::EigenSolver<Eigen::Matrix3d>(M, false).eigenvalues();
  double fastest = 0, slowest = std::numeric_limits<double>::infinity();
  for (const auto& p : poles) {
    fastest = std::max(fastest, std::abs(p));
    slowest = std::min(slowest, -p.real());
  }
  StepResponse r;
  if (!(slowest > 0)) {  // an unstable or undamped loop has no step response to report
    r.rise_time = r.settling_time = std::numeric_limits<double>::infinity();
    return r;
  }
  const double dt = 0.002 / fastest, duration = 15.0 / slowest;
  std::array<double, 3> x{0, 0, 0};
  double t = 0, t10 = -1, t90 = -1, peak = 0, previous = 0;
  const long steps = std::min(long(duration / dt), 50'000'000L);
  for (long k = 0; k < steps; ++k) {
    const auto k1 = rate(x);
    std::array<double, 3> y;
    for (int i = 0; i < 3; ++i) y[i] = x[i] + 0.5 * dt * k1[i];
    const auto k2 = rate(y);
    for (int i = 0; i < 3; ++i) y[i] = x[i] + 0.5 * dt * k2[i];
    const auto k3 = rate(y);
    for (int i = 0; i < 3; ++i) y[i] = x[i] + dt * k3[i];
    const auto k4 = rate(y);
    for (int i = 0; i < 3; ++i) x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    t += dt;
    // Crossings interpolated within the step.
    const auto crossing = [&](double level) { return t - dt * (x[0] - level) / (x[0] - previous); };
    if (t10 < 0 && x[0] >= 0.1) t10 = crossing(0.1);
    if (t90 < 0 && x[0] >= 0.9) t90 = crossing(0.9);
    previous = x[0];
    peak = std::max(peak, x[0]);
    if (std::fabs(x[0] - 1.0) > 0.02) r.settling_time = t;
  }
  r.rise_time = t10 >= 0 && t90 >= 0 ? t90 - t10 : std::numeric_limits<double>::infinity();
  r.overshoot = std::max(0.0, peak - 1.0);
  return r;
}

double safety_factor_secondary_force(double safety_factor, double torque, double Rp, double cos_beta, double mu_max,
                                     double psi) {
  if (!(Rp > 0) || !(mu_max > 0) || !(psi > 0)) throw std::invalid_argument("safety clamping: Rp, mu_max and Psi must be > 0");
  const double F_min = safety_factor * std::fabs(torque) * cos_beta / (2.0 * mu_max * Rp);
  return F_min / std::min(psi, 1.0);
}

double pi_command(const PiGains& g, double error, double dt, double F_min, double F_max, PiState& s) {
  const double grown = s.integral + g.ki * error * dt;
  const double unclamped = g.kp * error + grown;
  const double command = std::clamp(unclamped, F_min, F_max);
  const bool pushing_out = (unclamped > F_max && error > 0) || (unclamped < F_min && error < 0);
  if (!pushing_out) s.integral = grown;
  return command;
}

double actuator_response(double force, double command, double bandwidth, double dt) {
  return command + (force - command) * std::exp(-bandwidth * dt);
}

}  // namespace pushbelt
