// The whole step of the element-level simulator. Each stage is a function stage(const Model&,
// Data&) in its own file; the timer of each lands in d.timers for the benchmark and the summary.
#include "sim/engine/step.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/engine/stages.hpp"

namespace pushbelt {
namespace {

// Sum of one power array (one entry per body), in body order.
double total(const std::vector<double>& power) {
  double p = 0;
  for (double x : power) p += x;
  return p;
}

// Energy leaving through dampers and friction during this step, each contact type's total from
// the per-body rates its stage wrote, summed in a fixed order.
void account_dissipation(const Model& m, Data& d) {
  Energy& e = d.energy;
  const double dt = m.opt.dt;
  e.dissipated_block_pulley += dt * total(d.power.flank);
  e.dissipated_block_block += dt * total(d.power.pair);
  e.dissipated_block_ring += dt * total(d.power.block_ring);
  e.dissipated_ring_ring += dt * total(d.power.ring_ring);
  e.dissipated_ring_damping += dt * total(d.segment_power);
}

double total_elastic(const std::vector<ContactPoint>& contacts) {
  double e = 0;
  for (const ContactPoint& c : contacts) e += c.elastic;
  return e;
}

}  // namespace

// One parallel region for the whole step, forked once. Each thread takes its blocks, ring nodes
// and ring layers from the step's work partition (the same ranges in every loop of the step), so
// a stage may use its own bodies' results of an earlier stage without a barrier; the serial parts
// are `omp single nowait`. Five barriers a step:
//   1. ring geometry: every segment before the nodes' tangent factors read both neighbours
//   2. block-block pairs: every pair force (and the tangent factors, the flank reactions, the
//      block angular velocities) before the blocks gather them and the ring contacts start
//   3. ring-ring: every coupling and contact power before the gather and the pulleys
//   4. ring gather: every node force before the nodes move
//   5. the end of the region
// (deformable sheaves add one: every face's work before the energy books take it).
// Each thread's busy time between barriers moves work to the faster thread every 64 steps. The
// master thread times each stage: its own work, and its wait at the barrier that ends it.
void step(const Model& m, Data& d) {
  WorkPartition& part = d.partition;
  const int team = omp_get_max_threads();
  if (part.threads != team) reset_partition(part, team, m.block.count, m.ring.node_count(), 2 * m.ring.layers);
  auto& t = d.timers.seconds;
  double t0 = omp_get_wtime();
  auto lap = [&](int stage) {
    const double now = omp_get_wtime();
    t[stage] += now - t0;
    t0 = now;
  };
#pragma omp parallel
  {
    const bool timed = part.threads == omp_get_num_threads();
    ThreadClock* clock = timed ? &part.clock[omp_get_thread_num()] : nullptr;
    if (clock) clock->since = omp_get_wtime();
    stage_clear(m, d);
    stage_ring_geometry(m, d);
#pragma omp master
    lap(0);
    stage_block_sheave(m, d);
#pragma omp master
    lap(1);
    stage_block_block(m, d);
#pragma omp master
    lap(2);
    stage_block_ring(m, d);
#pragma omp master
    lap(3);
    stage_ring_ring(m, d);
#pragma omp master
    lap(4);
    // One thread settles the pulleys and the energy books while the others gather ring forces.
#pragma omp single nowait
    {
      stage_pulleys(m, d);
      account_dissipation(m, d);
    }
#pragma omp master
    lap(6);
    stage_ring_gather(m, d);
#pragma omp master
    lap(5);
    stage_sheave_deflection(m, d);
#pragma omp master
    lap(8);
    stage_integrate(m, d);
#pragma omp master
    lap(7);
    if (clock) clock->busy += omp_get_wtime() - clock->since;
  }
  if (++part.steps_timed >= 64) rebalance_partition(part, m.block.count, m.ring.node_count(), 2 * m.ring.layers);
}

double elastic_energy(const Model& m, const Data& d) {
  double e = total_elastic(d.flank) + total_elastic(d.face) + total_elastic(d.nose) + total_elastic(d.saddle) +
             total_elastic(d.head) + total_elastic(d.ring_ring);
  for (double s : d.segment_elastic) e += s;
  return e + sheave_stored_energy(m, d);
}

std::string check_health(const Model& m, const Data& d) {
  std::ostringstream why;
  for (int b = 0; b < m.block.count; ++b) {
    if (!d.blocks.pos[b].allFinite() || !d.blocks.vel[b].allFinite() || !d.blocks.omega_body[b].allFinite()) {
      why << "block " << b << ": position or velocity is not finite";
      return why.str();
    }
  }
  for (std::size_t i = 0; i < d.rings.pos.size(); ++i) {
    if (!d.rings.pos[i].allFinite() || !d.rings.vel[i].allFinite()) {
      why << "ring layer " << i / m.ring.nodes << " node " << i % m.ring.nodes << ": position or velocity is not finite";
      return why.str();
    }
  }
  for (int p = 0; p < 2; ++p) {
    if (!std::isfinite(d.pulley[p].omega) || !std::isfinite(d.pulley[p].c)) {
      why << (p == primary ? "primary" : "secondary") << " pulley: speed or sheave position is not finite";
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
    why << "block " << i / 2 << ": saddle penetration " << w * 1e6 << " um into the inner ring layer exceeds "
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
