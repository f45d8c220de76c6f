// The translation of a Scenario (the user's SI parameters) into the engine's immutable Model:
// block and ring models, pulleys, contact laws, deformable sheaves, the time step.
#pragma once

#include <optional>

#include "pulleys/slip_control.hpp"
#include "sim/engine/model.hpp"
#include "sim/scenario/scenario.hpp"

namespace pushbelt {

// Sets up the deformable sheaves of both pulleys from the scenario (the block and contact models
// must be built). Throws InputError for an influence table that cannot be used.
void build_sheave_deflection(const Scenario& s, Model& m);

// The rows of an influence table file (docs/sheaves.md), read through sim/core's CSV module.
// Throws InputError naming the file, the line and the column (and `key`, the scenario key that
// named the file) for a file that is not a regular file of at most `max_bytes`, has no header or
// lacks a column, a row of the wrong width, or a cell that is not a finite number.
SheaveTable read_sheave_table(const std::string& path, const std::string& key, std::size_t max_bytes = std::size_t(16) << 20);

// Sets up the clamping controller (control.* keys). Throws InputError for a controller the
// operating mode cannot carry or a closed loop faster than its actuator.
void build_clamping_control(const Scenario& s, Model& m);

// The scenario's operating point as the slip controller's gain schedule sees it (the held ratio's
// radii, Psi 1, the element level's shaft inertias; a speed-held primary does not answer torque).
SlipSchedulePoint slip_schedule_point(const Scenario& s);

// The slip controller's design at the scenario's point for setpoint nu, as the reduced model sees
// it: the plant of the reduced traction curve there and the plant the gains are designed for (the
// worse of the curve's slope and its falling branch), the gains, and the setpoint step response
// the linear loop predicts on the curve's plant. What `pushbelt reduced slip-control` prints and an
// element-level step response is held against. With `plant`, the plant the response is predicted
// on takes that traction and slope instead of the curve's (the element level's own, measured),
// the gains staying the design's. Throws std::invalid_argument where the curve carries no traction
// at nu.
struct TractionAt {
  double mu = 0, slope = 0;  // mu_eff and d(mu_eff)/d(nu) at a slip
};
struct SlipControlDesign {
  double setpoint = 0, mu = 0, slope = 0, design_slope = 0;
  SlipPlant on_curve, designed;
  PiGains gains;
  StepResponse response;
};
SlipControlDesign slip_control_design(const Scenario& s, double nu, const std::optional<TractionAt>& plant = std::nullopt);

// The primary torque below which a clamping strategy sits at the actuator's minimum force
// (control.minimum_clamping_force) at the scenario's ratio, with the smaller force Fs min(Psi, 1)
// (eq 5.3): thesis 7.3's reason why OD, with its large primary radius, gains little. Eq 5.1's
// capacity S_f |T| + T_sf reaches the minimum at T = (2 mu_max Rp F_min min(Psi,1) / cos(beta) - T_sf) / S_f
// (control.safety_factor, control.safety_torque; at most 0: never at the minimum), and the slip
// controller's belt carries T = 2 mu(nu_set) Rp F_min min(Psi,1) / cos(beta) at the minimum on the
// reduced traction curve, at its setpoint (control.slip.setpoint): below it the slip stays under
// the setpoint at the minimum force.
struct MinimumForceTorques {
  double safety = 0, slip = 0;  // [N m]
};
MinimumForceTorques minimum_force_torques(const Scenario& s, double psi);

// Builds the Model. Throws InputError for what cannot be simulated (naming the scenario key): a
// time step above the critical estimate, a belt that cannot be assembled.
Model build_model(const Scenario& s);

// Tension of both ring packs together that the rings' free lengths are cut for: S = 2 F tan(beta) /
// pi, belt.rings.fit_clamping_force at zero torque and rg 1. The belt is assembled on the
// operating path with its rings at this tension, the state in which it has its play [N].
double ring_fit_tension(const Scenario& s);

// Length of the closed polygon of `nodes` points evenly spaced along a ring layer's curve of
// `length` at offset h outside the pitch line of `path`: the chords the axial springs measure.
double ring_polygon_length(double length, int nodes, const BeltPath& path, double h);

// The warm start of simulation.warm_start: reduced (WarmStartModel in sim/engine/model.hpp); the
// rest of the Model must be built. Throws InputError, naming the key, for a point it cannot start:
// a position-held secondary sheave, a speed-held load, a torque beyond the model's capacity.
void build_warm_start(const Scenario& s, Model& m);

}  // namespace pushbelt
