#include "contact/friction.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace pushbelt {
namespace {

constexpr std::array<FrictionModel, 6> models = {FrictionModel::coulomb,      FrictionModel::coulomb_static,
                                                 FrictionModel::viscous,      FrictionModel::viscoplastic,
                                                 FrictionModel::stribeck,     FrictionModel::continuous_stribeck};

double sign(double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); }

}  // namespace

std::string_view friction_model_name(FrictionModel m) {
  switch (m) {
    case FrictionModel::coulomb: return "coulomb";
    case FrictionModel::coulomb_static: return "static";
    case FrictionModel::viscous: return "viscous";
    case FrictionModel::viscoplastic: return "viscoplastic";
    case FrictionModel::stribeck: return "stribeck";
    case FrictionModel::continuous_stribeck: return "continuous-stribeck";
  }
  return "?";
}

std::optional<FrictionModel> friction_model_from_name(std::string_view name) {
  for (FrictionModel m : models) {
    if (friction_model_name(m) == name) return m;
  }
  return std::nullopt;
}

std::span<const FrictionModel> all_friction_models() { return models; }

bool is_set_valued(FrictionModel m) {
  return m == FrictionModel::coulomb || m == FrictionModel::coulomb_static || m == FrictionModel::stribeck;
}

double friction_force(const FrictionLaw& law, double v, double fn) {
  if (law.model == FrictionModel::viscous) return law.viscous_damping * v;
  if (!(fn > 0)) return 0.0;
  switch (law.model) {
    case FrictionModel::coulomb:
    case FrictionModel::coulomb_static:
      return law.mu * fn * sign(v);
    case FrictionModel::viscoplastic:
      return sign(v) * std::min(law.viscous_damping * std::fabs(v), law.mu * fn);
    case FrictionModel::stribeck:
      if (v == 0.0) return 0.0;
      return (sign(v) * stribeck_curve(law, std::fabs(v)) + law.viscous_slope * v) * fn;
    case FrictionModel::continuous_stribeck:
      return (2.0 / std::numbers::pi * std::atan(v / law.regularization_velocity) * stribeck_curve(law, std::fabs(v)) +
              law.viscous_slope * v) *
             fn;
    case FrictionModel::viscous:
      break;
  }
  return 0.0;
}

double friction_coefficient(const FrictionLaw& law, double v, double fn) {
  if (!(fn > 0)) return 0.0;
  return friction_force(law, v, fn) / fn;
}

double static_limit(const FrictionLaw& law, double fn) {
  if (!(fn > 0)) return 0.0;
  switch (law.model) {
    case FrictionModel::coulomb: return law.mu * fn;
    case FrictionModel::coulomb_static:
    case FrictionModel::stribeck: return law.mu_static * fn;
    default: return 0.0;
  }
}

Eigen::Vector3d friction_force(const FrictionLaw& law, const Eigen::Vector3d& sliding_velocity, double fn) {
  const double speed = sliding_velocity.norm();
  if (speed == 0.0) return Eigen::Vector3d::Zero();
  return sliding_velocity * (friction_force(law, speed, fn) / speed);
}

}  // namespace pushbelt
