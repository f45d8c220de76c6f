// The node loop of the ring stages and the loop neighbours: the layer, place and neighbours they
// count without dividing must be the ones the divisions give, for any thread's range.
#include "sim/engine/stages.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace pushbelt {
namespace {

TEST(Stages, LoopNeighboursAreTheModuloOnes) {
  for (int n : {1, 2, 3, 90, 361}) {
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(next_in_loop(i, n), (i + 1) % n) << "i " << i << " of " << n;
      EXPECT_EQ(prev_in_loop(i, n), (i + n - 1) % n) << "i " << i << " of " << n;
    }
  }
}

// Ranges as the work partition cuts them: the whole ring, halves that split a layer and a pack,
// single nodes at the seams, and an empty one.
TEST(Stages, NodeLoopCountsLayerPackPlaceAsTheDivisionsDo) {
  const int n = 90, layers = 12, total = 2 * layers * n;
  const std::vector<IndexRange> ranges = {{0, total}, {0, 1037}, {1037, total}, {1079, 1081}, {89, 91},
                                          {total - 1, total}, {500, 500}};
  for (const IndexRange& r : ranges) {
    std::vector<int> seen;
    for_each_node(r, n, layers, [&](const RingNode& node) {
      seen.push_back(node.idx);
      EXPECT_EQ(node.l, node.idx / n) << "node " << node.idx;
      EXPECT_EQ(node.k, (node.idx / n) % layers) << "node " << node.idx;
      EXPECT_EQ(node.i, node.idx % n) << "node " << node.idx;
    });
    ASSERT_EQ(int(seen.size()), r.end - r.begin) << "range " << r.begin << "-" << r.end;
    for (int j = 0; j < int(seen.size()); ++j) EXPECT_EQ(seen[std::size_t(j)], r.begin + j);
  }
}

}  // namespace
}  // namespace pushbelt
