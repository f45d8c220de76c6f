// The picture's 2D layer, drawn over the 3D view: the colour bar with its title, unit and
// labelled ticks, and the caption. Pure geometry (pixel-space triangles), so it can be checked
// without rendering.
#pragma once

#include <vector>

#include "render/camera.hpp"
#include "render/draw_geometry.hpp"
#include "render/scene.hpp"

namespace pushbelt {

inline constexpr Rgb text_colour{0.13, 0.14, 0.16};
inline constexpr Rgb caption_colour{0.30, 0.32, 0.35};

// Where the colour bar's gradient is (pixels), for tests and callers that annotate.
struct ColourBarPlacement {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the gradient rectangle; top (y0) is the field's maximum
};
std::optional<ColourBarPlacement> colour_bar_placement(const Scene& scene, const Layout& layout);

// Triangles of the colour bar (when the scene has field values) and the caption (when it has one).
std::vector<OverlayVertex> overlay_triangles(const Scene& scene, const Layout& layout);

}  // namespace pushbelt
