// Rendering off-screen, no display: image size, an empty scene is only background, the belt
// appears where the geometry puts it (block centres projected with the renderer's own camera
// matrices land on block colours), and a block's colour follows its field value through viridis.
#include "render/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "belt/belt_path.hpp"
#include "belt/block_surface_mesh.hpp"
#include "render/belt_scene.hpp"
#include "render/overlay.hpp"
#include "sim/scenario/scenario.hpp"

namespace pushbelt {
namespace {

int byte(double c) { return int(std::lround(255 * c)); }

// Largest channel difference between a pixel and an sRGB colour, in 8-bit steps.
int colour_distance(const std::array<int, 3>& px, const Rgb& c) {
  return std::max({std::abs(px[0] - byte(c.r)), std::abs(px[1] - byte(c.g)), std::abs(px[2] - byte(c.b))});
}

std::array<int, 3> pixel_at(const Image& im, const Eigen::Vector2d& p) { return im.pixel(int(p.x()), int(p.y())); }

RenderOptions small(int w, int h) {
  RenderOptions o;
  o.width = w;
  o.height = h;
  o.flat_shading = true;
  o.background_top = o.background_bottom = Rgb{1.0, 1.0, 1.0};
  return o;
}

TEST(Render, EmptySceneIsOnlyBackgroundAtTheRequestedSize) {
  Scene empty;
  RenderOptions o = small(96, 64);
  o.background_top = o.background_bottom = Rgb{0.2, 0.4, 0.6};
  const Image im = render_scene(empty, o);
  ASSERT_EQ(im.width, 96);
  ASSERT_EQ(im.height, 64);
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x) ASSERT_LE(colour_distance(im.pixel(x, y), o.background_top), 1) << x << "," << y;
  }
}

TEST(Render, SizeOutsideTheLimitsIsRefused) {
  Scene empty;
  EXPECT_THROW(render_scene(empty, small(0, 10)), std::invalid_argument);
  EXPECT_THROW(render_scene(empty, small(10, max_image_size + 1)), std::invalid_argument);
}

// Three reference blocks side by side, values 0, 5, 10, seen along the shafts: the pixel at each
// block's centre has the published viridis colour of its value (bottom, middle, top).
TEST(Render, BlockColourFollowsItsFieldValueThroughViridis) {
  const Scenario sc = load_scenario(std::nullopt);
  const BlockGeometry& g = sc.belt.block;
  Scene scene;
  scene.block_meshes.push_back(block_surface_mesh(g));
  scene.camera.preset = CameraPreset::side;
  scene.field_label = "Test";
  const double values[3] = {0, 5, 10};
  for (int i = 0; i < 3; ++i) {
    BlockInstance b;
    // Turned so the block's outline across the belt (its y-z plane) faces the camera at +z:
    // block x along -z, block y along y, block z along x.
    b.rotation.col(0) = -Eigen::Vector3d::UnitZ();
    b.rotation.col(1) = Eigen::Vector3d::UnitY();
    b.rotation.col(2) = Eigen::Vector3d::UnitX();
    b.position = Eigen::Vector3d(0.04 * i, 0, 0);
    b.value = values[i];
    scene.blocks.push_back(b);
  }
  RenderOptions o = small(240, 120);
  o.overlay = false;
  const Image im = render_scene(scene, o);
  const View view = make_view(scene, o.width, o.height);
  const unsigned published[3] = {0x440154, 0x21918c, 0xfde725};
  for (int i = 0; i < 3; ++i) {
    const BlockInstance& b = scene.blocks[i];
    const Eigen::Vector3d centre = b.position + b.rotation * Eigen::Vector3d(-0.5 * g.thickness, 0.5 * g.bottom_y(), 0);
    const Rgb expected{((published[i] >> 16) & 0xff) / 255.0, ((published[i] >> 8) & 0xff) / 255.0, (published[i] & 0xff) / 255.0};
    EXPECT_LE(colour_distance(pixel_at(im, view.project(centre)), expected), 3) << "block " << i;
  }
  // Between the blocks: background.
  EXPECT_LE(colour_distance(pixel_at(im, view.project(Eigen::Vector3d(0.02, 0.02, 0))), Rgb{1, 1, 1}), 1);
}

