// The groove of a pulley as the deformable sheaves shape it: its width and each face's deflection
// at a point of the wrap, and the sliding angle of a block from its flank friction. Used by the
// measurements along the wrap (wrap.csv, blocks.csv) and the shift experiment.
#pragma once

#include "sim/engine/data.hpp"
#include "sim/engine/model.hpp"

namespace pushbelt {

struct GrooveSample {
  double width = 0;                // axial distance between the two faces [m]
  double deflection_fixed = 0;     // of the fixed face, away from the belt [m]
  double deflection_moveable = 0;  // of the moveable face [m]
};

// The groove of pulley p at radius r and direction (cos_t, sin_t) about its axis: the cones'
// width c_plus - c_minus + 2 r tan(beta) plus both faces' deflections.
GrooveSample groove_at(const Model& m, const Data& d, int p, double r, double cos_t, double sin_t);

// Running radius the groove gives a block of pitch width b where the groove is `width` wide at
// radius r: the faces converge at 2 tan(beta) per metre inward, so dr = -(width - b) / (2 tan beta).
double groove_running_radius(const PulleyModel& pm, double r, double width);

// Angle of the block's sliding on the sheave out of the running direction, from the friction on
// it (opposite to the sliding): positive when the block slides outward [rad].
double sliding_angle(double friction_tangential, double friction_radial);

}  // namespace pushbelt
