// The colour map against the published viridis values, the sRGB transfer function against its
// standard, and colour-bar ticks.
#include "render/colormap.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pushbelt {
namespace {

int byte(double c) { return int(std::lround(255 * c)); }

void expect_hex(const Rgb& c, unsigned hex, int tol = 1) {
  EXPECT_NEAR(byte(c.r), int((hex >> 16) & 0xff), tol);
  EXPECT_NEAR(byte(c.g), int((hex >> 8) & 0xff), tol);
  EXPECT_NEAR(byte(c.b), int(hex & 0xff), tol);
}

TEST(Colormap, ViridisMatchesThePublishedNineColourPalette) {
  // viridis(9) as published (R viridisLite, matplotlib): ends, quarters and middle.
  expect_hex(viridis(0.0), 0x440154);
  expect_hex(viridis(0.25), 0x3b528b);
  expect_hex(viridis(0.5), 0x21918c);
  expect_hex(viridis(0.75), 0x5ec962);
  expect_hex(viridis(1.0), 0xfde725);
  // Clamped outside [0, 1], NaN at the bottom.
  expect_hex(viridis(-3), 0x440154);
  expect_hex(viridis(7), 0xfde725);
  expect_hex(viridis(std::nan("")), 0x440154);
}

TEST(Colormap, LightnessRisesMonotonically) {
  // Relative luminance (linear light) must grow with t: that is what makes the map readable in grey.
  double last = -1;
  for (int i = 0; i <= 100; ++i) {
    const Rgb c = viridis(i / 100.0);
    const double y = 0.2126 * srgb_to_linear(c.r) + 0.7152 * srgb_to_linear(c.g) + 0.0722 * srgb_to_linear(c.b);
    EXPECT_GT(y, last) << "t = " << i / 100.0;
    last = y;
  }
}

TEST(Colormap, SrgbTransferFunctionHasItsStandardValues) {
  EXPECT_NEAR(srgb_to_linear(0.5), 0.21404, 1e-5);
  EXPECT_NEAR(linear_to_srgb(0.21404), 0.5, 1e-5);
  EXPECT_DOUBLE_EQ(srgb_to_linear(0.0), 0.0);
  EXPECT_NEAR(linear_to_srgb(1.0), 1.0, 1e-12);
}

TEST(Colormap, TicksAreNiceAndInsideTheRange) {
  // 42.7 over at most 5 gaps: steps of 10.
  const auto t = nice_ticks(54.1, 96.8, 6);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_DOUBLE_EQ(t.front(), 60);
  EXPECT_DOUBLE_EQ(t.back(), 90);
  EXPECT_EQ(tick_labels(t).front(), "60");
  const auto small = nice_ticks(0, 0.25, 6);
  EXPECT_EQ(tick_labels(small)[1], "0.05");
  EXPECT_EQ(tick_labels({0, 2.5, 5})[1], "2.5");
  EXPECT_TRUE(nice_ticks(1, 1).empty());
}

}  // namespace
}  // namespace pushbelt
