// From a scenario to the parameters of the reduced models (belt/, pulleys/): which scenario key
// feeds which model parameter, the checks between keys that only these models need (each error
// names the key to change), and the per-run choices a command line may override.
#pragma once

#include <optional>
#include <string>

#include "belt/continuous_belt_model.hpp"
#include "belt/psi_map.hpp"
#include "belt/pushbelt_model.hpp"
#include "belt/play_slip_model.hpp"
#include "pulleys/efficiency_model.hpp"
#include "pulleys/shift_models.hpp"
#include "pulleys/slip_dynamics.hpp"
#include "pulleys/traction_curve.hpp"
#include "sim/scenario/scenario.hpp"

namespace pushbelt {

enum class BeltModelKind { continuous, pushbelt };
std::optional<BeltModelKind> belt_model_from_name(const std::string& name);
std::string belt_model_name(BeltModelKind k);

// Per-run choices that replace scenario values for one model run (command-line options and sweep
// parameters). Unset means: the scenario's value.
struct ReducedOverrides {
  std::optional<std::string> friction;  // continuous model's law name
  std::optional<double> slip_angle;     // gamma [rad] of the chosen model, at every ratio
  std::optional<double> mu;             // continuous: its mu; pushbelt: mu2
  std::optional<double> mu1;            // pushbelt: bands-blocks
  std::optional<double> clamping_force; // secondary clamping force Fs [N]
};

// Stiffness AE of both ring packs together [N].
double ring_pack_stiffness(const Scenario& s);

// gamma of the pushbelt model at ratio rg: linear in ln(rg) through (ratio_low, gamma_low),
// (1, gamma_med), (ratio_od, gamma_od), constant beyond the outer two.
double pushbelt_slip_angle(const Scenario::Reduced::Pushbelt& p, double rg);

// Model parameters; InputError (naming the key or option) for combinations the models refuse.
ContinuousBeltParams continuous_belt_params(const Scenario& s, const ReducedOverrides& o = {});
PushbeltParams pushbelt_params(const Scenario& s, double rg, const ReducedOverrides& o = {});
double secondary_clamping_force(const Scenario& s, const ReducedOverrides& o = {});

// A belt model at ratio rg as a Psi solver that owns the model.
PsiSolver belt_solver(const Scenario& s, BeltModelKind kind, double rg, const ReducedOverrides& o = {});

// The Psi table of the chosen belt model over the scenario's ratio range, at its clamping force.
PsiMap clamping_balance_map(const Scenario& s, BeltModelKind kind, const ReducedOverrides& o = {});

PlaySlipParams play_slip_params(const Scenario& s);

// A point of the traction curve (thesis 3.1): the force state of a belt model (`solver`, at the
// ratio of `path`) at torque ratio tau (Tp = tau Tmax(Fs), eq 2.36), and the slip from the play
// between the blocks there. nullopt, with `why` set, beyond the torque capacity or in macro-slip.
// `pushbelt reduced traction` and the Python module's pushbelt.traction share it.
struct TractionPoint {
  VariatorForces forces;
  PlaySlipPoint slip;
};
std::optional<TractionPoint> traction_point(const Scenario& s, const PsiSolver& solver, const PlaySlipParams& pp, const BeltPath& path,
                                            double Fs, double tau, std::string* why = nullptr);

ShiftParams shift_params(const Scenario& s);
TractionCurve traction_curve(const Scenario& s);
SlipDynamicsParams slip_dynamics_params(const Scenario& s, const ClampingBalance& balance);
TorqueLossParams torque_loss_params(const Scenario& s);
PumpParams pump_params(const Scenario& s);
SafetyStrategy safety_strategy(const Scenario& s);

}  // namespace pushbelt
