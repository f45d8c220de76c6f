// Variator geometry against independent answers: the belt length of eq 2.1 recomputed from the
// solved path, the symmetry between rg and 1/rg, the medium-ratio closed form, finite differences
// for B.1-B.2, and the inverse relations of eqs 2.3-2.4.
#include "pulleys/variator_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pushbelt {
namespace {

constexpr double pi = std::numbers::pi;

VariatorDims p811() {
  VariatorDims d;
  d.center_distance = 0.155;
  d.belt_length = 0.650;
  d.wedge_angle = 11.0 * pi / 180.0;
  d.primary_min_radius = 0.030;
  d.primary_max_radius = 0.0745;
  d.secondary_min_radius = 0.030;
  d.secondary_max_radius = 0.0745;
  d.aligned_ratio = 1.0;
  return d;
}

std::vector<double> ratios_over_range(const VariatorDims& d, int n) {
  const RatioRange r = ratio_limits(d);
  std::vector<double> out;
  for (int i = 0; i < n; ++i) out.push_back(r.min * std::pow(r.max / r.min, double(i) / (n - 1)));
  return out;
}

TEST(VariatorGeometry, BeltLengthClosesOverTheRatioRange) {
  const VariatorDims d = p811();
  for (double rg : ratios_over_range(d, 201)) {
    const BeltPath p = belt_path_for_ratio(d, rg);
    EXPECT_NEAR(belt_length_of(d.center_distance, p.Rp, p.Rs, p.phi) / d.belt_length, 1.0, 1e-9) << "rg " << rg;
    EXPECT_NEAR(p.Rp / p.Rs, rg, 1e-12 * rg);
    // eq 2.2 with the sign convention of the thesis chapter 2: Rp - Rs = a sin(phi).
    EXPECT_NEAR(p.Rp - p.Rs, d.center_distance * std::sin(p.phi), 1e-12);
    EXPECT_NEAR(p.wrap_primary + p.wrap_secondary, 2 * pi, 1e-12);
  }
}

TEST(VariatorGeometry, OverdriveWrapsMoreOnThePrimary) {
  const VariatorDims d = p811();
  const BeltPath od = belt_path_for_ratio(d, 2.25);
  EXPECT_GT(od.phi, 0.0);
  EXPECT_GT(od.wrap_primary, pi);
  EXPECT_GT(od.Rp, od.Rs);
  const BeltPath low = belt_path_for_ratio(d, 0.45);
  EXPECT_LT(low.phi, 0.0);
  EXPECT_LT(low.wrap_primary, pi);
}

TEST(VariatorGeometry, MediumRatioHasTheClosedForm) {
  const VariatorDims d = p811();
  const BeltPath p = belt_path_for_ratio(d, 1.0);
  const double R = (d.belt_length - 2 * d.center_distance) / (2 * pi);
  EXPECT_NEAR(p.Rp, R, 1e-15);
  EXPECT_NEAR(p.Rs, R, 1e-15);
  EXPECT_EQ(p.phi, 0.0);
}

TEST(VariatorGeometry, RatioAndItsInverseAreMirrorImages) {
  const VariatorDims d = p811();  // symmetric pulleys
  for (double rg : {0.45, 0.6, 0.8, 0.95, 1.3, 2.25}) {
    const BeltPath a = belt_path_for_ratio(d, rg);
    const BeltPath b = belt_path_for_ratio(d, 1.0 / rg);
    EXPECT_NEAR(a.Rp, b.Rs, 1e-13);
    EXPECT_NEAR(a.Rs, b.Rp, 1e-13);
    EXPECT_NEAR(a.phi, -b.phi, 1e-13);
    EXPECT_NEAR(a.wrap_primary, b.wrap_secondary, 1e-13);
  }
}

TEST(VariatorGeometry, QuadraticApproximationErrorIsBoundedAndShrinksWithPhi) {
  const VariatorDims d = p811();
  double previous_error = 1.0;
  // From the extreme ratio towards medium: |phi| falls, and so must the error.
  for (double rg : {2.4, 2.0, 1.6, 1.3, 1.1, 1.02}) {
    const BeltPath exact = belt_path_for_ratio(d, rg);
    const BeltPath quad = belt_path_quadratic(d, rg);
    const double error = std::fabs(quad.Rp - exact.Rp) / exact.Rp;
    // The neglected terms of sin and cos are of order phi^3 and phi^4: a relative radius error
    // below phi^3 / 10 is what that allows (about 2e-3 at OD, phi = 0.29 rad).
    const double phi = std::fabs(exact.phi);
    EXPECT_LT(error, 0.1 * phi * phi * phi) << "rg " << rg;
    EXPECT_LT(error, previous_error) << "rg " << rg;
    previous_error = error;
  }
  EXPECT_NEAR(belt_path_quadratic(d, 1.0).Rp, belt_path_for_ratio(d, 1.0).Rp, 1e-15);
}

TEST(VariatorGeometry, PositionToRatioInvertsRatioToPosition) {
  const VariatorDims d = p811();
  for (double rg : ratios_over_range(d, 41)) {
    const BeltPath p = belt_path_for_ratio(d, rg);
    const SheavePositions s = sheave_positions(d, p);
    EXPECT_NEAR(s.xp, 2 * (p.Rp - d.primary_min_radius) * std::tan(d.wedge_angle), 1e-15);
    EXPECT_NEAR(belt_path_for_primary_position(d, s.xp).ratio, rg, 1e-10 * rg);
    EXPECT_NEAR(belt_path_for_secondary_position(d, s.xs).ratio, rg, 1e-10 * rg);
  }
}

TEST(VariatorGeometry, MisalignmentIsZeroWhereAlignedAndSmallAndEven) {
  const VariatorDims d = p811();
  EXPECT_NEAR(sheave_positions(d, belt_path_for_ratio(d, 1.0)).misalignment, 0.0, 1e-15);
  // Opposite-side moveable sheaves: the belt plane moves with Rp + Rs, which changes only to second
  // order in (Rp - Rs) (eq 2.1), so misalignment stays sub-millimetre and is the same at rg and 1/rg.
  for (double rg : {0.45, 0.7, 1.5, 2.25}) {
    const double m = sheave_positions(d, belt_path_for_ratio(d, rg)).misalignment;
    const double m_mirror = sheave_positions(d, belt_path_for_ratio(d, 1.0 / rg)).misalignment;
    EXPECT_LT(m, 0.0) << "Rp + Rs is largest at medium";
    EXPECT_GT(m, -1e-3);
    EXPECT_NEAR(m, m_mirror, 1e-12);
  }
}

TEST(VariatorGeometry, RadiusDerivativesMatchFiniteDifferences) {
  const VariatorDims d = p811();
  for (double rg : {0.5, 1.0, 2.0}) {
    const double h = 1e-6;
    const BeltPath up = belt_path_for_ratio(d, rg + h), down = belt_path_for_ratio(d, rg - h);
    const RadiusDerivatives der = radius_derivatives(d, rg);
    EXPECT_NEAR(der.dRp, (up.Rp - down.Rp) / (2 * h), 1e-8);
    EXPECT_NEAR(der.dRs, (up.Rs - down.Rs) / (2 * h), 1e-8);
    EXPECT_LT(der.dRs, 0.0);
  }
}

TEST(VariatorGeometry, RatioLimitsPutARadiusOnItsLimit) {
  const VariatorDims d = p811();
  const RatioRange r = ratio_limits(d);
  const BeltPath lo = belt_path_for_ratio(d, r.min), hi = belt_path_for_ratio(d, r.max);
  EXPECT_TRUE(std::fabs(lo.Rp - d.primary_min_radius) < 1e-12 || std::fabs(lo.Rs - d.secondary_max_radius) < 1e-12);
  EXPECT_TRUE(std::fabs(hi.Rp - d.primary_max_radius) < 1e-12 || std::fabs(hi.Rs - d.secondary_min_radius) < 1e-12);
  EXPECT_GE(lo.Rp, d.primary_min_radius - 1e-12);
  EXPECT_LE(lo.Rs, d.secondary_max_radius + 1e-12);
  // The thesis operating points LOW and OD lie inside.
  EXPECT_LT(r.min, 0.45);
  EXPECT_GT(r.max, 2.25);
}

TEST(VariatorGeometry, InfeasibleBeltsAreRefused) {
  VariatorDims d = p811();
  const LengthRange lengths = feasible_belt_lengths(d);
  EXPECT_LT(lengths.min, d.belt_length);
  EXPECT_GT(lengths.max, d.belt_length);
  d.belt_length = 0.25;  // shorter than twice the centre distance
  EXPECT_THROW(belt_path_for_ratio(d, 1.0), std::domain_error);
  EXPECT_THROW(ratio_limits(d), std::domain_error);
  EXPECT_THROW(belt_path_for_ratio(p811(), -1.0), std::domain_error);
}

}  // namespace
}  // namespace pushbelt
