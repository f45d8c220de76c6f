// `pushbelt geometry`: running radii, wrap angles, sheave positions and misalignment of the rigid
// belt path, at one ratio, from a sheave position, or over the whole ratio range.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>

#include "pulleys/variator_geometry.hpp"
#include "sim/cli/cli.hpp"
#include "sim/core/json.hpp"

namespace pushbelt {
namespace {

struct GeometryOptions {
  ScenarioArgs scenario;
  std::optional<double> ratio;
  std::optional<double> primary_position;
  std::optional<double> secondary_position;
  int sweep = 0;
  bool json = false;
};

void write_json_point(JsonWriter& j, const VariatorDims& d, const BeltPath& p) {
  const SheavePositions s = sheave_positions(d, p);
  j.begin_object()
      .field("ratio", p.ratio)
      .field("Rp", p.Rp)
      .field("Rs", p.Rs)
      .field("phi", p.phi)
      .field("wrap_primary", p.wrap_primary)
      .field("wrap_secondary", p.wrap_secondary)
      .field("xp", s.xp)
      .field("xs", s.xs)
      .field("misalignment", s.misalignment)
      .end_object();
}

void print_table_row(const VariatorDims& d, const BeltPath& p) {
  const double to_deg = 180.0 / std::numbers::pi;
  const SheavePositions s = sheave_positions(d, p);
  std::printf("%8.4f %9.3f %9.3f %8.3f %9.2f %9.2f %8.3f %8.3f %9.4f\n", p.ratio, p.Rp * 1e3, p.Rs * 1e3, p.phi * to_deg,
              p.wrap_primary * to_deg, p.wrap_secondary * to_deg, s.xp * 1e3, s.xs * 1e3, s.misalignment * 1e3);
}

int run_geometry(const GeometryOptions& o) {
  const Scenario sc = o.scenario.load();
  const VariatorDims d = sc.variator_dims();
  const RatioRange range = ratio_limits(d);
  const std::string range_text = std::to_string(range.min) + " <= value <= " + std::to_string(range.max);

  const int chosen = int(o.ratio.has_value()) + int(o.primary_position.has_value()) + int(o.secondary_position.has_value()) +
                     int(o.sweep > 0);
  if (chosen > 1) bad_option("--ratio", "give only one of --ratio, --primary-position, --secondary-position, --sweep", "one of them");

  std::vector<BeltPath> points;
  if (o.sweep > 0) {
    if (o.sweep < 2 || o.sweep > 100000) bad_option("--sweep", "needs at least two points", "2 <= value <= 100000");
    for (int i = 0; i < o.sweep; ++i) {
      // Geometric spacing: LOW and OD get the same resolution, as rg and 1/rg mirror each other.
      const double t = double(i) / (o.sweep - 1);
      points.push_back(belt_path_for_ratio(d, range.min * std::pow(range.max / range.min, t)));
    }
  } else if (o.primary_position) {
    const double xmax = 2.0 * (d.primary_max_radius - d.primary_min_radius) * std::tan(d.wedge_angle);
    const BeltPath lo = belt_path_for_ratio(d, range.min), hi = belt_path_for_ratio(d, range.max);
    const double x_lo = sheave_positions(d, lo).xp, x_hi = sheave_positions(d, hi).xp;
    if (!(*o.primary_position >= x_lo - 1e-12 && *o.primary_position <= x_hi + 1e-12) || xmax <= 0) {
      bad_option("--primary-position", "outside the travel of the primary sheave",
                 std::to_string(x_lo) + " m <= value <= " + std::to_string(x_hi) + " m");
    }
    points.push_back(belt_path_for_primary_position(d, *o.primary_position));
  } else if (o.secondary_position) {
    const BeltPath lo = belt_path_for_ratio(d, range.min), hi = belt_path_for_ratio(d, range.max);
    const double x_lo = sheave_positions(d, hi).xs, x_hi = sheave_positions(d, lo).xs;
    if (!(*o.secondary_position >= x_lo - 1e-12 && *o.secondary_position <= x_hi + 1e-12)) {
      bad_option("--secondary-position", "outside the travel of the secondary sheave",
                 std::to_string(x_lo) + " m <= value <= " + std::to_string(x_hi) + " m");
    }
    points.push_back(belt_path_for_secondary_position(d, *o.secondary_position));
  } else {
    const double rg = o.ratio.value_or(sc.operation.ratio);
    if (!(rg >= range.min && rg <= range.max)) bad_option("--ratio", "outside the reachable range of this variator", range_text);
    points.push_back(belt_path_for_ratio(d, rg));
  }

  if (o.json) {
    JsonWriter j;
    j.begin_object().field("scenario", sc.source).field("ratio_min", range.min).field("ratio_max", range.max);
    if (points.size() == 1) {
      const SheavePositions s = sheave_positions(d, points[0]);
      j.field("ratio", points[0].ratio)
          .field("Rp", points[0].Rp)
          .field("Rs", points[0].Rs)
          .field("phi", points[0].phi)
          .field("wrap_primary", points[0].wrap_primary)
          .field("wrap_secondary", points[0].wrap_secondary)
          .field("xp", s.xp)
          .field("xs", s.xs)
          .field("misalignment", s.misalignment);
    } else {
      j.key("points").begin_array();
      for (const BeltPath& p : points) write_json_point(j, d, p);
      j.end_array();
    }
    j.end_object();
    std::cout << j.str();
    return 0;
  }

  std::printf("Variator geometry, scenario %s\n", sc.source.c_str());
  std::printf("  centre distance %.1f mm, belt length %.1f mm, wedge angle %.2f deg, ratio range %.4f .. %.4f\n\n",
              d.center_distance * 1e3, d.belt_length * 1e3, d.wedge_angle * 180.0 / std::numbers::pi, range.min, range.max);
  std::printf("%8s %9s %9s %8s %9s %9s %8s %8s %9s\n", "rg", "Rp[mm]", "Rs[mm]", "phi[deg]", "wrap_p", "wrap_s", "xp[mm]",
              "xs[mm]", "misal[mm]");
  for (const BeltPath& p : points) print_table_row(d, p);
  std::printf("\n(wrap angles in degrees; xp, xs: moveable-sheave travel from the smallest radius, eqs 2.3-2.4;\n"
              " misalignment: belt plane on the primary relative to the secondary, zero at rg = %.3g)\n",
              d.aligned_ratio);
  return 0;
}

}  // namespace

Command add_geometry_command(CLI::App& parent) {
  auto o = std::make_shared<GeometryOptions>();
  CLI::App* app = parent.add_subcommand("geometry", "Running radii, wrap angles, sheave positions and misalignment (thesis 2.1-2.5)");
  o->scenario.add_to(app);
  app->add_option("--ratio", o->ratio, "Geometric ratio rg = Rp/Rs (default: operation.ratio)");
  app->add_option("--primary-position", o->primary_position, "Primary moveable-sheave travel xp [m] (eq 2.3 inverted)");
  app->add_option("--secondary-position", o->secondary_position, "Secondary moveable-sheave travel xs [m] (eq 2.4 inverted)");
  app->add_option("--sweep", o->sweep, "Tabulate N ratios over the reachable range");
  app->add_flag("--json", o->json, "JSON output in SI units");
  return {app, [o] { return run_geometry(*o); }};
}

}  // namespace pushbelt
