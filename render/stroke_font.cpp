#include "render/stroke_font.hpp"

#include <cmath>
#include <map>
#include <sstream>
#include <string>

namespace pushbelt {
namespace {

// Glyph programs: "M x y" starts a stroke, "L x y" draws to a point, "A cx cy rx ry a0 a1" draws
// an elliptic arc from angle a0 to a1 (degrees, counter-clockwise positive), "D x y" is a dot.
// Units: cap height 6. `width` is the glyph's ink width; the advance adds the letter spacing.
struct GlyphDef {
  char c;
  double width;
  const char* program;
};

constexpr GlyphDef glyph_defs[] = {
    {'0', 4, "A 2 3 2 3 0 360"},
    {'1', 4, "M 0.9 4.9 L 2.2 6 L 2.2 0"},
    {'2', 4, "M 0.1 4.8 A 2 4.2 1.9 1.8 160 -35 L 0 0 L 4 0"},
    {'3', 4, "M 0.3 5.3 A 2 4.5 1.8 1.5 150 -90 A 2 1.5 2 1.5 90 -155"},
    {'4', 4, "M 3 0 L 3 6 L 0 1.8 L 4 1.8"},
    {'5', 4, "M 3.7 6 L 0.5 6 L 0.25 3.4 A 1.95 1.9 1.95 1.9 125 -145"},
    {'6', 4, "M 3.5 5.6 A 3.1 2.2 3.0 3.8 70 180 A 2 1.9 2 1.9 180 540"},
    {'7', 4, "M 0 6 L 4 6 L 1.3 0"},
    {'8', 4, "A 2 4.5 1.7 1.5 270 630 A 2 1.5 2 1.5 90 450"},
    {'.', 0.8, "D 0.4 0.2"},
    {',', 0.8, "M 0.5 0.3 L 0 -1.1"},
    {':', 0.8, "D 0.4 0.2 D 0.4 3.6"},
    {'-', 2.6, "M 0.2 2.5 L 2.4 2.5"},
    {'+', 4, "M 0 2.6 L 4 2.6 M 2 0.6 L 2 4.6"},
    {'=', 3.6, "M 0 1.7 L 3.6 1.7 M 0 3.4 L 3.6 3.4"},
    {'/', 3, "M 0 -0.6 L 3 6.4"},
    {'(', 1.8, "A 2.4 2.9 2.4 3.7 118 242"},
    {')', 1.8, "A -0.6 2.9 2.4 3.7 62 -62"},
    {'[', 1.6, "M 1.6 6.5 L 0.2 6.5 L 0.2 -0.7 L 1.6 -0.7"},
    {']', 1.6, "M 0 6.5 L 1.4 6.5 L 1.4 -0.7 L 0 -0.7"},
    {'%', 4.4, "A 1 5 0.9 1 0 360 M 4.2 6 L 0.2 0 A 3.4 1 0.9 1 0 360"},
    {'\'', 0.8, "M 0.4 6 L 0.4 4.4"},
    {'_', 4, "M 0 -1 L 4 -1"},
    {'|', 0.8, "M 0.4 6.5 L 0.4 -1.5"},
    {'*', 3, "M 1.5 6 L 1.5 3 M 0 5.3 L 3 3.7 M 0 3.7 L 3 5.3"},
    {'<', 3.4, "M 3.4 4.6 L 0 2.5 L 3.4 0.4"},
    {'>', 3.4, "M 0 4.6 L 3.4 2.5 L 0 0.4"},
    {'A', 4.4, "M 0 0 L 2.2 6 L 4.4 0 M 0.8 2.1 L 3.6 2.1"},
    {'B', 4, "M 0 0 L 0 6 L 2.5 6 A 2.5 4.5 1.4 1.5 90 -90 L 0 3 M 0 3 L 2.6 3 A 2.6 1.5 1.5 1.5 90 -90 L 0 0"},
    {'C', 4.2, "A 2.3 3 2.3 3 48 312"},
    {'D', 4.2, "M 0 0 L 0 6 L 1.6 6 A 1.6 3 2.6 3 90 -90 L 0 0"},
    {'E', 3.6, "M 3.6 6 L 0 6 L 0 0 L 3.6 0 M 0 3 L 3 3"},
    {'F', 3.6, "M 3.6 6 L 0 6 L 0 0 M 0 3 L 3 3"},
    {'G', 4.4, "A 2.3 3 2.3 3 45 320 L 4.3 2.6 L 2.5 2.6"},
    {'H', 4, "M 0 0 L 0 6 M 4 0 L 4 6 M 0 3 L 4 3"},
    {'I', 0.8, "M 0.4 0 L 0.4 6"},
    {'J', 3, "M 3 6 L 3 1.5 A 1.5 1.5 1.5 1.5 0 -180"},
    {'K', 4, "M 0 0 L 0 6 M 4 6 L 0 2 M 1.4 3.4 L 4 0"},
    {'L', 3.5, "M 0 6 L 0 0 L 3.5 0"},
    {'M', 5, "M 0 0 L 0 6 L 2.5 1.4 L 5 6 L 5 0"},
    {'N', 4, "M 0 0 L 0 6 L 4 0 L 4 6"},
    {'O', 4.6, "A 2.3 3 2.3 3 0 360"},
    {'P', 4, "M 0 0 L 0 6 L 2.4 6 A 2.4 4.4 1.6 1.6 90 -90 L 0 2.8"},
    {'Q', 4.6, "A 2.3 3 2.3 3 0 360 M 2.8 1.3 L 4.6 -0.4"},
    {'R', 4, "M 0 0 L 0 6 L 2.4 6 A 2.4 4.4 1.6 1.6 90 -90 L 0 2.8 M 2 2.8 L 4 0"},
    {'S', 4, "A 2 4.5 1.9 1.5 25 270 A 2 1.5 2 1.5 90 -155"},
    {'T', 4.2, "M 0 6 L 4.2 6 M 2.1 6 L 2.1 0"},
    {'U', 4, "M 0 6 L 0 2 A 2 2 2 2 180 360 L 4 6"},
    {'V', 4.4, "M 0 6 L 2.2 0 L 4.4 6"},
    {'W', 5.6, "M 0 6 L 1.4 0 L 2.8 4.6 L 4.2 0 L 5.6 6"},
    {'X', 4, "M 0 0 L 4 6 M 0 6 L 4 0"},
    {'Y', 4.2, "M 0 6 L 2.1 3 L 4.2 6 M 2.1 3 L 2.1 0"},
    {'Z', 4, "M 0 6 L 4 6 L 0 0 L 4 0"},
    {'a', 3.6, "M 3.6 4 L 3.6 0 M 3.6 2 A 1.8 2 1.8 2 0 360"},
    {'b', 3.6, "M 0 6 L 0 0 M 0 2 A 1.8 2 1.8 2 180 540"},
    {'c', 3.4, "A 1.8 2 1.8 2 42 318"},
    {'d', 3.6, "M 3.6 6 L 3.6 0 M 3.6 2 A 1.8 2 1.8 2 0 360"},
    {'e', 3.6, "M 0.05 2 L 3.6 2 A 1.8 2 1.8 2 0 318"},
    {'f', 2.6, "M 2.7 5.8 A 2 5 1 1 55 180 L 1 0 M 0 4 L 2.4 4"},
    {'g', 3.6, "M 3.6 4 L 3.6 -0.5 A 1.8 -0.5 1.8 1.5 0 -160 M 3.6 2 A 1.8 2 1.8 2 0 360"},
    {'h', 3.6, "M 0 6 L 0 0 M 0 2.2 A 1.8 2.2 1.8 1.8 180 0 L 3.6 0"},
    {'i', 0.8, "M 0.4 0 L 0.4 4 D 0.4 5.5"},
    {'j', 1.6, "M 1.2 4 L 1.2 -0.7 A 0.1 -0.7 1.1 1.3 0 -110 D 1.2 5.5"},
    {'k', 3.4, "M 0 6 L 0 0 M 3.2 4 L 0 1.4 M 1.2 2.4 L 3.4 0"},
    {'l', 0.8, "M 0.4 6 L 0.4 0"},
    {'m', 5.6, "M 0 0 L 0 4 M 0 2.6 A 1.4 2.6 1.4 1.4 180 0 L 2.8 0 M 2.8 2.6 A 4.2 2.6 1.4 1.4 180 0 L 5.6 0"},
    {'n', 3.6, "M 0 0 L 0 4 M 0 2.2 A 1.8 2.2 1.8 1.8 180 0 L 3.6 0"},
    {'o', 3.8, "A 1.9 2 1.9 2 0 360"},
    {'p', 3.6, "M 0 4 L 0 -2 M 0 2 A 1.8 2 1.8 2 180 540"},
    {'q', 3.6, "M 3.6 4 L 3.6 -2 M 3.6 2 A 1.8 2 1.8 2 0 360"},
    {'r', 2.6, "M 0 0 L 0 4 M 0 2.2 A 2 2.2 2 1.8 180 65"},
    {'s', 3.2, "A 1.6 3 1.5 1 20 270 A 1.6 1 1.6 1 90 -160"},
    {'t', 2.6, "M 1 5.4 L 1 0.9 A 2 0.9 1 0.9 180 290 M 0 4 L 2.4 4"},
    {'u', 3.6, "M 0 4 L 0 1.8 A 1.8 1.8 1.8 1.8 180 360 M 3.6 4 L 3.6 0"},
    {'v', 3.4, "M 0 4 L 1.7 0 L 3.4 4"},
    {'w', 4.8, "M 0 4 L 1.2 0 L 2.4 3.2 L 3.6 0 L 4.8 4"},
    {'x', 3.4, "M 0 4 L 3.4 0 M 0 0 L 3.4 4"},
    {'y', 3.6, "M 0 4 L 1.8 0 M 3.6 4 L 1.1 -2"},
    {'z', 3.4, "M 0 4 L 3.4 4 L 0 0 L 3.4 0"},
};

constexpr double letter_spacing = 1.3;
constexpr double space_width = 2.6;
constexpr double stroke_width = 0.6;  // in font units (cap height 6)

// A glyph as polylines in font units (y up).
using GlyphStrokes = std::vector<std::vector<Eigen::Vector2d>>;

GlyphStrokes parse(const char* program) {
  GlyphStrokes out;
  std::istringstream in(program);
  std::string op;
  while (in >> op) {
    if (op == "M" || op == "D") {
      double x, y;
      in >> x >> y;
      out.push_back({{x, y}});
      if (op == "D") out.push_back({});
    } else if (op == "L") {
      double x, y;
      in >> x >> y;
      if (out.empty()) out.push_back({});
      out.back().emplace_back(x, y);
    } else if (op == "A") {
      double cx, cy, rx, ry, a0, a1;
      in >> cx >> cy >> rx >> ry >> a0 >> a1;
      if (out.empty()) out.push_back({});
      const int steps = std::max(2, int(std::ceil(std::abs(a1 - a0) / 12.0)));
      for (int k = 0; k <= steps; ++k) {
        const double a = (a0 + (a1 - a0) * k / steps) * M_PI / 180.0;
        out.back().emplace_back(cx + rx * std::cos(a), cy + ry * std::sin(a));
      }
    }
  }
  std::erase_if(out, [](const auto& s) { return s.empty(); });
  return out;
}

struct Glyph {
  double width = 0;
  GlyphStrokes strokes;
};

const std::map<char, Glyph>& glyphs() {
  static const std::map<char, Glyph> table = [] {
    std::map<char, Glyph> t;
    for (const GlyphDef& d : glyph_defs) t[d.c] = Glyph{d.width, parse(d.program)};
    // A 9 is a 6 turned half a turn.
    Glyph nine = t['6'];
    for (auto& s : nine.strokes) {
      for (auto& p : s) p = Eigen::Vector2d(nine.width - p.x(), 6.0 - p.y());
    }
    t['9'] = nine;
    return t;
  }();
  return table;
}

double advance(char c) {
  if (c == ' ') return space_width;
  const auto it = glyphs().find(c);
  return (it == glyphs().end() ? 3.0 : it->second.width) + letter_spacing;
}

}  // namespace

bool has_glyph(char c) { return c == ' ' || glyphs().count(c) > 0; }

double text_width(std::string_view text, double cap_height) {
  double w = 0;
  for (char c : text) w += advance(c);
  if (!text.empty()) w -= letter_spacing;
  return w * cap_height / 6.0;
}

TextStrokes text_strokes(std::string_view text, double x, double y, double cap_height) {
  const double scale = cap_height / 6.0;
  TextStrokes out;
  out.line_width = stroke_width * scale;
  double pen = 0;
  for (char c : text) {
    if (c != ' ') {
      const auto it = glyphs().find(c);
      GlyphStrokes strokes;
      if (it != glyphs().end()) {
        strokes = it->second.strokes;
      } else {
        strokes = {{{0, 0}, {3, 0}, {3, 6}, {0, 6}, {0, 0}}};  // unknown character: a box
      }
      for (const auto& s : strokes) {
        Stroke px;
        for (const auto& p : s) px.emplace_back(x + (pen + p.x()) * scale, y - p.y() * scale);
        out.strokes.push_back(std::move(px));
      }
    }
    pen += advance(c);
  }
  return out;
}

}  // namespace pushbelt
