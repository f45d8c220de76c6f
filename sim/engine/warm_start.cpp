#include "sim/engine/warm_start.hpp"

#include <algorithm>
#include <cmath>

#include "sim/engine/belt_assembly.hpp"
#include "sim/engine/measurement.hpp"
#include "sim/engine/step.hpp"

namespace pushbelt {
namespace {

// Linear interpolation of a profile's field at wrap angle theta (clamped to the profile). Where
// two segments repeat a node (a jump of the distribution), the later one's value holds past it.
double profile_at(const ArcProfile& arc, const std::vector<double>& field, double theta) {
  const std::vector<double>& th = arc.theta;
  if (th.empty()) return 0.0;
  if (theta <= th.front()) return field.front();
  if (theta >= th.back()) return field.back();
  const std::size_t j = std::size_t(std::upper_bound(th.begin(), th.end(), theta) - th.begin());
  const std::size_t i = j - 1;
  const double span = th[j] - th[i];
  if (!(span > 0)) return field[j];
  const double u = (theta - th[i]) / span;
  return field[i] + u * (field[j] - field[i]);
}

// Q below this counts as no compression: the model's open strand carries exactly zero, its
// profiles a rounding of it [N].
constexpr double no_compression = 1e-6;

// Where the loop's compression starts (an open-to-compressed sample), or -1 where it is
// compressed everywhere or nowhere.
double compression_start(const Model& m, const BeltCurve& edges) {
  const int samples = 8 * m.block.count;
  const double L = edges.length();
  auto compressed = [&](int i) { return warm_compression_at(m.warm, edges.at(L * i / samples)) > no_compression; };
  bool before = compressed(samples - 1);
  for (int i = 0; i < samples; ++i) {
    const bool now = compressed(i);
    if (now && !before) return L * i / samples;
    before = now;
  }
  return -1.0;
}

}  // namespace

double warm_secondary_face(const Model& m) { return m.pulley[secondary].c_for_radius(m.warm.path.Rs + m.warm.sink[secondary]); }

double warm_tension_at(const WarmStartModel& w, const PathPoint& p) {
  switch (p.segment) {
    case PathSegment::primary_arc: return profile_at(w.forces.primary, w.forces.primary.tension, p.wrap_angle);
    case PathSegment::lower_strand: return w.forces.tension_a;
    case PathSegment::secondary_arc: return profile_at(w.forces.secondary, w.forces.secondary.tension, p.wrap_angle);
    case PathSegment::upper_strand: return w.forces.tension_b;
  }
  return 0.0;
}

double warm_compression_at(const WarmStartModel& w, const PathPoint& p) {
  switch (p.segment) {
    case PathSegment::primary_arc: return profile_at(w.forces.primary, w.forces.primary.compression, p.wrap_angle);
    case PathSegment::lower_strand: return w.forces.compression_a;
    case PathSegment::secondary_arc: return profile_at(w.forces.secondary, w.forces.secondary.compression, p.wrap_angle);
    case PathSegment::upper_strand: return w.forces.compression_b;
  }
  return 0.0;
}

std::vector<double> block_stations(const Model& m, const BeltCurve& edges) {
  const int nb = m.block.count;
  const double L = edges.length();
  std::vector<double> s(std::size_t(nb), 0.0);
  const double start = m.warm.on ? compression_start(m, edges) : -1.0;
  if (start < 0) {
    for (int b = 0; b < nb; ++b) s[std::size_t(b)] = b * (L / nb);  // as the cold start always spaced them
    return s;
  }
  // From the start of the compression the blocks follow one another a thickness apart where they
  // are compressed and `extra` further apart where they are not; the extra that closes the loop is
  // found by bisection (the loop's end moves monotonically with it, from -play at 0).
  // Touching blocks are pressed together by the compression: sub-micrometre, but it is the force
  // that counts (without it the secondary's flanks first take the whole band tension radially,
  // P = S instead of S - Q). On an arc the neighbours touch on the two rocking-edge points, on a
  // strand with the two points above the edge as well.
  const double t = m.block.geom.thickness;
  const double k = m.block_block.stiffness;
  auto place = [&](double extra) {
    double x = start;
    for (int b = 0; b < nb; ++b) {
      s[std::size_t(b)] = std::fmod(x, L);
      const PathPoint p = edges.at(x);
      const double Q = warm_compression_at(m.warm, p);
      const bool on_arc = p.segment == PathSegment::primary_arc || p.segment == PathSegment::secondary_arc;
      x += Q > no_compression ? t - Q / ((on_arc ? 2.0 : 4.0) * k) : t + extra;
    }
    return x - start - L;
  };
  double lo = 0.0, hi = std::max(m.block.play, 0.0);
  if (place(hi) < 0) {
    // Too few open stations to take the play at the ends of their gaps: share it evenly.
    for (int b = 0; b < nb; ++b) s[std::size_t(b)] = std::fmod(start + b * L / nb, L);
    return s;
  }
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (place(mid) < 0 ? lo : hi) = mid;
  }
  place(hi);
  return s;
}

LayerStations ring_layer_stations(const Model& m, const BeltCurve& layer) {
  const int n = m.ring.nodes;
  const double L = layer.length();
  LayerStations out;
  out.s.resize(std::size_t(n));
  out.speed_factor.assign(std::size_t(n), 1.0);
  if (!m.warm.on) {
    for (int i = 0; i < n; ++i) out.s[std::size_t(i)] = i * L / n;
    return out;
  }
  // The stretch 1 + eps along the layer (up to the layer's mean strain, which the path sets), and
  // the running integral of its inverse on a grid finer than the nodes: the material coordinate.
  const double per_layer = m.ring.packs * m.ring.layers * m.ring.EA;
  auto stretch = [&](double x) { return 1.0 + (warm_tension_at(m.warm, layer.at(x)) - m.warm.band_tension) / per_layer; };
  const int grid = 16 * n;
  std::vector<double> material(std::size_t(grid) + 1, 0.0);
  double inv_prev = 1.0 / stretch(0.0);
  for (int g = 1; g <= grid; ++g) {
    const double inv_now = 1.0 / stretch(L * g / grid);
    material[std::size_t(g)] = material[std::size_t(g) - 1] + 0.5 * (inv_prev + inv_now) * L / grid;
    inv_prev = inv_now;
  }
  const double total = material.back();
  // Node i sits where the material reaches i / n of the layer's: equal material between nodes.
  // A steady flow carries as much material past every point, so the speed goes with the stretch;
  // its scale keeps the layer's time round, the integral of ds / v, at L over the mean speed.
  std::size_t g = 0;
  for (int i = 0; i < n; ++i) {
    const double target = total * i / n;
    while (g + 1 < material.size() && material[g + 1] < target) ++g;
    const double span = material[g + 1] - material[g];
    const double u = span > 0 ? (target - material[g]) / span : 0.0;
    const double x = L * (double(g) + u) / grid;
    out.s[std::size_t(i)] = x;
    out.speed_factor[std::size_t(i)] = stretch(x) * total / L;
  }
  return out;
}

AssembledForces assembled_forces(const Model& m) {
  Data d = make_data(m);
  assemble_belt(m, d);
  evaluate_forces(m, d);
  AssembledForces f;
  for (const SheaveReaction& r : d.acc.sheave) {
    if (r.pulley >= 0) f.axial[r.pulley] += m.pulley[r.pulley].moveable_side() * r.axial_moveable;
  }
  f.band_tension = band_tension(m, d);
  f.strands = strand_compression(m, d);
  return f;
}

}  // namespace pushbelt
