// The warm start (simulation.warm_start: reduced): the state a run is assembled in, from the
// reduced pushbelt model at the run's operating point (WarmStartModel in sim/engine/model.hpp).
//
// What sets the slow part of a cold start. The rings are cut to carry the tension of
// belt.rings.fit_clamping_force at zero torque and rg 1 (ring_fit_tension); a point at another
// ratio, torque or force needs another tension, and the rings only get it when the running radii
// move. With the primary held in place, the secondary's radius moves, and on rigid sheaves only
// the flanks' bounded radial creep lets its blocks slide in the groove: at LOW and tau 0.5 the
// reference (stick creep 3e-5 s, 20 um across the running direction) moves Rs out by 87 um over
// 0.3 s while the band tension rises from 2,320 N to 3,190 N, and Psi follows it.
//
// So the radii are solved for here: the primary's rocking edges sit as deep in its groove as the
// model's primary clamping force (Psi Fs) presses them (the sheave stays at the operating ratio's
// position), the secondary's radius is the one at which the assembled ring layers carry the
// model's band tension averaged along the loop, and the secondary sheave closes onto that radius
// until its flanks carry Fs. The three are solved on the assembled state's own forces
// (assembled_forces), from first guesses of the wedge and the rings' polygon.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "pulleys/root_finding.hpp"
#include "sim/core/input_error.hpp"
#include "sim/core/number_text.hpp"
#include "sim/engine/belt_assembly.hpp"
#include "sim/engine/stages.hpp"
#include "sim/engine/warm_start.hpp"
#include "sim/scenario/build_model.hpp"
#include "sim/scenario/reduced_scenario.hpp"

