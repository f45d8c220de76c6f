// Convex pieces against closed forms: a box's hull, support points, depths and ray exits; pieces
// that are not convex solids refused; Bullet's GJK/EPA against a sheave cone at the micrometre
// depths of a block on a sheave.
#include "contact/convex_piece.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace pushbelt {
namespace {

TriangleMesh prism(const std::vector<Eigen::Vector3d>& outline, const Eigen::Vector3d& sweep) { return extruded_polygon(outline, sweep); }

TriangleMesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return prism({{lo.x(), lo.y(), lo.z()}, {hi.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), lo.z()}, {lo.x(), hi.y(), lo.z()}},
               {0, 0, hi.z() - lo.z()});
}

// A box lofted through closely spaced sections (slivers 10 um wide, 30 mm long on its sides), its
// corners rounded to float32 as a file read back has them: each side is one face, its plane
// fitted to all its slivers, so the box stays convex and its faces stay where they are.
TEST(ConvexPiece, SliversOfOneFaceRoundedToFloatMakeOnePlane) {
  std::vector<std::vector<Eigen::Vector3d>> sections;
  for (int k = 0; k <= 40; ++k) {
    const double y = k < 40 ? 1e-5 * k : 5e-3;
    sections.push_back({{-1.8e-3, y, -15e-3}, {0.0, y, -15e-3}, {0.0, y, 15e-3}, {-1.8e-3, y, 15e-3}});
  }
  TriangleMesh m = lofted_sections(sections);
  if (mesh_mass_properties(m, 1.0).volume < 0) {
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
  }
  for (Eigen::Vector3d& v : m.vertices) v = v.cast<float>().cast<double>();
  const ConvexPiece p = make_convex_piece("slivers", m);
  EXPECT_EQ(p.faces.size(), 6u);
  // The front face (x = 0) at its far end, 5 mm from the slivers: within the rounding.
  EXPECT_NEAR(*ray_exit(p, {-0.9e-3, 4.9e-3, 14e-3}, {1, 0, 0}), 0.9e-3, 5e-9);
}

TEST(ConvexPiece, BoxHullHasItsCornersFacesAndVolume) {
  const ConvexPiece p = make_convex_piece("box", box({-1e-3, -2e-3, -3e-3}, {1e-3, 2e-3, 3e-3}));
  EXPECT_EQ(p.mesh.vertices.size(), 8u);
  EXPECT_EQ(p.faces.size(), 6u);  // one plane per face, of its two triangles
  EXPECT_NEAR(p.volume, 2e-3 * 4e-3 * 6e-3, 1e-20);
  EXPECT_TRUE(support_point(p, {1, 1, 1}).isApprox(Eigen::Vector3d(1e-3, 2e-3, 3e-3), 1e-12));
  EXPECT_TRUE(support_point(p, {-1, 0.1, -0.1}).isApprox(Eigen::Vector3d(-1e-3, 2e-3, -3e-3), 1e-12));
  // Depth at the centre: the nearest face, 1 mm away; outside, the distance to the face.
  EXPECT_NEAR(plane_distance(p, Eigen::Vector3d::Zero()), -1e-3, 1e-15);
  EXPECT_NEAR(plane_distance(p, {0, 0, 3.5e-3}), 0.5e-3, 1e-15);
  // A ray from inside leaves through the face it points at, a slanted one through the nearer one.
  EXPECT_NEAR(*ray_exit(p, Eigen::Vector3d::Zero(), {0, 1, 0}), 2e-3, 1e-15);
  EXPECT_NEAR(*ray_exit(p, Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 0).normalized()), std::sqrt(2.0) * 1e-3, 1e-15);
  // From outside, through it: the far side; beside it: no exit.
  EXPECT_NEAR(*ray_exit(p, {0, -5e-3, 0}, {0, 1, 0}), 7e-3, 1e-15);
  EXPECT_FALSE(ray_exit(p, {0, -5e-3, 5e-3}, {0, 1, 0}).has_value());
}

