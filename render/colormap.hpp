// Colours for field values: the viridis colour map (perceptually uniform, readable in greyscale
// and by the common colour-vision deficiencies), the steel greys of uncoloured parts, sRGB <->
// linear light, and the tick values of a colour bar.
#pragma once

#include <string>
#include <vector>

namespace pushbelt {

// An sRGB colour, each channel in [0, 1] (gamma-encoded, as stored in a PNG).
struct Rgb {
  double r = 0, g = 0, b = 0;
};

// Viridis at t in [0, 1] (clamped): piecewise linear between the published colour-map values at
// t = k/16, k = 0..16 (van der Walt and Smith, matplotlib 1.5, 2015).
Rgb viridis(double t);

// sRGB transfer function (IEC 61966-2-1), channel by channel.
double srgb_to_linear(double c);
double linear_to_srgb(double c);

// Colours of parts that carry no field value.
inline constexpr Rgb steel_colour{0.70, 0.72, 0.75};
inline constexpr Rgb sheave_colour{0.60, 0.63, 0.68};
inline constexpr Rgb shaft_colour{0.33, 0.35, 0.38};

// Where a value falls in [lo, hi] as t in [0, 1] (lo == hi gives 0).
double normalised(double value, double lo, double hi);

// "Nice" tick values (1, 2 or 5 times a power of ten apart) inside [lo, hi], at most max_count of
// them and at least two when the range is not empty.
std::vector<double> nice_ticks(double lo, double hi, int max_count = 6);

// Tick labels with as many decimals as the tick spacing needs ("54", "54.5", "0.25").
std::vector<std::string> tick_labels(const std::vector<double>& ticks);

}  // namespace pushbelt
