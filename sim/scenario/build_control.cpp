// The clamping controller of the Model (control.* keys): the choices checked against the operating
// mode they need, the traction at the setpoint from the reduced traction curve, and the check that
// the actuator is fast enough for the closed loop asked of it.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "belt/belt_path.hpp"
#include "pulleys/slip_control.hpp"
#include "sim/core/input_error.hpp"
#include "sim/core/number_text.hpp"
#include "sim/scenario/build_model.hpp"
#include "sim/scenario/reduced_scenario.hpp"

namespace pushbelt {
namespace {

ClampingMode clamping_mode(const std::string& name) {
  if (name == "safety-factor") return ClampingMode::safety_factor;
  if (name == "slip") return ClampingMode::slip;
  return ClampingMode::fixed;  // the schema admits only the three names
}

}  // namespace

SlipSchedulePoint slip_schedule_point(const Scenario& s) {
  const BeltPath path = belt_path_for_ratio(s.variator_dims(), s.operation.ratio);
  SlipSchedulePoint p;
  p.Rp = path.Rp;
  p.Rs = path.Rs;
  p.rg = path.ratio;
  p.wp = s.operation.primary_speed;
  p.cos_beta = std::cos(s.variator.wedge_angle);
  p.inv_Je = s.operation.primary_drive == "speed" ? 0.0 : 1.0 / s.variator.primary.shaft_inertia;
  p.inv_Js = 1.0 / s.variator.secondary.shaft_inertia;
  p.torque = s.operation.primary_torque;
  return p;
}

SlipControlDesign slip_control_design(const Scenario& s, double nu, const std::optional<TractionAt>& plant) {
  const TractionCurve curve = traction_curve(s);
  const Scenario::Control& c = s.control;
  SlipControlDesign d;
  d.setpoint = nu;
  d.mu = curve.mu(nu);
  if (!(nu > 0 && d.mu > 0)) throw std::invalid_argument("slip " + short_number(nu) + " carries no torque on the traction curve");
  d.slope = curve.slope(nu);
  d.design_slope = std::min(d.slope, curve.slope(1.0));
  const SlipSchedulePoint at = slip_schedule_point(s);
  const double two_pi = 2.0 * std::numbers::pi;
  const double wa = two_pi * c.actuator_bandwidth, wc = two_pi * c.slip_closed_loop_bandwidth;
  d.designed = scheduled_plant(at, nu, d.mu, d.design_slope, c.minimum_clamping_force, c.maximum_clamping_force);
  const TractionAt predicted_on = plant.value_or(TractionAt{d.mu, d.slope});
  d.on_curve = scheduled_plant(at, nu, predicted_on.mu, predicted_on.slope, c.minimum_clamping_force, c.maximum_clamping_force);
  d.gains = place_slip_poles(d.designed, wc, c.slip_damping_ratio, wa);
  d.response = setpoint_step_response(d.on_curve, d.gains, wa);
  return d;
}

MinimumForceTorques minimum_force_torques(const Scenario& s, double psi) {
  if (!(psi > 0)) throw std::invalid_argument("minimum_force_torques: Psi must be > 0");
  const Scenario::Control& c = s.control;
  const TractionCurve curve = traction_curve(s);
  const SlipSchedulePoint at = slip_schedule_point(s);
  // The belt torque one unit of traction coefficient carries at the minimum force.
  const double per_mu = 2.0 * at.Rp * c.minimum_clamping_force * std::min(psi, 1.0) / at.cos_beta;
  MinimumForceTorques t;
  t.safety = c.safety_factor > 0 ? std::max(0.0, (curve.peak_mu() * per_mu - c.safety_torque) / c.safety_factor) : 0.0;
  t.slip = std::max(0.0, curve.mu(c.slip_setpoint)) * per_mu;
  return t;
}

void build_clamping_control(const Scenario& s, Model& m) {
  const Scenario::Control& c = s.control;
  ClampingControlModel& k = m.control;
  k.mode = clamping_mode(c.clamping);
  const double two_pi = 2.0 * std::numbers::pi;
  k.start_time = s.simulation.ramp_time;
  k.sample_time = c.sample_time;
  k.actuator_bandwidth = two_pi * c.actuator_bandwidth;
  k.min_force = c.minimum_clamping_force;
  k.max_force = c.maximum_clamping_force;
  k.demanded_torque = s.operation.primary_torque;
  k.safety_factor = c.safety_factor;
  k.safety_torque = c.safety_torque;
  k.closed_loop_bandwidth = two_pi * c.slip_closed_loop_bandwidth;
  k.damping_ratio = c.slip_damping_ratio;
  k.filter_time = c.slip_filter_time;
  const TractionCurve curve = traction_curve(s);
  k.mu_max = curve.peak_mu();
  // Whichever side of the traction peak the belt puts the setpoint (the element level's curve is
  // not the reduced one), the gains must hold it: they are designed for the worse slope, as thesis
  // 7.2 takes the worst-case values over its operating points.
  const double falling = curve.slope(1.0);
  const auto target = [&](double nu) {
    return ClampingControlModel::SlipTarget{nu, curve.mu(nu), std::min(curve.slope(nu), falling)};
  };
  k.before_step = target(c.slip_setpoint);
  k.after_step = target(c.slip_setpoint + c.slip_step);
  k.step_time = c.slip_step == 0 ? std::numeric_limits<double>::infinity() : c.slip_step_time;
  if (k.mode == ClampingMode::fixed) return;

  // A controller acts through a force-controlled secondary sheave; the slip loop also needs a slip
  // that is free to move (a torque load) on a shaft turning forwards.
  const std::string why = "control.clamping '" + c.clamping + "' ";
  if (s.operation.secondary_sheave != "force")
    throw InputError(s.source, 0, "operation.secondary_sheave", why + "acts on the secondary force", "force");
  if (!(c.maximum_clamping_force > c.minimum_clamping_force))
    throw InputError(s.source, 0, "control.maximum_clamping_force", short_number(c.maximum_clamping_force) + " N is not above the minimum",
                     "value > control.minimum_clamping_force = " + short_number(c.minimum_clamping_force) + " N");
  if (k.mode != ClampingMode::slip) return;
  if (s.operation.secondary_load != "torque")
    throw InputError(s.source, 0, "operation.secondary_load", why + "needs the slip free to move", "torque");
  if (!(s.operation.primary_speed > 0))
    throw InputError(s.source, 0, "operation.primary_speed", why + "schedules its gains on a forward-turning primary", "value > 0 rad/s");
  if (!(k.before_step.mu > 0))
    throw InputError(s.source, 0, "control.slip.setpoint", "the traction curve (reduced.traction) carries no torque at " + short_number(c.slip_setpoint),
                     "a slip where mu_eff > 0");
  const double after = k.after_step.slip;
  if (!(after > 0 && after < 0.2 && k.after_step.mu > 0))
    throw InputError(s.source, 0, "control.slip.step", "the setpoint after the step, " + short_number(after) + ", is not a slip the loop can hold",
                     "0 < setpoint + step < 0.2 where mu_eff > 0");
  // With a stable plant the placed real pole is wa - a - 2 zeta wc > wa - 2 zeta wc: keep it
  // above a quarter of the actuator's bandwidth (pulleys/slip_control.hpp).
  const double need = 2.0 * c.slip_damping_ratio * c.slip_closed_loop_bandwidth;
  if (need > 0.75 * c.actuator_bandwidth)
    throw InputError(s.source, 0, "control.slip.closed_loop_bandwidth",
                     short_number(c.slip_closed_loop_bandwidth) + " Hz is too fast for an actuator of " + short_number(c.actuator_bandwidth) + " Hz",
                     "2 damping_ratio closed_loop_bandwidth <= 0.75 actuator_bandwidth, so value <= " +
                         short_number(0.75 * c.actuator_bandwidth / (2.0 * c.slip_damping_ratio)) + " Hz");
  // On the falling branch the open loop runs away at a = m F0 |M_nu|; the actuator must be fast
  // enough to place the loop there at the scenario's operating point (pulleys/slip_control.hpp).
  const SlipSchedulePoint at = slip_schedule_point(s);
  for (const ClampingControlModel::SlipTarget& t : {k.before_step, k.after_step}) {
    const double a = scheduled_plant(at, t.slip, t.mu, t.design_slope, k.min_force, k.max_force).a;
    const double need = (a + k.closed_loop_bandwidth * 2.0 * k.damping_ratio) / 0.75;
    if (k.actuator_bandwidth < need)
      throw InputError(s.source, 0, "control.actuator_bandwidth",
                       short_number(c.actuator_bandwidth) + " Hz cannot hold slip " + short_number(t.slip) + " on the falling branch of the traction curve at " +
                           short_number(k.demanded_torque) + " N m: the open loop runs away at " + short_number(a) + " 1/s with the secondary inertia " +
                           short_number(s.variator.secondary.shaft_inertia) + " kg m^2",
                       "value >= " + short_number(need / two_pi) + " Hz, or a heavier secondary (variator.secondary.shaft_inertia)");
  }
  // The PI is discretised at the sample time: ten samples per period of the loop at least.
  if (c.sample_time * c.slip_closed_loop_bandwidth > 0.1)
    throw InputError(s.source, 0, "control.sample_time", short_number(c.sample_time) + " s is too long for a loop of " +
                                                             short_number(c.slip_closed_loop_bandwidth) + " Hz",
                     "value <= 0.1 / closed_loop_bandwidth = " + short_number(0.1 / c.slip_closed_loop_bandwidth) + " s");
}

}  // namespace pushbelt
