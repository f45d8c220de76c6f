// `pushbelt render` and `pushbelt mesh` as a user runs them: a PNG of the requested size, and exit
// status 2 with a clear message for every kind of bad input.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>

#include "../support/process.hpp"

namespace pushbelt {
namespace {

using test::run_pushbelt;
namespace fs = std::filesystem;

// Width and height from a PNG's IHDR chunk (big-endian, bytes 16..23), read without libpng.
std::pair<int, int> png_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char h[24] = {};
  in.read(reinterpret_cast<char*>(h), 24);
  if (!in || h[1] != 'P' || h[2] != 'N' || h[3] != 'G') return {0, 0};
  auto be = [&](int o) { return int(h[o]) << 24 | int(h[o + 1]) << 16 | int(h[o + 2]) << 8 | int(h[o + 3]); };
  return {be(16), be(20)};
}

std::string temp_path(const std::string& name) { return (fs::temp_directory_path() / name).string(); }

TEST(RenderCli, WritesAPngOfTheRequestedSize) {
  const std::string out = temp_path("pushbelt_cli_render.png");
  fs::remove(out);
  const auto r = run_pushbelt("render --out " + out + " --width 200 --height 120 --camera side --field radial-position");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Wrote"), std::string::npos);
  EXPECT_EQ(png_size(out), std::make_pair(200, 120));
  fs::remove(out);
}

TEST(RenderCli, ZeroFieldsSayTheyComeFromTheSimulator) {
  const std::string out = temp_path("pushbelt_cli_compression.png");
  const auto r = run_pushbelt("render --out " + out + " --width 64 --height 48 --field compression");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("zero"), std::string::npos);
  fs::remove(out);
}

// Exit 2, and stderr names the option and what is allowed.
void expect_bad(const std::string& args, const std::string& needle1, const std::string& needle2) {
  const auto r = run_pushbelt(args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(needle1), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(needle2), std::string::npos) << r.err;
}

TEST(RenderCli, BadOptionsExitWithStatusTwo) {
  const std::string out = temp_path("pushbelt_cli_bad.png");
  expect_bad("render --out " + out + " --field bogus", "--field", "ring-tension");
  expect_bad("render --out " + out + " --camera top", "--camera", "primary-entry");
  expect_bad("render --out " + out + " --width 0", "--width", "16 <= value");
  expect_bad("render --out " + out + " --height -5", "--height", "16 <= value");
  expect_bad("render --out " + out + " --width 100000", "--width", "8192");
  expect_bad("render --out /nonexistent/dir/belt.png", "--out", "cannot write");
  expect_bad("render --out " + temp_path("belt.jpg"), "--out", ".png");
  expect_bad("render " + fs::temp_directory_path().string() + " --out " + out, "not a run directory", "pushbelt run");
  EXPECT_FALSE(fs::exists(out));
}

TEST(RenderCli, MissingOrBrokenBlockMeshExitsWithStatusTwo) {
  const std::string out = temp_path("pushbelt_cli_mesh.png");
  expect_bad("render --out " + out + " --set belt.block.mesh=/nonexistent/block.obj", "belt.block.mesh", "cannot read");
  test::TempFile broken("solid nonsense\n facet what\n", ".stl");
  expect_bad("render --out " + out + " --set belt.block.mesh=" + broken.path(), "belt.block.mesh", "allowed");
  test::TempFile scenario("belt:\n  block:\n    mesh: not_there.obj\n");
  expect_bad("render " + scenario.path() + " --out " + out, scenario.path(), "belt.block.mesh");
}

TEST(RenderCli, GeneratedBlockMeshIsAcceptedAsTheScenarioBlock) {
  const std::string mesh = temp_path("pushbelt_cli_block.obj");
  const auto m = run_pushbelt("mesh --part block --out " + mesh);
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_NE(m.out.find("closed"), std::string::npos);
  const std::string out = temp_path("pushbelt_cli_meshblock.png");
  const auto r = run_pushbelt("render --out " + out + " --width 64 --height 48 --set belt.block.mesh=" + mesh);
  EXPECT_EQ(r.status, 0) << r.err;
  expect_bad("mesh --part wheel --out " + mesh, "--part", "primary-sheave");
  fs::remove(mesh);
  fs::remove(out);
}

// A block whose contacts come from its pieces is drawn from them: the edge-moved block's picture
// renders (its pieces touch one another, so they are drawn each closed, not merged into one).
TEST(RenderCli, MeshContactBlockIsDrawnFromItsPieces) {
  const std::string out = temp_path("pushbelt_cli_pieces.png");
  const auto r = run_pushbelt("render " + std::string(PUSHBELT_SOURCE_DIR) + "/assets/scenarios/p811_mesh_edge_down_1mm.yaml --out " + out +
                              " --width 64 --height 48");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out));
  fs::remove(out);
}

}  // namespace
}  // namespace pushbelt
