#include "contact/spring_slider.hpp"

#include <cmath>

namespace pushbelt {

double sliding_limit(const FrictionLaw& law, double speed, double fn, bool sticking) {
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

TangentialResult spring_slider(const FrictionLaw& law, double k, double c, double fn, const Eigen::Vector3d& slip, double dt,
                               Eigen::Vector3d& xi) {
  TangentialResult r;
  if (!(fn > 0)) {
    xi.setZero();
    return r;
  }
  const double stored_before = 0.5 * k * xi.squaredNorm();
  const Eigen::Vector3d xi_trial = xi + slip * dt;
  const Eigen::Vector3d trial = -k * xi_trial - c * slip;
  const double trial_norm = trial.norm();
  const double speed = slip.norm();
  const double limit = sliding_limit(law, speed, fn, true);
  if (trial_norm <= limit) {
    xi = xi_trial;
    r.force = trial;
  } else {
    // Slide: the force sits on the limit of the current speed, opposing the trial direction;
    // the spring keeps only what that force stretches it to. (Only the static law has a sliding
    // limit below its sticking one.)
    const double slide_limit = law.model == FrictionModel::coulomb_static ? sliding_limit(law, speed, fn, false) : limit;
    r.force = trial * (slide_limit / trial_norm);
    xi = -r.force / k;
    r.sliding = true;
  }
  // The friction force's work rate on the sliding, less what went into the spring, is dissipated.
  r.elastic_energy = 0.5 * k * xi.squaredNorm();
  r.dissipation = -r.force.dot(slip) - (r.elastic_energy - stored_before) / dt;
  return r;
}

TangentialResult direct_friction(const FrictionLaw& law, double fn, const Eigen::Vector3d& slip) {
  TangentialResult r;
  r.force = -friction_force(law, slip, fn);
  r.sliding = slip.squaredNorm() > 0;
  r.dissipation = -r.force.dot(slip);
  return r;
}

}  // namespace pushbelt
