// Shift laws of thesis 2.3.3 against their definitions and each other: CMM is Ide to first order
// (2.55), the shift rate follows wp (Ide, CMM) or not (Shafai), Shafai's rate is the sheave speed
// over dxp/drg from the geometry, and the time integration against closed forms.
#include "pulleys/shift_models.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/scenario/scenario.hpp"

namespace pushbelt {
namespace {

const VariatorDims dims = load_scenario(std::nullopt).variator_dims();
const ShiftParams params{3e-7, 3e6, 6e-3, 0.0, 20000.0};

TEST(Shift, EveryLawHoldsTheRatioAtPsiAndShiftsTowardsTheStrongerClamp) {
  for (ShiftLaw law : {ShiftLaw::ide, ShiftLaw::shafai, ShiftLaw::cmm}) {
    EXPECT_NEAR(shift_rate(law, params, dims, 1.2, 1.3 * 20000, 20000, 100, 1.3), 0.0, 1e-15);
    EXPECT_GT(shift_rate(law, params, dims, 1.2, 1.5 * 20000, 20000, 100, 1.3), 0.0) << shift_law_name(law);
    EXPECT_LT(shift_rate(law, params, dims, 1.2, 1.1 * 20000, 20000, 100, 1.3), 0.0) << shift_law_name(law);
  }
}

TEST(Shift, CmmIsIdeToFirstOrder) {
  // ln(x) - ln(Psi) = (x - Psi)/Psi - (x - Psi)^2/(2 Psi^2) + ...: with kappa_ide Fs = kappa_cmm / Psi
  // the laws differ by a relative -(x - Psi)/(2 Psi), second order in the rate.
  const double Fs = 20000, wp = 150, psi = 0.8;
  ShiftParams p = params;
  p.ide_gain = p.cmm_gain / (psi * Fs);
  for (double d : {1e-2, 1e-3, 1e-4}) {
    const double cmm = shift_rate(ShiftLaw::cmm, p, dims, 0.7, (psi + d) * Fs, Fs, wp, psi);
    const double ide = shift_rate(ShiftLaw::ide, p, dims, 0.7, (psi + d) * Fs, Fs, wp, psi);
    EXPECT_NEAR(cmm / ide, 1.0 - d / (2.0 * psi), 2.0 * d * d / (psi * psi));
  }
}

TEST(Shift, IdeAndCmmScaleWithPrimarySpeedShafaiDoesNot) {
  // Thesis fig 2.20c: doubling wp doubles the shift speed (Ide, CMM); Shafai has no wp.
  for (ShiftLaw law : {ShiftLaw::ide, ShiftLaw::cmm}) {
    const double a = shift_rate(law, params, dims, 1.0, 30000, 20000, 100, 1.2), b = shift_rate(law, params, dims, 1.0, 30000, 20000, 200, 1.2);
    EXPECT_NEAR(b, 2.0 * a, 1e-15) << shift_law_name(law);
  }
  EXPECT_DOUBLE_EQ(shift_rate(ShiftLaw::shafai, params, dims, 1.0, 30000, 20000, 100, 1.2),
                   shift_rate(ShiftLaw::shafai, params, dims, 1.0, 30000, 20000, 200, 1.2));
}

TEST(Shift, ShafaiMovesTheSheaveAtForceOverDamping) {
  // c_r dxp/dt = Fp - Psi Fs (2.52), with dxp/drg from the sheave travel of eq 2.3 by differences.
  const double rg = 1.7, h = 1e-6, Fp = 33000, Fs = 20000, psi = 1.4;
  const double dxp_drg = (sheave_positions(dims, belt_path_for_ratio(dims, rg + h)).xp -
                          sheave_positions(dims, belt_path_for_ratio(dims, rg - h)).xp) / (2 * h);
  const double rate = shift_rate(ShiftLaw::shafai, params, dims, rg, Fp, Fs, 100, psi);
  EXPECT_NEAR(rate * dxp_drg * params.shafai_damping, Fp - psi * Fs, 1e-6 * (Fp - psi * Fs));
}

TEST(Shift, CmmGainFollowsTheClampingForce) {
  ShiftParams p = params;
  p.cmm_force_exponent = 0.5;
  const double a = shift_rate(ShiftLaw::cmm, p, dims, 1.0, 24000, 20000, 100, 1.0);
  const double b = shift_rate(ShiftLaw::cmm, p, dims, 1.0, 48000, 40000, 100, 1.0);
  EXPECT_NEAR(b / a, std::sqrt(2.0), 1e-12);
}

ClampingBalance constant_psi(double psi) {
  return {[psi](double, double) { return psi; }, [](double, int) { return 0.01; }};
}

TEST(Shift, IntegrationFollowsTheClosedForm) {
  // Ide with constant inputs and Psi: d(rg)/dt is constant, rg(t) linear.
  const std::vector<ShiftInput> sched = {{0.0, 26000, 20000, 100, 50}};
  const std::vector<ShiftSample> r = integrate_shift(ShiftLaw::ide, params, dims, constant_psi(1.2), sched, 1.0, 0.5, 1e-3);
  const double rate = 100 * params.ide_gain * (26000 - 1.2 * 20000);
  EXPECT_NEAR(r.back().t, 0.5, 1e-12);
  EXPECT_NEAR(r.back().rg, 1.0 + rate * 0.5, 1e-12);
  // A speed ramp wp(t) = 100 + 200 t: rg = 1 + kappa dF (100 t + 100 t^2), integrated exactly by RK4.
  const std::vector<ShiftInput> ramp = {{0.0, 26000, 20000, 100, 50}, {1.0, 26000, 20000, 300, 50}};
  const std::vector<ShiftSample> q = integrate_shift(ShiftLaw::ide, params, dims, constant_psi(1.2), ramp, 1.0, 0.5, 1e-2);
  EXPECT_NEAR(q.back().rg, 1.0 + params.ide_gain * 2000 * (100 * 0.5 + 100 * 0.25), 1e-12);
}

TEST(Shift, TheRatioStopsAtItsLimit) {
  const std::vector<ShiftInput> sched = {{0.0, 60000, 20000, 300, 50}};
  const std::vector<ShiftSample> r = integrate_shift(ShiftLaw::cmm, params, dims, constant_psi(1.0), sched, 2.0, 5.0, 1e-2, 50);
  const RatioRange lim = ratio_limits(dims);
  EXPECT_DOUBLE_EQ(r.back().rg, lim.max);
  EXPECT_TRUE(r.back().at_limit);
  EXPECT_EQ(r.back().rate, 0.0);
}

TEST(Shift, ScheduleIsLinearBetweenPoints) {
  const std::vector<ShiftInput> sched = {{0.0, 10, 20, 30, 40}, {2.0, 30, 40, 50, 60}};
  const ShiftInput mid = interpolate_schedule(sched, 0.5);
  EXPECT_DOUBLE_EQ(mid.Fp, 15);
  EXPECT_DOUBLE_EQ(mid.Tp, 45);
  EXPECT_DOUBLE_EQ(interpolate_schedule(sched, 9.0).wp, 50);
}

}  // namespace
}  // namespace pushbelt
