// Clamping-force control of the variator (thesis ch. 5 and 7): the safety-factor strategy of
// production CVTs and the gain-scheduled PI slip controller, as pure functions shared by the
// element level (sim/engine/clamping_control.cpp) and the reduced slip dynamics.
//
// The slip plant near a stationary point (thesis 7.2, re-derived in slip_dynamics.hpp) is first
// order once the shaft speed and the ratio are frozen:
//   d(dnu)/dt = a dnu + b dF,   a = -m F0 M_nu,   b = -m mu0 dF0/dF,
//   m = 2 Rs (1/(rg Js) + (1 - nu) rg / Je) / (cos(beta) wp)        (the slip mobility)
// with F0 = min(Fp, Fs), mu0 and M_nu the traction and its slope at the setpoint, and dF0/dF the
// share of a secondary force change that reaches the smaller force (1 when Fs is the smaller, Psi
// when the primary is). a < 0 in micro-slip, a > 0 in macro-slip (the unstable branch).
//
// The actuator is a first-order lag of bandwidth wa, and the controller a PI on the slip error
// e = nu - nu_set (more slip asks for more force): F = Kp e + I, dI/dt = Ki e. The closed loop of
// plant, actuator and PI is third order,
//   s^3 + (wa - a) s^2 + wa (g Kp - a) s + wa g Ki = 0,   g = -b > 0,
// and the two gains place a pair of poles at the natural frequency wc with damping zeta; the
// third pole is then p3 = wa - a - 2 zeta wc (pole placement in place of the thesis's
// maximum-sensitivity synthesis, which needs a numerical optimisation per point; the schedule
// variables are the thesis's: slip, ratio, shaft speed, and the torque through F0).
#pragma once

namespace pushbelt {

// The slip mobility m [1/(N s)] at a point. Pass inv_Je = 0 for a speed-held primary shaft
// (a stiff drive: the primary speed does not respond to the belt torque).
double slip_mobility(double Rs, double rg, double nu, double wp, double inv_Je, double inv_Js, double cos_beta);

struct SlipPlant {
  double a = 0;  // [1/s]
  double b = 0;  // [1/(N s)], < 0
};
// force_share: dF0/dF, the part of a secondary force change that reaches min(Fp, Fs).
SlipPlant slip_plant(double mobility, double F0, double mu0, double M_nu, double force_share);

// What the gain schedule needs of the operating point (measured on the element level).
struct SlipSchedulePoint {
  double Rp = 0, Rs = 0, rg = 0;  // running radii [m] and geometric ratio
  double wp = 0;                  // primary speed [rad/s]
  double cos_beta = 0;
  double inv_Je = 0, inv_Js = 0;  // inverse shaft inertias [1/(kg m^2)]; inv_Je = 0: speed-held primary
  double torque = 0;              // demanded input torque [N m]
  double psi = 1;                 // Fp / Fs
};
// The plant at setpoint nu with traction mu and slope M_nu there, at the force that carries the
// demanded torque, F0 = |T| cos(beta) / (2 mu Rp) within [F_min, F_max] (the torque schedule).
SlipPlant scheduled_plant(const SlipSchedulePoint& p, double nu, double mu, double M_nu, double F_min, double F_max);

struct PiGains {
  double kp = 0;         // [N per unit slip]
  double ki = 0;         // [N per unit slip per s]
  double real_pole = 0;  // p3 [1/s]
  double damping = 0;    // the pair's damping as placed (below zeta where the actuator cannot hold p3)
};

// Gains that place the closed loop's pair at wc [rad/s] with damping zeta, for an actuator of
// bandwidth wa [rad/s]. Where the plant is so unstable that p3 would fall below wa / 4, p3 is held
// there and the pair's damping gives way (reported in `damping`). Where the plant is so fast and
// stable that the pair would need Kp < 0, Kp is 0 and Ki puts the loop's slowest pole at -wc
// (real_pole = wc, damping = 1). Throws std::invalid_argument for b >= 0 or non-positive wc,
// zeta, wa.
PiGains place_slip_poles(const SlipPlant& plant, double wc, double zeta, double wa);

// The linear closed loop's slip response to a setpoint step (plant, actuator and a continuous PI;
// the prediction the element level's step response is held against): rise time from 10 % to
// 90 % of the step, overshoot beyond it as a fraction of the step, and the time after which the
// slip stays within 2 % of it. Integrated with RK4 at a step well inside the fastest pole.
struct StepResponse {
  double rise_time = 0, overshoot = 0, settling_time = 0;  // [s], [-], [s]
};
StepResponse setpoint_step_response(const SlipPlant& plant, const PiGains& g, double wa);

// Safety clamping on the smaller force (thesis 5.2-5.3): F_min = Sf |T| cos(beta) / (2 mu_max Rp),
// and the secondary force that puts it on min(Fp, Fs) = min(Psi, 1) Fs.
double safety_factor_secondary_force(double safety_factor, double torque, double Rp, double cos_beta, double mu_max,
                                     double psi);

// The PI's state and one update over dt with anti-windup (conditional integration: the integral
// holds while the command is clamped and the error would drive it further out).
struct PiState {
  double integral = 0;  // I [N]: the force the integral part asks for
};
double pi_command(const PiGains& g, double error, double dt, double F_min, double F_max, PiState& s);

// First-order actuator lag over dt (exact for a command held over the step).
double actuator_response(double force, double command, double bandwidth, double dt);

}  // namespace pushbelt
