#include "pulleys/slip_control.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pushbelt {

double slip_mobility(double Rs, double rg, double nu, double wp, double inv_Je, double inv_Js, double cos_beta) {
  if (!(Rs > 0) || !(rg > 0) || !(wp > 0) || !(cos_beta > 0)) throw std::invalid_argument("slip mobility: Rs, rg, wp and cos(beta) must be > 0");
  return 2.0 * Rs * (inv_Js / rg + (1.0 - nu) * rg * inv_Je) / (cos_beta * wp);
}

SlipPlant slip_plant(double mobility, double F0, double mu0, double M_nu, double force_share) {
  return {-mobility * F0 * M_nu, -mobility * mu0 * force_share};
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
