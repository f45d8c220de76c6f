// The slip-control experiment of thesis ch. 7 on the element level (docs/control.md):
//   1. efficiency against torque at LOW, MED and OD, 300 rad/s (fig 7.7): safety-factor clamping
//      (eq 5.3, S_f 1.3) against slip control at the thesis's setpoints (3 %, 2 %, 1.5 %), both
//      with the CK2's minimum clamping force;
//   2. a torque shock at MED (the road-surface transition of fig 5.5): the peak slip under both
//      strategies, whether the slip controller recovers its setpoint, and the F-v diagram of every
//      block pass during the shock against the wear boundary (wear.fv_boundary_power);
//   3. the closed loop's response to a setpoint step against the linearised slip dynamics'
//      prediction at the same point (rise time and overshoot).
// Every case is an ordinary element-level run (the case runner: resumable, several at a time, MPI
// ranks); the shock and the step come after each run's hold window, so one run gives both its
// efficiency point and its event. This file holds the plan and the measurements read back from the
// runs' files; `pushbelt experiment slip-control` runs and tabulates them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/core/csv.hpp"
#include "sim/scenario/scenario.hpp"

namespace pushbelt {

struct SlipControlRatio {
  std::string name;  // low, med, od
  double ratio = 1;  // rg
  double setpoint = 0.02;
};

// A clamping strategy of the comparison: its name in the tables and its control.* keys.
struct ClampingStrategy {
  std::string name;      // safety-factor, safety-torque, slip
  std::string clamping;  // control.clamping
  double safety_factor = 1, safety_torque = 0;
};
inline constexpr const char* strategy_safety_factor = "safety-factor";
inline constexpr const char* strategy_safety_torque = "safety-torque";
inline constexpr const char* strategy_slip = "slip";

struct SlipControlPlan {
  bool quick = false;
  double primary_speed = 300;  // rad/s, fig 7.7
  std::vector<SlipControlRatio> ratios;
  std::vector<double> torques;  // primary torques of the efficiency sweep [N m]
  // The strategies compared: eq 5.3 with S_f 1.3 (the baseline), in the full plan also
  // eq 5.1's absolute margin of 30 N m (thesis 5.2: 30-50 N m), which clamps like the production
  // TCM the thesis measured against (far above need at low torque, fig 4.8), and slip control.
  std::vector<ClampingStrategy> strategies;
  double safety_factor = 1.3;
  // The CK2's minimum line pressure, 0.66 MPa, on the 124 cm^2 secondary cylinder (thesis 7.3):
  // the force below which neither strategy can clamp, and so why OD gains little.
  double minimum_clamping_force = 0.66e6 * 124.0e-4;
  double ramp_time = 0.03;  // load ramp; the controller takes over at its end [s]
  // The steady window of every run [s]. Slip control starts at the minimum force, and at MED
  // 80 N m the slip creeps from 0.4 % to its setpoint over 0.25 s (the secondary's 0.35 kg m^2 at
  // the traction's margin) before the PI leaves the minimum; it holds from 0.3 s on.
  double hold_start = 0.3, hold_end = 0.45;
  // The events, at the MED ratio after the hold window:
  double shock_torque = 80;     // nominal torque of the shock runs (both strategies) [N m]
  double shock_factor = 3;      // peak secondary torque over nominal
  double shock_duration = 0.02; // [s]
  // The setpoint step, in a slip-controlled run of its own at `step_torque` [N m]: down, towards
  // more force, so that the actuator stays clear of its minimum (at low torque the minimum holds
  // the slip below the setpoint and a step moves nothing).
  double step_torque = 80;
  double setpoint_step = -0.005;  // [-]
  double shock_end = 0.75;        // the shock runs: 0.3 s to recover [s]
  double fv_after_shock = 0.05;   // the F-v diagram takes the passes from the pulse's start to this long after its end [s]
  double step_end = 0.75;         // the step run: its overshoot takes 0.2 s to return [s]
  bool step_run = true;           // the step run is part of the plan
  std::vector<Override> common; // shared by every case (the quick plan's lighter rings)
};

// Fig 7.7: three ratios at 20, 50, 80 and 120 N m, three strategies, and the step run.
SlipControlPlan full_slip_control_plan();
// MED at 80 N m only (CI): the setpoint hold, Fs below the safety factor's and the shock, 3 ring
// layers of 60 nodes per pack with the scenario's pack stiffness (three_layer_rings). No step run:
// its comparison with the linear loop does not pass yet (docs/control.md), and `make validate`
// reports it.
SlipControlPlan quick_slip_control_plan(const Scenario& s);
// A part of `plan` for a researcher's question or a machine's hours: the named ratios (of the
// plan's, in its order) and these torques in place of the plan's; empty keeps the plan's. The
// shock and the step stay at their torque, so they are in the part only when it has that torque.
// The cases keep their ids, so a part resumes into the whole plan's directory and back. Throws
// InputError naming `--ratios` or `--torques` for a ratio the plan lacks or a torque that is not
// a positive number of at most 1000 N m.
SlipControlPlan select_slip_control_cases(SlipControlPlan plan, const std::vector<std::string>& ratio_names,
                                          const std::vector<double>& torques);

struct SlipControlCase {
  std::string id;  // med_T080_slip
  SlipControlRatio ratio;
  double torque = 0;
  std::string strategy;  // a ClampingStrategy's name
  bool shock = false, step = false;  // a shock after the hold; the setpoint step run
  double end_time = 0;
  std::vector<Override> sets;  // on top of the researcher's scenario
};
std::vector<SlipControlCase> slip_control_cases(const SlipControlPlan& plan);
// The plan's times count on the operating clock. On a scenario whose slip counts from the zero-load
// ratio (operation.slip_reference: zero-load), that clock starts when the free phase that measures
// rs0 ends (docs/sheaves.md), so the phase's cap (zero_load_phase_cap) comes on top of the case's
// end. The phase also measures rs0 at the actuator's minimum force (the controllers take Fs down
// there), unless the scenario gives its own operation.zero_load.second_clamping_force: two stages,
// two caps. `s` is the case's resolved scenario. Nothing changes for slip against rg.
void add_zero_load_phase(const Scenario& s, SlipControlCase& c);

// Means over a run's hold window [t0, t1] of timeseries.csv.
struct HoldMeasurement {
  double slip = 0;                    // [-]
  double slip_low = 0, slip_high = 0; // smallest and largest mean over 10 ms windows (the hold's band)
  double efficiency = 0;              // mean belt power on the secondary over that on the primary (eq 4.1)
  double Tp = 0, Ts = 0, Fp = 0, Fs = 0;
  double at_minimum_force = 0;        // fraction of the window the actuator sat at its minimum
  // The actuation the element level does not model, from the reduced pump (eq 4.5) at the
  // measured cylinder pressures: its power and the efficiency with it counted as input.
  double pump_power = 0, efficiency_with_pump = 0;
};
// Throws InputError (naming the file) for a series without the columns or with too few samples.
HoldMeasurement measure_hold(const CsvColumns& ts, const Scenario& s, double t0, double t1);

// The slip's moving average over `width` samples (centred; shorter at the ends): the block
// passing frequency is aliased into the 0.1 ms samples, the shaft slip is much slower.
std::vector<double> smoothed(const std::vector<double>& v, int width);

// The response to a setpoint step of `step` at t_step, from the smoothed slip: normalised by the
// step from the mean of the 50 ms before it, the 10-90 % rise time and the overshoot beyond 1.
struct StepMeasurement {
  double rise_time = 0, overshoot = 0;
  double before = 0, after = 0;  // mean slip of the 50 ms before the step and of the last 50 ms
};
StepMeasurement measure_step(const std::vector<double>& time, const std::vector<double>& slip, double t_step, double step);

// A shock's slip: its peak after t_start, the slip before it (mean of the 50 ms before), the mean of
// the run's last 50 ms, and when after the pulse's end the slip entered the band |nu - target| <=
// band for good (none: not recovered by the end).
struct ShockMeasurement {
  double before = 0, peak = 0, peak_time = 0, final_slip = 0;
  std::optional<double> recovery_time;  // after the pulse's end [s]
};
ShockMeasurement measure_shock(const std::vector<double>& time, const std::vector<double>& slip, double t_start, double t_end,
                               double target, double band);

// One block pass of the F-v diagram (results.h5 /wear/passes) against the boundary F v = P: its
// two points (peak force with the slip speed then, peak slip speed with the force then) and the
// larger of their F v / P (above 1: beyond the boundary).
struct FvPass {
  int block = 0, pulley = 0;
  double entry_time = 0, exit_time = 0;
  double peak_force = 0, slip_at_peak_force = 0, peak_slip = 0, force_at_peak_slip = 0;
  double boundary_use = 0;
};
// The passes of a run that overlap [t0, t1], read from its results.h5.
std::vector<FvPass> fv_passes(const std::string& results_h5, double t0, double t1, double boundary_power);

}  // namespace pushbelt
