// Tangential contact of the DEM: a spring-slider (Cundall-Strack) whose sliding limit is the
// friction law of fig 2.4 evaluated at the current sliding speed. The elastic displacement xi
// holds true stick without creep drift; when the spring force exceeds the limit the contact
// slides and xi is shortened to the limit. With `spring_slider` off, the force comes straight from
// a continuous friction law (viscous, viscoplastic, continuous-stribeck).
#pragma once

#include <Eigen/Core>

#include "contact/friction.hpp"

namespace pushbelt {

struct TangentialResult {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // on the first body, opposing its sliding
  bool sliding = false;
  double dissipation = 0;     // friction power taken out of the relative motion, less the spring's storage rate [W]
  double elastic_energy = 0;  // 1/2 kt |xi|^2 [J]
};

// The largest friction force the contact carries at sliding speed |v|: the law's sliding value,
// with the static value for a sticking contact of a set-valued law and the Stribeck curve (without
// the arctan regularisation, which the spring replaces) for the Stribeck laws.
double sliding_limit(const FrictionLaw& law, double speed, double normal_force, bool sticking);

// One step of the spring-slider. slip: relative tangential velocity of the first body against the
// second (in the tangent plane); xi: elastic displacement, already in the current tangent plane,
// updated in place; dt: the time step.
TangentialResult spring_slider(const FrictionLaw& law, double stiffness, double damping, double normal_force,
                               const Eigen::Vector3d& slip, double dt, Eigen::Vector3d& xi);

// Friction straight from the law (no history): -friction_force(law, slip, FN).
TangentialResult direct_friction(const FrictionLaw& law, double normal_force, const Eigen::Vector3d& slip);

}  // namespace pushbelt
