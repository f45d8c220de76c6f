// Mesh mass properties against the closed forms of a box and a tetrahedron, in any placement.
#include "contact/mesh.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace pushbelt {
namespace {

TriangleMesh box(const Eigen::Vector3d& size) {
  return extruded_polygon({{0, 0, 0}, {size.x(), 0, 0}, {size.x(), size.y(), 0}, {0, size.y(), 0}}, {0, 0, size.z()});
}

TEST(Mesh, UnitCubeHasTheClosedFormProperties) {
  const TriangleMesh cube = box({1, 1, 1});
  ASSERT_TRUE(is_closed(cube));
  const MassProperties m = mesh_mass_properties(cube, 1.0);
  EXPECT_NEAR(m.volume, 1.0, 1e-14);
  EXPECT_TRUE(m.center_of_mass.isApprox(Eigen::Vector3d(0.5, 0.5, 0.5), 1e-14));
  EXPECT_TRUE(m.inertia.isApprox(Eigen::Matrix3d::Identity() / 6.0, 1e-13)) << m.inertia;
}

TEST(Mesh, BoxInAnyPlacementKeepsItsPrincipalInertia) {
  const Eigen::Vector3d size(0.3, 0.02, 0.005);
  const double rho = 7850;
  TriangleMesh b = box(size);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d shift(1.5, -2.0, 0.25);
  for (auto& v : b.vertices) v = R * v + shift;
  const MassProperties m = mesh_mass_properties(b, rho);
  const double mass = rho * size.prod();
  EXPECT_NEAR(m.mass, mass, 1e-12 * mass);
  EXPECT_TRUE(m.center_of_mass.isApprox(R * size / 2 + shift, 1e-12));
  const Eigen::Matrix3d body = R.transpose() * m.inertia * R;  // back to the box axes
  const Eigen::Vector3d s2 = size.cwiseProduct(size);
  const Eigen::Vector3d expected = mass / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(body(i, i), expected(i), 1e-10 * expected.maxCoeff());
  EXPECT_NEAR(body(0, 1), 0.0, 1e-10 * expected.maxCoeff());
}

TEST(Mesh, TetrahedronVolumeAndCentroid) {
  TriangleMesh t;
  t.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  t.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  ASSERT_TRUE(is_closed(t));
  const MassProperties m = mesh_mass_properties(t, 2.0);
  EXPECT_NEAR(m.volume, 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(m.mass, 1.0 / 3.0, 1e-15);
  EXPECT_TRUE(m.center_of_mass.isApprox(Eigen::Vector3d::Constant(0.25), 1e-14));
  // Closed form for this tetrahedron about its centroid: Ixx = rho (1/60 - 1/96) * 2 ... via
  // integral x^2 dV = 1/60 (unit density): C = rho (1/60 - V c^2) on the diagonal.
  const double cxx = 2.0 * (1.0 / 60.0 - (1.0 / 6.0) * 0.0625);
  const double cxy = 2.0 * (1.0 / 120.0 - (1.0 / 6.0) * 0.0625);
  EXPECT_NEAR(m.inertia(0, 0), 2 * cxx, 1e-14);
  EXPECT_NEAR(m.inertia(0, 1), -cxy, 1e-14);
}

TEST(Mesh, OpenOrInconsistentMeshIsNotClosed) {
  TriangleMesh cube = box({1, 1, 1});
  TriangleMesh open = cube;
  open.triangles.pop_back();
  EXPECT_FALSE(is_closed(open));
  TriangleMesh flipped = cube;
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_FALSE(is_closed(flipped));
  EXPECT_FALSE(is_closed(TriangleMesh{}));
  // Inside-out: negative volume.
  TriangleMesh inverted = cube;
  for (auto& tri : inverted.triangles) std::swap(tri[1], tri[2]);
  EXPECT_TRUE(is_closed(inverted));
  EXPECT_NEAR(mesh_mass_properties(inverted, 1.0).volume, -1.0, 1e-14);
}

}  // namespace
}  // namespace pushbelt