// The reference belt seen along the shafts (sheaves left out so nothing covers the blocks): block
// centres computed from the belt curve, projected with the view, show their block's colour.
TEST(Render, InitialBeltIsWhereTheGeometrySays) {
  const Scenario sc = load_scenario(std::nullopt, {{"operation.ratio", "2.0"}});
  Scene scene = build_initial_belt_scene(sc, Field::radial_position, CameraPreset::side);
  scene.pulleys.clear();
  // One sample per pixel: the pixel shows exactly what covers its centre.
  RenderOptions o = small(960, 540);
  o.supersample = 1;
  o.msaa_samples = 0;
  const Image im = render_scene(scene, o);
  const View view = make_view(scene, o.width, o.height);
  const FieldRange range = *field_range(scene);

  // Independent positions: the pitch curve at the block spacing; half a block behind the rocking
  // edge and half way up to the saddles (below the rocking edge the blocks taper and gaps open on
  // the arcs; above the saddles the rings lie).
  const VariatorDims d = sc.variator_dims();
  const BeltPath path = belt_path_for_ratio(d, 2.0);
  // The view is orthographic along z, so the belt planes' axial offsets do not matter here.
  const BeltCurve curve(path, d.center_distance);
  const int n = int(scene.blocks.size());
  int checked = 0;
  for (int i = 0; i < n; i += n / 12) {
    const PathPoint p = curve.at(curve.length() * i / n);
    const Eigen::Vector3d centre = p.position - 0.5 * sc.belt.block.thickness * p.tangent + 0.5 * sc.belt.block.saddle_height * p.normal;
    const double radius = std::min(p.position.head<2>().norm(), (p.position.head<2>() - Eigen::Vector2d(d.center_distance, 0)).norm());
    const Rgb expected = viridis(normalised(radius, range.lo, range.hi));
    // Neighbouring blocks differ a little in value; allow for that and for edge pixels.
    EXPECT_LE(colour_distance(pixel_at(im, view.project(centre)), expected), 12) << "block " << i;
    ++checked;
  }
  EXPECT_GE(checked, 12);
  // The primary's axis, inside the belt loop: background.
  EXPECT_LE(colour_distance(pixel_at(im, view.project(Eigen::Vector3d::Zero())), Rgb{1, 1, 1}), 1);
}

// Fully lit with translucent sheaves, every preset shows the belt: a block on the primary (at
// its entry for the entry close-up, half way round the wrap otherwise) is in the picture and its
// pixel is not background.
TEST(Render, EveryCameraPresetShowsTheBelt) {
  const Scenario sc = load_scenario(std::nullopt);
  const VariatorDims d = sc.variator_dims();
  const BeltCurve curve(belt_path_for_ratio(d, sc.operation.ratio), d.center_distance);
  for (CameraPreset c : {CameraPreset::side, CameraPreset::isometric, CameraPreset::primary_entry, CameraPreset::wrap}) {
    const Scene scene = build_initial_belt_scene(sc, Field::radial_position, c);
    RenderOptions o;
    o.width = 320;
    o.height = 180;
    o.background_top = o.background_bottom = Rgb{1, 1, 1};
    const Image im = render_scene(scene, o);
    ASSERT_EQ(im.width, 320);
    ASSERT_EQ(im.height, 180);
    const View view = make_view(scene, o.width, o.height);
    const double s = c == CameraPreset::primary_entry ? 0.004 : 0.5 * curve.segment_length(PathSegment::primary_arc);
    const PathPoint p = curve.at(s);
    const Eigen::Vector2d px = view.project(p.position - 0.5 * sc.belt.block.thickness * p.tangent + 0.5 * sc.belt.block.bottom_y() * p.normal);
    ASSERT_TRUE(px.x() >= 0 && px.x() < o.width && px.y() >= 0 && px.y() < o.height) << camera_preset_name(c);
    EXPECT_GT(colour_distance(pixel_at(im, px), Rgb{1, 1, 1}), 20) << camera_preset_name(c);
  }
}

TEST(Render, ColourBarRunsFromTheBottomToTheTopOfTheMap) {
  const Scenario sc = load_scenario(std::nullopt);
  const Scene scene = build_initial_belt_scene(sc, Field::radial_position, CameraPreset::side);
  RenderOptions o = small(640, 360);
  const Image im = render_scene(scene, o);
  const auto bar = colour_bar_placement(scene, layout_for(scene, o.width, o.height));
  ASSERT_TRUE(bar.has_value());
  // The bar is linear in the value: the pixel row at height fraction f shows viridis(f).
  const int x = int(0.5 * (bar->x0 + bar->x1));
  for (int y : {int(bar->y0) + 3, int(0.5 * (bar->y0 + bar->y1)), int(bar->y1) - 4}) {
    const double f = 1.0 - (y + 0.5 - bar->y0) / (bar->y1 - bar->y0);
    EXPECT_LE(colour_distance(im.pixel(x, y), viridis(f)), 3) << "row " << y;
  }
}

TEST(Render, UniformFieldSitsAtTheBottomOfItsBar) {
  const Scenario sc = load_scenario(std::nullopt);
  const Scene scene = build_initial_belt_scene(sc, Field::block_compression, CameraPreset::side);
  const auto range = field_range(scene);
  ASSERT_TRUE(range.has_value());
  EXPECT_EQ(range->lo, 0.0);
  EXPECT_GT(range->hi, 0.0);
  for (const RingLayer& r : scene.rings) EXPECT_TRUE(r.values.empty());  // compression is a block field
}

}  // namespace
}  // namespace pushbelt

namespace pushbelt {
namespace {

// A quarter turn about z takes the block's running direction x to world y.
TEST(Scene, BlockPlacedByQuaternionHasThatRotation) {
  const BlockInstance b = block_at(Eigen::Vector3d(1, 2, 3), Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())), 4.0);
  EXPECT_NEAR((b.rotation.col(0) - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((b.rotation.col(2) - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_EQ(b.position, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(b.value, 4.0);
}

}  // namespace
}  // namespace pushbelt
