// The ring packs: the shape and axial elasticity of every layer, blocks on the inner layer and
// under the outer layer, layer on layer; then each layer gathers the forces on its nodes.
#include <algorithm>
#include <cmath>
#include <limits>

#include "belt/ring_axial_implicit.hpp"
#include "belt/ring_layer.hpp"
#include "contact/point_contact_batch.hpp"
#include "contact/ring_slot.hpp"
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

// Each layer's inner edge against the neck's side wall of block b (contact/ring_slot.hpp): the
// layer's spline point across the saddle (layer 0: the saddle's own; the others walk their hints)
// gives the pack's lateral position; the wall pushes the layer away from the neck. A pack whose
// layers are all more than 20 um clear is looked at again only every 16th step, as the heads are:
// the layers move across the blocks at mm/s, far below the 1 m/s that would close 20 um in 16
// steps. Its couplings are zero then (so were they when it was last looked at).
void pillar_contacts(const Model& m, Data& d, int b, int pack, const SplinePoint& inner, const Vec3& s, const Vec3& up,
                     const Vec3& axial, Vec3& force, Vec3& torque, double& power) {
  const int n = m.ring.nodes, nb = m.block.count, layers = m.ring.layers;
  const double side = pack == 0 ? 1.0 : -1.0;  // the pack's side of the neck along the block's z
  const double half_w = 0.5 * m.ring.width, neck_half = 0.5 * m.block.geom.neck_width;
  const double pack_z = std::fabs(m.ring.pack_z[pack]);
  const double slot = m.block.geom.slot_height;
  PointContactLaw law = m.ring_pillar;
  law.friction = m.opt.on(Part::block_ring_friction);
  const Vec3& p = d.blocks.pos[b];
  double& clear = d.pillar_clear[b * 2 + pack];
  if (clear > 20e-6 && d.step % 16 != 0) return;
  clear = std::numeric_limits<double>::infinity();
  bool touching = false;
  for (int k = 0; k < layers; ++k) {
    const int c = (b * 2 + pack) * layers + k;
    const int l = m.ring.layer_index(pack, k);
    RingCoupling& coupling = d.acc.pillar[std::size_t(l) * nb + b];
    ContactPoint& cp = d.pillar[c];
    const std::size_t base = std::size_t(l) * n;
    SplinePoint sp = inner;
    if (k > 0) {
      const Vec3 q = s + ((k + 0.5) * m.ring.thickness) * up;
      SplineHint& h = d.pillar_hint[c];
      sp = closest_on_spline({&d.rings.pos[base], &d.ring_scale[base], n}, q, h.segment, h.u);
      h = {sp.segment, sp.u};
    }
    // The wall stands between saddle and head only: a layer found outside the slot (a parked or
    // far layer) does not touch it.
    const Vec3 rel = sp.position - s;
    const double height = rel.dot(up);
    const bool in_slot = height > -slot && height < 2.0 * slot;
    const double offset = pack_z + side * rel.dot(axial);
    const double penetration = in_slot ? pillar_penetration(offset, half_w, neck_half) : -1.0;
    const Vec3 normal = side * axial;  // on the layer, away from the neck
    const Vec3 edge = sp.position - (side * half_w) * axial;
    const Vec3 v_rel = spline_velocity(&d.rings.vel[base], sp) - block_point_velocity(d, b, edge);
    const PointContactResult r = body_contact(law, d.block_rot[b], normal, penetration, v_rel, m.opt.dt, cp);
    capture_contact(d, &ContactCapture::pillar, std::size_t(c), edge, v_rel);
    set_coupling(coupling, sp, r.force);
    force -= r.force;
    torque -= (edge - p).cross(r.force);
    power += r.power;
    clear = std::min(clear, -penetration);
    touching = touching || r.force != Vec3::Zero();
  }
  d.pillar_touching[b * 2 + pack] = touching;
}