TEST(ConvexPiece, RefusesAPieceThatIsNotAConvexSolid) {
  // An L-shaped prism: closed and outward, but notched.
  const TriangleMesh l_shape = prism({{0, 0, 0}, {2e-3, 0, 0}, {2e-3, 1e-3, 0}, {1e-3, 1e-3, 0}, {1e-3, 2e-3, 0}, {0, 2e-3, 0}}, {0, 0, 1e-3});
  ASSERT_TRUE(is_closed(l_shape));
  EXPECT_THROW(
      {
        try {
          make_convex_piece("ell", l_shape);
        } catch (const ConvexPieceError& e) {
          EXPECT_NE(std::string(e.what()).find("piece 'ell' is not convex"), std::string::npos) << e.what();
          throw;
        }
      },
      ConvexPieceError);
  // Inside out.
  TriangleMesh inverted = box({0, 0, 0}, {1e-3, 1e-3, 1e-3});
  for (auto& t : inverted.triangles) std::swap(t[1], t[2]);
  EXPECT_THROW(make_convex_piece("inverted", inverted), ConvexPieceError);
  // More vertices than a piece may have (unused ones count: the check is on the file's size).
  TriangleMesh many = box({0, 0, 0}, {1e-3, 1e-3, 1e-3});
  many.vertices.resize(max_piece_vertices + 1, Eigen::Vector3d::Zero());
  EXPECT_THROW(make_convex_piece("many", many), ConvexPieceError);
  // Open: one triangle missing.
  TriangleMesh open = box({0, 0, 0}, {1e-3, 1e-3, 1e-3});
  open.triangles.pop_back();
  EXPECT_THROW(make_convex_piece("open", open), ConvexPieceError);
}

// A slab whose outer face is the tangent plane of the sheave's cone along the generator x = 0 at
// radius R, moved into the cone by delta along its normal: the depth is delta exactly (the cone
// curves away from the plane everywhere else), and apart by g the distance is g.
TEST(ConvexPiece, GjkEpaFindsMicrometreDepthsAgainstASheaveCone) {
  const double beta = 11.0 * std::numbers::pi / 180.0, tb = std::tan(beta);
  const double R = 0.06, half_width = 0.012;  // the flank's z at radius R
  TriangleMesh slab;
  {
    std::vector<Eigen::Vector3d> outline;  // in the (y, z) plane, counter-clockwise seen from +x
    const double y0 = R - 5e-3, y1 = R + 3e-3;
    auto face_z = [&](double y) { return half_width + (y - R) * tb; };
    outline = {{-0.75e-3, y0, face_z(y0) - 8e-3}, {-0.75e-3, y1, face_z(y1) - 8e-3}, {-0.75e-3, y1, face_z(y1)}, {-0.75e-3, y0, face_z(y0)}};
    slab = prism(outline, {1.5e-3, 0, 0});
    if (mesh_mass_properties(slab, 1.0).volume < 0) {
      for (auto& t : slab.triangles) std::swap(t[1], t[2]);
    }
  }
  const ConvexPiece p = make_convex_piece("flank", slab);
  for (double delta : {0.5e-6, 2e-6}) {
    const ConeSolid cone{half_width - R * tb - delta / std::cos(beta), tb, +1};
    EXPECT_NEAR(signed_distance(p, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), cone), -delta, 1e-3 * delta);
  }
  const double gap = 20e-6;
  const ConeSolid apart{half_width - R * tb + gap / std::cos(beta), tb, +1};
  EXPECT_NEAR(signed_distance(p, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), apart), gap, 1e-3 * gap);
  // The mirror image against the face on the other side of the groove.
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1, 1, -1).asDiagonal();
  TriangleMesh flipped = slab;
  for (auto& v : flipped.vertices) v = mirror * v;
  for (auto& t : flipped.triangles) std::swap(t[1], t[2]);
  const ConvexPiece q = make_convex_piece("flank_minus", flipped);
  const ConeSolid other{-(half_width - R * tb - 1e-6 / std::cos(beta)), tb, -1};
  EXPECT_NEAR(signed_distance(q, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), other), -1e-6, 1e-9);
}

}  // namespace
}  // namespace pushbelt
