// The ring packs: the shape and axial elasticity of every layer, blocks on the inner layer and
// under the outer layer, layer on layer; then each layer gathers the forces on its nodes.
#include <cmath>

#include "belt/ring_layer.hpp"
#include "contact/ring_spline.hpp"
#include "sim/engine/stages.hpp"

namespace pushbelt {
namespace {

void set_coupling(RingCoupling& c, const SplinePoint& sp, const Vec3& force) {
  c.segment = sp.segment;
  c.weight = sp.weights;
  c.force = force;
}

// Adds the spline-point forces of the couplings [first, last), all on the layer of n nodes whose
// first node is `base`, to its nodes in coupling order: a node gets its sums in the same order
// whichever thread gathers its layer. A zero force is skipped (adding it would change no bit).
void scatter_onto_layer(const RingCoupling* first, const RingCoupling* last, std::size_t base, int n,
                        std::vector<Vec3>& node_force) {
  const Vec3 zero = Vec3::Zero();
  for (const RingCoupling* c = first; c < last; ++c) {
    if (c->force == zero) continue;
    const std::array<int, 4> node = spline_support(c->segment, n);
    for (int k = 0; k < 4; ++k) node_force[base + node[k]] += c->weight[k] * c->force;
  }
}

// One saddle point under the inner layer of its pack (the layer's nodes from `base`): the contact
// that pushes the ring outward along the saddle normal `up`, its record, walking hint and ring
// coupling. Returns the force on the ring. A crowned saddle changes only this function.
Vec3 saddle_contact(const Model& m, Data& d, const PointContactLaw& law, int b, const Vec3& s, const Vec3& up, std::size_t base,
                    ContactPoint& cp, SplineHint& h, RingCoupling& coupling) {
  const int n = m.ring.nodes;
  const SplinePoint sp = closest_on_spline({&d.rings.pos[base], &d.ring_scale[base], n}, s, h.segment, h.u);
  h = {sp.segment, sp.u};
  const double penetration = 0.5 * m.ring.thickness - (sp.position - s).dot(up);
  const Vec3 v_rel = spline_velocity(&d.rings.vel[base], sp) - block_point_velocity(d, b, s);
  const PointContactResult r = body_contact(law, d.block_rot[b], up, penetration, v_rel, m.opt.dt, cp);
  set_coupling(coupling, sp, r.force);
  return r.force;
}

}  // namespace

void stage_ring_segments(const Model& m, Data& d) {
  const int n = m.ring.nodes;
  const int layers = m.ring.layers;
  const double EA = m.ring.EA;
  const bool damped = m.opt.on(Part::ring_damping);
  const IndexRange mine = my_nodes(m, d);
  for (int idx = mine.begin; idx < mine.end; ++idx) {
    const int l = idx / n;
    const int i = idx % n;
    const std::size_t next = std::size_t(l) * n + (i + 1) % n;
    const double damping = damped ? m.ring.axial_damping[l % layers] : 0.0;
    const SegmentForce f = segment_force(EA, m.ring.segment_rest[l % layers], damping, d.rings.pos[idx],
                                         d.rings.pos[next], d.rings.vel[idx], d.rings.vel[next]);
    d.segment_dir[idx] = f.direction;
    d.segment_rate[idx] = f.rate;
    d.segment_tension[idx] = f.tension;
    d.segment_power[idx] = f.power;
    d.segment_elastic[idx] = f.elastic;
  }
}

void stage_ring_tangents(const Model& m, Data& d) {
  const int n = m.ring.nodes;
  const IndexRange mine = my_nodes(m, d);
  for (int idx = mine.begin; idx < mine.end; ++idx) {
    const int i = idx % n;
    const std::size_t prev = std::size_t(idx / n) * n + (i + n - 1) % n;
    d.ring_scale[idx] = tangent_scale_of_directions(d.segment_dir[prev], d.segment_dir[idx]);
  }
}

void stage_block_ring(const Model& m, Data& d) {
  const int nb = m.block.count;
  const int n = m.ring.nodes;
  const double half_t = 0.5 * m.ring.thickness;
  const double dt = m.opt.dt;
  PointContactLaw law = m.block_ring;
  law.friction = m.opt.on(Part::block_ring_friction);
  PointContactLaw saddle_law = m.block_saddle;
  saddle_law.friction = law.friction;
  const int sp = m.block.saddle_per_pack;
  const IndexRange mine = my_blocks(m, d);
  for (int b = mine.begin; b < mine.end; ++b) {
    const Mat3& R = d.block_rot[b];
    const Vec3& p = d.blocks.pos[b];
    const Vec3 up = R * m.block.radial_axis;  // the saddle normal, outward
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
    double power = 0;
    for (int pack = 0; pack < 2; ++pack) {
      const int c = b * 2 + pack;     // the contact records
      const int cc = pack * nb + b;   // the couplings
      // Saddle points under the inner layer, across the thickness: push the ring outward.
      {
        const std::size_t base = std::size_t(m.ring.layer_index(pack, 0)) * n;
        for (int i = 0; i < sp; ++i) {
          const std::size_t rec = std::size_t(c) * sp + i;  // record and hint: (b * 2 + pack) * sp + i
          const std::size_t cpl = std::size_t(cc) * sp + i;  // coupling: (pack * nb + b) * sp + i
          const Vec3 s = p + R * m.block.saddle_points[std::size_t(pack) * sp + i];
          const Vec3 f = saddle_contact(m, d, saddle_law, b, s, up, base, d.saddle[rec], d.saddle_hint[rec], d.acc.saddle[cpl]);
          force -= f;
          torque -= (s - p).cross(f);
          power += d.saddle[rec].power;
        }
      }
      // Head underside over the outer layer: pushes the ring inward. The slot leaves the pack a
      // clearance of a few tenths of a millimetre, so the head is mostly far from the ring: a head
      // more than 20 um clear is looked at again only every 16th step (it cannot close 20 um in 16
      // steps unless the ring moves radially at more than 1 m/s relative to the block).
      if (d.head[c].penetration < -20e-6 && d.step % 16 != 0) {
        // Written only if it is not zero already: the line stays where the gather read it.
        if (d.acc.head[cc].force != Vec3::Zero()) d.acc.head[cc].force.setZero();
        d.head[c].normal_force = 0;
        d.head[c].friction.setZero();
        d.head[c].power = 0;
        d.head[c].elastic = 0;
      } else {
        const std::size_t base = std::size_t(m.ring.layer_index(pack, m.ring.layers - 1)) * n;
        const Vec3 s = p + R * m.block.head_points[pack];
        SplineHint& h = d.head_hint[c];
        const SplinePoint sp = closest_on_spline({&d.rings.pos[base], &d.ring_scale[base], n}, s, h.segment, h.u);
        h = {sp.segment, sp.u};
        const double penetration = (sp.position - s).dot(up) + half_t;
        const Vec3 v_rel = spline_velocity(&d.rings.vel[base], sp) - block_point_velocity(d, b, s);
        const PointContactResult r = body_contact(law, R, -up, penetration, v_rel, dt, d.head[c]);
        set_coupling(d.acc.head[cc], sp, r.force);
        force -= r.force;
        torque -= (s - p).cross(r.force);
        power += r.power;
      }
    }
    d.acc.block_force[b] += force;
    d.acc.block_torque[b] += torque;
    d.power.block_ring[b] = power;
  }
}

void stage_ring_ring(const Model& m, Data& d) {
  const int n = m.ring.nodes;
  const int layers = m.ring.layers;
  const double t = m.ring.thickness;
  const double dt = m.opt.dt;
  PointContactLaw law = m.ring_ring;
  law.friction = m.opt.on(Part::ring_ring_friction);
  const IndexRange mine = my_nodes(m, d);
  for (int idx = mine.begin; idx < mine.end; ++idx) {
    const int l = idx / n;
    const int k = l % layers;
    RingCoupling& coupling = d.acc.layer[idx];
    if (k == 0) {
      coupling.force.setZero();
      d.power.ring_ring[idx] = 0;
      continue;
    }
    const std::size_t below = std::size_t(l - 1) * n;
    const Vec3& x = d.rings.pos[idx];
    SplineHint& h = d.ring_hint[idx];
    const SplinePoint sp = closest_on_spline({&d.rings.pos[below], &d.ring_scale[below], n}, x, h.segment, h.u);
    h = {sp.segment, sp.u};
    // Outward normal of the layer beneath, in the belt plane: tangent x z for a counter-clockwise
    // loop.
    const Vec3 normal = Vec3(sp.tangent.y(), -sp.tangent.x(), 0.0).normalized();
    const double penetration = t - (x - sp.position).dot(normal);
    const Vec3 v_rel = d.rings.vel[idx] - spline_velocity(&d.rings.vel[below], sp);
    ContactPoint& cp = d.ring_ring[idx];
    const PointContactResult r = point_contact(law, normal, penetration, v_rel, dt, cp.xi);
    record_contact(cp, normal, penetration, r);
    set_coupling(coupling, sp, -r.force);
    d.power.ring_ring[idx] = r.power;
  }
}

// One layer per iteration: its nodes' contact forces in a fixed order (saddles, heads, then the
// layer above, as the couplings are laid out), then each node's own contact with the layer
// beneath and the tensions of its two segments.
void stage_ring_gather(const Model& m, Data& d) {
  const int n = m.ring.nodes;
  const int layers = m.ring.layers;
  const int nb = m.block.count;
  const IndexRange mine = my_layers(m, d);
  for (int l = mine.begin; l < mine.end; ++l) {
    const int pack = l / layers, k = l % layers;
    const std::size_t base = std::size_t(l) * n;
    std::fill(d.acc.node_force.begin() + base, d.acc.node_force.begin() + base + n, Vec3::Zero());
    // The pack's saddles touch its inner layer, its heads the outer one; every layer but the
    // outer carries the one above.
    const std::size_t sp = std::size_t(m.block.saddle_per_pack);
    const RingCoupling* saddles = &d.acc.saddle[std::size_t(pack) * nb * sp];
    const RingCoupling* heads = &d.acc.head[std::size_t(pack) * nb];
    if (k == 0) scatter_onto_layer(saddles, saddles + nb * sp, base, n, d.acc.node_force);
    if (k == layers - 1) scatter_onto_layer(heads, heads + nb, base, n, d.acc.node_force);
    if (k + 1 < layers) {
      const RingCoupling* above = &d.acc.layer[base + n];
      scatter_onto_layer(above, above + n, base, n, d.acc.node_force);
    }
    for (int i = 0; i < n; ++i) {
      const std::size_t idx = base + i;
      const std::size_t prev = base + (i + n - 1) % n;
      Vec3 f = d.segment_tension[idx] * d.segment_dir[idx] - d.segment_tension[prev] * d.segment_dir[prev];
      if (k != 0) f += d.ring_ring[idx].normal * d.ring_ring[idx].normal_force + d.ring_ring[idx].friction;
      d.acc.node_force[idx] += f;
    }
  }
}

}  // namespace pushbelt
