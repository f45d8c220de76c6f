// The shift experiment of thesis figs 2.20-2.21 in the element-level simulator: at a ratio, a
// secondary clamping force Fs and a primary speed wp, first hold the ratio (primary sheave
// position-controlled) until the belt has run in, which measures Psi = Fp/Fs; then apply a primary
// clamping force Fp = Psi Fs exp(offset) instead, the ratio free, and measure d(rg)/dt from the
// sheave position. The CMM law (2.54), d(rg)/dt = kappa wp (ln(Fp/Fs) - ln Psi), is fitted to all
// the shifts with pulleys/shift_models.hpp.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pulleys/shift_models.hpp"
#include "sim/engine/data.hpp"
#include "sim/engine/model.hpp"
#include "sim/scenario/scenario.hpp"

namespace pushbelt {

struct ShiftCondition {
  double ratio = 1;      // rg held while Psi is measured [-]
  double Fs = 20000;     // secondary clamping force [N]
  double wp = 100;       // primary speed [rad/s]
  std::string name() const;  // "rg1.00_Fs20000_wp100", for file names
};

struct ShiftPlan {
  std::vector<ShiftCondition> conditions;
  std::vector<double> offsets;  // ln(Fp/Fs) - ln(Psi) of the shifts at each condition
  double primary_torque = 20;   // N m, a light load (tau well below 1)
  // Durations as belt travel [m] (creep goes with the blocks passing through the wraps, so the
  // same travel at any speed and ratio):
  // held ratio: run-in of the spiral. At rg 1 with 3 ring layers Psi still drifts from 0.99 to
  // 1.12 between 0.25 and 0.5 m, after which a shift at Psi holds the ratio (|d(rg)/dt| 0.01 1/s).
  double settle_travel = 0.6;
  double shift_travel = 0.16;   // each shift
  double fit_from = 1.0 / 3.0;  // the rate is fitted over the shift after this fraction
};

// Thesis figs 2.20-2.21: rg 0.6-1.8 at (Fs 20 kN, wp 100), (30 kN, 100), (20 kN, 200), four offsets.
ShiftPlan full_shift_plan();
// Medium ratio only, at the three (Fs, wp), two offsets, shorter phases.
ShiftPlan quick_shift_plan();

struct HeldRatio {
  double Fp = 0, Fs = 0, psi = 0, slip = 0, Tp = 0;  // averaged over the last third of the run-in
};

struct ShiftMeasurement {
  ShiftCondition condition;
  double offset = 0;          // asked ln(Fp/Fs) - ln(Psi_held)
  double psi_held = 0;        // Psi of the held-ratio run
  double Fp_applied = 0;      // primary clamping force of the shift [N]
  double force_ratio = 0;     // Fp_applied / Fs
  double rate = 0;            // d(rg)/dt, least squares over the fitted part [1/s]
  double rate_error = 0;      // its standard error [1/s]
  double rg_start = 0, rg_end = 0;  // geometric ratio at the switch and at the end
  double slip = 0;            // mean over the fitted part [-]
};

struct ShiftConditionResult {
  ShiftCondition condition;
  HeldRatio held;
  std::vector<ShiftMeasurement> shifts;  // one per offset asked
};

// What a caller may watch while a condition runs: a line per phase, each shift as soon as it is
// measured, and every sample of the held-ratio run-in (model and state).
struct ShiftHooks {
  std::function<void(const std::string&)> log;
  std::function<void(const ShiftMeasurement&)> on_shift;
  std::function<void(const Model&, const Data&)> on_held_sample;
};

// Runs one condition from assembly: the held-ratio run-in, then each offset from that state.
// `scenario_file` and `overrides` are the user's scenario.
ShiftConditionResult run_shift_condition(const std::optional<std::string>& scenario_file, const std::vector<Override>& overrides,
                                         const ShiftCondition& c, const ShiftPlan& plan, const std::vector<double>& offsets,
                                         const ShiftHooks& hooks = {});

// Least-squares gain of a shift law through the origin: rate = gain x with x the law's rate at
// unit gain (pulleys/shift_models.hpp) and each shift's psi_held, and the coefficient of
// determination of that fit. The gain is kappa_cmm [-] for CMM, kappa_ide [1/N] for Ide and
// 1 / c_r [m/(N s)] for Shafai (at the held ratio; dims only for Shafai's dRp/drg).
struct ShiftFit {
  double gain = 0, r2 = 0;
  int points = 0;
};
ShiftFit fit_shift_law(const std::vector<ShiftMeasurement>& shifts, ShiftLaw law, const VariatorDims& dims);

// The CMM fit (eq 2.54), the one the thesis prefers: gain is kappa_cmm.
ShiftFit fit_cmm(const std::vector<ShiftMeasurement>& shifts);

// Slope d(rate)/d(ln(Fp/Fs)) of one condition's shifts (least squares with an intercept); the
// zero crossing gives Psi as the shifts see it.
struct ShiftSlope {
  double slope = 0, intercept = 0;
  double psi_zero_crossing() const;
};
ShiftSlope shift_slope(const std::vector<ShiftMeasurement>& shifts);

// The shifts with Psi of each condition replaced by where its shifts cross zero (thesis definition
// 5: the clamping force ratio at which the variator does not shift), for conditions with two or
// more shifts.
std::vector<ShiftMeasurement> with_zero_crossing_psi(const std::vector<ShiftMeasurement>& shifts);

// Mean over the ratios present in both of slope(b) / slope(a), the conditions of b and a picked
// by the predicates: the speed-doubling factor (wp 200 over 100) and the clamping-force effect
// (Fs 30 over 20 kN).
std::optional<double> slope_ratio(const std::vector<ShiftMeasurement>& shifts,
                                  const std::function<bool(const ShiftCondition&)>& a,
                                  const std::function<bool(const ShiftCondition&)>& b);

}  // namespace pushbelt
