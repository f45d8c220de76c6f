#include "render/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace pushbelt {
namespace {

// Text that fits `max_width`: shrunk when it would not.
void append_text(std::vector<OverlayVertex>& out, const std::string& text, double x, double baseline, double cap_height,
                 double max_width, const Rgb& colour, bool right_align = false) {
  double h = cap_height;
  const double w = text_width(text, h);
  if (max_width > 0 && w > max_width) h *= max_width / w;
  const double left = right_align ? x - text_width(text, h) : x;
  append_strokes(out, text_strokes(text, left, baseline, h), colour);
}

}  // namespace

std::optional<ColourBarPlacement> colour_bar_placement(const Scene& scene, const Layout& layout) {
  if (!layout.colour_bar_panel || !field_range(scene)) return std::nullopt;
  const PixelRect& p = *layout.colour_bar_panel;
  const double th = layout.text_height;
  const double pad = std::max(4.0, 1.2 * th);
  ColourBarPlacement b;
  b.x0 = p.x + pad;
  b.x1 = b.x0 + std::max(1.8 * th, 0.12 * p.width);
  // Room above for the two title lines, below for the last tick label.
  const double top = p.y + pad + 4.6 * th, bottom = p.y + p.height - pad - 1.5 * th;
  const double height = std::min(bottom - top, std::max(10.0, 0.62 * p.height));
  b.y0 = top + 0.5 * ((bottom - top) - height);
  b.y1 = b.y0 + height;
  return b;
}

std::vector<OverlayVertex> overlay_triangles(const Scene& scene, const Layout& layout) {
  std::vector<OverlayVertex> out;
  const double th = layout.text_height;
  if (const auto bar = colour_bar_placement(scene, layout)) {
    const FieldRange range = *field_range(scene);
    const PixelRect& panel = *layout.colour_bar_panel;
    const double pad = bar->x0 - panel.x;
    const double text_room = panel.x + panel.width - pad - bar->x0;
    append_text(out, scene.field_label.empty() ? std::string("Field") : scene.field_label, bar->x0, bar->y0 - 2.9 * th, th,
                text_room, text_colour);
    if (!scene.field_unit.empty()) append_text(out, "[" + scene.field_unit + "]", bar->x0, bar->y0 - 1.2 * th, th, text_room, text_colour);

    // The gradient, top = maximum, in slices the colour map interpolates within.
    constexpr int slices = 96;
    for (int k = 0; k < slices; ++k) {
      const double t_top = 1.0 - double(k) / slices, t_bottom = 1.0 - double(k + 1) / slices;
      const double y0 = bar->y0 + (bar->y1 - bar->y0) * k / slices, y1 = bar->y0 + (bar->y1 - bar->y0) * (k + 1) / slices;
      append_gradient_rect(out, bar->x0, y0, bar->x1, y1, viridis(t_top), viridis(t_bottom));
    }
    const double line = std::max(1.0, th / 9.0);
    append_rect(out, bar->x0 - line, bar->y0 - line, bar->x1 + line, bar->y0, text_colour);
    append_rect(out, bar->x0 - line, bar->y1, bar->x1 + line, bar->y1 + line, text_colour);
    append_rect(out, bar->x0 - line, bar->y0, bar->x0, bar->y1, text_colour);
    append_rect(out, bar->x1, bar->y0, bar->x1 + line, bar->y1, text_colour);

    // Ticks in the shown unit.
    const double s = scene.field_display_scale;
    const std::vector<double> ticks = nice_ticks(range.lo * s, range.hi * s, 6);
    const std::vector<std::string> labels = tick_labels(ticks);
    const double label_x = bar->x1 + 0.6 * th + line;
    for (std::size_t i = 0; i < ticks.size(); ++i) {
      const double t = normalised(ticks[i], range.lo * s, range.hi * s);
      const double y = bar->y1 - t * (bar->y1 - bar->y0);
      append_rect(out, bar->x1, y - 0.5 * line, bar->x1 + 0.45 * th, y + 0.5 * line, text_colour);
      append_text(out, labels[i], label_x, y + 0.5 * 0.9 * th, 0.9 * th, panel.x + panel.width - label_x - 2, text_colour);
    }
  }
  if (layout.caption_strip && !scene.caption.empty()) {
    const PixelRect& c = *layout.caption_strip;
    const double h = 0.85 * th;
    append_text(out, scene.caption, c.x + 1.2 * th, c.y + 0.5 * c.height + 0.5 * h, h, c.width - 2.4 * th, caption_colour);
  }
  return out;
}

}  // namespace pushbelt
