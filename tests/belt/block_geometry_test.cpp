// Block geometry: the analytic mass properties against the mesh (divergence theorem) and against
// hand formulas, the contact features lying on the surfaces they claim, and the block count.
#include "belt/block_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/scenario/scenario.hpp"

namespace pushbelt {
namespace {

BlockGeometry reference_block() { return load_scenario(std::nullopt).belt.block; }

TEST(BlockGeometry, ReferenceBlockIsBuildableAndWeighsAboutTwoGrams) {
  const BlockGeometry g = reference_block();
  EXPECT_EQ(block_geometry_problem(g), "");
  const MassProperties m = block_mass_properties(g);
  EXPECT_GT(m.mass, 1.5e-3);
  EXPECT_LT(m.mass, 3.5e-3);
}

TEST(BlockGeometry, MeshIsClosedAndHasTheAnalyticMassProperties) {
  const BlockGeometry g = reference_block();
  const TriangleMesh mesh = block_mesh(g);
  ASSERT_TRUE(is_closed(mesh));  // four closed shells that touch, sharing no vertices
  const MassProperties a = block_mass_properties(g);
  const MassProperties b = mesh_mass_properties(mesh, g.density);
  EXPECT_NEAR(b.volume / a.volume, 1.0, 1e-12);
  EXPECT_LT((b.center_of_mass - a.center_of_mass).norm(), 1e-12);
  EXPECT_LT((b.inertia - a.inertia).norm() / a.inertia.norm(), 1e-10) << a.inertia << "\n" << b.inertia;
}

TEST(BlockGeometry, VolumeMatchesHandFormula) {
  const BlockGeometry g = reference_block();
  const double tb = std::tan(g.flank_angle);
  const double D = -g.bottom_y();
  // Lower body: thickness and width both linear in y; integral of (a + b s)(c + d s) over s in [0, 1].
  const double t0 = g.bottom_thickness, t1 = g.thickness;
  const double w0 = g.width - 2 * D * tb, w1 = g.width;
  const double lower = D * (t0 * w0 + (t0 * (w1 - w0) + w0 * (t1 - t0)) / 2 + (t1 - t0) * (w1 - w0) / 3);
  const double upper = g.thickness * g.saddle_height * (g.width + g.saddle_height * tb);
  const double neck = g.thickness * g.neck_width * g.slot_height;
  const double head = g.thickness * g.head_width * g.head_height;
  EXPECT_NEAR(block_mass_properties(g).volume, lower + upper + neck + head, 1e-18);
}

TEST(BlockGeometry, MassPropertiesAreSymmetricAcrossTheBelt) {
  const MassProperties m = block_mass_properties(reference_block());
  EXPECT_NEAR(m.center_of_mass.z(), 0.0, 1e-18);
  EXPECT_NEAR(m.inertia(0, 2), 0.0, 1e-18);
  EXPECT_NEAR(m.inertia(1, 2), 0.0, 1e-18);
  // Behind the front face, inside the thickness.
  EXPECT_LT(m.center_of_mass.x(), 0.0);
  EXPECT_GT(m.center_of_mass.x(), -reference_block().thickness);
  // Largest moment about the running direction (the block is widest across the belt).
  EXPECT_GT(m.inertia(0, 0), m.inertia(1, 1));
  EXPECT_GT(m.inertia(2, 2), 0.0);
}

TEST(BlockGeometry, UntaperedBlockHasItsCentreHalfwayThroughTheThickness) {
  BlockGeometry g = reference_block();
  g.bottom_thickness = g.thickness;
  EXPECT_NEAR(block_mass_properties(g).center_of_mass.x(), -0.5 * g.thickness, 1e-15);
  EXPECT_NEAR(block_mass_properties(g).inertia(0, 1), 0.0, 1e-18);
}

TEST(BlockGeometry, FlankPointsLieOnTheFlanksWithOutwardNormals) {
  const BlockGeometry g = reference_block();
  const FlankPoints f = flank_sample_points(g, 3, 2);
  ASSERT_EQ(f.points.size(), 12u);
  const double tb = std::tan(g.flank_angle);
  for (std::size_t i = 0; i < f.points.size(); ++i) {
    const Eigen::Vector3d& p = f.points[i];
    const double side = i < 6 ? 1.0 : -1.0;
    EXPECT_NEAR(side * p.z(), 0.5 * g.width + p.y() * tb, 1e-15);
    EXPECT_GT(p.y(), g.bottom_y());
    EXPECT_LT(p.y(), g.saddle_height);
    EXPECT_GT(p.x(), -g.thickness);
    EXPECT_LT(p.x(), g.front_x(p.y()));
  }
  // The +z flank's normal is perpendicular to the flank line z = w/2 + y tan(beta) and points out.
  EXPECT_NEAR(f.normal_plus_z.dot(Eigen::Vector3d(0, 1, tb)), 0.0, 1e-15);
  EXPECT_GT(f.normal_plus_z.z(), 0.0);
  EXPECT_LT(f.normal_plus_z.y(), 0.0);  // the sheave pushes the block radially inward
  EXPECT_NEAR(f.normal_plus_z.norm(), 1.0, 1e-15);
}

TEST(BlockGeometry, TaperLetsNeighboursPivotOnTheSmallestRadius) {
  const BlockGeometry g = reference_block();
  // Two blocks pivoting on the rocking edge at radius R open an angle t / R; the taper must keep
  // their lower parts apart at the smallest running radius of the reference variator.
  const double R = load_scenario(std::nullopt).variator.primary.min_running_radius;
  const double taper_angle = (g.thickness - g.bottom_thickness) / (-g.bottom_y());
  EXPECT_GT(taper_angle, g.thickness / R);
}

TEST(BlockGeometry, BlockCountLeavesThePlay) {
  EXPECT_EQ(block_count(0.650, 0.0002, 0.0018), 361);
  EXPECT_EQ(block_count(0.650, 0.0020, 0.0018), 360);
  EXPECT_EQ(block_count(0.650, 0.0, 0.0018), 361);
  const int n = block_count(0.650, 0.0005, 0.0018);
  EXPECT_GE(0.650 - n * 0.0018, 0.0005);
  EXPECT_LT(0.650 - n * 0.0018, 0.0005 + 0.0018);
}

TEST(BlockGeometry, ImpossibleGeometryIsNamed) {
  BlockGeometry g = reference_block();
  g.bottom_thickness = 2 * g.thickness;
  EXPECT_EQ(block_geometry_problem(g).rfind("bottom_thickness", 0), 0u);
  g = reference_block();
  g.flank_height = g.saddle_height / 2;
  EXPECT_EQ(block_geometry_problem(g).rfind("flank_height", 0), 0u);
}

// The taper runs the front face back by t - t_bottom over the depth below the rocking edge.
TEST(BlockGeometry, TaperAngleIsTheFrontFaceSlopeBelowTheRockingEdge) {
  const BlockGeometry g = reference_block();
  const double phi = taper_angle(g);
  // From the face itself: front_x(y) = y tan(phi) below the edge.
  EXPECT_NEAR(std::tan(phi), g.front_x(g.bottom_y()) / g.bottom_y(), 1e-12);
  EXPECT_NEAR(std::tan(phi), (0.0018 - 0.0012) / 0.0048, 1e-12);  // the reference: 0.6 mm over 4.8 mm
}

TEST(BlockGeometry, SaddlePointsSplitTheThicknessEvenlyOnTheSaddle) {
  const BlockGeometry g = reference_block();
  for (int n : {1, 2, 3, 4}) {
    const auto pts = saddle_sample_points(g, 0.007, n);
    ASSERT_EQ(int(pts.size()), n);
    double mean = 0;
    for (int j = 0; j < n; ++j) {
      EXPECT_DOUBLE_EQ(pts[j].y(), g.saddle_height);
      EXPECT_DOUBLE_EQ(pts[j].z(), 0.007);
      EXPECT_NEAR(pts[j].x(), -g.thickness + (j + 0.5) * g.thickness / n, 1e-15);
      mean += pts[j].x() / n;
    }
    EXPECT_NEAR(mean, -0.5 * g.thickness, 1e-15);  // centred: no pitch moment from an even load
  }
}

// Rolling on a cylinder of radius rho tangent to the flat face at rho tan(t0 / 2), its centre at
// rho (-1, tan(t0 / 2)): a neighbour pitched by theta touches at centre + rho (cos theta, sin theta),
// so the contact height (the lever arm of the compression about the nominal edge) changes by
// rho d(theta), and the neighbour's back plane there is at distance rho from the centre whatever
// theta (the point lies on the plane's normal through the centre). theta is limited to [-phi, 0].
// The back plane's offset ahead of the sharp edge's, rho (1 - cos theta + tan(t0 / 2) sin theta),
// is zero at theta = 0 (the strands) and at theta = -t0.
TEST(BlockGeometry, RockingEdgeContactRollsOnTheCylinderWithinTheTaperAngle) {
  const BlockGeometry g = reference_block();
  const double rho = 0.005, ref = 0.04;
  const RockingEdge e = rocking_edge(g, rho, ref);
  const double phi = taper_angle(g), lift = rho * std::tan(0.5 * ref);
  EXPECT_NEAR(e.center().x(), -rho, 1e-15);
  EXPECT_NEAR(e.center().y(), lift, 1e-15);
  for (double theta : {-0.11, -0.08, -0.04, -0.02, -0.001}) {
    ASSERT_GT(theta, -phi);
    const Eigen::Vector2d u(std::cos(theta), std::sin(theta));
    const Eigen::Vector2d c = rocking_edge_contact(e, 3.0 * u);  // the direction's length does not matter
    EXPECT_NEAR(c.x(), -rho + rho * std::cos(theta), 1e-15) << theta;
    EXPECT_NEAR(c.dot(u), rho * (1 - std::cos(theta) + std::tan(0.5 * ref) * std::sin(theta)), 1e-15) << theta;
    EXPECT_NEAR(c.y(), lift + rho * std::sin(theta), 1e-15) << theta;
    // The plane through c with normal u is tangent: the centre lies rho behind it.
    EXPECT_NEAR((c - e.center()).dot(u), rho, 1e-15);
    // Lever arm against pitch: dy/dtheta = rho cos(theta) (central difference).
    const double h = 1e-6;
    const Eigen::Vector2d up = rocking_edge_contact(e, {std::cos(theta + h), std::sin(theta + h)});
    const Eigen::Vector2d dn = rocking_edge_contact(e, {std::cos(theta - h), std::sin(theta - h)});
    EXPECT_NEAR((up.y() - dn.y()) / (2 * h), rho * std::cos(theta), 1e-6 * rho);
    // Between no pitch and the reference pitch the neighbour sits behind the sharp edge's plane.
    if (theta > -ref) EXPECT_LT(c.dot(u), 0.0) << theta;
    if (theta < -ref) EXPECT_GT(c.dot(u), 0.0) << theta;
  }
  // At the reference pitch the neighbour's back plane passes through the sharp edge's point.
  const Eigen::Vector2d at_ref(std::cos(-ref), std::sin(-ref));
  EXPECT_NEAR(rocking_edge_contact(e, at_ref).dot(at_ref), 0.0, 1e-18);
  // Unpitched (a strand) or pitched up: the top of the cylinder, on the flat face's plane, so a
  // strand's blocks lie a thickness apart as with the sharp edge.
  for (double theta : {0.0, 0.03}) {
    const Eigen::Vector2d top = rocking_edge_contact(e, {std::cos(theta), std::sin(theta)});
    EXPECT_NEAR(top.x(), 0.0, 1e-18) << theta;
    EXPECT_NEAR(top.y(), lift, 1e-15) << theta;
  }
  // Beyond the taper angle: the cylinder's lower end, where the taper begins (normal at -phi).
  const Eigen::Vector2d low = rocking_edge_contact(e, {std::cos(phi + 0.05), -std::sin(phi + 0.05)});
  EXPECT_NEAR(low.x(), -rho + rho * std::cos(phi), 1e-15);
  EXPECT_NEAR(low.y(), lift - rho * std::sin(phi), 1e-15);
  // A sharp edge is the origin, whatever the neighbour.
  EXPECT_EQ(rocking_edge_contact(rocking_edge(g, 0.0, ref), {0.99, -0.1}), Eigen::Vector2d::Zero());
}

// The reference pitch for two arcs: the neighbours' offsets ahead of the sharp edge's planes sum to
// zero over the arcs' blocks (so the belt's pitch length is the sharp edge's), and with one pitch
// on both it is that pitch.
TEST(BlockGeometry, RockingEdgeReferencePitchKeepsTheArcsPitchLength) {
  const BlockGeometry g = reference_block();
  const double rho = 0.005;
  EXPECT_NEAR(rocking_edge_reference_pitch(170, 0.037, 180, 0.037), 0.037, 1e-16);
  // OD-like: a small secondary (few blocks at a large pitch) and a large primary.
  const double na = 230, ta = 0.024, nb = 90, tb = 0.06;
  const double ref = rocking_edge_reference_pitch(na, ta, nb, tb);
  EXPECT_GT(ref, ta);
  EXPECT_LT(ref, tb);
  const RockingEdge e = rocking_edge(g, rho, ref);
  auto offset = [&](double theta) {
    const Eigen::Vector2d u(std::cos(theta), -std::sin(theta));
    return rocking_edge_contact(e, u).dot(u);
  };
  EXPECT_NEAR(na * offset(ta) + nb * offset(tb), 0.0, 1e-15);
  EXPECT_LT(offset(ta), -1e-7);  // the primary's blocks behind, the secondary's ahead
  EXPECT_GT(offset(tb), 1e-7);
  EXPECT_EQ(rocking_edge_reference_pitch(0, 0.0, 0, 0.0), 0.0);
}

}  // namespace
// A mesh's edge as a profile of samples over the taper's pitches: the contact runs linearly in the
// pitch from sample to sample (here the samples of a straight line, so the contact is exact), is
// held at the end samples beyond them, and is the flat face's end when pitched up.
TEST(BlockGeometry, RockingEdgeProfileIsInterpolatedInThePitchAndHeldAtItsEnds) {
  const BlockGeometry g = reference_block();
  RockingEdge e = rocking_edge(g, 0.0, 0.0);
  const double phi = e.phi;
  const int n = 8;
  const auto line = [](double theta) { return Eigen::Vector2d(2e-4 * theta, 3e-3 * theta); };
  for (int k = 0; k < n; ++k) e.profile.push_back(line(edge_profile_pitch(phi, k, n)));
  EXPECT_TRUE(e.rolls());
  for (double share : {0.1, 0.37, 0.5, 0.81}) {
    const double theta = -share * phi;
    const Eigen::Vector2d c = rocking_edge_contact(e, 2.0 * Eigen::Vector2d(std::cos(theta), std::sin(theta)));
    EXPECT_LT((c - line(theta)).norm(), 1e-15) << share;
  }
  EXPECT_EQ(rocking_edge_contact(e, {std::cos(0.02), std::sin(0.02)}), e.profile.front());
  EXPECT_EQ(rocking_edge_contact(e, {std::cos(1e-4), -std::sin(1e-4)}), e.profile.front());
  EXPECT_EQ(rocking_edge_contact(e, {std::cos(phi + 0.1), -std::sin(phi + 0.1)}), e.profile.back());
  EXPECT_EQ(rocking_edge_contact(e, {-1.0, -0.1}), e.profile.front());
  EXPECT_FALSE(rocking_edge(g, 0.0, 0.0).rolls());
  EXPECT_TRUE(rocking_edge(g, 0.005, 0.0).rolls());
}

}  // namespace pushbelt
