// Numbers as text: the exact form reads back bit for bit (the round trip of IEEE 754 doubles needs
// 17 significant digits), the short form is printf's %g at six digits.
#include "sim/core/number_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

namespace pushbelt {
namespace {

TEST(NumberText, ExactReadsBackAsTheSameDouble) {
  for (double v : {1.0 / 3.0, 0.1, 2.25, -1e-300, std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max(),
                   std::nextafter(1.0, 2.0), 8184.0}) {
    EXPECT_EQ(std::strtod(exact_number(v).c_str(), nullptr), v) << exact_number(v);
  }
  // Six digits do not: 1/3 and its neighbour print the same.
  EXPECT_NE(std::strtod(short_number(1.0 / 3.0).c_str(), nullptr), 1.0 / 3.0);
}

TEST(NumberText, ShortIsSixSignificantDigits) {
  EXPECT_EQ(short_number(1.0 / 3.0), "0.333333");
  EXPECT_EQ(short_number(8184.0), "8184");
  EXPECT_EQ(short_number(1234567.0), "1.23457e+06");
  EXPECT_EQ(short_number(0.45), "0.45");
}

}  // namespace
}  // namespace pushbelt
