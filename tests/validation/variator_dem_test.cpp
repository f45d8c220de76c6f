// The whole variator in the element-level simulator, short runs at medium ratio, checked against
// conservation and the thesis: the power that goes in comes out or is dissipated (energy balance,
// Ts omega_s = Tp omega_p - losses), slip is small and positive in micro-slip, and the block
// compression sits in the strand of thesis fig 2.14: the one leaving the driving pulley, with the
// play gathered where the compression is zero.
//
// To stay fast these runs use 3 ring layers of 60 nodes per pack (the belt and blocks are the
// reference ones) and 50 ms of motion, averaged over its second half.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>

#include "sim/engine/measurement.hpp"
#include "sim/run/run.hpp"
#include "sim/engine/step.hpp"
#include "tests/support/dem_fixture.hpp"

namespace pushbelt {
namespace {

struct RunResult {
  Model model;
  Sample average;       // over the second half
  Sample last;
  double loss_power = 0;  // dissipation rate over the second half [W]
  double stored_change_rate = 0;
  std::vector<BlockRecord> blocks;
};

// One run per torque (each test runs in its own process under ctest, so each runs one).
const RunResult& run_at(double torque) {
  static std::map<double, std::unique_ptr<RunResult>> cache;
  auto& slot = cache[torque];
  if (slot) return *slot;
  slot = std::make_unique<RunResult>();
  RunResult& r = *slot;
  r.model = test::reference_model({{"belt.rings.layers", "3"},
                                   {"belt.rings.nodes_per_layer", "60"},
                                   {"operation.primary_torque", std::to_string(torque)},
                                   {"simulation.end_time", "0.05"},
                                   {"simulation.ramp_time", "0.01"}});
  const Model& m = r.model;
  Data d = make_data(m);
  assemble_belt(m, d);
  RunConfig cfg;  // no files
  // Run the first half, then average by hand over the second.
  Model first = m;
  first.opt.end_time = 0.025;
  run_simulation(first, d, cfg);
  const Sample start = measure(m, d);
  const double d0 = d.energy.total_dissipated();
  SteadyState avg(1.0, 0.0, 0.0, m.pulley[secondary].cos_beta);  // one window covers the half
  const long steps = std::lround(0.025 / m.opt.dt);
  const long every = std::max(1L, std::lround(1e-4 / m.opt.dt));
  for (long k = 1; k <= steps; ++k) {
    step(m, d);
    if (k % every == 0) avg.add(measure(m, d));
  }
  r.last = measure(m, d);
  r.average = avg.average();
  r.loss_power = (d.energy.total_dissipated() - d0) / (r.last.time - start.time);
  r.stored_change_rate = (r.last.stored - start.stored) / (r.last.time - start.time);
  r.blocks = block_records(m, d);
  return r;
}

TEST(VariatorDem, SmallTorquePassesThroughWithItsLosses) {
  const RunResult& r = run_at(20.0);
  const Sample& a = r.average;
  // Every joule accounted for: input = output + dissipated + change of stored energy.
  EXPECT_LT(std::fabs(r.last.energy_balance_error), 0.01);
  EXPECT_GT(r.last.input_work, 0.0);
  EXPECT_NEAR(a.Tp, 20.0, 1.0);  // the load asks for it, the speed controller gives it
  // At rg = 1 the torques are equal up to the losses: Tp wp - Ts ws is what the contacts
  // dissipate plus what the belt stores, both measured independently of the shaft torques.
  const double transmitted = a.power_p;
  EXPECT_NEAR(a.power_p - a.power_s, r.loss_power + r.stored_change_rate, 0.02 * transmitted);
  EXPECT_LT(a.power_s, a.power_p);
  EXPECT_NEAR(a.Ts, a.Tp, 0.05 * a.Tp);
  // Micro-slip: small and positive (the driving pulley runs ahead).
  EXPECT_GT(a.slip, 0.0);
  EXPECT_LT(a.slip, 0.02);
}

// Mean compression of the blocks in a segment and the gaps summed there.
std::pair<double, double> compression_and_gaps(const RunResult& r, PathSegment seg) {
  double q = 0, gaps = 0;
  int n = 0;
  for (const BlockRecord& b : r.blocks) {
    if (b.where.segment != seg) continue;
    q += b.compression;
    gaps += b.gap;
    ++n;
  }
  return {n ? q / n : 0.0, gaps};
}

TEST(VariatorDem, PositiveTorquePushesThroughTheStrandLeavingThePrimary) {
  const RunResult& r = run_at(80.0);
  EXPECT_LT(std::fabs(r.last.energy_balance_error), 0.01);
  const auto [q_lower, gaps_lower] = compression_and_gaps(r, PathSegment::lower_strand);
  const auto [q_upper, gaps_upper] = compression_and_gaps(r, PathSegment::upper_strand);
  const auto [q_prim, gaps_prim] = compression_and_gaps(r, PathSegment::primary_arc);
  // The pushing strand carries most of Tp / Rp (the rest is the band tension difference).
  const double push = r.average.Tp / r.model.path.Rp;
  EXPECT_GT(q_lower, 0.6 * push);
  EXPECT_LT(q_lower, 1.2 * push);
  EXPECT_LT(q_upper, 0.05 * q_lower);
  // The play is where the compression is zero: in the slack strand and the primary's inactive
  // arc, none in the pushing strand; together at least the play of the new belt.
  const double total = gaps_lower + gaps_upper + gaps_prim + compression_and_gaps(r, PathSegment::secondary_arc).second;
  EXPECT_LT(gaps_lower, 0.01 * total);
  EXPECT_GT(gaps_upper + gaps_prim, 0.9 * total);
  EXPECT_GT(total, 0.9 * r.model.block.play);
  // The compression stays inside the secondary wrap too (it decays on the secondary's active arc).
  EXPECT_GT(compression_and_gaps(r, PathSegment::secondary_arc).first, 0.3 * push);
}

TEST(VariatorDem, NegativeTorqueMovesTheCompressionToTheOtherStrand) {
  const RunResult& r = run_at(-60.0);
  const auto [q_lower, gaps_lower] = compression_and_gaps(r, PathSegment::lower_strand);
  const auto [q_upper, gaps_upper] = compression_and_gaps(r, PathSegment::upper_strand);
  const double push = -r.average.Tp / r.model.path.Rp;
  EXPECT_GT(push, 0.0);
  EXPECT_GT(q_upper, 0.6 * push);
  EXPECT_LT(q_lower, 0.05 * q_upper);
  EXPECT_LT(gaps_upper, 0.01 * (gaps_lower + gaps_upper + 1e-9) + 1e-7);
  EXPECT_LT(std::fabs(r.last.energy_balance_error), 0.01);
}

}  // namespace
}  // namespace pushbelt
