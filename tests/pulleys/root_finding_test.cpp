// Brent's method and golden-section search on functions with known roots and maxima.
#include "pulleys/root_finding.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pushbelt {
namespace {

TEST(RootFinding, FindsBracketedRootsAndRefusesUnbracketed) {
  int calls = 0;
  const auto f = [&](double x) {
    ++calls;
    return std::exp(x) - 3.0;
  };
  EXPECT_NEAR(*find_root(f, 0.0, 5.0), std::log(3.0), 1e-14);
  EXPECT_LT(calls, 30);  // superlinear, not bisection
  EXPECT_FALSE(find_root(f, 2.0, 5.0).has_value());
  EXPECT_DOUBLE_EQ(*find_root([](double x) { return x - 1.0; }, 1.0, 2.0), 1.0);
  // A step: Brent converges to the jump, like bisection.
  EXPECT_NEAR(*find_root([](double x) { return x < 0.3 ? -1.0 : 1.0; }, 0.0, 1.0), 0.3, 1e-12);
}

TEST(RootFinding, GoldenSectionFindsTheMaximum) {
  EXPECT_NEAR(golden_section_max([](double x) { return -(x - 0.7) * (x - 0.7); }, 0.0, 2.0, 1e-10), 0.7, 1e-8);
}

}  // namespace
}  // namespace pushbelt
