// The ring slot's geometry against constructions that do not use it: a point placed at a known
// distance along a known normal of the crown, the flat limit, and the neck wall's edge.
#include <gtest/gtest.h>

#include <cmath>

#include "contact/ring_slot.hpp"

namespace pushbelt {
namespace {

// A point g clear of the crown of radius R, along its normal at angle phi from the top: the
// surface point is R (cos phi, sin phi) from the axis, which sits R below the top line.
TEST(CrownedSaddle, RecoversGapNormalAndSurfacePointOfAConstructedPoint) {
  const double R = 0.15;
  for (double phi : {-0.03, -0.004, 0.0, 0.002, 0.05}) {
    for (double g : {-5e-6, 0.0, 1e-4}) {
      const double h = (R + g) * std::cos(phi) - R, e = (R + g) * std::sin(phi);
      const SaddleGap s = crowned_saddle_gap(h, e, R);
      EXPECT_NEAR(s.gap, g, 1e-15);
      EXPECT_NEAR(s.normal_height, std::cos(phi), 1e-14);
      EXPECT_NEAR(s.normal_lateral, std::sin(phi), 1e-14);
      EXPECT_NEAR(s.contact_height, R * std::cos(phi) - R, 1e-15);
      EXPECT_NEAR(s.contact_lateral, R * std::sin(phi), 1e-15);
    }
  }
}

// The normal's lateral part is e / R to first order: a pack 0.5 mm off a 150 mm crown sees its
// saddle force tilted by 3.3 mrad away from the top. The surface drops by e^2 / 2R there (0.83 um).
TEST(CrownedSaddle, SmallOffsetTiltsTheNormalByOffsetOverRadius) {
  const double R = 0.15, e = 5e-4;
  const SaddleGap s = crowned_saddle_gap(0.0, e, R);
  // e / sqrt(R^2 + e^2) = e / R (1 - e^2 / 2R^2 + ...): first order within e^3 / R^3.
  EXPECT_NEAR(s.normal_lateral, e / R, e * e * e / (R * R * R));
  EXPECT_GT(e / R - s.normal_lateral, 0.0);
  EXPECT_NEAR(s.gap, e * e / (2 * R), 1e-11);
  const SaddleGap other = crowned_saddle_gap(0.0, -e, R);
  EXPECT_DOUBLE_EQ(other.normal_lateral, -s.normal_lateral);
}

TEST(CrownedSaddle, ZeroRadiusIsTheFlatSaddle) {
  const SaddleGap s = crowned_saddle_gap(2e-6, 3e-4, 0.0);
  EXPECT_EQ(s.gap, 2e-6);
  EXPECT_EQ(s.normal_height, 1.0);
  EXPECT_EQ(s.normal_lateral, 0.0);
  EXPECT_EQ(s.contact_height, 0.0);
  EXPECT_EQ(s.contact_lateral, 3e-4);
  // A large crown approaches it: the tilt e / R vanishes.
  EXPECT_LT(crowned_saddle_gap(2e-6, 3e-4, 1e6).normal_lateral, 1e-9);
}

// Pack centre 7.1 mm from the mid-plane, 9.2 mm wide, neck 4 mm: 0.5 mm clear of the wall.
TEST(PillarContact, PenetrationIsTheEdgeInsideTheNeckFace) {
  EXPECT_NEAR(pillar_penetration(7.1e-3, 4.6e-3, 2e-3), -0.5e-3, 1e-15);
  EXPECT_NEAR(pillar_penetration(6.5e-3, 4.6e-3, 2e-3), 0.1e-3, 1e-15);
  EXPECT_DOUBLE_EQ(pillar_penetration(6.6e-3, 4.6e-3, 2e-3), 0.0);
}

}  // namespace
}  // namespace pushbelt
