// Scenario loading: the reference is complete and consistent with the thesis, overlays and --set
// work, and every class of bad input is refused with file, line, key and allowed range.
#include "sim/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/core/input_error.hpp"
#include "sim/scenario/build_model.hpp"
#include "sim/scenario/schema.hpp"
#include "tests/support/process.hpp"

namespace pushbelt {
namespace {

using test::TempFile;

const std::string scenarios = std::string(PUSHBELT_SOURCE_DIR) + "/assets/scenarios/";

// The InputError a scenario text raises; fails the test when it loads.
InputError error_of(const std::string& text, const std::vector<Override>& sets = {}) {
  TempFile f(text);
  try {
    load_scenario(f.path(), sets);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "scenario was accepted:\n" << text;
  return InputError("", 0, "", "");
}

TEST(Scenario, ReferenceIsTheP811Beltbox) {
  const Scenario s = load_scenario(std::nullopt);
  EXPECT_DOUBLE_EQ(s.variator.center_distance, 0.155);
  EXPECT_DOUBLE_EQ(s.belt.length, 0.650);
  EXPECT_NEAR(s.variator.wedge_angle, 11.0 * std::numbers::pi / 180.0, 1e-15);  // degrees at the edge only
  EXPECT_DOUBLE_EQ(s.belt.block.thickness, 0.0018);
  EXPECT_DOUBLE_EQ(s.variator.primary.cylinder_area, 259.8e-4);
  EXPECT_DOUBLE_EQ(s.variator.secondary.cylinder_area, 124.0e-4);
  EXPECT_DOUBLE_EQ(s.operation.ratio, 1.0);
  EXPECT_EQ(s.source, "<reference p811>");
}

TEST(Scenario, ReferenceFileAndEmbeddedCopyAreTheSame) {
  EXPECT_EQ(test::slurp(scenarios + "p811.yaml"), std::string(reference_scenario_text()));
}

TEST(Scenario, RatioVariantsLoad) {
  EXPECT_DOUBLE_EQ(load_scenario(scenarios + "p811_low.yaml").operation.ratio, 0.45);
  EXPECT_DOUBLE_EQ(load_scenario(scenarios + "p811_med.yaml").operation.ratio, 1.0);
  EXPECT_DOUBLE_EQ(load_scenario(scenarios + "p811_od.yaml").operation.ratio, 2.25);
  EXPECT_DOUBLE_EQ(load_scenario(scenarios + "p811.yaml").operation.ratio, 1.0);
}

// The scenario the benchmarks time as every physics feature on: each of them on, the rest the
// reference's.
TEST(Scenario, AllFeaturesScenarioTurnsEveryFeatureOn) {
  const Scenario s = load_scenario(scenarios + "p811_all_features.yaml");
  EXPECT_EQ(s.variator.primary.sheave.model, "plate");
  EXPECT_EQ(s.variator.secondary.sheave.model, "plate");
  EXPECT_DOUBLE_EQ(s.belt.rocking_edge_radius, 0.005);
  EXPECT_EQ(s.belt.rings.node_placement, "per_block");
  EXPECT_EQ(s.belt.rings.axial_integration, "implicit");
  EXPECT_EQ(s.contact.flank_rows, 2);
  EXPECT_EQ(s.contact.saddle_points, 2);
  EXPECT_DOUBLE_EQ(s.contact.block_pulley.stick_relaxation_time, 3.0e-5);
  EXPECT_DOUBLE_EQ(s.contact.block_pulley.stick_creep_length, 2.0e-5);
  EXPECT_EQ(s.contact.flank_creep_bound, "radial");
  EXPECT_TRUE(build_model(s).block_pulley.creep_free_running);
  // A layer contact per node at one node per block: the reference's stiffness per length of belt,
  // k n the same as at its 90 nodes (3e7 N/m and 2e7 N/m per node), to the file's two digits.
  const Scenario ref = load_scenario(std::nullopt);
  const double nodes = build_model(s).ring.nodes, ref_nodes = ref.belt.rings.nodes_per_layer;
  EXPECT_EQ(nodes, build_model(ref).block.count);
  EXPECT_NEAR(s.contact.ring_ring.stiffness * nodes / (ref.contact.ring_ring.stiffness * ref_nodes), 1.0, 0.01);
  EXPECT_NEAR(s.contact.ring_ring.tangential_stiffness * nodes / (ref.contact.ring_ring.tangential_stiffness * ref_nodes), 1.0, 0.01);
  EXPECT_TRUE(s.contact.ring_pillar_enabled);
  EXPECT_EQ(s.contact.ring_ring_normal, "blocks");
  EXPECT_DOUBLE_EQ(s.operation.ratio, 1.0);
  EXPECT_DOUBLE_EQ(s.operation.primary_torque, 80.0);
}

TEST(Scenario, FileOverlaysReferenceAndSetOverridesFile) {
  TempFile f("operation:\n  ratio: 2.0\n  primary_torque: -20\n");
  const Scenario s = load_scenario(f.path(), {{"operation.ratio", "0.6"}});
  EXPECT_DOUBLE_EQ(s.operation.ratio, 0.6);
  EXPECT_DOUBLE_EQ(s.operation.primary_torque, -20.0);
  EXPECT_DOUBLE_EQ(s.belt.length, 0.650);
}

TEST(Scenario, UnknownKeySuggestsTheNearestKey) {
  const InputError e = error_of("variator:\n  center_distanse: 0.155\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "variator.center_distanse");
  EXPECT_NE(std::string(e.what()).find("did you mean 'variator.center_distance'"), std::string::npos) << e.what();
  // A right name under the wrong section.
  const InputError e2 = error_of("operation:\n  wedge_angle_deg: 11\n");
  EXPECT_NE(std::string(e2.what()).find("variator.wedge_angle_deg"), std::string::npos) << e2.what();
}

TEST(Scenario, WrongTypeIsRefused) {
  const InputError e = error_of("belt:\n  length: long\n");
  EXPECT_EQ(e.key(), "belt.length");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(std::string(e.what()).find("expected a number"), std::string::npos);
  EXPECT_NE(error_of("belt:\n  rings:\n    layers: 12.5\n").key(), "");
  EXPECT_NE(std::string(error_of("belt:\n  length:\n    x: 1\n").what()).find("expected a single value"), std::string::npos);
  EXPECT_NE(std::string(error_of("belt: 3\n").what()).find("expected a section"), std::string::npos);
  EXPECT_NE(std::string(error_of("friction:\n  block_pulley:\n    model: lugre\n").what()).find("coulomb"), std::string::npos);
}

TEST(Scenario, MissingValueIsRefused) {
  const InputError e = error_of("\n\noperation:\n  ratio:\n");
  EXPECT_EQ(e.key(), "operation.ratio");
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(std::string(e.what()).find("missing value"), std::string::npos);
  // Each kind of key names what it takes: a choice its choices, a switch its two values.
  const InputError choice = error_of("contact:\n  block_pulley:\n    stick_creep_bound:\n");
  EXPECT_NE(std::string(choice.what()).find("allowed: all, radial"), std::string::npos) << choice.what();
  const InputError on_off = error_of("contact:\n  ring_pillar:\n    enabled:\n");
  EXPECT_NE(std::string(on_off.what()).find("allowed: true, false"), std::string::npos) << on_off.what();
}

TEST(Scenario, OutOfRangeValuesNameTheAllowedRange) {
  const InputError neg = error_of("belt:\n  length: -0.65\n");
  EXPECT_NE(std::string(neg.what()).find("allowed: value > 0 m"), std::string::npos) << neg.what();
  for (const char* angle : {"0", "45", "-3", "60"}) {
    const InputError e = error_of(std::string("variator:\n  wedge_angle_deg: ") + angle + "\n");
    EXPECT_EQ(e.key(), "variator.wedge_angle_deg");
    EXPECT_NE(std::string(e.what()).find("0 < value < 45 deg"), std::string::npos) << e.what();
  }
  EXPECT_EQ(error_of("belt:\n  block:\n    thickness: 0\n").key(), "belt.block.thickness");
  EXPECT_EQ(error_of("operation:\n  secondary_clamping_force: -1\n").key(), "operation.secondary_clamping_force");
}

TEST(Scenario, BeltThatCannotBeBuiltIsRefused) {
  const InputError short_belt = error_of("belt:\n  length: 0.45\n");
  EXPECT_EQ(short_belt.key(), "belt.length");
  EXPECT_NE(std::string(short_belt.what()).find("too short"), std::string::npos);
  const InputError long_belt = error_of("belt:\n  length: 0.9\n");
  EXPECT_NE(std::string(long_belt.what()).find("too long"), std::string::npos);
  EXPECT_EQ(error_of("variator:\n  center_distance: 0.09\n").key(), "variator.center_distance");
}

TEST(Scenario, UnreachableRatioIsRefused) {
  const InputError e = error_of("operation:\n  ratio: 3.0\n");
  EXPECT_EQ(e.key(), "operation.ratio");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(std::string(e.what()).find("reachable range"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("<= value <="), std::string::npos);
}

TEST(Scenario, StaticFrictionBelowSlidingIsRefused) {
  EXPECT_EQ(error_of("friction:\n  block_pulley:\n    mu_static: 0.05\n").key(), "friction.block_pulley.mu_static");
}

TEST(Scenario, BadSetOverridesAreRefused) {
  EXPECT_THROW(parse_override("operation.ratio"), InputError);
  try {
    load_scenario(std::nullopt, {{"operation.rato", "1"}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "--set");
    EXPECT_NE(std::string(e.what()).find("operation.ratio"), std::string::npos);
  }
  EXPECT_THROW(load_scenario(std::nullopt, {{"operation", "1"}}), InputError);
  EXPECT_THROW(load_scenario(std::nullopt, {{"operation.ratio", ""}}), InputError);
}

TEST(Scenario, MissingAndBrokenFilesAreRefused) {
  EXPECT_THROW(load_scenario("/nonexistent/scenario.yaml"), InputError);
  const InputError e = error_of("variator: [1, 2\n");
  EXPECT_NE(std::string(e.what()).find("not valid YAML"), std::string::npos);
  EXPECT_NE(std::string(error_of("operation:\n  ratio: 1\n  ratio: 2\n").what()).find("twice"), std::string::npos);
}

// The zero-load ratio is measured over three whole windows, the belt run by the speed-held primary.
TEST(Scenario, ZeroLoadReferenceNeedsThreeWindowsAndASpeedHeldPrimary) {
  const InputError torque = error_of(
      "operation:\n  slip_reference: zero-load\n  primary_drive: torque\n  secondary_load: speed\n");
  EXPECT_EQ(torque.key(), "operation.slip_reference");
  EXPECT_NE(std::string(torque.what()).find("torque-driven"), std::string::npos) << torque.what();
  const InputError short_phase = error_of(
      "operation:\n  slip_reference: zero-load\n  secondary_load: speed\n  zero_load:\n    max_time: 0.02\n"
      "simulation:\n  average_window: 0.01\n");
  EXPECT_EQ(short_phase.key(), "operation.zero_load.max_time");
  EXPECT_NE(std::string(short_phase.what()).find(">= 0.03 s"), std::string::npos) << short_phase.what();
  EXPECT_EQ(error_of("operation:\n  slip_reference: rigid\n").key(), "operation.slip_reference");
  EXPECT_EQ(error_of("operation:\n  zero_load:\n    tolerance: 0.02\n").key(), "operation.zero_load.tolerance");
}

// rs0 at a second clamping force (eq 3.29) belongs to a zero-load phase on a force-held secondary
// sheave, at a force far enough from the scenario's (20 kN) to give a slope.
TEST(Scenario, SecondZeroLoadForceNeedsThePhaseAForceHeldSheaveAndADistinctForce) {
  const std::string key = "operation.zero_load.second_clamping_force";
  const InputError geometric = error_of("operation:\n  zero_load:\n    second_clamping_force: 10000\n");
  EXPECT_EQ(geometric.key(), key);
  EXPECT_NE(std::string(geometric.what()).find("slip_reference"), std::string::npos) << geometric.what();
  const std::string phase = "operation:\n  slip_reference: zero-load\n  secondary_load: speed\n";
  const InputError held = error_of(phase + "  secondary_sheave: position\n  zero_load:\n    second_clamping_force: 10000\n");
  EXPECT_EQ(held.key(), key);
  EXPECT_NE(std::string(held.what()).find("secondary_sheave"), std::string::npos) << held.what();
  const InputError close = error_of(phase + "  zero_load:\n    second_clamping_force: 19000\n");
  EXPECT_EQ(close.key(), key);
  EXPECT_NE(std::string(close.what()).find("value <= 18000 N"), std::string::npos) << close.what();
  EXPECT_EQ(error_of(phase + "  zero_load:\n    second_clamping_force: -1\n").key(), key);
  // Two stages, each with its own cap.
  const Scenario s = load_scenario(std::nullopt, {{"operation.slip_reference", "zero-load"}, {"operation.secondary_load", "speed"},
                                                  {key, "10000"}, {"operation.zero_load.max_time", "0.15"}});
  EXPECT_NEAR(zero_load_phase_cap(s), 0.3, 1e-15);
  EXPECT_EQ(zero_load_phase_cap(load_scenario(std::nullopt)), 0.0);
}

TEST(Scenario, DocumentationFileIsCurrent) {
  EXPECT_EQ(test::slurp(std::string(PUSHBELT_SOURCE_DIR) + "/docs/scenario.md"), scenario_documentation())
      << "run `make docs` to regenerate docs/scenario.md";
}

TEST(Scenario, EverySchemaKeyIsDocumentedWithAUnit) {
  for (const KeySpec& k : scenario_schema()) {
    EXPECT_FALSE(k.doc.empty()) << k.path;
    if (!std::holds_alternative<TextField>(k.field)) {
      EXPECT_FALSE(k.unit.empty()) << k.path;
    }
    if (k.path.ends_with("_deg")) {
      EXPECT_NEAR(k.to_si, std::numbers::pi / 180, 1e-18) << k.path;
    }
  }
}

}  // namespace
}  // namespace pushbelt
