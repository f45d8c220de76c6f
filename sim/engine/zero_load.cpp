// The zero-load ratio (operation.slip_reference: zero-load). The thesis defines slip against the
// speed ratio the variator runs at without load, rs0 = rs at Ts = 0 (Definition 11, eq
// 3.26-3.28), because deflecting sheaves move the running radii away from the rigid geometry's: on
// the plate model at OD the free belt runs 2.8 % slower than rg says. So the run lets the
// secondary run free first and measures rs0 from the shaft speeds. Then a held slip counts from
// rs0, and a torque-loaded run begins its load ramp, with its slip (and the slip controller's)
// counted from rs0. The phase is also the torque runs' warm start: the free secondary settles
// its speed without the load damping, which would push into a drifting shaft.
//
// rs0 depends on the clamping force (eq 3.29: the thesis's estimator looks rs0 up over Fs), because
// the sheaves deflect in proportion to it: on the plate model at MED the reference belt's rs0 lies
// 0.77 % below rg at 20 kN and 0.13 % at 8.2 kN. A slip controller that takes Fs down to its
// minimum would read its slip 0.6 % off, twice its +-0.3 % band. With
// operation.zero_load.second_clamping_force the phase measures rs0 at that force first, then at
// the scenario's, and the slip counts from the line through the two at the secondary actuator's
// force of the moment (linear beyond them too: the plate's deflection is linear in its load).
#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/engine/stages.hpp"

namespace pushbelt {

bool zero_load_phase(const Model& m, const Data& d) { return m.opt.zero_load_reference && d.zero_load.measured == 0; }

double operating_time(const Model& m, const Data& d) {
  if (!m.opt.zero_load_reference) return d.time;
  return d.zero_load.measured != 0 ? d.time - d.zero_load.end_time : -std::numeric_limits<double>::infinity();
}

bool zero_load_at_second_force(const Model& m, const Data& d) {
  return zero_load_phase(m, d) && m.opt.zero_load_second_force > 0 && d.zero_load.stage == 0;
}

double zero_load_ratio_slope(const Model& m, const Data& d) {
  const ZeroLoadState& z = d.zero_load;
  const double F2 = m.opt.zero_load_second_force;
  if (z.measured == 0 || !(F2 > 0)) return 0.0;
  return (z.ratio_second - z.ratio) / (F2 - m.pulley[secondary].clamping_force);
}

double zero_load_ratio_at(const Model& m, const Data& d, double Fs) {
  const ZeroLoadState& z = d.zero_load;
  if (z.measured == 0) return 0.0;
  return z.ratio + zero_load_ratio_slope(m, d) * (Fs - m.pulley[secondary].clamping_force);
}

double zero_load_ratio(const Model& m, const Data& d) {
  return zero_load_ratio_at(m, d, d.pulley[secondary].clamping_force_applied);
}

double held_slip_reference(const Model& m, const Data& d) {
  const double rs0 = zero_load_ratio(m, d);
  return rs0 > 0 ? rs0 : m.opt.ratio;
}

namespace {

// Largest relative difference between the three windows' ratios, and their mean.
std::pair<double, double> spread_and_mean(const std::array<double, 3>& r) {
  const double lo = *std::min_element(r.begin(), r.end()), hi = *std::max_element(r.begin(), r.end());
  const double mean = (r[0] + r[1] + r[2]) / 3.0;
  return {(hi - lo) / std::fabs(mean), mean};
}

}  // namespace

// The speed ratio is taken over windows of simulation.average_window as the ratio of the integrated
// shaft speeds (so the belt's pulsation at the block passing frequency averages out). Three
// windows that agree end the phase, as for the run's steady state: a slow drift of the ratio, which
// the secondary's inertia makes on deflecting sheaves, shows over three windows where two hide it.
// At the cap the phase ends anyway, with the spread it had, and the run says so (summary.json).
void update_zero_load(const Model& m, Data& d) {
  ZeroLoadState& z = d.zero_load;
  const double dt = m.opt.dt;
  z.sum_ws += d.pulley[secondary].omega * dt;
  z.sum_wp += d.pulley[primary].omega * dt;
  // Windows of whole steps, the nearest to average_window (half a step of margin against rounding).
  const bool closes = d.time + dt >= z.window_start + m.opt.average_window - 0.5 * dt;
  if (closes) {
    z.recent[std::size_t(z.windows) % 3] = z.sum_wp != 0 ? z.sum_ws / z.sum_wp : 0.0;
    z.windows += 1;
    z.sum_ws = z.sum_wp = 0;
    z.window_start = d.time + dt;
  }
  // The cap ends the stage on the step it is reached, with the last three closed windows (the
  // scenario keeps it at three windows or more: operation.zero_load.max_time).
  const bool capped = d.time + dt >= z.stage_start + m.opt.zero_load_max_time - 0.5 * dt;
  if (z.windows < 3 || (!closes && !capped)) return;
  const auto [spread, mean] = spread_and_mean(z.recent);
  if (spread > m.opt.zero_load_tolerance && !capped) return;
  if (zero_load_at_second_force(m, d)) {
    // rs0 at the second force; the scenario's force comes back, and with it fresh windows.
    z.ratio_second = mean;
    z.spread_second = spread;
    z.settled_second = spread <= m.opt.zero_load_tolerance ? 1 : 0;
    z.stage = 1;
    z.stage_start = z.window_start = d.time + dt;
    z.windows = 0;
    z.sum_ws = z.sum_wp = 0;
    z.recent = {};
    return;
  }
  z.spread = spread;
  z.ratio = mean;
  z.settled = z.spread <= m.opt.zero_load_tolerance ? 1 : 0;
  z.end_time = d.time + dt;
  z.measured = 1;
  // The speed controller or the load takes over from the free shaft's speed: no integral wound up
  // before, and the load damping's mean speed is the speed of now.
  d.pulley[secondary].speed_error_integral = 0;
  d.pulley[secondary].mean_speed = d.pulley[secondary].omega;
}

}  // namespace pushbelt
