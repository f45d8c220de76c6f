// The ring-layer spline: weights that conserve momentum, the error on a circle that the design
// relies on (0.023 theta^4 R between nodes), and a walking closest-point search that crosses
// segments and the seam of the loop.
#include "contact/ring_spline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace pushbelt {
namespace {

using Vec3 = Eigen::Vector3d;

std::vector<Vec3> circle(int n, double R) {
  std::vector<Vec3> x;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    x.emplace_back(R * std::cos(a), R * std::sin(a), 0.0);
  }
  return x;
}

TEST(RingSpline, WeightsSumToOneAndInterpolateTheNodes) {
  for (double u : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0}) {
    const auto w = spline_weights(u, 1.01, 0.99), d1 = spline_weights_d1(u, 1.01, 0.99), d2 = spline_weights_d2(u, 1.01, 0.99);
    EXPECT_NEAR(w[0] + w[1] + w[2] + w[3], 1.0, 1e-15);
    EXPECT_NEAR(d1[0] + d1[1] + d1[2] + d1[3], 0.0, 1e-15);
    EXPECT_NEAR(d2[0] + d2[1] + d2[2] + d2[3], 0.0, 1e-14);
  }
  EXPECT_NEAR(spline_weights(0.0)[1], 1.0, 1e-15);
  EXPECT_NEAR(spline_weights(1.0)[2], 1.0, 1e-15);
}

TEST(RingSpline, PlainCatmullRomCircleErrorIsTheFourthPowerOfTheNodeAngle) {
  const double R = 0.03;
  for (int n : {60, 120, 240}) {
    const auto x = circle(n, R);
    const double theta = 2 * std::numbers::pi / n;
    const SplinePoint mid = spline_at({x.data(), nullptr, n}, 7, 0.5);
    const double error = R - mid.position.norm();
    EXPECT_NEAR(error, 0.0234375 * std::pow(theta, 4) * R, 0.05 * 0.0234375 * std::pow(theta, 4) * R) << n;
  }
}

TEST(RingSpline, ArcCorrectedTangentsFollowTheCircle) {
  const double R = 0.03;
  for (int n : {60, 120}) {
    const auto x = circle(n, R);
    std::vector<double> f(n);
    for (int i = 0; i < n; ++i) f[i] = tangent_scale(x[(i + n - 1) % n], x[i], x[(i + 1) % n]);
    const double theta = 2 * std::numbers::pi / n;
    double worst = 0;
    for (double u = 0; u <= 1.0; u += 0.05) worst = std::max(worst, std::fabs(R - spline_at({x.data(), f.data(), n}, 3, u).position.norm()));
    EXPECT_LT(worst, 1e-3 * 0.0234375 * std::pow(theta, 4) * R) << n;
  }
  // Straight: no correction.
  EXPECT_DOUBLE_EQ(tangent_scale(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)), 1.0);
}

// The factor from the chords' unit directions is 4 tan(theta/4) / sin(theta) for the turn angle
// theta between them, on both sides of the small-angle series, and agrees with the node form.
TEST(RingSpline, TangentFactorFromDirectionsIsTheArcFactor) {
  for (double theta : {1e-6, 5e-5, 2e-4, 0.01, 0.1, 0.5, 1.0, 2.0}) {
    const Vec3 into(1, 0, 0), out_of(std::cos(theta), std::sin(theta), 0);
    const double arc = 4.0 * std::tan(0.25 * theta) / std::sin(theta);
    EXPECT_NEAR(tangent_scale_of_directions(into, out_of), arc, 1e-12 * arc) << theta;
    const Vec3 before(-2.0, 0, 0), at(0, 0, 0), after = 3.0 * out_of;
    EXPECT_NEAR(tangent_scale(before, at, after), arc, 1e-12 * arc) << theta;
  }
}

TEST(RingSpline, ClosestPointWalksAcrossSegmentsAndTheSeam) {
  const int n = 120;
  const double R = 0.05;
  const auto x = circle(n, R);
  // A point outside the circle near node 0 (the seam), found from a hint several segments away.
  const double a = 0.013;
  const Vec3 p(1.01 * R * std::cos(a), 1.01 * R * std::sin(a), 0.0);
  const SplinePoint sp = closest_on_spline({x.data(), nullptr, n}, p, n - 3, 0.5, 30);
  EXPECT_NEAR(std::atan2(sp.position.y(), sp.position.x()), a, 1e-6);
  EXPECT_NEAR(sp.tangent.normalized().dot(Vec3(-std::sin(a), std::cos(a), 0.0)), 1.0, 1e-6);
  EXPECT_EQ(sp.segment, 0);
  const SplinePoint back = closest_on_spline({x.data(), nullptr, n}, Vec3(R * std::cos(-0.02), R * std::sin(-0.02), 0), 2, 0.1, 30);
  EXPECT_EQ(back.segment, n - 1);
}

TEST(RingSpline, VelocityUsesTheSameWeights) {
  const int n = 12;
  std::vector<Vec3> x = circle(n, 1.0), v(n, Vec3(0.2, -0.1, 0.3));
  const SplinePoint sp = spline_at({x.data(), nullptr, n}, 4, 0.3);
  EXPECT_TRUE(spline_velocity(v.data(), sp).isApprox(Vec3(0.2, -0.1, 0.3), 1e-14));
}

}  // namespace
}  // namespace pushbelt
