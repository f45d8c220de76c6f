#include "sim/engine/model.hpp"

namespace pushbelt {

double PulleyModel::radius_for_c(double c_moveable) const {
  const double width_offset = fixed_side * (c_fixed - c_moveable);  // c_plus - c_minus
  return (pitch_width - width_offset) / (2.0 * tan_beta);
}

}  // namespace pushbelt
