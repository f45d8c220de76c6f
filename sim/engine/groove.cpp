#include "sim/engine/groove.hpp"

#include <cmath>

namespace pushbelt {

GrooveSample groove_at(const Model& m, const Data& d, int p, double r, double cos_t, double sin_t) {
  const PulleyModel& pm = m.pulley[p];
  const double c_moveable = d.pulley[p].c;
  const double c_plus = pm.fixed_side > 0 ? pm.c_fixed : c_moveable;
  const double c_minus = pm.fixed_side > 0 ? c_moveable : pm.c_fixed;
  GrooveSample g;
  g.width = c_plus - c_minus + 2.0 * r * pm.tan_beta;
  if (!pm.deformable) return g;
  for (int side : {+1, -1}) {
    const double w = field_sample(d.sheave_face[face_index(p, side)].field, r, cos_t, sin_t).w;
    g.width += w;
    (side == pm.fixed_side ? g.deflection_fixed : g.deflection_moveable) = w;
  }
  return g;
}

double groove_running_radius(const PulleyModel& pm, double r, double width) {
  return r - (width - pm.pitch_width) / (2.0 * pm.tan_beta);
}

double sliding_angle(double friction_tangential, double friction_radial) {
  if (friction_tangential == 0 && friction_radial == 0) return 0.0;
  return std::atan2(-friction_radial, std::fabs(friction_tangential));
}

}  // namespace pushbelt
