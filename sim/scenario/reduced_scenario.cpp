#include "sim/scenario/reduced_scenario.hpp"

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "sim/core/input_error.hpp"
#include "sim/core/number_text.hpp"

namespace pushbelt {
namespace {

constexpr const char* scenario_origin = "scenario";
constexpr int psi_map_ratios = 13;
constexpr int psi_map_taus = 21;

[[noreturn]] void refuse(const std::string& key, const std::string& problem, const std::string& allowed) {
  throw InputError(scenario_origin, 0, key, problem, allowed);
}

// A model constructor's own refusal, reported against the inputs that feed it.
template <class Make>
auto checked(const std::string& what, Make make) {
  try {
    return make();
  } catch (const std::invalid_argument& e) {
    throw InputError(scenario_origin, 0, what, e.what());
  }
}

}  // namespace

std::optional<BeltModelKind> belt_model_from_name(const std::string& name) {
  if (name == "continuous") return BeltModelKind::continuous;
  if (name == "pushbelt") return BeltModelKind::pushbelt;
  return std::nullopt;
}

std::string belt_model_name(BeltModelKind k) { return k == BeltModelKind::continuous ? "continuous" : "pushbelt"; }

double ring_pack_stiffness(const Scenario& s) {
  const auto& r = s.belt.rings;
  return 2.0 * r.layers * r.thickness * r.width * r.youngs_modulus;
}

double pushbelt_slip_angle(const Scenario::Reduced::Pushbelt& p, double rg) {
  const double x = std::log(rg);
  if (rg <= p.ratio_low) return p.slip_angle_low;
  if (rg >= p.ratio_od) return p.slip_angle_od;
  if (rg <= 1.0) {
    const double t = (x - std::log(p.ratio_low)) / (0.0 - std::log(p.ratio_low));
    return p.slip_angle_low + t * (p.slip_angle_med - p.slip_angle_low);
  }
  const double t = x / std::log(p.ratio_od);
  return p.slip_angle_med + t * (p.slip_angle_od - p.slip_angle_med);
}

ContinuousBeltParams continuous_belt_params(const Scenario& s, const ReducedOverrides& o) {
  ContinuousBeltParams p;
  p.dims = s.variator_dims();
  p.law = friction_law(s.friction.block_pulley);
  if (o.friction) p.law.model = friction_model_from_name(*o.friction).value();
  p.law.mu = o.mu.value_or(s.reduced.continuous.mu);
  p.slip_angle = o.slip_angle.value_or(s.reduced.continuous.slip_angle);
  p.axial_stiffness = s.reduced.continuous.axial_stiffness;
  p.contact_length = s.belt.block.thickness;
  p.primary_speed = s.operation.primary_speed;
  const std::string mu_origin = o.mu ? "mu (command line)" : "reduced.continuous.mu";
  const bool stribeck = p.law.model == FrictionModel::stribeck || p.law.model == FrictionModel::continuous_stribeck;
  if (stribeck && s.friction.block_pulley.mu_static < p.law.mu) {
    refuse("friction.block_pulley.mu_static", "the Stribeck law needs it at least the continuous model's mu (" + mu_origin + " = " + short_number(p.law.mu) + ")",
           "value >= " + short_number(p.law.mu));
  }
  const double mu_max = stribeck ? std::max(p.law.mu, s.friction.block_pulley.mu_static) : p.law.mu;
  const double beta = p.dims.wedge_angle;
  if (p.law.model != FrictionModel::viscous && mu_max * std::fabs(std::sin(p.slip_angle)) >= std::tan(beta)) {
    refuse(o.slip_angle ? "gamma (command line)" : "reduced.continuous.gamma_deg",
           "mu sin(gamma) reaches tan(beta): the belt would lock in the groove",
           "|gamma| < " + short_number(std::asin(std::min(1.0, std::tan(beta) / mu_max)) * 180.0 / std::numbers::pi) + " deg for mu = " + short_number(mu_max));
  }
  if (!(p.primary_speed > 0)) refuse("operation.primary_speed", "the continuous belt model needs a running belt", "value > 0 rad/s");
  return p;
}

PushbeltParams pushbelt_params(const Scenario& s, double rg, const ReducedOverrides& o) {
  PushbeltParams p;
  p.dims = s.variator_dims();
  p.mu_pulley = o.mu.value_or(s.friction.block_pulley.mu);
  p.mu_ring = o.mu1.value_or(s.friction.block_ring.mu);
  p.slip_angle = o.slip_angle.value_or(pushbelt_slip_angle(s.reduced.pushbelt, rg));
  p.bands_faster = s.reduced.pushbelt.band_slip == "faster";
  p.inactive_arc = s.reduced.pushbelt.inactive_arc == "stack" ? InactiveArc::stack : InactiveArc::sheave_friction;
  const double beta = p.dims.wedge_angle;
  if (p.mu_pulley * std::fabs(std::sin(p.slip_angle)) >= std::tan(beta)) {
    refuse(o.slip_angle ? "gamma (command line)" : "reduced.pushbelt.gamma_*_deg", "mu2 sin(gamma) reaches tan(beta): the blocks would lock in the groove",
           "|gamma| < " + short_number(std::asin(std::min(1.0, std::tan(beta) / p.mu_pulley)) * 180.0 / std::numbers::pi) + " deg");
  }
  const double rate = p.mu_pulley * std::cos(p.slip_angle) / (std::sin(beta) + p.mu_pulley * std::fabs(std::sin(p.slip_angle)) * std::cos(beta));
  if (p.mu_ring >= rate) {
    refuse(o.mu1 ? "mu1 (command line)" : "friction.block_ring.mu", "band friction as strong as the sheave friction: no inactive arc can hold the blocks",
           "value < " + short_number(rate));
  }
  return p;
}

double secondary_clamping_force(const Scenario& s, const ReducedOverrides& o) {
  return o.clamping_force.value_or(s.operation.secondary_clamping_force);
}

PsiSolver belt_solver(const Scenario& s, BeltModelKind kind, double rg, const ReducedOverrides& o) {
  if (kind == BeltModelKind::continuous) {
    const ContinuousBeltParams p = continuous_belt_params(s, o);
    return owning_psi_solver<ContinuousBeltModel>(checked("reduced.continuous", [&] { return std::make_shared<const ContinuousBeltModel>(p, rg); }));
  }
  const PushbeltParams p = pushbelt_params(s, rg, o);
  return owning_psi_solver<PushbeltModel>(checked("reduced.pushbelt", [&] { return std::make_shared<const PushbeltModel>(p, rg); }));
}

PsiMap clamping_balance_map(const Scenario& s, BeltModelKind kind, const ReducedOverrides& o) {
  const RatioRange range = ratio_limits(s.variator_dims());
  try {
    return build_psi_map([&](double rg) { return belt_solver(s, kind, rg, o); }, range, psi_map_ratios, psi_map_taus,
                         secondary_clamping_force(s, o));
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    throw InputError(scenario_origin, 0, "reduced." + belt_model_name(kind), std::string(e.what()) + " (needed for the Psi table)",
                     "a friction law that reaches |tau| = 0.99, e.g. coulomb");
  }
}

PlaySlipParams play_slip_params(const Scenario& s) {
  PlaySlipParams p;
  p.initial_play = s.belt.play;
  p.ring_stiffness = ring_pack_stiffness(s);
  p.block_thickness = s.belt.block.thickness;
  return p;
}

std::optional<TractionPoint> traction_point(const Scenario& s, const PsiSolver& solver, const PlaySlipParams& pp, const BeltPath& path,
                                            double Fs, double tau, std::string* why) {
  std::optional<VariatorForces> f = solver.solve(tau * solver.reference_torque(Fs, tau >= 0 ? 1 : -1), Fs);
  if (!f) {
    if (why) *why = "beyond the torque capacity";
    return std::nullopt;
  }
  const std::optional<PlaySlipPoint> p = play_slip(pp, path, s.variator.center_distance, s.variator.wedge_angle, *f, why);
  if (!p) return std::nullopt;
  return TractionPoint{std::move(*f), *p};
}

ShiftParams shift_params(const Scenario& s) {
  const auto& r = s.reduced.shift;
  return {r.ide_gain, r.shafai_damping, r.cmm_gain, r.cmm_force_exponent, r.cmm_reference_force};
}

TractionCurve traction_curve(const Scenario& s) {
  const auto& t = s.reduced.traction;
  if (!(t.peak_slip > t.knee_slip)) {
    refuse("reduced.traction.peak_slip", short_number(t.peak_slip) + " is not above reduced.traction.knee_slip", "value > " + short_number(t.knee_slip));
  }
  return TractionCurve({t.knee_slip, t.peak_slip}, {t.micro_slope, t.transition_slope, t.macro_slope});
}

SlipDynamicsParams slip_dynamics_params(const Scenario& s, const ClampingBalance& balance) {
  SlipDynamicsParams p;
  p.dims = s.variator_dims();
  p.primary_inertia = s.reduced.dynamics.primary_inertia;
  p.secondary_inertia = s.reduced.dynamics.secondary_inertia;
  p.shift_gain = s.reduced.shift.cmm_gain;
  p.traction = traction_curve(s);
  p.balance = balance;
  return p;
}

TorqueLossParams torque_loss_params(const Scenario& s) {
  const auto& e = s.reduced.efficiency;
  return {e.torque_loss_constant, e.torque_loss_per_clamping, e.torque_loss_per_speed};
}

PumpParams pump_params(const Scenario& s) {
  const auto& p = s.reduced.pump;
  return {p.displacement, p.friction_torque, p.speed_ratio};
}

SafetyStrategy safety_strategy(const Scenario& s) { return safety_strategy_from_name(s.reduced.clamping.strategy).value(); }

}  // namespace pushbelt
