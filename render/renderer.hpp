// Draws a Scene into an Image off-screen: lit, anti-aliased (supersampling plus multisampling),
// blocks and ring layers coloured by the scene's field through viridis, sheaves on the camera's
// side of the belt translucent so the wrap stays visible, then the colour bar and caption.
#pragma once

#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/image.hpp"
#include "render/scene.hpp"

namespace pushbelt {

inline constexpr int max_image_size = 8192;  // largest width or height [px]

struct RenderOptions {
  int width = 1280;
  int height = 720;
  // Anti-aliasing: drawn at `supersample` times the size and averaged down, with multisampling on
  // top (0: off). Both are reduced for pictures too large for the driver or for 64 M samples.
  int supersample = 2;
  int msaa_samples = 4;
  bool flat_shading = false;  // colours exactly as the colour map gives them, no lighting (for checks)
  bool overlay = true;        // colour bar and caption
  Rgb background_top{0.975, 0.978, 0.985};
  Rgb background_bottom{0.855, 0.875, 0.905};
};

// Throws std::invalid_argument for a size outside 1..max_image_size and RenderError when the
// off-screen context fails. Uses one process-wide OpenGL context: call from one thread.
Image render_scene(const Scene& scene, const RenderOptions& options);

// Whether each pulley's sheaves are drawn translucent from this view: those on the camera's side
// of the belt, when the camera looks at the belt plane from the side of the shafts.
bool sheave_is_translucent(const View& view, const PulleyDrawing& pulley, const SheaveDrawing& sheave);

}  // namespace pushbelt
