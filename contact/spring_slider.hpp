// Tangential contact of the DEM: a spring-slider (Cundall-Strack) whose sliding limit is the
// friction law of fig 2.4 evaluated at the current sliding speed. The elastic displacement xi
// holds true stick without creep drift; when the spring force exceeds the limit the contact
// slides and xi is shortened to the limit. With `spring_slider` off, the force comes straight from
// a continuous friction law (viscous, viscoplastic, continuous-stribeck).
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

#include "contact/friction.hpp"

namespace pushbelt {

// What a step of the law leaves. Its loss over the step is the books' (contact/step_dissipation.hpp):
// the trapezoid of the force before and now on the sliding, less the spring's energy change.
struct TangentialResult {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // on the first body, opposing its sliding
  bool sliding = false;
  double elastic_energy = 0;  // 1/2 kt |xi|^2 [J]
};

// The largest friction force the contact carries at sliding speed |v|: the law's sliding value,
// with the static value for a sticking contact of a set-valued law and the Stribeck curve (without
// the arctan regularisation, which the spring replaces) for the Stribeck laws.
inline double sliding_limit(const FrictionLaw& law, double speed, double normal_force, bool sticking);

// One step of the spring-slider. slip: relative tangential velocity of the first body against the
// second (in the tangent plane); xi: elastic displacement, already in the current tangent plane,
// updated in place; dt: the time step. The stuck spring may creep, xi' = slip - r xi (an oil-film
// boundary contact that creeps at zero nominal speed, so a stuck contact forgets its entry
// history), at the rate r = 1 / relaxation_time + k creep_velocity / limit, each term only when its
// parameter is > 0:
//  - relaxation_time tau: a fixed Maxwell time;
//  - creep_velocity v_c: the speed at which a contact loaded to its sliding limit creeps, so the
//    Maxwell time limit / (k v_c) follows the normal force and a steady slip v < v_c carries
//    limit v / v_c: the contact reaches its sliding limit at v_c whatever its load.
// Both 0 keep an elastic stick that never relaxes.
// creep_length bounds the creep: the stuck spring creeps by at most this much (the length of the
// relaxed displacement, summed over the steps it sticks) between the contact's closing and its
// opening, and then holds as the elastic stick does. A groove's entry friction relaxes with a few
// um of a block's travel, while an imbalance of the clamping forces would make an unbounded creep
// slide on for as long as it lasts (docs/element_model.md, "Bounded creep"). creep_used carries
// the creep made so far (reset with xi when the contact opens); it is needed when creep_length > 0.
// 0: no bound. free_direction (a unit vector in the tangent plane, or null): the bound counts and
// caps only the creep across it, and the creep along it stays free. A flank's running direction:
// the arcs' micro-slip under torque is a steady creep along it that would use up the bound, while
// the entry's memory and a clamping imbalance act across it (docs/element_model.md).
inline TangentialResult spring_slider(const FrictionLaw& law, double stiffness, double damping, double normal_force,
                                      const Eigen::Vector3d& slip, double dt, Eigen::Vector3d& xi, double relaxation_time = 0,
                                      double creep_velocity = 0, double creep_length = 0, double* creep_used = nullptr,
                                      const Eigen::Vector3d* free_direction = nullptr);

// The creep rate r of the stuck spring (above) [1/s]; 0 for an elastic stick.
inline double stick_creep_rate(double stiffness, double limit, double relaxation_time, double creep_velocity) {
  double rate = relaxation_time > 0 ? 1.0 / relaxation_time : 0.0;
  if (creep_velocity > 0 && limit > 0) rate += stiffness * creep_velocity / limit;
  return rate;
}

// The bounded creep's cap: the step's creep (from the stretched spring `held` to the relaxed
// `trial`) shortened along its line to `left`, what is left of the bound; `creep` is what the step
// makes. With a free direction only the creep across it is counted and shortened. Out of line, so
// the common path of spring_slider stays as small as it was.
[[gnu::noinline]] inline Eigen::Vector3d cap_creep(const Eigen::Vector3d& held, const Eigen::Vector3d& trial, double left,
                                                   double& creep, const Eigen::Vector3d* free_direction) {
  Eigen::Vector3d across = trial - held;
  if (free_direction) across -= across.dot(*free_direction) * *free_direction;
  const double made = across.norm();
  creep = std::min(made, left);
  return made > left ? Eigen::Vector3d(trial - across * (1.0 - left / made)) : trial;
}

// Friction straight from the law (no history): -friction_force(law, slip, FN).
inline TangentialResult direct_friction(const FrictionLaw& law, double normal_force, const Eigen::Vector3d& slip);

// Definitions inline: every contact of every step calls them.
inline double sliding_limit(const FrictionLaw& law, double speed, double fn, bool sticking) {
  if (!(fn > 0)) return 0.0;
  switch (law.model) {
    case FrictionModel::coulomb: return law.mu * fn;
    case FrictionModel::coulomb_static: return (sticking ? law.mu_static : law.mu) * fn;
    case FrictionModel::stribeck:
    case FrictionModel::continuous_stribeck: return (stribeck_curve(law, speed) + law.viscous_slope * speed) * fn;
    case FrictionModel::viscous:
    case FrictionModel::viscoplastic: return std::fabs(friction_force(law, speed, fn));
  }
  return 0.0;
}

// Always inlined into point_contact: every contact point of every step calls it (out of line it
// costs 3 % of the reference step).
[[gnu::always_inline]] inline TangentialResult spring_slider(const FrictionLaw& law, double k, double c, double fn,
                                                             const Eigen::Vector3d& slip, double dt, Eigen::Vector3d& xi,
                                                             double relaxation_time, double creep_velocity, double creep_length,
                                                             double* creep_used, const Eigen::Vector3d* free_direction) {
  TangentialResult r;
  if (!(fn > 0)) {
    xi.setZero();
    if (creep_used) *creep_used = 0;
    return r;
  }
  const double speed = slip.norm();
  const double limit = sliding_limit(law, speed, fn, true);
  // Creep by implicit Euler, (xi_new - xi) / dt = slip - r xi_new: stable for any step. A bounded
  // creep makes only what is left of its length (across its free direction, if it has one).
  const double rate = stick_creep_rate(k, limit, relaxation_time, creep_velocity);
  Eigen::Vector3d xi_trial = rate > 0 ? Eigen::Vector3d((xi + slip * dt) / (1.0 + dt * rate)) : Eigen::Vector3d(xi + slip * dt);
  const bool bounded = creep_length > 0 && creep_used && rate > 0;
  double creep = 0;
  if (bounded) xi_trial = cap_creep(xi + slip * dt, xi_trial, creep_length - *creep_used, creep, free_direction);
  const Eigen::Vector3d trial = -k * xi_trial - c * slip;
  const double trial_norm = trial.norm();
  if (trial_norm <= limit) {
    xi = xi_trial;
    r.force = trial;
    if (bounded) *creep_used = std::min(creep_length, *creep_used + creep);  // a sliding step is sliding, not creep
  } else {
    // Slide: the force sits on the limit of the current speed, opposing the trial direction;
    // the spring keeps only what that force stretches it to. (Only the static law has a sliding
    // limit below its sticking one.)
    const double slide_limit = law.model == FrictionModel::coulomb_static ? sliding_limit(law, speed, fn, false) : limit;
    r.force = trial * (slide_limit / trial_norm);
    xi = -r.force / k;
    r.sliding = true;
  }
  r.elastic_energy = 0.5 * k * xi.squaredNorm();
  return r;
}

inline TangentialResult direct_friction(const FrictionLaw& law, double fn, const Eigen::Vector3d& slip) {
  TangentialResult r;
  r.force = -friction_force(law, slip, fn);
  r.sliding = slip.squaredNorm() > 0;
  return r;
}

}  // namespace pushbelt