// The block nearest a ring node, walked from the last one along the belt's order (the node moves
// by far less than a block per step, so the walk is a step or two).
int walk_to_nearest_block(const Data& d, int nb, int b, const Vec3& x) {
  auto dist = [&](int j) { return (d.blocks.pos[j] - x).squaredNorm(); };
  double here = dist(b);
  for (int dir : {+1, -1}) {
    for (;;) {
      const int next = dir > 0 ? next_in_loop(b, nb) : prev_in_loop(b, nb);
      const double there = dist(next);
      if (!(there < here)) break;
      b = next;
      here = there;
    }
  }
  return b;
}

// Node `node`'s partner on the layer beneath, walked from its hint, into sp.
void layer_walk(const Model& m, Data& d, const RingNode& node, SplinePoint& sp) {
  const int n = m.ring.nodes;
  const std::size_t below = std::size_t(node.l - 1) * n;
  SplineHint& h = d.ring_hint[node.idx];
  closest_on_spline({&d.rings.pos[below], &d.ring_scale[below], n}, d.rings.pos[node.idx], h.segment, h.u, sp);
  h = {sp.segment, sp.u};
}

// The normal of node `node`'s contact with the layer beneath, at its partner sp.
Vec3 layer_normal(const Model& m, Data& d, const RingNode& node, const SplinePoint& sp) {
  // Outward normal of the layer beneath: in the belt plane, tangent x z for a counter-clockwise
  // loop; or the lower layer's own surface, its tangent crossed with its axial direction. A thin
  // band's binormal is undefined in the strands (no curvature), so the axial direction comes from
  // the nearest block: its z axis, turned with the saddle's crown at the band's lateral offset
  // (the layers lie on the crown as the inner one does).
  const Vec3 in_plane = Vec3(sp.tangent.y(), -sp.tangent.x(), 0.0);
  if (!m.ring_ring_normal_from_blocks) return in_plane.normalized();
  const int idx = node.idx;
  const int pack = node.l < m.ring.layers ? 0 : 1;
  // The nearest block changes when the layer has slid half a block over the blocks (ms);
  // every 16th step is plenty.
  if (d.step % 16 == 0) d.node_block[idx] = walk_to_nearest_block(d, m.block.count, d.node_block[idx], d.rings.pos[idx]);
  const int b = d.node_block[idx];
  const Mat3& R = d.block_rot[b];
  const Vec3 up = R * m.block.radial_axis, axial = R * m.block.axial_axis;
  const Vec3 rel = sp.position - (d.blocks.pos[b] + R * m.block.middle_saddle_point(pack));
  const SaddleGap g = crowned_saddle_gap(rel.dot(up), rel.dot(axial), m.block.geom.saddle_crown_radius);
  const Vec3 across = g.normal_height * axial - g.normal_lateral * up;
  const Vec3 c = sp.tangent.cross(across);
  // Only the side of the belt plane's normal counts here, so it needs no length.
  return (c.dot(in_plane) < 0 ? -c : c).normalized();
}

// One saddle point under the inner layer of its pack (the layer's nodes from `base`): the contact
// that pushes the ring outward, its record, walking hint and ring coupling. Crowned across the
// belt (contact/ring_slot.hpp): the normal tilts with the pack's lateral offset from the crown's
// top, and the force acts where the pack sits.
struct SaddleResult {
  Vec3 force;      // on the ring
  Vec3 at;         // where it acts
  SplinePoint sp;  // the inner layer's point over the saddle point
};
SaddleResult saddle_contact(const Model& m, Data& d, const PointContactLaw& law, int b, const Vec3& s, const Vec3& up,
                            const Vec3& axial, std::size_t base, ContactPoint& cp, SplineHint& h, RingCoupling& coupling) {
  const int n = m.ring.nodes;
  const SplinePoint sp = closest_on_spline({&d.rings.pos[base], &d.ring_scale[base], n}, s, h.segment, h.u);
  h = {sp.segment, sp.u};
  const Vec3 rel = sp.position - s;
  const SaddleGap g = crowned_saddle_gap(rel.dot(up), rel.dot(axial), m.block.geom.saddle_crown_radius);
  const Vec3 normal = g.normal_height * up + g.normal_lateral * axial;
  const Vec3 at = s + g.contact_height * up + g.contact_lateral * axial;
  const double penetration = 0.5 * m.ring.thickness - g.gap;
  const Vec3 v_rel = spline_velocity(&d.rings.vel[base], sp) - block_point_velocity(d, b, at);
  const PointContactResult r = body_contact(law, d.block_rot[b], normal, penetration, v_rel, m.opt.dt, cp);
  capture_contact(d, &ContactCapture::saddle, std::size_t(&cp - d.saddle.data()), at, v_rel);
  set_coupling(coupling, sp, r.force);
  return {r.force, at, sp};
}

}  // namespace

