// Helpers for tests of the element-level simulator: the reference Model with overrides, and a Data
// whose bodies are parked far apart (no contacts) so a test can place the few it needs.
#pragma once

#include <vector>

#include "sim/engine/belt_assembly.hpp"
#include "sim/engine/data.hpp"
#include "sim/engine/model.hpp"
#include "sim/scenario/scenario.hpp"
#include "tests/support/scenes.hpp"

namespace pushbelt::test {

using scenes::reference_model;

// Every block upright (geometry frame = world frame), 0.1 m apart along z, 1 m above the
// pulleys; every ring node further up; everything at rest, shafts at rest.
inline void park_everything(const Model& m, Data& d) {
  for (int b = 0; b < m.block.count; ++b) {
    d.blocks.q[b] = Quat(m.block.R_gb).normalized();
    d.block_rot[b] = d.blocks.q[b].toRotationMatrix();
    d.blocks.pos[b] = Vec3(0.0, 1.0, 0.1 * b) + m.block.com_geom;
    d.blocks.vel[b].setZero();
    d.blocks.omega_body[b].setZero();
  }
  for (std::size_t i = 0; i < d.rings.pos.size(); ++i) {
    d.rings.pos[i] = Vec3(0.001 * double(i), 5.0, 0.0);
    d.rings.vel[i].setZero();
  }
  for (int p = 0; p < 2; ++p) {
    d.pulley[p] = PulleyState{};
    d.pulley[p].c = m.pulley[p].c_target;
  }
}

// Places block b with its rocking edge at a world point, geometry axes along the columns of frame.
inline void place_block(const Model& m, Data& d, int b, const Vec3& rocking_edge, const Mat3& frame) {
  d.blocks.q[b] = Quat(frame * m.block.R_gb).normalized();
  d.block_rot[b] = d.blocks.q[b].toRotationMatrix();
  d.blocks.pos[b] = rocking_edge + frame * m.block.com_geom;
}

}  // namespace pushbelt::test
