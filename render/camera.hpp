// Where the picture is taken from: the camera presets (side view along the shafts, isometric,
// close-up of the primary entry, wrap detail) framed from the scene's extent, the picture's
// layout (3D view, colour-bar panel, caption strip) and the matrices that map world points to
// pixels. The renderer and the tests use the same View, so a test can say where a block must
// appear.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <string_view>

#include "render/scene.hpp"

namespace pushbelt {

// Pixel rectangle, origin at the top-left corner of the image, y down.
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

// How the image is divided: the 3D view, the colour bar panel on the right (when the scene has
// field values) and the caption strip at the bottom (when it has a caption).
struct Layout {
  int width = 0, height = 0;
  PixelRect view;
  std::optional<PixelRect> colour_bar_panel;
  std::optional<PixelRect> caption_strip;
  double text_height = 10;  // cap height of labels [px]
};
Layout layout_for(const Scene& scene, int width, int height);

struct View {
  Layout layout;
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();        // world -> camera
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();  // camera -> clip
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();
  Eigen::Vector3d forward = -Eigen::Vector3d::UnitZ();  // viewing direction (unit)
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  Eigen::Vector3d right = Eigen::Vector3d::UnitX();
  double near_plane = 0.01, far_plane = 10;

  // Pixel coordinates (x right, y down, pixel centres at +0.5) of a world point in the image.
  Eigen::Vector2d project(const Eigen::Vector3d& world) const;
};

// The view of `scene` in an image of width x height pixels: the scene's camera, a preset framed
// to the relevant extent (whole scene, or the region around the primary entry or the wrap).
View make_view(const Scene& scene, int width, int height);

std::optional<CameraPreset> camera_preset_from_name(std::string_view name);
const char* camera_preset_name(CameraPreset preset);
// "side, isometric, primary-entry, wrap" for messages that list what is allowed.
std::string camera_preset_names_text();

}  // namespace pushbelt
