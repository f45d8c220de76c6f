// Play-slip traction model (thesis 3.1) against its kinematics: the belt stretch of a uniform
// tension, slip from play over the gap arc, the trends of figs 3.3 and 3.6, and macro-slip.
#include "belt/play_slip_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "belt/pushbelt_model.hpp"
#include "sim/scenario/reduced_scenario.hpp"
#include "sim/scenario/scenario.hpp"

namespace pushbelt {
namespace {

constexpr double Fs_ref = 20000.0;

struct Reference {
  Scenario s = load_scenario(std::nullopt);
  PlaySlipParams play = play_slip_params(s);
};

VariatorForces state(const Reference& u, double rg, double tau, double Fs = Fs_ref) {
  const PsiSolver solver = belt_solver(u.s, BeltModelKind::pushbelt, rg);
  return *solver.solve(tau * solver.reference_torque(Fs, tau >= 0 ? 1 : -1), Fs);
}

PlaySlipPoint slip(const Reference& u, double rg, double tau, double Fs = Fs_ref) {
  const BeltPath path = belt_path_for_ratio(u.s.variator_dims(), rg);
  return *play_slip(u.play, path, u.s.variator.center_distance, u.s.variator.wedge_angle, state(u, rg, tau, Fs));
}

TEST(PlaySlip, UniformTensionStretchesTheBeltBySL_AE) {
  // At rg = 1 without torque the band tension is the same everywhere: dL = S L / AE with L of eq 2.1.
  Reference u;
  const VariatorForces f = state(u, 1.0, 0.0);
  const BeltPath path = belt_path_for_ratio(u.s.variator_dims(), 1.0);
  const double expected = f.tension_a * u.s.belt.length / ring_pack_stiffness(u.s);
  EXPECT_NEAR(belt_lengthening(f, path, u.s.variator.center_distance, ring_pack_stiffness(u.s)), expected, 1e-12 * expected);
}

TEST(PlaySlip, SlipIsThePlayOverTheGapArc) {
  // Eq 3.7 with the gap arc on the primary (positive compression regime).
  Reference u;
  const PlaySlipPoint p = slip(u, 1.0, 0.5);
  ASSERT_TRUE(p.gap_on_primary);
  const BeltPath path = belt_path_for_ratio(u.s.variator_dims(), 1.0);
  EXPECT_NEAR(p.slip, (u.s.belt.play + p.belt_lengthening) / (p.gap_arc * path.Rp), 1e-15);
  EXPECT_NEAR(p.total_play, u.s.belt.play + p.belt_lengthening, 1e-15);
}

TEST(PlaySlip, SlipGrowsWithTorqueAndPlay) {
  // Figs 3.1 and 3.6: more torque shortens the gap arc; one block less (1.8 mm play) shifts the curve.
  Reference u;
  double prev = -1;
  for (double tau : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    const PlaySlipPoint p = slip(u, 1.0, tau);
    EXPECT_GT(p.slip, prev) << tau;
    EXPECT_GT(p.traction, 0.0);
    prev = p.slip;
  }
  Reference loose;
  loose.play.initial_play += u.s.belt.block.thickness;
  EXPECT_NEAR(slip(loose, 1.0, 0.5).slip - slip(u, 1.0, 0.5).slip, u.s.belt.block.thickness / (slip(u, 1.0, 0.5).gap_arc * belt_path_for_ratio(u.s.variator_dims(), 1.0).Rp), 1e-12);
}

TEST(PlaySlip, MoreClampingStretchesTheBeltAndMovesMicroSlipRight) {
  // Fig 3.3: at the same traction the higher clamping force gives more slip (longer belt).
  Reference u;
  const PlaySlipPoint lo = slip(u, 2.25, 0.5, 5000), hi = slip(u, 2.25, 0.5, 8000);
  EXPECT_NEAR(lo.traction, hi.traction, 1e-9);
  EXPECT_GT(hi.slip, lo.slip);
}

TEST(PlaySlip, TractionIsTorqueOverTheSmallerClampingForce) {
  // Eq 3.1 written out.
  Reference u;
  const VariatorForces f = state(u, 0.45, 0.6);
  const BeltPath path = belt_path_for_ratio(u.s.variator_dims(), 0.45);
  EXPECT_NEAR(traction_coefficient(f, u.s.variator.wedge_angle),
              f.Tp * std::cos(u.s.variator.wedge_angle) / (2.0 * std::min(f.Fp, f.Fs) * path.Rp), 1e-15);
}

TEST(PlaySlip, TooShortAGapArcIsMacroSlip) {
  // Fewer than one block in the gap arc: the model reports macro-slip instead of a number.
  Reference u;
  VariatorForces f = state(u, 1.0, 0.5);
  const BeltPath path = belt_path_for_ratio(u.s.variator_dims(), 1.0);
  f.primary.inactive_arc = 0.5 * u.s.belt.block.thickness / path.Rp;
  std::string why;
  EXPECT_FALSE(play_slip(u.play, path, u.s.variator.center_distance, u.s.variator.wedge_angle, f, &why).has_value());
  EXPECT_NE(why.find("macro-slip"), std::string::npos) << why;
}

}  // namespace
}  // namespace pushbelt
