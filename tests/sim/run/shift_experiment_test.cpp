// The shift laws' fits of the shift experiment on synthetic shifts whose rates a law made: each
// law recovers its own gain exactly, and a rate that doubles with wp is what Shafai's law (which
// has no wp) cannot follow.
#include "sim/run/shift_experiment.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pushbelt {
namespace {

const VariatorDims dims = load_scenario(std::nullopt).variator_dims();

// Shifts at two ratios, the clamping forces given and two speeds, offsets +-0.15 and +-0.3 in
// ln(Fp/Fs) around Psi 1.1, with rates from `law` at `params`.
std::vector<ShiftMeasurement> synthetic(ShiftLaw law, const ShiftParams& params,
                                        const std::vector<double>& forces = {20000.0, 30000.0}) {
  std::vector<ShiftMeasurement> out;
  for (double rg : {0.8, 1.4}) {
    for (double Fs : forces) {
      for (double wp : {100.0, 200.0}) {
        for (double offset : {-0.3, -0.15, 0.15, 0.3}) {
          ShiftMeasurement m;
          m.condition = {rg, Fs, wp};
          m.offset = offset;
          m.psi_held = 1.1;
          m.force_ratio = 1.1 * std::exp(offset);
          m.Fp_applied = m.force_ratio * Fs;
          m.rate = shift_rate(law, params, dims, rg, m.Fp_applied, Fs, wp, m.psi_held);
          out.push_back(m);
        }
      }
    }
  }
  return out;
}

TEST(ShiftFits, EachLawRecoversTheGainThatMadeItsRates) {
  ShiftParams p;
  p.cmm_gain = 0.011;
  p.ide_gain = 4e-7;
  p.shafai_damping = 2.5e6;
  EXPECT_NEAR(fit_shift_law(synthetic(ShiftLaw::cmm, p), ShiftLaw::cmm, dims).gain, 0.011, 1e-14);
  EXPECT_NEAR(fit_shift_law(synthetic(ShiftLaw::ide, p), ShiftLaw::ide, dims).gain, 4e-7, 1e-19);
  EXPECT_NEAR(1.0 / fit_shift_law(synthetic(ShiftLaw::shafai, p), ShiftLaw::shafai, dims).gain, 2.5e6, 1e-3);
  for (ShiftLaw law : {ShiftLaw::cmm, ShiftLaw::ide, ShiftLaw::shafai}) {
    const ShiftFit f = fit_shift_law(synthetic(law, p), law, dims);
    EXPECT_NEAR(f.r2, 1.0, 1e-12) << shift_law_name(law);
    EXPECT_EQ(f.points, 32);
  }
  // fit_cmm is the CMM fit.
  EXPECT_NEAR(fit_cmm(synthetic(ShiftLaw::cmm, p)).gain, 0.011, 1e-14);
}

// CMM rates (proportional to wp) at 100 and 200 rad/s and one clamping force: Ide fits them nearly
// as well (it is CMM to first order, eq 2.55: the rates differ by (x - Psi) / (2 Psi), under 18 %
// at the largest offset), Shafai cannot: one c_r for rates a factor two apart at the same force
// ratio leaves a tenth of their variance (mean square 5/2 a^2 against a residual of 1/4 a^2 at
// the best gain 3/2 a), so its R2 stays below 0.9.
TEST(ShiftFits, ShafaiCannotFollowARateThatDoublesWithSpeed) {
  ShiftParams p;
  p.cmm_gain = 0.011;
  const std::vector<ShiftMeasurement> cmm = synthetic(ShiftLaw::cmm, p, {20000.0});
  const double ide = fit_shift_law(cmm, ShiftLaw::ide, dims).r2, shafai = fit_shift_law(cmm, ShiftLaw::shafai, dims).r2;
  EXPECT_GT(ide, 0.97);
  EXPECT_LT(shafai, 0.9);
}

TEST(ShiftFits, NoShiftsNoFit) {
  const ShiftFit f = fit_shift_law({}, ShiftLaw::ide, dims);
  EXPECT_EQ(f.points, 0);
  EXPECT_EQ(f.gain, 0.0);
}

}  // namespace
}  // namespace pushbelt
