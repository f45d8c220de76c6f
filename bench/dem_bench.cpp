// Cost of one step of the element-level simulator: the reference belt at 1 and 2 threads with the
// time of each stage, the cost at 180, 361 and 722 blocks (the same variator, blocks of twice, once
// and half the reference thickness; ring nodes held) and at 90, 180 and 360 nodes per ring layer
// (blocks held): each doubling must add the same cost per added block or node (linear).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "sim/engine/belt_assembly.hpp"
#include "sim/engine/model.hpp"
#include "sim/engine/step.hpp"
#include "sim/scenario/build_model.hpp"
#include "sim/scenario/scenario.hpp"
#include "tests/support/scenes.hpp"

namespace pushbelt {
namespace {

using scenes::loaded_belt;
using scenes::reference_model;

// Microseconds per step of each stage (the master thread's laps: its own work and its wait at the
// barrier that ends the stage), so a stage that does not scale with threads shows by name.
// With it, each thread's busy time per step (its work between barriers, waits excluded): the
// rest of the step is what the thread waited for the other.
void stage_counters(benchmark::State& state, const Data& d) {
  const double steps = double(state.iterations());
  for (int i = 0; i < StageTimers::count; ++i) {
    state.counters[std::string("us_") + StageTimers::name(i)] = d.timers.seconds[std::size_t(i)] / steps * 1e6;
  }
  // Both threads' counters on every run, 0 for a thread the run did not have: the CSV reporter
  // needs the same counters in every row.
  const std::size_t threads = std::max<std::size_t>(2, d.partition.clock.size());
  for (std::size_t t = 0; t < threads; ++t) {
    const double busy = t < d.partition.clock.size() ? d.partition.clock[t].busy_total : 0.0;
    state.counters["us_busy_thread" + std::to_string(t)] = busy / steps * 1e6;
  }
}

// The benchmark's steps of a loaded belt, its stage and busy counters from them alone (the
// loading steps' timers and partition cleared first).
void timed_steps(benchmark::State& state, const Model& m) {
  Data d = loaded_belt(m);
  d.timers = StageTimers{};
  d.partition = WorkPartition{};
  for (auto _ : state) step(m, d);
  stage_counters(state, d);
}

void BM_ReferenceStep(benchmark::State& state) {
  omp_set_num_threads(int(state.range(0)));
  const Model m = reference_model({});
  timed_steps(state, m);
  state.counters["blocks"] = m.block.count;
  state.counters["dt_us"] = m.opt.dt * 1e6;
  // Wall seconds per belt revolution at this step: L / (omega_p Rp) of simulated time.
  const double revolution = scenes::revolution_time(m);
  state.counters["steps_per_revolution"] = revolution / m.opt.dt;
}
BENCHMARK(BM_ReferenceStep)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->MinTime(3.0)->UseRealTime();

// The same belt with deformable sheaves on both pulleys (plate model, tilt, Fourier order 3):
// against BM_ReferenceStep, the cost of the sheave deflection per step (target: under 25 % extra).
void BM_DeformableSheavesStep(benchmark::State& state) {
  omp_set_num_threads(int(state.range(0)));
  const Model m = scenes::deformable_model();
  Data d = loaded_belt(m);
  for (auto _ : state) step(m, d);
  state.counters["blocks"] = m.block.count;
  state.counters["sheave_faces"] = 4;
}
BENCHMARK(BM_DeformableSheavesStep)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->MinTime(3.0)->UseRealTime();

// The reference belt with its contacts read off the block's convex pieces (belt.block.contact:
// mesh, docs/block_mesh.md), and the crowned-flank variant with its eight flank levels: against
// BM_ReferenceStep, what mesh contact costs per step (the bound: 2.5 times).
void BM_MeshContactStep(benchmark::State& state) {
  omp_set_num_threads(int(state.range(0)));
  const bool crowned = state.range(1) != 0;
  std::vector<Override> o = {{"belt.block.contact", "mesh"}, {"belt.block.rocking_edge_radius", "0"}};
  if (crowned) {
    o.push_back({"belt.block.mesh", std::string(PUSHBELT_SOURCE_DIR) + "/assets/meshes/block_p811_crowned_flank.obj"});
    o.push_back({"contact.flank_points", "8"});
  }
  const Model m = reference_model(o);
  timed_steps(state, m);
  state.counters["flank_points"] = double(m.block.flank_points.size());
  state.counters["dt_us"] = m.opt.dt * 1e6;
}
BENCHMARK(BM_MeshContactStep)->Args({1, 0})->Args({2, 0})->Args({1, 1})->Args({2, 1})->Unit(benchmark::kMicrosecond)->MinTime(3.0)->UseRealTime();

// The step as the physics issue would leave it if every feature it added became the default
// (assets/scenarios/p811_all_features.yaml): deformable sheaves, two flank rows and two saddle
// points, a 5 mm rocking edge, one ring node per block with the implicit axial update (and the
// layer contact per node scaled to the same stiffness per length of belt, docs/element_model.md),
// the neck walls, ring-ring normals across the blocks and stick creep on the flanks. Against
// BM_ReferenceStep, what those features cost per step and what the implicit ring gives back in the
// time step (dt_us).
void BM_AllFeaturesStep(benchmark::State& state) {
  omp_set_num_threads(int(state.range(0)));
  const Model m = build_model(load_scenario(std::string(PUSHBELT_SOURCE_DIR) + "/assets/scenarios/p811_all_features.yaml"));
  timed_steps(state, m);
  state.counters["ring_nodes"] = m.ring.node_count();
  state.counters["dt_us"] = m.opt.dt * 1e6;
  state.counters["steps_per_revolution"] = scenes::revolution_time(m) / m.opt.dt;
}
BENCHMARK(BM_AllFeaturesStep)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->MinTime(3.0)->UseRealTime();

void BM_StepPerBlock(benchmark::State& state) {
  omp_set_num_threads(1);
  const int blocks = int(state.range(0));
  const double L = 0.650, play = 0.0002;
  const double t = (L - play) / blocks;
  // Ring nodes stay at the reference 90 per layer (the least the model accepts at MED is 46), so
  // the cost growth is the blocks'.
  const int nodes = 90;
  const Model m = reference_model({{"belt.block.thickness", std::to_string(t)},
                              {"belt.rings.nodes_per_layer", std::to_string(nodes)},
                              {"belt.block.bottom_thickness", std::to_string(t * 2.0 / 3.0)},
                              {"belt.block.nose_length", std::to_string(std::min(0.001, 0.5 * t))}});
  Data d = loaded_belt(m);
  for (auto _ : state) step(m, d);
  state.counters["blocks"] = m.block.count;
  state.counters["ring_nodes"] = m.ring.node_count();
  state.counters["s_per_block_step"] =
      benchmark::Counter(double(m.block.count), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_StepPerBlock)->Arg(180)->Arg(361)->Arg(722)->Unit(benchmark::kMicrosecond)->MinTime(2.0)->UseRealTime();

// The reference belt with 90, 180 and 360 nodes per ring layer (blocks as they are): the step's
// growth per ring node, which must be the same from 90 to 180 as from 180 to 360 (linear).
void BM_StepPerRingNode(benchmark::State& state) {
  omp_set_num_threads(1);
  const Model m = reference_model({{"belt.rings.nodes_per_layer", std::to_string(state.range(0))}});
  Data d = loaded_belt(m);
  for (auto _ : state) step(m, d);
  state.counters["blocks"] = m.block.count;
  state.counters["ring_nodes"] = m.ring.node_count();
}
BENCHMARK(BM_StepPerRingNode)->Arg(90)->Arg(180)->Arg(360)->Unit(benchmark::kMicrosecond)->MinTime(2.0)->UseRealTime();

// The machine under the numbers above: how long a cache line takes to go from one core to the
// other and back, and one OpenMP barrier of two threads. A step has five barriers and moves the
// ring and block data its threads share; on a virtual machine whose two cores sit far apart
// (this one has measured 0.1-0.5 us round trips), these set the floor of the two-thread step.
void BM_CoreToCoreRoundTrip(benchmark::State& state) {
  alignas(64) std::atomic<long> turn{0};
  std::atomic<bool> stop{false};
  std::thread partner([&] {
    long expect = 1;
    while (!stop.load(std::memory_order_relaxed)) {
      if (turn.load(std::memory_order_acquire) == expect) {
        turn.store(expect + 1, std::memory_order_release);
        expect += 2;
      }
    }
  });
  long next = 0;
  for (auto _ : state) {
    turn.store(next + 1, std::memory_order_release);
    while (turn.load(std::memory_order_acquire) != next + 2) {
    }
    next += 2;
  }
  stop = true;
  partner.join();
}
BENCHMARK(BM_CoreToCoreRoundTrip)->Unit(benchmark::kNanosecond)->MinTime(0.5)->UseRealTime();

void BM_OmpBarrierTwoThreads(benchmark::State& state) {
  const int per_batch = 1000;
  for (auto _ : state) {
#pragma omp parallel num_threads(2)
    for (int i = 0; i < per_batch; ++i) {
#pragma omp barrier
    }
  }
  state.SetItemsProcessed(state.iterations() * per_batch);
}
BENCHMARK(BM_OmpBarrierTwoThreads)->Unit(benchmark::kMicrosecond)->MinTime(0.5)->UseRealTime();

}  // namespace
}  // namespace pushbelt

BENCHMARK_MAIN();
