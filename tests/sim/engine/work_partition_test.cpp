// The work partition: ranges that cover every body once, in order, and shares that settle where
// the threads' busy times are equal.
#include "sim/engine/work_partition.hpp"

#include <gtest/gtest.h>

namespace pushbelt {
namespace {

void expect_covering(const std::vector<int>& cut, int count) {
  ASSERT_GE(cut.size(), 2u);
  EXPECT_EQ(cut.front(), 0);
  EXPECT_EQ(cut.back(), count);
  for (std::size_t t = 1; t < cut.size(); ++t) EXPECT_LT(cut[t - 1], cut[t]) << "thread " << t - 1 << " has no work";
}

TEST(WorkPartition, EqualSharesCutEvenly) {
  WorkPartition p;
  reset_partition(p, 2, 361, 2160, 24);
  EXPECT_EQ(p.block_cut, (std::vector<int>{0, 181, 361}));  // lround(180.5) = 181
  EXPECT_EQ(p.node_cut, (std::vector<int>{0, 1080, 2160}));
  EXPECT_EQ(p.layer_cut, (std::vector<int>{0, 12, 24}));
  reset_partition(p, 3, 361, 2160, 24);
  expect_covering(p.block_cut, 361);
  expect_covering(p.layer_cut, 24);
  EXPECT_EQ(p.node_cut, (std::vector<int>{0, 720, 1440, 2160}));
}

// A thread twice as slow ends with a third of the work, where both are busy equally long: speed
// s_t = share_t / busy_t and busy_t = work_t / true speed_t.
TEST(WorkPartition, SharesSettleWhereBusyTimesAreEqual) {
  WorkPartition p;
  reset_partition(p, 2, 361, 2160, 24);
  const double true_speed[2] = {1.0, 2.0};
  for (int round = 0; round < 30; ++round) {
    for (int t = 0; t < 2; ++t) p.clock[t].busy = p.share[t] / true_speed[t];
    rebalance_partition(p, 361, 2160, 24);
    expect_covering(p.block_cut, 361);
    expect_covering(p.node_cut, 2160);
    expect_covering(p.layer_cut, 24);
  }
  EXPECT_NEAR(p.share[0], 1.0 / 3.0, 1e-6);
  EXPECT_NEAR(p.share[1], 2.0 / 3.0, 1e-6);
  EXPECT_NEAR(p.node_cut[1], 720, 1);
  EXPECT_EQ(p.clock[0].busy, 0.0);  // the clocks start over after each rebalance
}

TEST(WorkPartition, OneNoisyIntervalCannotStarveAThread) {
  WorkPartition p;
  reset_partition(p, 2, 361, 2160, 24);
  // Thread 0 seemed a thousand times slower (a descheduled interval): it moves half-way, and
  // never below a quarter of its equal share.
  p.clock[0].busy = 1.0;
  p.clock[1].busy = 1e-3;
  rebalance_partition(p, 361, 2160, 24);
  EXPECT_NEAR(p.share[0], 0.5 * 0.5 + 0.5 * (0.5 / 1.0) / (0.5 / 1.0 + 0.5 / 1e-3), 1e-9);
  for (int round = 0; round < 20; ++round) {
    p.clock[0].busy = 1.0;
    p.clock[1].busy = 1e-3;
    rebalance_partition(p, 361, 2160, 24);
  }
  EXPECT_GE(p.share[0], 0.125 / (1.0 + 0.125) - 1e-12);
  expect_covering(p.layer_cut, 24);
}

TEST(WorkPartition, NoMeasurementKeepsTheShares) {
  WorkPartition p;
  reset_partition(p, 2, 100, 100, 4);
  p.clock[0].busy = 0.5;  // thread 1 measured nothing
  rebalance_partition(p, 100, 100, 4);
  EXPECT_EQ(p.share[0], 0.5);
  EXPECT_EQ(p.block_cut, (std::vector<int>{0, 50, 100}));
}

// Outside a parallel region a stage's loops run everything on the one thread, whatever the
// partition was made for.
TEST(WorkPartition, OutsideTheStepOneThreadTakesAll) {
  WorkPartition p;
  reset_partition(p, 2, 361, 2160, 24);
  const IndexRange r = my_range(p, p.block_cut, 361);
  EXPECT_EQ(r.begin, 0);
  EXPECT_EQ(r.end, 361);
}

}  // namespace
}  // namespace pushbelt
