// Cost of one step of the element-level simulator: the reference belt at 1 and 2 threads, and the
// cost per block-step at 100, 200 and 400 blocks (the same variator, blocks of a third, two thirds
// and four thirds the reference count... by their thickness; ring nodes in proportion), which must
// stay flat: nothing in the step is worse than linear.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <atomic>
#include <cmath>
#include <string>
#include <thread>

#include "sim/engine/belt_assembly.hpp"
#include "sim/engine/model.hpp"
#include "sim/engine/step.hpp"
#include "tests/support/scenes.hpp"

namespace pushbelt {
namespace {

using scenes::loaded_belt;
using scenes::reference_model;

void BM_ReferenceStep(benchmark::State& state) {
  omp_set_num_threads(int(state.range(0)));
  const Model m = reference_model({});
  Data d = loaded_belt(m);
  for (auto _ : state) step(m, d);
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
BENCHMARK(BM_StepPerBlock)->Arg(100)->Arg(200)->Arg(400)->Unit(benchmark::kMicrosecond)->MinTime(2.0)->UseRealTime();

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
