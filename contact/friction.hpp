// The friction laws of thesis fig 2.4 as pure functions, shared by the element-level simulator and
// the reduced models. Each law gives the friction force of a contact from its sliding speed v and
// normal force FN; the force on the body opposes the sliding, so callers apply -friction_force().
//
//   coulomb              Fw = mu_c FN sign(v), |Fw| <= mu_c FN at v = 0                 (2.7-2.8)
//   static               Fw = mu_c FN sign(v), |Fw| <= mu_s FN at v = 0                 (2.9-2.10)
//   viscous              Fw = c v                                                      (2.11)
//   viscoplastic         Fw = sign(v) min(c |v|, mu_c FN)                              (2.12)
//   stribeck             Fw = (sign(v) g(v) + c0 v) FN, |Fw| <= (a0 + a1) FN at v = 0  (2.13-2.14)
//   continuous-stribeck  Fw = (2/pi atan(v / v_reg) g(v) + c0 v) FN                    (2.15)
// with g(v) = a0 + a1 exp(-(v/v1)^2), a0 = mu_c, a1 = mu_s - mu_c. c [N s/m] is the viscous
// damping of 2.11-2.12; c0 [s/m] the viscous slope of 2.13-2.15 (per unit normal force).
//
// For the set-valued laws (coulomb, static, stribeck) the force at v = 0 is not a function of v:
// friction_force() returns 0 there and static_limit() gives the bound; a caller that can stick
// (a spring-slider, an active/inactive arc) decides the force inside that bound.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <optional>
#include <span>
#include <string_view>

namespace pushbelt {

enum class FrictionModel { coulomb, coulomb_static, viscous, viscoplastic, stribeck, continuous_stribeck };

struct FrictionLaw {
  FrictionModel model = FrictionModel::coulomb;
  double mu = 0;                       // mu_c, a0 [-]
  double mu_static = 0;                // mu_s = a0 + a1 [-]
  double stribeck_velocity = 1;        // v1 [m/s]
  double viscous_slope = 0;            // c0 of 2.13/2.15 [s/m]
  double viscous_damping = 0;          // c of 2.11/2.12 [N s/m]
  double regularization_velocity = 1;  // v_reg of 2.15 [m/s]
};

// Scenario names of the laws: "coulomb", "static", "viscous", "viscoplastic", "stribeck",
// "continuous-stribeck".
std::string_view friction_model_name(FrictionModel m);
std::optional<FrictionModel> friction_model_from_name(std::string_view name);
std::span<const FrictionModel> all_friction_models();

// Stribeck curve g(|v|) = a0 + a1 exp(-(v/v1)^2): the speed-dependent coefficient of 2.13-2.15.
// Inline: every DEM contact evaluates it every step.
inline double stribeck_curve(const FrictionLaw& law, double speed) {
  const double x = speed / law.stribeck_velocity;
  const double x2 = x * x;
  // Beyond 6 v1 the static excess is below 1e-15 of itself: skip the exponential.
  if (x2 > 36.0) return law.mu;
  // Far below v1 (ring contacts creep at um/s): the series is exact to 1e-16.
  if (x2 < 1e-5) return law.mu_static - (law.mu_static - law.mu) * x2 * (1.0 - 0.5 * x2);
  return law.mu + (law.mu_static - law.mu) * std::exp(-x2);
}

// Friction force with the sign of v [N] for sliding speed v [m/s] and normal force FN >= 0 [N].
// Zero for FN <= 0 (no contact, no friction), except the viscous law, which ignores FN.
double friction_force(const FrictionLaw& law, double v, double normal_force);

// Friction coefficient mu(v, FN) = friction_force / FN, with the sign of v; 0 for FN <= 0.
double friction_coefficient(const FrictionLaw& law, double v, double normal_force);

// Largest friction force the contact can carry without sliding [N]: mu_c FN for coulomb, mu_s FN
// for static and stribeck; 0 for the laws that are single-valued at v = 0 (no stick).
double static_limit(const FrictionLaw& law, double normal_force);

// True for the laws whose force at v = 0 is a set (coulomb, static, stribeck).
bool is_set_valued(FrictionModel m);

// Vector form: the friction force along the full sliding velocity in the contact plane (the
// caller removes the normal component). Direction of the sliding velocity, magnitude
// friction_force(|v|, FN); zero at zero sliding.
Eigen::Vector3d friction_force(const FrictionLaw& law, const Eigen::Vector3d& sliding_velocity, double normal_force);

}  // namespace pushbelt