void stage_ring_segments(const Model& m, Data& d) {
  const int n = m.ring.nodes;
  const int layers = m.ring.layers;
  const double EA = m.ring.EA;
  // With the implicit update the dampers act in the layer's solve (stage_ring_gather), which
  // also writes the segments' power then.
  const bool damped = m.opt.on(Part::ring_damping) && !m.ring.implicit_axial;
  const bool explicit_axial = !m.ring.implicit_axial;
  for_each_node(my_nodes(m, d), n, layers, [&](const RingNode& node) {
    const int idx = node.idx;
    const std::size_t next = std::size_t(node.l) * n + next_in_loop(node.i, n);
    const double damping = damped ? m.ring.axial_damping[node.k] : 0.0;
    const SegmentForce f = segment_force(EA, m.ring.segment_rest[node.k], damping, d.rings.pos[idx], d.rings.pos[next],
                                         d.rings.vel[idx], d.rings.vel[next]);
    // The explicit segment's damper is booked by the trapezoid of its force, as a contact's is
    // (contact/step_dissipation.hpp).
    if (explicit_axial) d.segment_power[idx] = segment_damper_dissipation(damping, d.segment_rate[idx], f.rate);
    d.segment_dir[idx] = f.direction;
    d.segment_rate[idx] = f.rate;
    d.segment_tension[idx] = f.tension;
    d.segment_elastic[idx] = f.elastic;
  });
}