namespace pushbelt {
namespace {

// A path of two running radii at the centre distance (eq 2.1's geometry without its length).
BeltPath path_of_radii(double center_distance, double Rp, double Rs) {
  BeltPath p;
  p.Rp = Rp;
  p.Rs = Rs;
  p.ratio = Rp / Rs;
  p.phi = std::asin((Rp - Rs) / center_distance);
  p.wrap_primary = std::numbers::pi + 2.0 * p.phi;
  p.wrap_secondary = std::numbers::pi - 2.0 * p.phi;
  return p;
}

// Tension of every ring layer of both packs together on a path [N]: each layer's chords against
// its free length; a slack layer carries nothing, or, with `slack_pushes`, its negative strain
// counts too (for a slope that a slack start can follow to the stretched rings).
double ring_tension_on(const Model& m, const BeltPath& path, bool slack_pushes = false) {
  const double pitch = belt_length_of(m.dims.center_distance, path.Rp, path.Rs, path.phi);
  double total = 0;
  for (int k = 0; k < m.ring.layers; ++k) {
    const double h = m.ring.offset[k];
    const double strain = ring_polygon_length(pitch + 2.0 * std::numbers::pi * h, m.ring.nodes, path, h) / m.ring.free_length[k] - 1.0;
    total += m.ring.packs * m.ring.EA * (slack_pushes ? strain : std::max(0.0, strain));
  }
  return total;
}

// d(tension)/d(Rs) of the rings on a path, the primary radius held, as if no layer were slack [N/m].
double ring_stretch_slope(const Model& m, const BeltPath& path) {
  const double h = 1e-7, a = m.dims.center_distance;
  return (ring_tension_on(m, path_of_radii(a, path.Rp, path.Rs + h), true) -
          ring_tension_on(m, path_of_radii(a, path.Rp, path.Rs - h), true)) / (2.0 * h);
}

// The model's band tension averaged along the pitch loop [N]: both arcs by their profiles, the
// strands at their constant values.
double loop_mean_tension(const VariatorForces& f, const BeltPath& path, double center_distance) {
  const double strand = center_distance * std::cos(path.phi);
  const double on_primary = arc_integral(f.primary, f.primary.tension) * f.primary.radius;
  const double on_secondary = arc_integral(f.secondary, f.secondary.tension) * f.secondary.radius;
  const double length = f.primary.radius * f.primary.wrap + f.secondary.radius * f.secondary.wrap + 2.0 * strand;
  return (on_primary + on_secondary + (f.tension_a + f.tension_b) * strand) / length;
}

// Mean normal penetration of one flank point on a pulley [m]: the wrap's normal force per flank
// over the blocks in the wrap, split over the flank's points as the assembly splits it (linear
// penalty law).
double mean_flank_penetration(const Model& m, const ArcProfile& arc, double pitch_length) {
  const double per_flank = arc_integral(arc, arc.normal);
  const double blocks_in_wrap = m.block.count * arc.radius * arc.wrap / pitch_length;
  const double per_point = 2.0 * per_flank / blocks_in_wrap / double(m.block.flank_points.size());
  return per_point / m.block_pulley.stiffness;
}

// Deformable sheaves: the faces' static answer to the loads of the belt as assembled now, the
// blocks held where they are, by the run's own relaxation (pulleys/sheave_deflection.hpp) taken on
// the whole compliance (a modal face's fundamental modes then set at their static amplitudes),
// from the faces of the last correction, until no deflection moves by more than 1e-5 of the
// largest in a step (on the reference's plates at MED about 2,100 steps from flat, a few dozen
// once near). The belt then sits deeper in a deflected groove (140 um at MED, 20 kN), which the
// next correction of the sinks sees.
void deflect_sheaves(Model& m) {
  std::array<SheaveDeflectionModel, 4> modal_models;
  for (int face = 0; face < 4; ++face) {
    PulleyModel& pm = m.pulley[face / 2];
    if (!pm.deformable) continue;
    SheaveDeflectionModel& dm = pm.face_deflection[face % 2];
    modal_models[face] = dm;
    dm.response = SheaveResponse::quasi_static;
    dm.relaxation = dm.static_relaxation;
  }
  Data d = make_data(m);
  assemble_belt(m, d);
  constexpr int max_steps = 4000;
  constexpr double settled = 1e-5;  // largest change of a deflection per step, of the largest deflection
  for (int step = 0; step < max_steps; ++step) {
    std::array<std::vector<double>, 4> before;
    for (int face = 0; face < 4; ++face) before[face] = d.sheave_face[face].field.table;
    stage_clear(m, d);
    stage_block_sheave(m, d);
    stage_sheave_loads(m, d);
    // The deflections w only: each node's first `terms` numbers (its slopes and rates follow).
    double change = 0, largest = 0;
    for (int face = 0; face < 4; ++face) {
      const SheaveField& f = d.sheave_face[face].field;
      for (int i = 0; i < f.nodes; ++i) {
        for (int h = 0; h < f.terms; ++h) {
          const std::size_t at = std::size_t(i) * 3 * f.terms + h;
          change = std::max(change, std::fabs(f.table[at] - before[face][at]));
          largest = std::max(largest, std::fabs(f.table[at]));
        }
      }
    }
    if (change <= settled * largest) break;
  }
  for (int face = 0; face < 4; ++face) {
    PulleyModel& pm = m.pulley[face / 2];
    if (!pm.deformable) continue;
    pm.face_deflection[face % 2] = std::move(modal_models[face]);
    settle_modes(pm.face_deflection[face % 2], d.sheave_face[face], m.opt.dt);
    m.warm.sheave_face[face] = d.sheave_face[face];
  }
  m.warm.sheaves_deflected = true;
}

// The primary torque the point is loaded with, and the secondary force the assembly starts at.
struct WarmPoint {
  double Tp = 0, Fs = 0;
};
WarmPoint warm_point(const Scenario& s, const Model& m) {
  const auto& op = s.operation;
  const std::string key = "simulation.warm_start";
  if (op.secondary_sheave != "force") {
    throw InputError(s.source, 0, key, "'reduced' needs the secondary's clamping force, and operation.secondary_sheave is '" +
                                           op.secondary_sheave + "'",
                     "none, or operation.secondary_sheave: force");
  }
  if (op.primary_sheave != "position") {
    throw InputError(s.source, 0, key, "'reduced' starts at the held ratio's Psi, and operation.primary_sheave is '" + op.primary_sheave + "'",
                     "none, or operation.primary_sheave: position");
  }
  if (op.primary_drive != "torque" && op.secondary_load != "torque") {
    throw InputError(s.source, 0, key, "'reduced' needs the load torque, and both shafts are speed-held (a held slip)",
                     "none, or operation.secondary_load: torque (or operation.primary_drive: torque)");
  }
  WarmPoint p;
  // A zero-load phase measures rs0 at zero torque first; the assembly is its state.
  p.Tp = m.opt.zero_load_reference ? 0.0 : op.primary_torque;
  p.Fs = m.opt.zero_load_reference && m.opt.zero_load_second_force > 0 ? m.opt.zero_load_second_force : op.secondary_clamping_force;
  return p;
}

}  // namespace

void build_warm_start(const Scenario& s, Model& m) {
  m.warm = WarmStartModel{};
  if (s.simulation.warm_start == "none") return;
  const WarmPoint point = warm_point(s, m);
  const PushbeltModel model(pushbelt_params(s, m.opt.ratio), m.opt.ratio);
  std::optional<VariatorForces> forces = model.solve(point.Tp, point.Fs);
  if (!forces) {
    const int direction = point.Tp >= 0 ? 1 : -1;
    throw InputError(s.source, 0, "operation.primary_torque",
                     short_number(point.Tp) + " N m is beyond the pushbelt model's capacity at " + short_number(point.Fs) +
                         " N, so simulation.warm_start: reduced has no state to start from",
                     "|value| < " + short_number(model.torque_capacity(point.Fs, direction)) + " N m, or simulation.warm_start: none");
  }
  WarmStartModel& w = m.warm;
  w.on = true;
  w.forces = std::move(*forces);
  const double pitch_length = belt_length_of(m.dims.center_distance, m.path.Rp, m.path.Rs, m.path.phi);
  w.band_tension = loop_mean_tension(w.forces, m.path, m.dims.center_distance);
  // First guesses: every flank point pressed in alike, the rings' chords of an evenly spaced
  // planar polygon. A flank pressed in by d sits d / sin(beta) deeper in the groove (the cone's
  // axial closure d / cos(beta) per side over its slope tan(beta)).
  const double sin_beta = m.pulley[primary].sin_beta;
  double sink[2] = {mean_flank_penetration(m, w.forces.primary, pitch_length) / sin_beta,
                    mean_flank_penetration(m, w.forces.secondary, pitch_length) / sin_beta};
  const double a = m.dims.center_distance;
  std::string why;
  const std::optional<PlaySlipPoint> slip =
      play_slip(play_slip_params(s), m.path, a, s.variator.wedge_angle, w.forces, &why);
  if (!slip) {
    throw InputError(s.source, 0, "operation.primary_torque",
                     "the play-slip model has no slip to start the secondary at for simulation.warm_start: reduced (" + why + ")",
                     "a torque in micro-slip, or simulation.warm_start: none");
  }
  w.slip = slip->slip;
  auto excess = [&](double Rs) { return ring_tension_on(m, path_of_radii(a, m.path.Rp - sink[primary], Rs)) - w.band_tension; };
  // The rings' strain is a few 1e-4: the radius that stretches them lies within a millimetre.
  const std::optional<double> Rs0 = find_root(excess, m.path.Rs - 2e-3, m.path.Rs + 2e-3);
  if (!Rs0) {
    throw InputError(s.source, 0, "simulation.warm_start",
                     "no secondary radius within 2 mm of the rigid path's lets the rings carry the pushbelt model's band tension of " +
                         short_number(w.band_tension) + " N",
                     "none, or belt.rings.fit_clamping_force near the operating point's clamping force");
  }
  double Rs = *Rs0;

  // Then the element level's own forces of the assembled state decide: the flank rows across the
  // thickness do not touch alike (a flat flank on the cone: at the reference's 54 mm radius the
  // rear rows stand 0.1-0.4 um off when the front one touches), blocks at the arc's ends carry a
  // part, and the strands' misalignment and the chords across the arc-strand junctions stretch
  // the rings a little more than the planar polygon does. Each unknown has its own force: the
  // primary's sink its axial force, the secondary's its own (each corrected by a secant), the
  // secondary radius the rings' tension (by Newton on the rings' geometric stretch); the rings do
  // not press the blocks before the first step, so the three converge together.
  const double target[3] = {w.forces.Fp, w.forces.Fs, w.band_tension};
  double x[3] = {sink[primary], sink[secondary], Rs};
  double x_prev[3] = {0, 0, 0}, r_prev[3] = {0, 0, 0};
  double residual[3] = {0, 0, 0};
  auto apply = [&](const double* v) {
    w.sink[primary] = v[0];
    w.sink[secondary] = v[1];
    w.path = path_of_radii(a, m.path.Rp - v[0], v[2]);
  };
  constexpr int max_iterations = 12;
  constexpr double tolerance = 1e-3;
  bool converged = false;
  const bool deformable = (m.pulley[primary].deformable || m.pulley[secondary].deformable) && m.opt.on(Part::sheave_deflection);
  for (int it = 0; it < max_iterations && !converged; ++it) {
    apply(x);
    if (deformable) deflect_sheaves(m);
    const AssembledForces f = assembled_forces(m);
    const double measured[3] = {f.axial[primary], f.axial[secondary], f.band_tension};
    converged = true;
    for (int i = 0; i < 3; ++i) {
      residual[i] = measured[i] - target[i];
      if (std::fabs(residual[i]) > tolerance * std::fabs(target[i])) converged = false;
    }
    if (converged) break;
    for (int i = 0; i < 3; ++i) {
      double slope;
      if (i == 2) {
        // The rings' tension moves with the primary's sink as much as with Rs: a secant would
        // take that for its own slope. Their stretch per Rs is geometry, and nearly linear.
        slope = ring_stretch_slope(m, w.path);
      } else if (it == 0 || x[i] == x_prev[i] || residual[i] == r_prev[i]) {
        // First step: the forces' proportion to the sink.
        slope = measured[i] / x[i];
      } else {
        slope = (residual[i] - r_prev[i]) / (x[i] - x_prev[i]);
      }
      x_prev[i] = x[i];
      r_prev[i] = residual[i];
      if (slope > 0) x[i] -= residual[i] / slope;
    }
  }
  if (!converged) {
    throw InputError(s.source, 0, "simulation.warm_start",
                     "the assembly does not reach the pushbelt model's forces within " + std::to_string(max_iterations) +
                         " corrections (left: Fp " + short_number(residual[0]) + " N, Fs " + short_number(residual[1]) + " N, band tension " +
                         short_number(residual[2]) + " N)",
                     "none");
  }
  w.assembled_Fp = target[0] + residual[0];
  w.assembled_Fs = target[1] + residual[1];
  w.assembled_band_tension = target[2] + residual[2];

}

}  // namespace pushbelt
