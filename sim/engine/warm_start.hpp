// Where the assembly puts the blocks and ring nodes along the loop: evenly for a cold start, or
// by the reduced pushbelt model's force state for a warm one (WarmStartModel in model.hpp,
// simulation.warm_start: reduced).
#pragma once

#include <vector>

#include "belt/belt_path.hpp"
#include "sim/engine/measurement.hpp"
#include "sim/engine/model.hpp"

namespace pushbelt {

// The moveable secondary face of the warm start: where the groove's pitch radius is the belt's
// running radius plus the secondary's sink.
double warm_secondary_face(const Model& m);

// The warm start's band tension S and block compression Q at a point of the loop [N]: the arcs'
// profiles at the point's wrap angle (clamped to the profile's wrap), the strands' constant values
// (strand A is the lower one, out of the primary).
double warm_tension_at(const WarmStartModel& w, const PathPoint& p);
double warm_compression_at(const WarmStartModel& w, const PathPoint& p);

// Arc length of every block's rocking edge along `edges`, the loop of rocking edges. Cold: evenly
// spaced, the play shared between all blocks. Warm: blocks touch wherever the model has
// compression, pressed together by it (linear contact points), and the play is shared between the
// blocks where it has none (the thesis's gap of fig 2.14).
std::vector<double> block_stations(const Model& m, const BeltCurve& edges);

// Arc length of every node of a ring layer along its curve, and the factor on the layer's mean
// speed at each node. Cold: evenly spaced at the mean speed. Warm: spaced as the model's tension
// stretches the layer, node spacing in proportion to 1 + (S - S_mean) / (packs layers EA), and
// moving as fast as that stretch asks of a steady flow of ring material.
struct LayerStations {
  std::vector<double> s, speed_factor;
};
LayerStations ring_layer_stations(const Model& m, const BeltCurve& layer);

// The forces of the belt as assemble_belt leaves it, by one force evaluation before any step: the
// belt's axial push on each moveable sheave, the rings' tension (both packs, mean over the nodes)
// and the mean block-block force on each strand (sim/engine/measurement.cpp's measure). The warm
// start matches the first three to its model (sim/scenario/build_warm_start.cpp).
struct AssembledForces {
  double axial[2] = {0, 0};
  double band_tension = 0;
  StrandCompression strands;
};
AssembledForces assembled_forces(const Model& m);

}  // namespace pushbelt