void stage_ring_tangents(const Model& m, Data& d) {
  const int n = m.ring.nodes;
  for_each_node(my_nodes(m, d), n, m.ring.layers, [&](const RingNode& node) {
    const std::size_t prev = std::size_t(node.l) * n + prev_in_loop(node.i, n);
    d.ring_scale[node.idx] = tangent_scale_of_directions(d.segment_dir[prev], d.segment_dir[node.idx]);
  });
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
  const int n_saddle = m.block.saddle_per_pack;
  const IndexRange mine = my_blocks(m, d);
  for (int b = mine.begin; b < mine.end; ++b) {
    const Mat3& R = d.block_rot[b];
    const Vec3& p = d.blocks.pos[b];
    const Vec3 up = R * m.block.radial_axis;  // the saddle's top normal, outward
    const Vec3 axial = R * m.block.axial_axis;
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
    double power = 0;
    for (int pack = 0; pack < 2; ++pack) {
      const int c = b * 2 + pack;     // the contact records
      const int cc = pack * nb + b;   // the couplings
      // Saddle points under the inner layer, across the thickness: push the ring outward.
      {
        const std::size_t base = std::size_t(m.ring.layer_index(pack, 0)) * n;
        // The walls take the pack's position over the middle saddle point.
        const int mid = n_saddle / 2;
        SaddleResult middle;
        for (int i = 0; i < n_saddle; ++i) {
          const std::size_t rec = std::size_t(c) * n_saddle + i;  // record and hint: (b * 2 + pack) * n_saddle + i
          const std::size_t cpl = std::size_t(cc) * n_saddle + i;  // coupling: (pack * nb + b) * n_saddle + i
          const Vec3 s = p + R * m.block.saddle_point(pack, i);
          const SaddleResult r = saddle_contact(m, d, saddle_law, b, s, up, axial, base, d.saddle[rec], d.saddle_hint[rec], d.acc.saddle[cpl]);
          force -= r.force;
          torque -= (r.at - p).cross(r.force);
          power += d.saddle[rec].power;
          if (i == mid) middle = r;
        }
        if (m.ring_pillar_on) {
          pillar_contacts(m, d, b, pack, middle.sp, p + R * m.block.middle_saddle_point(pack), up, axial, force, torque, power);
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
        capture_contact(d, &ContactCapture::head, std::size_t(c), s, v_rel);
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

// Every node but the inner layer's on the layer beneath it, in chunks of nodes and passes over
// each: the walks, the normals, the gaps, the contact law, then the records and couplings. Each
// pass is a short loop whose iterations do not depend on each other, so the core overlaps the
// division and square-root chains of several nodes (one loop doing it all kept about one node's
// chain in flight); and the law, where batchable() takes it, runs in SIMD lanes over the chunk
// (contact/point_contact_batch.hpp; docs/performance.md, "The ring stages in passes"). Every
// contact of a run goes through the same path, so the bits do not depend on the thread count.
void stage_ring_ring(const Model& m, Data& d) {
  const int n = m.ring.nodes;
  const int layers = m.ring.layers;
  const double dt = m.opt.dt;
  PointContactLaw law = m.ring_ring;
  law.friction = m.opt.on(Part::ring_ring_friction);
  const bool lanes = batchable(law);
  constexpr int chunk = ContactBatch::N;
  const IndexRange mine = my_nodes(m, d);
  SplinePoint walked[chunk];
  ContactBatch batch;
  for (int first = mine.begin; first < mine.end; first += chunk) {
    const IndexRange part{first, std::min(first + chunk, mine.end)};
    // Lanes past the range, and the inner layer's nodes, are open contacts whose results are unused.
    for (int i = 0; i < chunk; ++i) {
      batch.penetration[i] = -1.0;
      batch.nx[i] = batch.ny[i] = batch.nz[i] = batch.vx[i] = batch.vy[i] = batch.vz[i] = 0.0;
    }
    for_each_node(part, n, layers, [&](const RingNode& node) {
      if (node.k != 0) layer_walk(m, d, node, walked[node.idx - first]);
    });
    for_each_node(part, n, layers, [&](const RingNode& node) {
      if (node.k == 0) return;
      const Vec3 nrm = layer_normal(m, d, node, walked[node.idx - first]);
      const int i = node.idx - first;
      batch.nx[i] = nrm.x(), batch.ny[i] = nrm.y(), batch.nz[i] = nrm.z();
    });
    for_each_node(part, n, layers, [&](const RingNode& node) {
      if (node.k == 0) return;
      const int i = node.idx - first;
      const SplinePoint& sp = walked[i];
      const Vec3 v_rel = d.rings.vel[node.idx] - spline_velocity(&d.rings.vel[std::size_t(node.l - 1) * n], sp);
      batch.penetration[i] = m.ring.thickness - (d.rings.pos[node.idx] - sp.position).dot(Vec3(batch.nx[i], batch.ny[i], batch.nz[i]));
      batch.vx[i] = v_rel.x(), batch.vy[i] = v_rel.y(), batch.vz[i] = v_rel.z();
    });
    if (lanes) {
      const int count = part.end - first;
      for (int i = 0; i < chunk; ++i) {
        const ContactPoint& cp = d.ring_ring[first + std::min(i, count - 1)];  // past the range: any record, unused
        const Vec3 damper = contact_before(law, cp).damper;
        batch.xi_x[i] = cp.xi.x(), batch.xi_y[i] = cp.xi.y(), batch.xi_z[i] = cp.xi.z();
        batch.damper_x[i] = damper.x(), batch.damper_y[i] = damper.y(), batch.damper_z[i] = damper.z();
        batch.friction_before_x[i] = cp.friction.x(), batch.friction_before_y[i] = cp.friction.y();
        batch.friction_before_z[i] = cp.friction.z();
      }
      point_contact_batch(law, dt, batch);
    }
    for_each_node(part, n, layers, [&](const RingNode& node) {
      const int idx = node.idx, i = idx - first;
      RingCoupling& coupling = d.acc.layer[idx];
      if (node.k == 0) {
        coupling.force.setZero();
        d.power.ring_ring[idx] = 0;
        return;
      }
      const Vec3 nrm(batch.nx[i], batch.ny[i], batch.nz[i]), v_rel(batch.vx[i], batch.vy[i], batch.vz[i]);
      ContactPoint& cp = d.ring_ring[idx];
      PointContactResult r;
      if (lanes) {
        r = batch_result(batch, i);
        cp.xi = Vec3(batch.xi_x[i], batch.xi_y[i], batch.xi_z[i]);
        record_contact(cp, nrm, batch.penetration[i], r, dt);
      } else {
        r = contact_step(law, nrm, batch.penetration[i], v_rel, dt, cp, cp.xi);
      }
      capture_contact(d, &ContactCapture::ring_ring, idx, d.rings.pos[idx], v_rel);
      const SplinePoint& sp = walked[i];
      coupling.segment = sp.segment;
      coupling.weight = sp.weights;
      coupling.force = -r.force;
      d.power.ring_ring[idx] = r.power;
    });
  }
}

namespace {

// The implicit axial update of layers [first, last) (belt/ring_axial_implicit.hpp), once every
// other force on their nodes is gathered: their systems solved side by side, then each layer's
// tension increments added to its tensions and to its nodes' forces. What the increments dissipate
// is the segments' power for the energy books. Each layer gets the same bits as solved alone, so
// the result does not depend on which thread took which layers.
void implicit_axial_update(const Model& m, Data& d, int first, int last) {
  if (first >= last) return;
  const int n = m.ring.nodes;
  const double dt = m.opt.dt;
  ImplicitAxial* a = &d.ring_axial_coefficients[first];
  for (int l = first; l < last; ++l) {
    const int k = l % m.ring.layers;
    const double damping = m.opt.on(Part::ring_damping) ? m.ring.axial_damping[k] : 0.0;
    a[l - first] = {m.ring.implicit_theta * m.ring.EA * dt / m.ring.segment_rest[k] + damping, dt / m.ring.node_mass[k]};
  }
  const std::size_t from = std::size_t(first) * n;
  solve_implicit_axial_layers(n, last - first, a, &d.segment_dir[from], &d.rings.vel[from], &d.acc.node_force[from],
                              &d.ring_tau[from], &d.ring_solve_scratch[std::size_t(first) * implicit_axial_scratch(n)]);
  for (int l = first; l < last; ++l) {
    const std::size_t base = std::size_t(l) * n;
    const double* tau = &d.ring_tau[base];
    for (int i = 0; i < n; ++i) {
      const std::size_t idx = base + i;
      const int before = prev_in_loop(i, n);
      d.acc.node_force[idx] += tau[i] * d.segment_dir[idx] - tau[before] * d.segment_dir[base + before];
    }
    const double impedance = a[l - first].impedance;
    for (int i = 0; i < n; ++i) {
      const std::size_t idx = base + i;
      const double rate = tau[i] / impedance;  // the segment's elongation rate at the step's end
      d.segment_tension[idx] += tau[i];
      d.segment_rate[idx] = rate;
      d.segment_power[idx] = tau[i] * rate;
    }
  }
}

}  // namespace

// One layer per iteration: its nodes' contact forces in a fixed order (saddles, heads, neck walls,
// then the layer above, as the couplings are laid out), then each node's own contact with the layer
// beneath and the tensions of its two segments; with the implicit axial update then the solve of
// all the thread's layers.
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
    if (m.ring_pillar_on) {
      const RingCoupling* walls = &d.acc.pillar[std::size_t(l) * nb];
      for (int b = 0; b < nb; ++b) {
        if (d.pillar_touching[b * 2 + pack]) scatter_onto_layer(walls + b, walls + b + 1, base, n, d.acc.node_force);
      }
    }
    if (k + 1 < layers) {
      const RingCoupling* above = &d.acc.layer[base + n];
      scatter_onto_layer(above, above + n, base, n, d.acc.node_force);
    }
    for (int i = 0; i < n; ++i) {
      const std::size_t idx = base + i;
      const std::size_t prev = base + prev_in_loop(i, n);
      Vec3 f = d.segment_tension[idx] * d.segment_dir[idx] - d.segment_tension[prev] * d.segment_dir[prev];
      // The node's own contact with the layer beneath: the opposite of the force its coupling puts
      // on that layer, so the contact's 152-byte record need not be read again.
      if (k != 0) f -= d.acc.layer[idx].force;
      d.acc.node_force[idx] += f;
    }
  }
  if (m.ring.implicit_axial) implicit_axial_update(m, d, mine.begin, mine.end);
}

}  // namespace pushbelt
