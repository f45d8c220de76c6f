// Block meshes from files: the generated reference block (assets/meshes/block_p811.obj) has the
// analytic mass properties of the parametric block; the watertight surface mesh and the revolved
// sheave are closed with their analytic volumes; unusable files give InputError naming the
// scenario file and belt.block.mesh.
#include "belt/block_mesh_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "../support/process.hpp"
#include "belt/block_surface_mesh.hpp"
#include "pulleys/sheave_mesh.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/core/input_error.hpp"

namespace pushbelt {
namespace {

const std::string reference_block = std::string(PUSHBELT_SOURCE_DIR) + "/assets/meshes/block_p811.obj";

void expect_same_mass(const MassProperties& a, const MassProperties& b, double rel) {
  EXPECT_NEAR(a.volume, b.volume, rel * b.volume);
  EXPECT_NEAR(a.mass, b.mass, rel * b.mass);
  EXPECT_NEAR((a.center_of_mass - b.center_of_mass).norm(), 0.0, rel * 0.01);
  EXPECT_NEAR((a.inertia - b.inertia).norm(), 0.0, rel * b.inertia.norm());
}

TEST(BlockSurfaceMesh, ClosedWithTheParametricMassProperties) {
  const Scenario s = load_scenario(std::nullopt);
  const TriangleMesh m = block_surface_mesh(s.belt.block);
  EXPECT_TRUE(is_closed(m));
  expect_same_mass(mesh_mass_properties(m, s.belt.block.density), block_mass_properties(s.belt.block), 1e-12);
}

TEST(BlockSurfaceMesh, TriangulatesAConcavePolygonWithoutLosingArea) {
  // An L shape of area 3 with a collinear vertex on its long side.
  const std::vector<Eigen::Vector2d> l = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  double area = 0;
  for (const auto& t : triangulate_polygon(l)) {
    const Eigen::Vector2d a = l[t[0]], b = l[t[1]], c = l[t[2]];
    const double twice = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    EXPECT_GT(twice, 0);
    area += 0.5 * twice;
  }
  EXPECT_NEAR(area, 3.0, 1e-12);
}

TEST(BlockMeshFile, GeneratedReferenceBlockEqualsTheAnalyticValues) {
  const Scenario s = load_scenario(std::nullopt);
  const BlockMeshFile f = load_block_mesh_file(reference_block, s.belt.block, "test");
  EXPECT_TRUE(is_closed(f.mesh));
  // The OBJ keeps 9 significant digits.
  expect_same_mass(f.mass, block_mass_properties(s.belt.block), 1e-6);
  EXPECT_LT(std::abs(f.volume_difference), 1e-6);
  EXPECT_LT(f.center_of_mass_difference, 1e-6);
  EXPECT_LT(f.inertia_difference, 1e-6);
  EXPECT_NE(block_mesh_comparison_text(f).find("volume"), std::string::npos);
}

TEST(SheaveMesh, ClosedWithThePolygonalPappusVolume) {
  const SheaveShape shape{0.022, 0.076, 11.0 * std::numbers::pi / 180, 0.006};
  const int n = 64;
  const TriangleMesh m = sheave_mesh(shape, n);
  EXPECT_TRUE(is_closed(m));
  // Profile quadrilateral (r, z): area and centroid radius by the shoelace formula, then Pappus.
  const double r0 = shape.inner_radius, r1 = shape.outer_radius, zb = shape.back_z(), zf = shape.face_z(r1);
  const double pr[4] = {r0, r0, r1, r1}, pz[4] = {0.0, zb, zb, zf};
  double a2 = 0, cr = 0;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    const double c = pr[i] * pz[j] - pr[j] * pz[i];
    a2 += c;
    cr += (pr[i] + pr[j]) * c;
  }
  const double area = 0.5 * a2, centroid_r = cr / (3 * a2);
  const double exact = 2 * std::numbers::pi * centroid_r * area;
  const double polygon_factor = n / (2 * std::numbers::pi) * std::sin(2 * std::numbers::pi / n);
  EXPECT_NEAR(mesh_mass_properties(m, 1.0).volume, exact * polygon_factor, 1e-12 * exact);
}

// A cube of side `side` metres as OBJ text, optionally missing a triangle or turned inside out.
std::string cube_obj(double side, bool open = false, bool inward = false) {
  std::string s;
  for (int i = 0; i < 8; ++i) {
    s += "v " + std::to_string(side * (i & 1)) + " " + std::to_string(side * ((i >> 1) & 1)) + " " + std::to_string(side * ((i >> 2) & 1)) + "\n";
  }
  const int f[12][3] = {{1, 4, 2}, {1, 3, 4}, {5, 6, 8}, {5, 8, 7}, {1, 2, 6}, {1, 6, 5},
                        {2, 4, 8}, {2, 8, 6}, {4, 3, 7}, {4, 7, 8}, {3, 1, 5}, {3, 5, 7}};
  for (int t = open ? 1 : 0; t < 12; ++t) {
    s += inward ? "f " + std::to_string(f[t][0]) + " " + std::to_string(f[t][2]) + " " + std::to_string(f[t][1]) + "\n"
                : "f " + std::to_string(f[t][0]) + " " + std::to_string(f[t][1]) + " " + std::to_string(f[t][2]) + "\n";
  }
  return s;
}

// The input error of a bad mesh names the scenario file, the line, the key and the problem.
void expect_refused(const std::string& mesh_text, const std::string& problem_part) {
  test::TempFile f(mesh_text, ".obj");
  const Scenario s = load_scenario(std::nullopt);
  try {
    load_block_mesh(f.path(), s.belt.block, "my_scenario.yaml", 7);
    FAIL() << "accepted a bad mesh: " << problem_part;
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "belt.block.mesh");
    EXPECT_EQ(e.file(), "my_scenario.yaml");
    EXPECT_EQ(e.line(), 7);
    EXPECT_NE(std::string(e.what()).find(problem_part), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("allowed"), std::string::npos);
  }
}

TEST(BlockMeshFile, UnusableFilesAreRefusedClearly) {
  expect_refused(cube_obj(0.01, true), "not a closed surface");
  expect_refused(cube_obj(0.01, false, true), "no positive volume");
  expect_refused(cube_obj(24.0), "not a block size");
  expect_refused(cube_obj(1e-4), "not a block size");
  expect_refused("garbage that is no mesh\n", "");
  const Scenario s = load_scenario(std::nullopt);
  EXPECT_THROW(load_block_mesh_file("/nonexistent/block.obj", s.belt.block, "x.yaml"), BlockMeshError);
  EXPECT_THROW(load_block_mesh("/nonexistent/block.obj", s.belt.block, "x.yaml"), InputError);
}

TEST(BlockMeshFile, ScenarioResolvesRelativePathsFromItsFolder) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "pushbelt_mesh_scenario";
  fs::create_directories(dir);
  std::ofstream(dir / "cube.obj") << cube_obj(0.01);
  std::ofstream(dir / "s.yaml") << "belt:\n  block:\n    mesh: cube.obj\n";
  const Scenario s = load_scenario((dir / "s.yaml").string());
  EXPECT_EQ(fs::path(s.belt.block_mesh), dir / "cube.obj");
  std::ofstream(dir / "bad.yaml") << "belt:\n  block:\n    mesh: missing.obj\n";
  try {
    load_scenario((dir / "bad.yaml").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "belt.block.mesh");
    EXPECT_EQ(e.line(), 3);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pushbelt
