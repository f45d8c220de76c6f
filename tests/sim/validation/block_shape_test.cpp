// The block-shape case of the validation (sim/validation/block_shape.cpp): the flank pressure over
// the height by hand, the plan's three runs, and the pieces file the case writes from the
// scenario's block, read back by a run as a researcher's edited file would be.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "sim/scenario/build_model.hpp"
#include "sim/validation/cases.hpp"
#include "tests/support/scenes.hpp"

namespace pushbelt {
namespace {

TEST(BlockShapeCase, FlankPressureProfileByHand) {
  // Levels at -1, 1 and 3 mm carrying 2, 4 and 4 N (the 1 mm level from two points, given apart).
  const FlankPressureProfile p = flank_pressure_profile({1e-3, -1e-3, 1e-3 + 1e-13, 3e-3}, {1, 2, 3, 4});
  ASSERT_EQ(p.heights.size(), 3u);
  EXPECT_NEAR(p.heights[0], -1e-3, 1e-15);
  EXPECT_DOUBLE_EQ(p.forces[1], 4.0);
  EXPECT_DOUBLE_EQ(p.total, 10.0);
  // Centre (-2 + 4 + 12) / 10 mm; spread sqrt((2 + 4 + 36) / 10 - 1.4^2) mm.
  EXPECT_NEAR(p.centre, 1.4e-3, 1e-12);
  EXPECT_NEAR(p.spread, std::sqrt(2.24) * 1e-3, 1e-12);
  const FlankPressureProfile none = flank_pressure_profile({0.0, 1e-3}, {0.0, 0.0});
  EXPECT_EQ(none.total, 0.0);
  EXPECT_EQ(none.centre, 0.0);
  EXPECT_THROW(flank_pressure_profile({0.0}, {1.0, 2.0}), std::runtime_error);
}

TEST(BlockShapeCase, PlanRunsParametricPiecesAndCrownAtTheSameOperatingPoint) {
  const Scenario s = load_scenario(std::nullopt);
  for (bool quick : {true, false}) {
    const ValidationPlan plan = make_validation_plan(s, quick, {ValidationCase::block_shape}, ValidationStart::warm);
    const std::vector<const OperatingPoint*> pts = plan.points_of(ValidationCase::block_shape);
    ASSERT_EQ(pts.size(), 3u);
    for (const OperatingPoint* p : pts) {
      EXPECT_DOUBLE_EQ(p->ratio, 1.0);
      EXPECT_DOUBLE_EQ(p->primary_torque, pts[0]->primary_torque);
      EXPECT_LE(p->primary_torque, 80.0);
      EXPECT_NEAR(p->tau * p->torque_capacity, p->primary_torque, 1e-9);
      const Scenario ps = load_scenario(std::nullopt, p->sets);
      EXPECT_EQ(ps.contact.flank_points, 8) << p->id;
      EXPECT_EQ(ps.belt.block_contact, p->block_pieces.empty() ? "parametric" : "mesh") << p->id;
    }
    EXPECT_EQ(pts[1]->block_pieces, "reference");
    EXPECT_EQ(pts[2]->block_pieces, "crowned_flank");
    // The full plan resolves the 2 % on slip: the parametric and reference runs go 20 belt
    // revolutions, the last 15 averaged, without stopping when steady; the crown's pressure needs no
    // more than the other torque points' 3, which the quick plan's three runs have too.
    for (int k = 0; k < 3; ++k) {
      const OperatingPoint& p = *pts[k];
      std::vector<Override> sets = plan.common;  // as pushbelt validate runs it: the plan's common keys, then the point's
      sets.insert(sets.end(), p.sets.begin(), p.sets.end());
      const Scenario ps = load_scenario(std::nullopt, sets);
      const bool long_run = !quick && k < 2;
      EXPECT_NEAR(p.end_time, (long_run ? 20.0 : 3.0) * p.revolution_time, 1e-12) << p.id;
      EXPECT_NEAR(ps.simulation.end_time, p.end_time, 1e-9 * p.end_time) << p.id;
      if (long_run) {
        EXPECT_NEAR(p.average_length, 15.0 * p.revolution_time, 1e-12) << p.id;
      }
      EXPECT_EQ(ps.simulation.stop_at_steady_state, !long_run) << p.id;
    }
  }
}

TEST(BlockShapeCase, WrittenReferencePiecesGiveTheParametricContactPoints) {
  const Scenario s = load_scenario(std::nullopt);
  const ValidationPlan plan = make_validation_plan(s, true, {ValidationCase::block_shape}, ValidationStart::warm);
  const std::string out = testing::TempDir() + "/pushbelt_block_shape_case";
  std::filesystem::remove_all(out);
  const Model parametric = build_model(load_scenario(std::nullopt, plan.points[0].sets));
  for (const OperatingPoint& p : plan.points) {
    std::vector<Override> sets = p.sets;
    const std::vector<Override> mesh = block_shape_mesh_sets(s, p, out);
    ASSERT_EQ(mesh.size(), p.block_pieces.empty() ? 0u : 1u) << p.id;
    if (mesh.empty()) continue;
    EXPECT_TRUE(std::filesystem::is_regular_file(mesh[0].value)) << mesh[0].value;
    sets.insert(sets.end(), mesh.begin(), mesh.end());
    const Model m = build_model(load_scenario(std::nullopt, sets));
    ASSERT_EQ(m.block.flank_points.size(), parametric.block.flank_points.size());
    double largest = 0;
    for (std::size_t j = 0; j < m.block.flank_points.size(); ++j) {
      largest = std::max(largest, (m.block.flank_points[j] - parametric.block.flank_points[j]).norm());
    }
    if (p.block_pieces == "reference") {
      // The file's single-precision reading (assimp) rounds 30 mm coordinates by about 2 nm.
      EXPECT_LT(largest, 10e-9) << p.id;
    } else {
      // A 500 mm crown recedes by h^2 / 2R at h from its top: at most 9 um over the P811 flank.
      EXPECT_GT(largest, 1e-6) << p.id;
      EXPECT_LT(largest, 12e-6) << p.id;
    }
  }
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace pushbelt
