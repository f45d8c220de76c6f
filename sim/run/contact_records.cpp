#include "sim/run/contact_records.hpp"

#include <cmath>

#include "contact/spring_slider.hpp"

namespace pushbelt {

const char* contact_kind_name(ContactKind k) {
  switch (k) {
    case ContactKind::block_sheave: return "block_sheave";
    case ContactKind::block_block: return "block_block";
    case ContactKind::nose: return "nose";
    case ContactKind::saddle: return "saddle";
    case ContactKind::head: return "head";
    case ContactKind::pillar: return "pillar";
    case ContactKind::ring_ring: return "ring_ring";
  }
  return "?";
}

void ContactRows::clear() {
  for (auto* v : {&kind, &first, &second, &point}) v->clear();
  for (auto* v : {&position, &normal, &slip_velocity, &friction, &penetration, &penetration_rate, &mu, &normal_force,
                  &friction_power, &power, &dissipated, &friction_work, &creep}) {
    v->clear();
  }
}

ContactRecorder::ContactRecorder(const Model& m, const ContactSelection& selection)
    : block_on_(std::size_t(m.block.count), selection.blocks.empty() ? 1 : 0),
      everything_(selection.blocks.empty() && selection.pulley < 0),
      pulley_(selection.pulley),
      nearest_(std::size_t(m.ring.node_count()), 0) {
  for (int b : selection.blocks) {
    if (b >= 0 && b < m.block.count) block_on_[std::size_t(b)] = 1;
  }
}

bool ContactRecorder::block_selected(const Data& d, int b) const {
  if (!block_on_[std::size_t(b)]) return false;
  return pulley_ < 0 || d.block_pulley[std::size_t(b)] == pulley_;
}

// Walked from the last record's block along the belt (the engine keeps its own only when the
// layers take their normal from the blocks).
int ContactRecorder::nearest_block(const Data& d, std::size_t node) {
  const int nb = int(d.blocks.pos.size());
  const Vec3& x = d.rings.pos[node];
  auto dist = [&](int j) { return (d.blocks.pos[std::size_t(j)] - x).squaredNorm(); };
  // The first time, every block: a walk from anywhere could stop on the other strand.
  if (!nearest_known_) {
    int best = 0;
    for (int j = 1; j < nb; ++j) {
      if (dist(j) < dist(best)) best = j;
    }
    nearest_[node] = best;
  }
  int b = nearest_[node];
  double here = dist(b);
  for (int dir : {+1, -1}) {
    for (int walked = 0; walked < nb; ++walked) {
      const int next = (b + dir + nb) % nb;
      const double there = dist(next);
      if (!(there < here)) break;
      b = next;
      here = there;
    }
  }
  nearest_[node] = b;
  return b;
}

namespace {

// The friction coefficient the contact's law allows at its slip speed: the spring-slider's limit
// (sticking or sliding), or the direct law's value.
double law_mu(const PointContactLaw& law, double slip_speed, bool sliding) {
  if (!law.friction) return 0;
  if (law.spring_slider) return sliding_limit(law.law, slip_speed, 1.0, !sliding);
  return slip_speed > 0 ? friction_force(law.law, slip_speed, 1.0) : static_limit(law.law, 1.0);
}

void push3(std::vector<double>& v, const Vec3& x) { v.insert(v.end(), {x.x(), x.y(), x.z()}); }

// One row: the record's results and the captured kinematics; friction_work since the last row.
// The energy counters a row is formed against: each point's work and friction work at its last row.
struct Counters {
  std::vector<double>& work;
  std::vector<double>& friction;
};

void add_row(ContactRows& out, ContactKind kind, int first, int second, int point, const ContactPoint& cp, const ContactDetail& detail,
             const PointContactLaw& law, Counters counters, std::size_t i) {
  const double work = cp.work - counters.work[i], friction_work = cp.friction_work - counters.friction[i];
  if (!cp.active && work == 0 && friction_work == 0) return;
  counters.work[i] = cp.work;
  counters.friction[i] = cp.friction_work;
  out.kind.push_back(int(kind));
  out.first.push_back(first);
  out.second.push_back(second);
  out.point.push_back(point);
  push3(out.position, detail.at);
  push3(out.normal, cp.normal);
  const double vn = detail.v_rel.dot(cp.normal);
  push3(out.slip_velocity, cp.active ? Vec3(detail.v_rel - vn * cp.normal) : Vec3::Zero());
  push3(out.friction, cp.friction);
  out.penetration.push_back(cp.penetration);
  // The contact pushes the first body along the normal: closing is a relative velocity against it.
  out.penetration_rate.push_back(cp.active ? -vn : 0.0);
  out.mu.push_back(cp.active ? law_mu(law, cp.slip_speed, cp.sliding) : 0.0);
  out.normal_force.push_back(cp.normal_force);
  out.friction_power.push_back(cp.friction_power);
  out.power.push_back(cp.power);
  out.dissipated.push_back(work);
  out.friction_work.push_back(friction_work);
  out.creep.push_back(cp.creep);
}

}  // namespace

void ContactRecorder::collect(const Model& m, const Data& d, ContactRows& out) {
  out.clear();
  const int nb = m.block.count, n = m.ring.nodes, layers = m.ring.layers;
  const ContactCapture& cap = d.capture;
  auto counters = [&](ContactKind k, std::size_t size) {
    std::vector<double>& w = last_work_[std::size_t(k)];
    std::vector<double>& f = last_friction_[std::size_t(k)];
    if (w.size() != size) w.assign(size, 0.0);
    if (f.size() != size) f.assign(size, 0.0);
    return Counters{w, f};
  };

  // Flanks on the sheave faces: which face from the flank's side in the world.
  const std::size_t np = m.block.flank_points.size();
  const Counters flank_work = counters(ContactKind::block_sheave, d.flank.size());
  for (int b = 0; b < nb; ++b) {
    if (!block_selected(d, b)) continue;
    const int pi = d.block_pulley[std::size_t(b)];
    for (std::size_t j = 0; j < np; ++j) {
      const std::size_t i = std::size_t(b) * np + j;
      const Vec3 side_normal = d.block_rot[b] * (m.block.flank_side[j] > 0 ? m.block.axial_axis : Vec3(-m.block.axial_axis));
      const int face = pi < 0 ? -1 : face_index(pi, side_normal.z() > 0 ? +1 : -1);
      add_row(out, ContactKind::block_sheave, b, face, int(j), d.flank[i], cap.flank[i], m.block_pulley, flank_work, i);
    }
  }
  // Faces and noses of neighbours: with the rear block of the pair.
  const Counters face_work = counters(ContactKind::block_block, d.face.size());
  const Counters nose_work = counters(ContactKind::nose, d.nose.size());
  for (int b = 0; b < nb; ++b) {
    if (!block_selected(d, b)) continue;
    const int next = (b + 1) % nb;
    for (int j = 0; j < 4; ++j) {
      const std::size_t i = std::size_t(b) * 4 + j;
      add_row(out, ContactKind::block_block, b, next, j, d.face[i], cap.face[i], m.block_block, face_work, i);
    }
    add_row(out, ContactKind::nose, b, next, 0, d.nose[std::size_t(b)], cap.nose[std::size_t(b)], m.nose, nose_work, std::size_t(b));
  }
  // Saddles, heads and neck walls against the packs: the ring node that starts the segment touched.
  const int spp = m.block.saddle_per_pack;
  const Counters saddle_work = counters(ContactKind::saddle, d.saddle.size());
  const Counters head_work = counters(ContactKind::head, d.head.size());
  const Counters pillar_work = counters(ContactKind::pillar, d.pillar.size());
  for (int b = 0; b < nb; ++b) {
    if (!block_selected(d, b)) continue;
    for (int pack = 0; pack < 2; ++pack) {
      const int inner = m.ring.layer_index(pack, 0), outer = m.ring.layer_index(pack, layers - 1);
      for (int i = 0; i < spp; ++i) {
        const std::size_t rec = std::size_t(b * 2 + pack) * spp + i;
        add_row(out, ContactKind::saddle, b, inner * n + d.saddle_hint[rec].segment, pack * spp + i, d.saddle[rec], cap.saddle[rec],
                m.block_saddle, saddle_work, rec);
      }
      const std::size_t c = std::size_t(b) * 2 + pack;
      add_row(out, ContactKind::head, b, outer * n + d.head_hint[c].segment, pack, d.head[c], cap.head[c], m.block_ring, head_work, c);
      if (d.pillar.empty()) continue;
      for (int k = 0; k < layers; ++k) {
        const std::size_t pc = (std::size_t(b) * 2 + pack) * layers + k;
        add_row(out, ContactKind::pillar, b, m.ring.layer_index(pack, k) * n + d.pillar_hint[pc].segment, pack * layers + k, d.pillar[pc],
                cap.pillar[pc], m.ring_pillar, pillar_work, pc);
      }
    }
  }
  // Layer on layer: by the block nearest the outer node.
  const Counters ring_work = counters(ContactKind::ring_ring, d.ring_ring.size());
  for (int l = 0; l < m.ring.layer_count(); ++l) {
    if (l % layers == 0) continue;
    for (int i = 0; i < n; ++i) {
      const std::size_t idx = std::size_t(l) * n + i;
      if (!everything_ && !block_selected(d, nearest_block(d, idx))) continue;
      add_row(out, ContactKind::ring_ring, int(idx), (l - 1) * n + d.ring_hint[idx].segment, l % layers, d.ring_ring[idx], cap.ring_ring[idx],
              m.ring_ring, ring_work, idx);
    }
  }
  if (!everything_) nearest_known_ = true;
}

}  // namespace pushbelt
