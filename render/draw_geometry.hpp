// Triangles ready for the GPU, built on the CPU: meshes with smooth normals inside creases and
// sharp edges across them, ring layers as bands, shafts as cylinders, and the 2D triangles of
// strokes. Colours here are linear-light RGBA.
#pragma once

#include <Eigen/Core>

#include <vector>

#include "contact/mesh.hpp"
#include "render/colormap.hpp"
#include "render/scene.hpp"
#include "render/stroke_font.hpp"

namespace pushbelt {

struct DrawVertex {
  float position[3];
  float normal[3];
  float colour[4];  // linear RGBA
};

// Linear-light RGBA from an sRGB colour.
std::array<float, 4> linear_rgba(const Rgb& c, double alpha = 1.0);

// The mesh's triangles with per-corner normals: the area-weighted average of the normals of the
// triangles around that vertex that lie within `crease_angle` of this triangle's (so a sheave's
// cone is smooth and a block's edges stay sharp). White, opaque.
std::vector<DrawVertex> shaded_triangles(const TriangleMesh& mesh, double crease_angle);

// A ring layer as a closed band of rectangular section (width across, thickness radial), coloured
// node by node; `colour_of(i)` gives node i's colour.
template <class ColourOf>
std::vector<DrawVertex> ring_band_triangles(const RingLayer& ring, ColourOf colour_of);

// A closed cylinder along `axis` from a to b (the shafts).
TriangleMesh cylinder_mesh(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, int segments);

// 2D vertex of the overlay, in pixels (x right, y down), sRGB colour (drawn without lighting).
struct OverlayVertex {
  float x, y;
  float colour[4];
};

// Strokes as triangles: a quad per segment and a disc at every point (round joins and caps).
void append_strokes(std::vector<OverlayVertex>& out, const TextStrokes& strokes, const Rgb& colour);
// A filled axis-aligned rectangle, or one with a colour per corner (top-left, top-right,
// bottom-right, bottom-left).
void append_rect(std::vector<OverlayVertex>& out, double x0, double y0, double x1, double y1, const Rgb& colour, double alpha = 1.0);
void append_gradient_rect(std::vector<OverlayVertex>& out, double x0, double y0, double x1, double y1, const Rgb& top,
                          const Rgb& bottom);

// --- template implementation ---
std::vector<DrawVertex> band_triangles_from_colours(const RingLayer& ring, const std::vector<std::array<float, 4>>& colours);

template <class ColourOf>
std::vector<DrawVertex> ring_band_triangles(const RingLayer& ring, ColourOf colour_of) {
  std::vector<std::array<float, 4>> colours(ring.nodes.size());
  for (std::size_t i = 0; i < ring.nodes.size(); ++i) colours[i] = colour_of(i);
  return band_triangles_from_colours(ring, colours);
}

}  // namespace pushbelt
