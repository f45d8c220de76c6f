#include "sim/engine/data.hpp"

#include "belt/ring_axial_implicit.hpp"

namespace pushbelt {

const char* StageTimers::name(int i) {
  static const char* names[count] = {"kinematics", "block_sheave", "block_block", "block_ring",
                                     "ring_ring",  "ring_gather",  "pulleys",     "integrate",
                                     "sheave_deflection"};
  return i >= 0 && i < count ? names[i] : "?";
}

Data make_data(const Model& m) {
  Data d;
  const int nb = m.block.count;
  const int nn = m.ring.node_count();
  d.blocks.pos.assign(nb, Vec3::Zero());
  d.blocks.vel.assign(nb, Vec3::Zero());
  d.blocks.omega_body.assign(nb, Vec3::Zero());
  d.blocks.q.assign(nb, Quat::Identity());
  d.rings.pos.assign(nn, Vec3::Zero());
  d.rings.vel.assign(nn, Vec3::Zero());
  d.flank.assign(std::size_t(nb) * m.block.flank_points.size(), ContactPoint{});
  d.face.assign(std::size_t(nb) * 4, ContactPoint{});
  d.nose.assign(nb, ContactPoint{});
  const std::size_t saddles = std::size_t(nb) * 2 * m.block.saddle_per_pack;
  d.saddle.assign(saddles, ContactPoint{});
  d.head.assign(std::size_t(nb) * 2, ContactPoint{});
  d.ring_ring.assign(nn, ContactPoint{});
  d.saddle_hint.assign(saddles, SplineHint{});
  d.head_hint.assign(std::size_t(nb) * 2, SplineHint{});
  d.ring_hint.assign(nn, SplineHint{});
  if (m.ring_pillar_on) {
    d.pillar.assign(std::size_t(nb) * 2 * m.ring.layers, ContactPoint{});
    d.pillar_hint.assign(std::size_t(nb) * 2 * m.ring.layers, SplineHint{});
    d.acc.pillar.assign(std::size_t(nb) * 2 * m.ring.layers, RingCoupling{});
    d.pillar_clear.assign(std::size_t(nb) * 2, 0.0);
    d.pillar_touching.assign(std::size_t(nb) * 2, 0);
  }
  if (m.ring_ring_normal_from_blocks) d.node_block.assign(nn, 0);
  d.block_pulley.assign(nb, -1);
  if (m.pulley[primary].deformable || m.pulley[secondary].deformable) {
    d.flank_load.assign(std::size_t(nb) * m.block.flank_points.size(), FlankLoad{});
  }
  for (int p = 0; p < 2; ++p) {
    if (!m.pulley[p].deformable) continue;
    for (int side : {+1, -1}) d.sheave_face[face_index(p, side)] = make_face_state(m.pulley[p].face_deflection[side > 0 ? 0 : 1]);
  }
  d.block_rot.assign(nb, Mat3::Identity());
  d.block_omega.assign(nb, Vec3::Zero());
  d.segment_tension.assign(nn, 0.0);
  d.segment_rate.assign(nn, 0.0);
  d.ring_scale.assign(nn, 1.0);
  d.segment_dir.assign(nn, Vec3::Zero());
  d.acc.saddle.assign(saddles, RingCoupling{});
  d.acc.head.assign(std::size_t(nb) * 2, RingCoupling{});
  d.acc.layer.assign(nn, RingCoupling{});
  d.acc.sheave.assign(nb, SheaveReaction{});
  d.segment_power.assign(nn, 0.0);
  d.segment_elastic.assign(nn, 0.0);
  if (m.ring.implicit_axial) {
    d.ring_tau.assign(nn, 0.0);
    d.ring_solve_scratch.assign(std::size_t(m.ring.layer_count()) * implicit_axial_scratch(m.ring.nodes), 0.0);
    d.ring_axial_coefficients.assign(std::size_t(m.ring.layer_count()), ImplicitAxial{});
  }
  d.acc.block_force.assign(nb, Vec3::Zero());
  d.acc.block_torque.assign(nb, Vec3::Zero());
  d.acc.node_force.assign(nn, Vec3::Zero());
  d.acc.pair_force.assign(nb, Vec3::Zero());
  d.acc.pair_torque_front.assign(nb, Vec3::Zero());
  d.acc.pair_torque_back.assign(nb, Vec3::Zero());
  d.power.flank.assign(nb, 0.0);
  d.power.pair.assign(nb, 0.0);
  d.power.block_ring.assign(nb, 0.0);
  d.power.ring_ring.assign(nn, 0.0);
  return d;
}

// Translational and rotational energy of every body, rotation in the principal frame.
double kinetic_energy(const Model& m, const Data& d) {
  double e = 0;
  const Vec3& I = m.block.principal_inertia;
  for (int b = 0; b < m.block.count; ++b) {
    const Vec3& w = d.blocks.omega_body[b];
    e += 0.5 * m.block.mass * d.blocks.vel[b].squaredNorm() + 0.5 * (I.array() * w.array() * w.array()).sum();
  }
  for (int l = 0; l < m.ring.layer_count(); ++l) {
    const double mass = m.ring.node_mass[l % m.ring.layers];
    for (int i = 0; i < m.ring.nodes; ++i) e += 0.5 * mass * d.rings.vel[std::size_t(l) * m.ring.nodes + i].squaredNorm();
  }
  for (int p = 0; p < 2; ++p) {
    e += 0.5 * m.pulley[p].shaft_inertia * d.pulley[p].omega * d.pulley[p].omega;
    if (m.pulley[p].sheave_control == SheaveControl::force) e += 0.5 * m.pulley[p].sheave_mass * d.pulley[p].c_rate * d.pulley[p].c_rate;
  }
  return e;
}

void allocate_capture(Data& d) {
  ContactCapture& c = d.capture;
  c.flank.assign(d.flank.size(), ContactDetail{});
  c.face.assign(d.face.size(), ContactDetail{});
  c.nose.assign(d.nose.size(), ContactDetail{});
  c.saddle.assign(d.saddle.size(), ContactDetail{});
  c.head.assign(d.head.size(), ContactDetail{});
  c.ring_ring.assign(d.ring_ring.size(), ContactDetail{});
  c.pillar.assign(d.pillar.size(), ContactDetail{});
}

}  // namespace pushbelt
