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

}  // namespace pushbelt
