// The clamping controller of the secondary sheave (control.* keys, docs/control.md): what a
// transmission control unit does with the sensors a test rig has, the shaft speeds and the primary
// sheave position. It samples at control.sample_time, the actuator follows its command with a
// first-order lag every step, and before the load ramp ends the scenario's force holds.
#include <algorithm>
#include <cmath>

#include "pulleys/slip_control.hpp"
#include "sim/engine/measurement.hpp"
#include "sim/engine/stages.hpp"

namespace pushbelt {
namespace {

struct Reading {
  BeltPath path;
  double slip = 0, psi = 1, wp = 0;
};

// The sensors: slip from the shaft speeds and the geometric ratio of the primary sheave position
// (the thesis's estimator, eq 3.3; with a zero-load phase its rs0, eq 3.28), Psi from the belt's
// axial forces on the two moveable sheaves.
Reading read_sensors(const Model& m, const Data& d) {
  Reading r;
  r.path = measured_path(m, d);
  r.wp = d.pulley[primary].omega;
  const double ws = d.pulley[secondary].omega;
  // rg, or rs0 once a zero-load phase has measured it (the thesis's estimate of rg, eq 3.27).
  const double rs0 = zero_load_ratio(m, d);
  const double reference = rs0 > 0 ? rs0 : r.path.ratio;
  if (reference > 0 && r.wp != 0) r.slip = 1.0 - ws / (r.wp * reference);
  const double Fp = m.pulley[primary].moveable_side() * d.pulley[primary].axial_force_moveable;
  const double Fs = m.pulley[secondary].moveable_side() * d.pulley[secondary].axial_force_moveable;
  if (Fp > 0 && Fs > 0) r.psi = Fp / Fs;
  return r;
}

// The gains at this sample from the reduced slip dynamics linearised where the loop should be:
// the setpoint's traction and design slope, the measured ratio and shaft speed, and the force the
// demanded torque needs there (the torque schedule). A speed-held primary does not answer the belt
// torque.
PiGains scheduled_gains(const Model& m, const ClampingControlModel::SlipTarget& set, const Reading& r, double psi) {
  const ClampingControlModel& c = m.control;
  const PulleyModel& pp = m.pulley[primary];
  const PulleyModel& ps = m.pulley[secondary];
  SlipSchedulePoint at;
  at.Rp = r.path.Rp;
  at.Rs = r.path.Rs;
  at.rg = r.path.ratio;
  at.wp = r.wp;
  at.cos_beta = ps.cos_beta;
  at.inv_Je = pp.shaft_control == ShaftControl::speed ? 0.0 : 1.0 / pp.shaft_inertia;
  at.inv_Js = 1.0 / ps.shaft_inertia;
  at.torque = c.demanded_torque;
  at.psi = psi;
  const SlipPlant plant = scheduled_plant(at, set.slip, set.mu, set.design_slope, c.min_force, c.max_force);
  return place_slip_poles(plant, c.closed_loop_bandwidth, c.damping_ratio, c.actuator_bandwidth);
}

// One sample of the controller: filter the readings, then the new command.
void sample_controller(const Model& m, Data& d) {
  const ClampingControlModel& c = m.control;
  ClampingControlState& s = d.control;
  const Reading r = read_sensors(m, d);
  const double keep = c.filter_time > 0 ? std::exp(-c.sample_time / c.filter_time) : 0.0;
  s.slip = keep * s.slip + (1.0 - keep) * r.slip;
  s.psi = keep * s.psi + (1.0 - keep) * r.psi;
  double command = s.command;
  if (c.mode == ClampingMode::safety_factor) {
    // Eqs 5.1 and 5.2 together: the capacity S_f |T| + T_sf on the smaller force (5.3).
    const double capacity = c.safety_factor * std::fabs(c.demanded_torque) + c.safety_torque;
    command = safety_factor_secondary_force(1.0, capacity, r.path.Rp, m.pulley[secondary].cos_beta, c.mu_max, s.psi);
  } else if (c.mode == ClampingMode::slip) {
    const ClampingControlModel::SlipTarget& set = c.target(operating_time(m, d));
    const PiGains g = scheduled_gains(m, set, r, s.psi);
    s.kp = g.kp;
    s.ki = g.ki;
    PiState pi{s.integral};
    command = pi_command(g, s.slip - set.slip, c.sample_time, c.min_force, c.max_force, pi);
    s.integral = pi.integral;
  }
  s.command = std::clamp(command, c.min_force, c.max_force);
}

}  // namespace

double secondary_clamping_force(const Model& m, Data& d) {
  const ClampingControlModel& c = m.control;
  const PulleyModel& pm = m.pulley[secondary];
  ClampingControlState& s = d.control;
  // The zero-load phase's first stage measures rs0 at its second force.
  if (zero_load_at_second_force(m, d)) return m.opt.zero_load_second_force;
  if (c.mode == ClampingMode::fixed) return pm.clamping_force;
  if (s.engaged == 0) {
    if (operating_time(m, d) < c.start_time) return pm.clamping_force;
    // Bumpless take-over: the actuator and the integral start from the force that holds now, the
    // filters from the readings of now.
    const Reading r = read_sensors(m, d);
    s.engaged = 1;
    s.next_sample = d.time;
    s.force = s.command = s.integral = pm.clamping_force;
    s.slip = r.slip;
    s.psi = r.psi;
  }
  if (d.time >= s.next_sample) {
    sample_controller(m, d);
    s.next_sample += c.sample_time;
  }
  s.force = actuator_response(s.force, s.command, c.actuator_bandwidth, m.opt.dt);
  return s.force;
}

}  // namespace pushbelt
