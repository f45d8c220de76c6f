// Mesh files: a unit cube written by hand as OBJ and as ASCII STL loads as a closed surface with
// the analytic mass properties of a cube; OBJ and STL written by write_mesh read back the same;
// bad files give MeshFileError.
#include "contact/mesh_io.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "../support/process.hpp"

namespace pushbelt {
namespace {

// The unit cube [0, 1]^3 as OBJ: 8 corners, 12 outward triangles.
const char* cube_obj =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";

// The same cube as ASCII STL: every triangle lists its own corners.
std::string cube_stl() {
  const double v[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int f[12][3] = {{1, 3, 2}, {1, 4, 3}, {5, 6, 7}, {5, 7, 8}, {1, 2, 6}, {1, 6, 5},
                        {2, 3, 7}, {2, 7, 6}, {3, 4, 8}, {3, 8, 7}, {4, 1, 5}, {4, 5, 8}};
  std::string s = "solid cube\n";
  for (const auto& t : f) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const double* p = v[t[k] - 1];
      s += "   vertex " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
    }
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid cube\n";
}

// Analytic unit cube of density rho: volume 1, centre (1/2, 1/2, 1/2), I = rho (1 + 1)/12 on the diagonal.
void expect_unit_cube(const TriangleMesh& m, double tol) {
  EXPECT_TRUE(is_closed(m));
  EXPECT_EQ(m.vertices.size(), 8u);
  const MassProperties p = mesh_mass_properties(m, 2.0);
  EXPECT_NEAR(p.volume, 1.0, tol);
  EXPECT_NEAR(p.mass, 2.0, 2 * tol);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(p.center_of_mass[k], 0.5, tol);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(p.inertia(i, j), i == j ? 2.0 / 6.0 : 0.0, tol);
  }
}

TEST(MeshIo, UnitCubeFromObjHasAnalyticMassProperties) {
  test::TempFile f(cube_obj, ".obj");
  expect_unit_cube(load_mesh(f.path()), 1e-12);
}

TEST(MeshIo, UnitCubeFromAsciiStlIsMergedAndClosed) {
  test::TempFile f(cube_stl(), ".stl");
  expect_unit_cube(load_mesh(f.path()), 1e-6);
}

TEST(MeshIo, WrittenObjAndStlReadBackTheSameSolid) {
  test::TempFile src(cube_obj, ".obj");
  const TriangleMesh cube = load_mesh(src.path());
  for (const char* ext : {".obj", ".stl"}) {
    test::TempFile out("", ext);
    write_mesh(cube, out.path());
    expect_unit_cube(load_mesh(out.path()), 1e-6);
  }
}

// Two cubes as named parts: written as OBJ objects, read back each on its own (not joined, as
// a pre-transformed read would join parts that share a material), in order, with their names.
TEST(MeshIo, NamedPartsReadBackSeparatelyWithTheirNames) {
  test::TempFile src(cube_obj, ".obj");
  const TriangleMesh cube = load_mesh(src.path());
  TriangleMesh moved = cube;
  for (auto& v : moved.vertices) v += Eigen::Vector3d(0, 0, 3);
  test::TempFile out("", ".obj");
  write_named_obj({{"flank_pz", cube}, {"head", moved}}, out.path());
  const std::vector<NamedMesh> parts = load_named_meshes(out.path());
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].name, "flank_pz");
  EXPECT_EQ(parts[1].name, "head");
  expect_unit_cube(parts[0].mesh, 1e-12);
  const MassProperties p = mesh_mass_properties(parts[1].mesh, 1.0);
  EXPECT_NEAR(p.volume, 1.0, 1e-12);
  EXPECT_NEAR(p.center_of_mass.z(), 3.5, 1e-12);
  EXPECT_THROW(load_named_meshes("/nonexistent/pieces.obj"), MeshFileError);
}

TEST(MeshIo, MergeJoinsOnlyCloseVertices) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1e-9, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 2, 3}, {1, 2, 3}};
  EXPECT_EQ(merge_duplicate_vertices(m, 1e-6), 1);
  EXPECT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.triangles.size(), 2u);
}

TEST(MeshIo, MissingBrokenAndEmptyFilesAreErrors) {
  EXPECT_THROW(load_mesh("/nonexistent/block.obj"), MeshFileError);
  test::TempFile garbage("this is not a mesh\n\x01\x02\x03", ".stl");
  EXPECT_THROW(load_mesh(garbage.path()), MeshFileError);
  test::TempFile no_faces("v 0 0 0\nv 1 0 0\nv 0 1 0\n", ".obj");
  EXPECT_THROW(load_mesh(no_faces.path()), MeshFileError);
  test::TempFile src(cube_obj, ".obj");
  EXPECT_THROW(write_mesh(load_mesh(src.path()), "/tmp/pushbelt_cube.ply"), MeshFileError);
  EXPECT_THROW(write_mesh(load_mesh(src.path()), "/nonexistent/dir/cube.obj"), MeshFileError);
}

}  // namespace
}  // namespace pushbelt
