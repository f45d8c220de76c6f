// The command line as a user meets it: exit status 0 for good input, 2 with one clear message for
// every class of bad input, never a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/support/process.hpp"

namespace pushbelt {
namespace {

using test::run_pushbelt;
using test::TempFile;

void expect_refused(const std::string& args, const std::string& needle) {
  const auto r = run_pushbelt(args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\nstderr: " << r.err;
  EXPECT_TRUE(r.out.empty()) << args << " wrote to stdout: " << r.out;
}

TEST(Cli, GeometryOfTheReferenceWorksWithoutAFile) {
  const auto r = run_pushbelt("geometry");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("54.113"), std::string::npos) << r.out;  // (L - 2a) / (2 pi) at MED
}

TEST(Cli, GeometryJsonHasTheRequiredKeysInSI) {
  const auto r = run_pushbelt("geometry --ratio 2.25 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* k : {"\"ratio\"", "\"Rp\"", "\"Rs\"", "\"phi\"", "\"wrap_primary\"", "\"wrap_secondary\"", "\"xp\"", "\"xs\"",
                        "\"misalignment\""}) {
    EXPECT_NE(r.out.find(k), std::string::npos) << k;
  }
  EXPECT_NE(r.out.find("\"Rp\": 0.0725"), std::string::npos) << r.out;  // metres, not millimetres
}

TEST(Cli, GeometryFromASheavePositionInvertsTheRatio) {
  const auto fwd = run_pushbelt("geometry --ratio 1.7 --json");
  const auto pos = fwd.out.find("\"xp\": ");
  ASSERT_NE(pos, std::string::npos);
  const std::string xp = fwd.out.substr(pos + 6, fwd.out.find(',', pos) - pos - 6);
  const auto inv = run_pushbelt("geometry --primary-position " + xp + " --json");
  ASSERT_EQ(inv.status, 0) << inv.err;
  EXPECT_NE(inv.out.find("\"ratio\": 1.69999999"), std::string::npos) << inv.out;
}

// `pushbelt mesh --part block-pieces` writes the pieces the assets hold (so a scenario that names
// them runs the shape the command makes), and refuses variants that leave no flank.
TEST(Cli, BlockPiecesAreTheAssetsAndBadVariantsAreRefused) {
  struct Variant {
    std::string options, asset;
  };
  for (const Variant& v : {Variant{"", "block_p811_pieces.obj"}, Variant{"--crown-radius-mm 500", "block_p811_crowned_flank.obj"},
                           Variant{"--rocking-edge-shift-mm -1", "block_p811_edge_down_1mm.obj"},
                           Variant{"--rocking-edge-radius-mm 5", "block_p811_rounded_edge_5mm.obj"}}) {
    const std::string out = testing::TempDir() + "/pushbelt_pieces_" + v.asset;
    const auto r = run_pushbelt("mesh --part block-pieces " + v.options + " --out " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("4 convex pieces (flank_pz, flank_mz, neck, head)"), std::string::npos) << r.out;
    auto text = [](const std::string& path) {
      std::ifstream in(path);
      return std::string(std::istreambuf_iterator<char>(in), {});
    };
    EXPECT_EQ(text(out), text(std::string(PUSHBELT_SOURCE_DIR) + "/assets/meshes/" + v.asset))
        << v.asset << " is stale: regenerate it with pushbelt mesh --part block-pieces " << v.options;
    std::filesystem::remove(out);
  }
  const std::string out = testing::TempDir() + "/pushbelt_pieces_bad.obj";
  expect_refused("mesh --part block-pieces --crown-radius-mm 1 --out " + out, "--crown-radius-mm");
  expect_refused("mesh --part block-pieces --crown-radius-mm 5 --crown-height-mm 1.2 --out " + out, "--crown-radius-mm");  // the arc ends above the bottom
  expect_refused("mesh --part block-pieces --rocking-edge-shift-mm 9 --out " + out, "--rocking-edge-shift-mm");
  expect_refused("mesh --part block-pieces --rocking-edge-radius-mm 0.05 --out " + out, "--rocking-edge-radius-mm");
  expect_refused("mesh --part block-pieces --rocking-edge-radius-mm nan --out " + out, "--rocking-edge-radius-mm");
  expect_refused("mesh --part block-pieces --rocking-edge-radius-mm 50 --out " + out, "does not fit");  // its arc runs past the saddle
  expect_refused("mesh --part block-pieces --crown-height-mm 5 --crown-radius-mm 500 --out " + out, "--crown-height-mm");
  expect_refused("mesh --part block-pieces --crown-height-mm nan --crown-radius-mm 500 --out " + out, "--crown-height-mm");
  expect_refused("mesh --part block-pieces --out " + testing::TempDir() + "/pieces.stl", "--out");
  expect_refused("mesh --part block --crown-radius-mm 500 --out " + out, "--part");
  // A saddle crown whose ends would cut below the rocking edge (it passes the key's own check).
  expect_refused("mesh --part block-pieces --set belt.block.saddle_crown_radius_mm=10.3 --out " + out, "below the rocking edge's top");
  const auto crowned = run_pushbelt("mesh --part block-pieces --set belt.block.saddle_crown_radius_mm=150 --out " + out);
  ASSERT_EQ(crowned.status, 0) << crowned.err;
  EXPECT_NE(crowned.out.find("6 convex pieces (flank_pz, flank_mz, neck, head, flank_pz_saddle, flank_mz_saddle)"), std::string::npos) << crowned.out;
  std::filesystem::remove(out);
}

TEST(Cli, ScenarioErrorsExitWithStatusTwo) {
  TempFile unknown("variator:\n  center_distanse: 0.155\n");
  expect_refused("geometry " + unknown.path(), "did you mean 'variator.center_distance'");
  expect_refused("geometry " + unknown.path(), unknown.path() + ":2");
  TempFile wrong_type("belt:\n  length: long\n");
  expect_refused("geometry " + wrong_type.path(), "expected a number");
  TempFile missing("operation:\n  ratio:\n");
  expect_refused("geometry " + missing.path(), "missing value");
  TempFile angle("variator:\n  wedge_angle_deg: 50\n");
  expect_refused("geometry " + angle.path(), "variator.wedge_angle_deg: 50 is out of range (allowed: 0 < value < 45 deg)");
  TempFile negative("belt:\n  length: -1\n");
  expect_refused("geometry " + negative.path(), "belt.length");
  TempFile too_short("belt:\n  length: 0.45\n");
  expect_refused("geometry " + too_short.path(), "too short");
  TempFile ratio("operation:\n  ratio: 5\n");
  expect_refused("geometry " + ratio.path(), "reachable range");
  expect_refused("geometry /nonexistent.yaml", "cannot read");
}

TEST(Cli, CommandLineErrorsExitWithStatusTwo) {
  expect_refused("geometry --set operation.ratio=9", "operation.ratio");
  expect_refused("geometry --set nonsense", "expected key.path=value");
  expect_refused("geometry --ratio 0.1", "--ratio");
  expect_refused("geometry --ratio abc", "--ratio");
  expect_refused("geometry --sweep 1", "--sweep");
  expect_refused("geometry --primary-position 1.0", "--primary-position");
  expect_refused("nosuchcommand", "nosuchcommand");
  expect_refused("", "subcommand");
}

TEST(Cli, HistoryOptionsOutOfRangeAreRefusedBeforeTheFolderIsTouched) {
  const std::string out = " --out /tmp/pushbelt_history_refused";
  expect_refused("run --history-interval -1" + out, "--history-interval");
  expect_refused("run --history-interval 1e-9" + out, "shorter than the time step");
  expect_refused("run --history-interval 100" + out, "simulation.end_time");
  expect_refused("run --history-interval nan" + out, "--history-interval");
  expect_refused("run --history-blocks 0-9999" + out, "0 <= id <= 360");
  expect_refused("run --history-blocks 5-2" + out, "--history-blocks");
  expect_refused("run --history-blocks x" + out, "--history-blocks");
  expect_refused("run --history-pulley middle" + out, "primary or secondary");
  EXPECT_FALSE(std::filesystem::exists("/tmp/pushbelt_history_refused"));
}

TEST(Cli, ScenarioCommandShowsOrigins) {
  TempFile f("operation:\n  ratio: 2.25\n");
  const auto r = run_pushbelt("scenario " + f.path() + " --set operation.primary_speed=200");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("ratio: 2.25  # " + f.path() + ":2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("primary_speed: 200  # --set"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("center_distance: 0.155  # <reference p811>"), std::string::npos) << r.out;
  // The resolved output is itself a valid scenario that loads to the same values.
  TempFile again(r.out);
  const auto r2 = run_pushbelt("scenario " + again.path());
  EXPECT_EQ(r2.status, 0) << r2.err;
}

}  // namespace
}  // namespace pushbelt
