// The follow error of the inner ring layer (sim/engine/ring_follow.hpp): a ring whose saddle
// penetrations vary smoothly, or step at a junction, follows the blocks (error 0); a crushed
// saddle between lifted neighbours, as a spline too coarse for the saddles gives, does not.
#include "sim/engine/ring_follow.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pushbelt {
namespace {

struct Belt {
  Model m;
  Data d;
  explicit Belt(int blocks) {
    m.block.count = blocks;
    d.saddle.assign(std::size_t(blocks) * 2, ContactPoint{});
  }
  void set(int b, double pen) {
    d.saddle[std::size_t(b) * 2].penetration = pen;
    d.saddle[std::size_t(b) * 2 + 1].penetration = pen;
  }
};

TEST(RingFollow, SmoothPressureAndAJunctionStepFollow) {
  Belt belt(40);
  // Arc (1 um, rising slowly), then a strand where the blocks hang loose below the ring.
  for (int b = 0; b < 40; ++b) belt.set(b, b < 20 ? 1e-6 + 1e-8 * b : -30e-6 - 1e-6 * (b % 3));
  // At most what the trend changes over two blocks, where the median next to the step picks a
  // neighbour's value.
  for (double e : ring_follow_errors(belt.m, belt.d)) EXPECT_NEAR(e, 0.0, 2e-8 + 1e-15);
}

TEST(RingFollow, CrushedAndLiftedSaddlesShow) {
  Belt belt(40);
  for (int b = 0; b < 40; ++b) belt.set(b, 1e-6);
  belt.set(10, 9e-6);   // crushed: the spline cuts under the saddles here
  belt.set(12, -4e-6);  // lifted off though its neighbours carry the ring
  const std::vector<double> e = ring_follow_errors(belt.m, belt.d);
  EXPECT_NEAR(e[20], 8e-6, 1e-12);
  EXPECT_NEAR(e[24], -5e-6, 1e-12);
  EXPECT_NEAR(e[22], 0.0, 1e-12);
  EXPECT_NEAR(e[21], 8e-6, 1e-12);  // both packs
}

}  // namespace
}  // namespace pushbelt
