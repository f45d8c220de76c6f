#include "render/colormap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pushbelt {
namespace {

// Viridis sampled at t = k/16, 8-bit sRGB as published with the colour map.
constexpr unsigned viridis_anchors[17] = {0x440154, 0x48186a, 0x472d7b, 0x424086, 0x3b528b, 0x33638d,
                                          0x2c728e, 0x26828e, 0x21918c, 0x1fa088, 0x28ae80, 0x3fbc73,
                                          0x5ec962, 0x84d44b, 0xaddc30, 0xd8e219, 0xfde725};

Rgb from_hex(unsigned hex) { return {((hex >> 16) & 0xff) / 255.0, ((hex >> 8) & 0xff) / 255.0, (hex & 0xff) / 255.0}; }

}  // namespace

Rgb viridis(double t) {
  if (!(t > 0)) t = 0;  // NaN too
  if (t > 1) t = 1;
  const double x = t * 16.0;
  const int k = std::min(15, int(std::floor(x)));
  const double f = x - k;
  const Rgb a = from_hex(viridis_anchors[k]), b = from_hex(viridis_anchors[k + 1]);
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

double srgb_to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

double linear_to_srgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

double normalised(double value, double lo, double hi) {
  if (!(hi > lo)) return 0.0;
  return std::clamp((value - lo) / (hi - lo), 0.0, 1.0);
}

std::vector<double> nice_ticks(double lo, double hi, int max_count) {
  std::vector<double> ticks;
  if (!(hi > lo) || max_count < 2) return ticks;
  const double raw = (hi - lo) / (max_count - 1);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power * 10.0;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * power >= raw) {
      step = m * power;
      break;
    }
  }
  // Tolerance so a tick on the range's end, rounded, still counts.
  const double eps = 1e-9 * step;
  for (double v = std::ceil((lo - eps) / step) * step; v <= hi + eps; v += step) ticks.push_back(std::abs(v) < eps ? 0.0 : v);
  if (ticks.size() < 2) ticks = {lo, hi};
  return ticks;
}

std::vector<std::string> tick_labels(const std::vector<double>& ticks) {
  double step = 0;
  for (std::size_t i = 1; i < ticks.size(); ++i) {
    const double d = std::abs(ticks[i] - ticks[i - 1]);
    if (d > 0 && (step == 0 || d < step)) step = d;
  }
  int decimals = 0;
  if (step > 0) {
    // Enough decimals that consecutive labels differ (2.5 needs one, 0.02 needs two).
    while (decimals < 9 && std::abs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) > 1e-6 * step * std::pow(10.0, decimals))
      ++decimals;
  }
  std::vector<std::string> out;
  for (double v : ticks) {
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
    out.push_back(text);
  }
  return out;
}

}  // namespace pushbelt
