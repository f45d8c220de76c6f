// Assembly and start-up state of the element-level simulator: blocks and ring nodes on the rigid
// path at the operating ratio, moving at the belt speed, rings pretensioned to carry the clamping
// force, shafts at their speeds and the sheaves at the ratio.
#pragma once

#include "belt/belt_path.hpp"
#include "sim/engine/data.hpp"
#include "sim/engine/model.hpp"

namespace pushbelt {

// The pitch-line curve of the assembled belt (with the misalignment of the two belt planes).
BeltCurve pitch_curve(const Model& m);

// Fills the state of d. Blocks sit evenly spaced along the pitch line (the play shared equally
// between them), their rocking edges on it; ring nodes evenly spaced on their offset curves; the
// force-controlled moveable sheaves start closed by the flank compression expected at their force.
// A warm start (m.warm) assembles on its radii instead, with the blocks and nodes placed by its
// force state (sim/engine/warm_start.hpp).
// The energy books start from this state (start_energy_books).
void assemble_belt(const Model& m, Data& d);

// The frame of a block whose rocking edge sits at a path point: geometry axes x = tangent,
// y = outward normal, z = x cross y, as a rotation geometry -> world.
Mat3 block_geometry_frame(const PathPoint& p);

}  // namespace pushbelt
