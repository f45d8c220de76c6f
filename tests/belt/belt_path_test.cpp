// The belt curve against the geometry it comes from: its length is eq 2.1 (plus 2 pi offset for
// the ring layers), it is continuous with a continuous tangent, the arcs lie on their circles and
// the frame is orthonormal and turns counter-clockwise.
#include "belt/belt_path.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "sim/scenario/scenario.hpp"

namespace pushbelt {
namespace {

constexpr double pi = std::numbers::pi;

class EveryRatio : public ::testing::TestWithParam<double> {};

TEST_P(EveryRatio, LengthIsThePitchLengthPlusTwoPiOffset) {
  const VariatorDims d = load_scenario(std::nullopt).variator_dims();
  const BeltPath path = belt_path_for_ratio(d, GetParam());
  EXPECT_NEAR(BeltCurve(path, d.center_distance).length(), d.belt_length, 1e-12);
  const double h = 0.0013;
  EXPECT_NEAR(BeltCurve(path, d.center_distance, h).length(), d.belt_length + 2 * pi * h, 1e-12);
}

TEST_P(EveryRatio, CurveIsContinuousWithAContinuousTangent) {
  const VariatorDims d = load_scenario(std::nullopt).variator_dims();
  const BeltCurve c(belt_path_for_ratio(d, GetParam()), d.center_distance, 0.001, 2e-4, -2e-4);
  const int n = 4000;
  const double ds = c.length() / n;
  for (int i = 0; i < n; ++i) {
    const PathPoint p = c.at(i * ds), q = c.at((i + 1) * ds);
    EXPECT_NEAR((q.position - p.position).norm(), ds, 1e-6 * ds + 1e-9) << i;
    EXPECT_GT(p.tangent.dot(q.tangent), std::cos(2.0 * ds / (c.path().Rs * 0.9))) << i;
    EXPECT_NEAR(p.tangent.norm(), 1.0, 1e-12);
    EXPECT_NEAR(p.tangent.dot(p.normal), 0.0, 1e-12);
    // Counter-clockwise seen from +z: tangent x normal = -z.
    EXPECT_NEAR(p.tangent.cross(p.normal).z(), -1.0, 1e-6);
  }
}

TEST_P(EveryRatio, ArcsLieOnTheirCirclesAndWrapTheThesisAngles) {
  const VariatorDims d = load_scenario(std::nullopt).variator_dims();
  const BeltPath path = belt_path_for_ratio(d, GetParam());
  const BeltCurve c(path, d.center_distance);
  EXPECT_NEAR(c.segment_length(PathSegment::primary_arc), path.Rp * (pi + 2 * path.phi), 1e-14);
  EXPECT_NEAR(c.segment_length(PathSegment::secondary_arc), path.Rs * (pi - 2 * path.phi), 1e-14);
  for (double f : {0.01, 0.5, 0.99}) {
    const PathPoint p = c.at(c.segment_start(PathSegment::primary_arc) + f * c.segment_length(PathSegment::primary_arc));
    EXPECT_EQ(p.segment, PathSegment::primary_arc);
    EXPECT_NEAR(p.position.head<2>().norm(), path.Rp, 1e-14);
    EXPECT_NEAR(p.wrap_angle, f * path.wrap_primary, 1e-12);
    const PathPoint q = c.at(c.segment_start(PathSegment::secondary_arc) + f * c.segment_length(PathSegment::secondary_arc));
    EXPECT_EQ(q.segment, PathSegment::secondary_arc);
    EXPECT_NEAR((q.position - Eigen::Vector3d(d.center_distance, 0, 0)).norm(), path.Rs, 1e-14);
  }
  // The primary is entered at the top (moving to -x) and the lower strand runs to the secondary.
  EXPECT_GT(c.at(0.0).position.y(), 0.0);
  EXPECT_LT(c.at(0.0).tangent.x(), 0.0);
  const PathPoint lower = c.at(c.segment_start(PathSegment::lower_strand) + 1e-3);
  EXPECT_LT(lower.position.y(), 0.0);
  EXPECT_GT(lower.tangent.x(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(LowMedOd, EveryRatio, ::testing::Values(0.45, 1.0, 2.25));

}  // namespace
}  // namespace pushbelt
