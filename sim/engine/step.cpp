// The whole step of the element-level simulator, stage by stage with its barriers. Each stage is a
// function stage(const Model&, Data&) (sim/engine/stages.hpp); the timer of each lands in
// d.timers for the benchmark and the summary.
#include "sim/engine/step.hpp"

#include <omp.h>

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
}

// The ring dampers' share, once the ring gather has written it (the implicit axial update writes
// the segments' power there).
void account_ring_damping(const Model& m, Data& d) { d.energy.dissipated_ring_damping += m.opt.dt * total(d.segment_power); }

double total_elastic(const std::vector<ContactPoint>& contacts) {
  double e = 0;
  for (const ContactPoint& c : contacts) e += c.elastic;
  return e;
}

}  // namespace

// One parallel region for the whole step, forked once. Each thread takes its blocks, ring nodes
// and ring layers from the step's work partition (the same ranges in every loop of the step), so
// a stage may use its own bodies' results of an earlier stage without a barrier; the serial parts
// are `omp single nowait`. The barriers are all here, each where a stage reads what other
// threads' bodies wrote:
//   1. every ring segment before the nodes' tangent factors read both neighbours
//   2. every block pair force (and the tangent factors, the flank reactions, the block angular
//      velocities) before the blocks gather them and the ring contacts start
//   3. every ring-ring coupling and contact power before the gather and the pulleys
//   4. every node force before the nodes move (and the ring damping books read the segments)
//   5. (deformable sheaves) every face's work before the energy books take it
//   6. the end of the region
// Each thread's busy time between barriers moves work to the faster thread every 64 steps. The
// master thread times each stage: its own work, and its wait at the barrier that ends it. Parts
// switched off in m.opt.disabled (Part) are skipped or frictionless inside their stages.
void step(const Model& m, Data& d) {
  WorkPartition& part = d.partition;
  const int team = omp_get_max_threads();
  if (part.threads != team) reset_partition(part, team, m.block.count, m.ring.node_count(), 2 * m.ring.layers);
  const bool sheaves = !d.flank_load.empty() && m.opt.on(Part::sheave_deflection);
  double t0 = omp_get_wtime();
  auto lap = [&](Stage stage) {
    const double now = omp_get_wtime();
    d.timers[stage] += now - t0;
    t0 = now;
  };
#pragma omp parallel
  {
    const bool timed = part.threads == omp_get_num_threads();
    ThreadClock* clock = timed ? &part.clock[omp_get_thread_num()] : nullptr;
    if (clock) clock->since = omp_get_wtime();
    stage_clear(m, d);
    stage_ring_segments(m, d);
    timed_barrier(part);  // 1
    stage_ring_tangents(m, d);
#pragma omp master
    lap(Stage::kinematics);
    stage_block_sheave(m, d);
#pragma omp master
    lap(Stage::block_sheave);
    stage_block_pairs(m, d);
    timed_barrier(part);  // 2
    stage_block_pair_gather(m, d);
#pragma omp master
    lap(Stage::block_block);
    stage_block_ring(m, d);
#pragma omp master
    lap(Stage::block_ring);
    stage_ring_ring(m, d);
    timed_barrier(part);  // 3
#pragma omp master
    lap(Stage::ring_ring);
    // One thread settles the pulleys and the energy books while the others gather ring forces.
#pragma omp single nowait
    {
      stage_pulleys(m, d);
      account_dissipation(m, d);
    }
#pragma omp master
    lap(Stage::pulleys);
    stage_ring_gather(m, d);
    timed_barrier(part);  // 4
#pragma omp single nowait
    account_ring_damping(m, d);
#pragma omp master
    lap(Stage::ring_gather);
    if (sheaves) {
      stage_sheave_loads(m, d);
      timed_barrier(part);  // 5
      stage_sheave_books(m, d);
    }
#pragma omp master
    lap(Stage::sheave_deflection);
    stage_integrate(m, d);
#pragma omp master
    lap(Stage::integrate);
    if (clock) clock->busy += omp_get_wtime() - clock->since;
  }  // 6
  if (++part.steps_timed >= 64) rebalance_partition(part, m.block.count, m.ring.node_count(), 2 * m.ring.layers);
}

void evaluate_forces(const Model& m, Data& d) {
  stage_clear(m, d);
  stage_ring_segments(m, d);
  stage_ring_tangents(m, d);
  stage_block_sheave(m, d);
  stage_block_pairs(m, d);
  stage_block_pair_gather(m, d);
  stage_block_ring(m, d);
  stage_ring_ring(m, d);
  stage_ring_gather(m, d);
}

void start_energy_books(const Model& m, Data& d) {
  Data probe = d;
  evaluate_forces(m, probe);
  d.energy.initial_stored = kinetic_energy(m, probe) + elastic_energy(m, probe);
}

double elastic_energy(const Model& m, const Data& d) {
  double e = total_elastic(d.flank) + total_elastic(d.face) + total_elastic(d.nose) + total_elastic(d.saddle) +
             total_elastic(d.head) + total_elastic(d.ring_ring) + total_elastic(d.pillar);
  for (double s : d.segment_elastic) e += s;
  return e + sheave_stored_energy(m, d);
}

}  // namespace pushbelt
