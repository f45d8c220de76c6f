// A small built-in vector font for labels (ASCII letters, digits and the punctuation of units and
// numbers): each glyph is a few strokes on a grid (cap height 6, x-height 4, baseline 0,
// descenders to -2), drawn as round-capped lines. No font files, so pictures look the same on
// every machine and the renderer has nothing to find at run time.
#pragma once

#include <Eigen/Core>

#include <string_view>
#include <vector>

namespace pushbelt {

// One stroke: a polyline in pixel coordinates (x right, y down); a single point is a dot.
using Stroke = std::vector<Eigen::Vector2d>;

struct TextStrokes {
  std::vector<Stroke> strokes;
  double line_width = 1;  // [px]
};

// The strokes of `text` with its baseline's left end at (x, y), cap height `cap_height` pixels.
TextStrokes text_strokes(std::string_view text, double x, double y, double cap_height);

// Advance width of `text` at that cap height [px].
double text_width(std::string_view text, double cap_height);

// True when the font has a glyph for c (others are drawn as a small box).
bool has_glyph(char c);

}  // namespace pushbelt
