// The health check of a run: a state the model can no longer mean (a non-finite number, a
// penetration beyond what a penalty contact stands for) stops the run with a diagnosis.
#include "sim/engine/health.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pushbelt {

std::string check_health(const Model& m, const Data& d) {
  std::ostringstream why;
  // Non-finite state, each with the keys that usually put it there.
  for (int b = 0; b < m.block.count; ++b) {
    if (!d.blocks.pos[b].allFinite() || !d.blocks.vel[b].allFinite() || !d.blocks.omega_body[b].allFinite()) {
      why << "block " << b << ": position or velocity is not finite (look at belt.block.*, contact.* and operation.* against the reference)";
      return why.str();
    }
  }
  for (std::size_t i = 0; i < d.rings.pos.size(); ++i) {
    if (!d.rings.pos[i].allFinite() || !d.rings.vel[i].allFinite()) {
      why << "ring layer " << i / m.ring.nodes << " node " << i % m.ring.nodes
          << ": position or velocity is not finite (look at belt.rings.*, contact.ring_ring, contact.block_ring and operation.*)";
      return why.str();
    }
  }
  for (int p = 0; p < 2; ++p) {
    const PulleyState& ps = d.pulley[p];
    if (!std::isfinite(ps.omega) || !std::isfinite(ps.c) || !std::isfinite(ps.angle) || !std::isfinite(ps.c_rate) ||
        !std::isfinite(ps.drive_torque)) {
      const char* name = p == primary ? "primary" : "secondary";
      why << name << " pulley: speed, drive torque or sheave position is not finite (look at variator." << name
          << ".shaft_inertia, variator." << name << ".moveable_sheave_mass and operation.*)";
      return why.str();
    }
  }
  const Energy& e = d.energy;
  for (double v : {e.input_work, e.output_work}) {
    if (!std::isfinite(v)) {
      why << "the work put in or taken out is not finite (operation.* speeds and torques far out of scale)";
      return why.str();
    }
  }
  for (int face = 0; face < 4; ++face) {
    if (!m.pulley[face / 2].deformable) continue;
    const SheaveFaceState& st = d.sheave_face[face];
    if (!std::isfinite(st.stored) || !std::all_of(st.field.table.begin(), st.field.table.end(), [](double v) { return std::isfinite(v); })) {
      why << (face < 2 ? "primary" : "secondary") << " sheave face " << (face % 2 == 0 ? "+z" : "-z")
          << ": deflection is not finite";
      return why.str();
    }
  }
  // Penetrations a penalty contact can still mean: a tenth of a block thickness, half a ring layer.
  const double block_limit = 0.1 * m.block.geom.thickness;
  const double ring_limit = 0.5 * m.ring.thickness;
  auto deepest = [](const std::vector<ContactPoint>& cps, std::size_t& where) {
    double worst = 0;
    for (std::size_t i = 0; i < cps.size(); ++i) {
      if (cps[i].penetration > worst) {
        worst = cps[i].penetration;
        where = i;
      }
    }
    return worst;
  };
  std::size_t i = 0;
  const std::size_t np = m.block.flank_points.size();
  if (double w = deepest(d.flank, i); w > block_limit) {
    why << "block " << i / np << ": flank penetration " << w * 1e6 << " um into the "
        << (d.block_pulley[i / np] == primary ? "primary" : "secondary") << " sheave exceeds " << block_limit * 1e6
        << " um (the clamping force is too high for contact.block_pulley.stiffness, or the step too large)";
    return why.str();
  }
  if (double w = deepest(d.face, i); w > block_limit) {
    why << "block " << i / 4 << ": face penetration " << w * 1e6 << " um into block " << (i / 4 + 1) % m.block.count
        << " exceeds " << block_limit * 1e6 << " um (the compression is too high for contact.block_block.stiffness)";
    return why.str();
  }
  if (double w = deepest(d.saddle, i); w > ring_limit) {
    why << "block " << i / (2 * m.block.saddle_per_pack) << ": saddle penetration " << w * 1e6 << " um into the inner ring layer exceeds "
        << ring_limit * 1e6 << " um (the ring load is too high for contact.block_ring.stiffness)";
    return why.str();
  }
  if (double w = deepest(d.ring_ring, i); w > ring_limit) {
    why << "ring layer " << i / m.ring.nodes << " node " << i % m.ring.nodes << ": penetration " << w * 1e6
        << " um into the layer beneath exceeds " << ring_limit * 1e6 << " um (the ring pressure is too high for contact.ring_ring.stiffness)";
    return why.str();
  }
  return {};
}

}  // namespace pushbelt
