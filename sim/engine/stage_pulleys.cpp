// The pulleys: the belt's reaction on each shaft and sheave, the drive and load motors (speed
// PI with torque limit, or a set torque) and the moveable-sheave actuators (force or position).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/engine/stages.hpp"

namespace pushbelt {

double load_ramp(const Model& m, double t) {
  if (m.opt.ramp_time <= 0 || t >= m.opt.ramp_time) return 1.0;
  if (t <= 0) return 0.0;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * t / m.opt.ramp_time));
}

double torque_shock(const PulleyModel& pm, double t) {
  const double u = (t - pm.shock_start) / pm.shock_duration;
  if (pm.shock_factor == 1.0 || u <= 0.0 || u >= 1.0) return 1.0;
  return 1.0 + (pm.shock_factor - 1.0) * 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * u));
}

namespace {

// PI speed control of a shaft with anti-windup: the integral stops while the torque saturates in
// the direction it would grow.
double speed_control(const PulleyModel& pm, PulleyState& ps, double target, double dt) {
  const double error = target - ps.omega;
  const double unclamped = pm.kp * error + pm.ki * (ps.speed_error_integral + error * dt);
  const double torque = std::clamp(unclamped, -pm.torque_limit, pm.torque_limit);
  if (torque == unclamped || (unclamped > pm.torque_limit) != (error > 0)) ps.speed_error_integral += error * dt;
  return torque;
}

// The serial work of the pulley stage (a few dozen operations).
void update_pulleys(const Model& m, Data& d) {
  const double dt = m.opt.dt;
  const double clock = operating_time(m, d);
  const double ramp = load_ramp(m, clock);
  // Belt reactions, summed over the blocks in belt order.
  for (int pi = 0; pi < 2; ++pi) {
    d.pulley[pi].belt_torque = 0;
    d.pulley[pi].axial_force_fixed = 0;
    d.pulley[pi].axial_force_moveable = 0;
  }
  for (const SheaveReaction& r : d.acc.sheave) {
    if (r.pulley < 0) continue;
    PulleyState& ps = d.pulley[r.pulley];
    ps.belt_torque += r.torque;
    ps.axial_force_fixed += r.axial_fixed;
    ps.axial_force_moveable += r.axial_moveable;
  }

  for (int pi = 0; pi < 2; ++pi) {
    const PulleyModel& pm = m.pulley[pi];
    PulleyState& ps = d.pulley[pi];
    // The works of the step are booked by the trapezoid of the torque and the actuator's force
    // on the speeds now, as the contacts' are (contact/step_dissipation.hpp).
    const double torque_before = ps.drive_torque, actuator_before = ps.clamping_force_applied;
    if (pi == secondary && zero_load_phase(m, d)) {
      // Ts = 0 by definition of the zero-load ratio: no motor torque, no damping.
      ps.drive_torque = 0;
      update_zero_load(m, d);
    } else if (pm.shaft_control == ShaftControl::speed) {
      double target = pm.speed_target;
      if (pi == secondary) target = (1.0 - m.opt.slip_target) * held_slip_reference(m, d) * d.pulley[primary].omega;
      ps.drive_torque = speed_control(pm, ps, target, dt);
    } else {
      // The primary drives (+), the secondary load brakes (-); a dynamometer also damps the
      // shaft's speed deviations from their slow mean, without biasing the mean torque.
      ps.drive_torque = (pi == primary ? 1.0 : -1.0) * ramp * torque_shock(pm, clock) * pm.torque_target -
                        pm.load_damping * (ps.omega - ps.mean_speed);
      ps.mean_speed += dt / pm.load_damping_time * (ps.omega - ps.mean_speed);
    }
    const double shaft_power = 0.5 * (torque_before + ps.drive_torque) * ps.omega;
    if (shaft_power >= 0) {
      d.energy.input_work += shaft_power * dt;
    } else {
      d.energy.output_work -= shaft_power * dt;
    }

    if (pm.sheave_control == SheaveControl::force) {
      // The actuator pushes the moveable sheave towards the belt (against its side).
      ps.clamping_force_applied = pi == secondary ? secondary_clamping_force(m, d) : pm.clamping_force;
      d.energy.input_work += 0.5 * (actuator_before + ps.clamping_force_applied) * (-pm.moveable_side() * ps.c_rate) * dt;
      d.energy.dissipated_sheave_damping += pm.sheave_damping * ps.c_rate * ps.c_rate * dt;
    } else {
      // Held in place: the actuator force is whatever the blocks push with.
      ps.clamping_force_applied = pm.moveable_side() * ps.axial_force_moveable;
    }
  }
}

}  // namespace

// Serial: call it from one thread (step.cpp runs it in an `omp single`).
void stage_pulleys(const Model& m, Data& d) { update_pulleys(m, d); }

}  // namespace pushbelt
