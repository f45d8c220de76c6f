// The piecewise-linear traction curve of eq 3.40: continuous pieces with the given slopes, zero at
// zero slip, odd, its peak and its inverse on the micro-slip branch.
#include "pulleys/traction_curve.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace pushbelt {
namespace {

const TractionCurve curve({0.01, 0.025}, {5.0, 1.6, -0.5});

TEST(TractionCurve, PiecesJoinWithTheirSlopes) {
  EXPECT_DOUBLE_EQ(curve.mu(0.0), 0.0);
  EXPECT_NEAR(curve.mu(0.01), 0.05, 1e-15);
  EXPECT_NEAR(curve.mu(0.025), 0.05 + 1.6 * 0.015, 1e-15);
  EXPECT_NEAR(curve.mu(0.045), 0.074 - 0.5 * 0.02, 1e-15);
  for (double nu : {0.004, 0.017, 0.03}) {
    const TractionPiece p = curve.piece(nu);
    EXPECT_NEAR(p.slope * nu + p.offset, curve.mu(nu), 1e-15);
    EXPECT_NEAR((curve.mu(nu + 1e-7) - curve.mu(nu - 1e-7)) / 2e-7, p.slope, 1e-6);
  }
  EXPECT_DOUBLE_EQ(curve.mu(-0.02), -curve.mu(0.02));  // reverse torque, reverse slip
}

TEST(TractionCurve, PeakAndMicroSlipInverse) {
  EXPECT_NEAR(curve.peak_mu(), 0.074, 1e-15);
  EXPECT_DOUBLE_EQ(curve.peak_slip(), 0.025);
  for (double mu : {0.0, 0.01, 0.05, 0.06, 0.074}) EXPECT_NEAR(curve.mu(*curve.micro_slip_for(mu)), mu, 1e-15);
  EXPECT_FALSE(curve.micro_slip_for(0.08).has_value());
  EXPECT_FALSE(curve.micro_slip_for(-0.01).has_value());
}

TEST(TractionCurve, RefusesCurvesWithoutMicroSlip) {
  EXPECT_THROW(TractionCurve({0.01}, {-1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(TractionCurve({0.02, 0.01}, {1.0, 1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(TractionCurve({0.01}, {1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace pushbelt
