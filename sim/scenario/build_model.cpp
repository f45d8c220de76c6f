#include "sim/scenario/build_model.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "belt/block_mesh_file.hpp"
#include "sim/core/input_error.hpp"

namespace pushbelt {
namespace {

constexpr double pi = std::numbers::pi;

std::string num(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

// Principal axes, each matched to the geometry axis it is closest to and pointing the same way,
// so the body frame reads like the block frame (the taper tilts them only slightly).
void principal_frame(BlockModel& b) {
  Eigen::SelfAdjointEigenSolver<Mat3> eig(b.mass_props.inertia);
  Mat3 axes = eig.eigenvectors();
  Vec3 moments = eig.eigenvalues();
  Mat3 sorted;
  Vec3 sorted_moments;
  std::array<bool, 3> used{false, false, false};
  for (int g = 0; g < 3; ++g) {
    int best = -1;
    for (int e = 0; e < 3; ++e) {
      if (!used[e] && (best < 0 || std::fabs(axes(g, e)) > std::fabs(axes(g, best)))) best = e;
    }
    used[best] = true;
    Vec3 axis = axes.col(best);
    if (axis(g) < 0) axis = -axis;
    sorted.col(g) = axis;
    sorted_moments(g) = moments(best);
  }
  if (sorted.determinant() < 0) sorted.col(2) = -sorted.col(2);
  b.R_gb = sorted;
  b.principal_inertia = sorted_moments;
}

BlockModel make_block(const Scenario& s) {
  BlockModel b;
  b.geom = s.belt.block;
  // With mesh contact the pieces give the contacts and the mass. Otherwise a block mesh in the
  // scenario carries the real block's mass, centre of mass and inertia (the parametric outline
  // leaves out fillets, the nose and the hole) and the contacts stay parametric.
  const bool mesh_contact = s.belt.block_contact == "mesh";
  const BlockContactFeatures f = mesh_contact ? load_block_contact(s, s.source)
                                              : parametric_contact_features(b.geom, s.contact.flank_points, s.contact.flank_rows,
                                                                            s.contact.saddle_points, b.geom.pack_center_z());
  if (mesh_contact) {
    b.geom.saddle_crown_radius = f.saddle_crown_radius;
    b.mass_props = f.mass;
    b.mass_source = s.belt.block_mesh == "parametric" ? "the reference block's convex pieces (belt.block.contact: mesh)"
                                                      : "the convex pieces of " + s.belt.block_mesh + " (belt.block.contact: mesh)";
  } else if (s.belt.block_mesh == "parametric") {
    b.mass_props = block_mass_properties(b.geom);
    b.mass_source = "parametric";
  } else {
    const BlockMeshFile file = load_block_mesh(s.belt.block_mesh, b.geom, s.source);
    b.mass_props = file.mass;
    b.mass_source = block_mesh_comparison_text(file);
  }
  b.mass = b.mass_props.mass;
  b.com_geom = b.mass_props.center_of_mass;
  principal_frame(b);
  b.running_axis = b.R_gb.transpose() * Vec3::UnitX();
  b.radial_axis = b.R_gb.transpose() * Vec3::UnitY();
  b.axial_axis = b.R_gb.transpose() * Vec3::UnitZ();

  // One row: each level's point slides along the running axis to where the flat flank meets the
  // cone (within the flank's reach along the thickness). Several rows: fixed points across the
  // thickness, so the flank resists pitch.
  b.flank_shift = s.contact.flank_rows == 1;
  const std::size_t half = f.flank.points.size() / 2;
  for (std::size_t i = 0; i < f.flank.points.size(); ++i) {
    b.flank_points.push_back(b.body_point(f.flank.points[i]));
    b.flank_side.push_back(i < half ? +1 : -1);
    b.flank_back.push_back(b.flank_shift ? f.flank_back[i] : 0.0);
    b.flank_front.push_back(b.flank_shift ? f.flank_front[i] : 0.0);
  }
  for (int i = 0; i < 4; ++i) b.front_points[i] = b.body_point(f.front[i]);
  b.back_plane_point = b.body_point(Vec3(f.back_x, 0.0, 0.0));
  b.rocking_edge.profile = f.edge_profile;
  b.rocking_edge.phi = f.edge_profile_phi;
  b.saddle_per_pack = s.contact.saddle_points;
  for (int p = 0; p < 2; ++p) {
    for (const Vec3& g : f.saddle[p]) b.saddle_points.push_back(b.body_point(g));
    b.head_points[p] = b.body_point(f.head[p]);
  }
  b.nose_point = b.body_point(Vec3(0.5 * b.geom.nose_length, b.geom.nose_y(), 0.0));
  b.hole_axis_point = b.body_point(Vec3(-b.geom.thickness, b.geom.nose_y(), 0.0));

  b.edge_height = f.front[0].y();
  const double edge_loop = s.belt.length + 2.0 * pi * b.edge_height;
  b.count = block_count(edge_loop, s.belt.play, b.geom.thickness);
  b.play = edge_loop - b.count * b.geom.thickness;
  return b;
}

}  // namespace

// Tension the rings are cut to carry: that of belt.rings.fit_clamping_force at zero torque with
// equal running radii. The radial balance of a belt element on the arc, S / R = 2 q_N sin(beta),
// integrated over the wrap alpha for the axial force F = q_N cos(beta) R alpha, gives
// S = 2 F tan(beta) / alpha, and alpha = pi on both pulleys at rg 1. The force and the ratio are
// the belt's, not the scenario's: with the operating clamping force, a run at 9,850 N had rings
// 6.2e-4 longer (3 layers) than one at 20 kN, another belt with its own free ratio and traction;
// with the operating ratio's wrap, the reference's LOW and OD belts differed by 4e-5 and 6e-5.
double ring_fit_tension(const Scenario& s) { return 2.0 * s.belt.rings.fit_clamping_force * std::tan(s.variator.wedge_angle) / pi; }

// Length of the closed polygon of `nodes` points evenly spaced along a layer's curve of `length`
// at offset h: the axial springs measure these chords, and on an arc of radius rho each chord is
// shorter than its arc by the factor (2 rho / l) sin(l / (2 rho)). A free length taken from the
// curve instead left every layer slack on the arcs by about l^2 / (24 rho^2), more than the
// pretension strain of a full pack (7e-4 against 3e-4 at MED with 90 nodes of 12 layers).
double ring_polygon_length(double length, int nodes, const BeltPath& path, double h) {
  const double l = length / nodes;
  double out = length;
  for (const auto& [R, wrap] : {std::pair{path.Rp, path.wrap_primary}, std::pair{path.Rs, path.wrap_secondary}}) {
    const double rho = R + h;
    out -= rho * wrap * (1.0 - 2.0 * rho / l * std::sin(l / (2.0 * rho)));
  }
  return out;
}

namespace {

RingModel make_ring(const Scenario& s, const BlockModel& b, const BeltPath& path) {
  RingModel r;
  const auto& in = s.belt.rings;
  r.layers = in.layers;
  r.nodes = in.node_placement == "per_block" ? b.count : in.nodes_per_layer;
  r.implicit_axial = in.axial_integration == "implicit";
  r.implicit_theta = in.implicit_theta;
  r.thickness = in.thickness;
  r.width = in.width;
  r.youngs_modulus = in.youngs_modulus;
  r.density = in.density;
  r.EA = in.youngs_modulus * in.thickness * in.width;
  r.pack_z = {b.geom.pack_center_z(), -b.geom.pack_center_z()};
  r.assembly_tension = ring_fit_tension(s);
  const double strain = r.assembly_tension / (r.packs * r.layers * r.EA);
  for (int k = 0; k < r.layers; ++k) {
    const double h = b.geom.saddle_height + (k + 0.5) * in.thickness;
    r.offset.push_back(h);
    // Each layer on its offset curve (length L + 2 pi h, nodes joined by chords) carries the same
    // strain at assembly; the fit clearance lengthens every layer over the one beneath.
    const double free = ring_polygon_length(s.belt.length + 2.0 * pi * h, r.nodes, path, h) / (1.0 + strain) + k * in.fit_clearance;
    r.free_length.push_back(free);
    r.segment_rest.push_back(free / r.nodes);
    const double m = in.density * in.thickness * in.width * free / r.nodes;
    r.node_mass.push_back(m);
    const double k_axial = r.EA / (free / r.nodes);
    r.axial_damping.push_back(2.0 * in.axial_damping_ratio * std::sqrt(k_axial * 0.5 * m));
  }
  return r;
}

PulleyModel make_pulley(const Scenario& s, const BeltPath& path, const BeltPath& aligned, int which) {
  PulleyModel p;
  const PulleySetParams& set = which == primary ? s.variator.primary : s.variator.secondary;
  const double beta = s.variator.wedge_angle;
  p.axis = which == primary ? Vec3::Zero() : Vec3(s.variator.center_distance, 0.0, 0.0);
  p.tan_beta = std::tan(beta);
  p.sin_beta = std::sin(beta);
  p.cos_beta = std::cos(beta);
  // Moveable sheaves on opposite sides (thesis fig 2.1): primary fixed on +z, secondary on -z.
  p.fixed_side = which == primary ? +1 : -1;
  p.pitch_width = s.belt.block.width;
  const double R_aligned = which == primary ? aligned.Rp : aligned.Rs;
  // Fixed face so that the belt plane is z = 0 at the aligned ratio.
  p.c_fixed = p.fixed_side * (0.5 * p.pitch_width - R_aligned * p.tan_beta);
  p.min_radius = set.min_running_radius;
  p.max_radius = set.max_running_radius;
  p.outer_radius = set.sheave_outer_radius;
  p.shaft_radius = set.shaft_radius;
  p.shaft_inertia = set.shaft_inertia;
  p.sheave_mass = set.moveable_sheave_mass;
  p.sheave_damping = set.moveable_sheave_damping;
  p.c_target = p.c_for_radius(which == primary ? path.Rp : path.Rs);

  const auto& op = s.operation;
  if (which == primary) {
    p.sheave_control = op.primary_sheave == "force" ? SheaveControl::force : SheaveControl::position;
    p.clamping_force = op.primary_clamping_force;
    p.shaft_control = op.primary_drive == "torque" ? ShaftControl::torque : ShaftControl::speed;
    p.speed_target = op.primary_speed;
    p.torque_target = op.primary_torque;
  } else {
    p.sheave_control = op.secondary_sheave == "force" ? SheaveControl::force : SheaveControl::position;
    p.clamping_force = op.secondary_clamping_force;
    p.shaft_control = op.secondary_load == "speed" ? ShaftControl::speed : ShaftControl::torque;
    p.speed_target = (1.0 - op.slip) * op.ratio * op.primary_speed;
    p.torque_target = op.primary_torque / op.ratio;  // Ts = Tp / rg for a loss-free variator
    p.shock_factor = op.shock_factor;
    p.shock_start = op.shock_start;
    p.shock_duration = op.shock_duration;
  }
  p.torque_limit = op.primary_torque_limit * (which == primary ? 1.0 : 1.0 / op.ratio);
  // PI on J d(omega)/dt: critically damped closed loop at the bandwidth.
  const double w = 2.0 * pi * op.speed_control_bandwidth;
  p.kp = 2.0 * p.shaft_inertia * w;
  p.ki = p.shaft_inertia * w * w;
  p.load_damping = op.load_damping;
  p.load_damping_time = op.load_damping_time;
  return p;
}

ContactModel make_contact(const ContactParams& c, const FrictionParams& f, const std::string& tangential, double mass_per_point) {
  ContactModel m;
  m.stiffness = c.stiffness;
  const double zeta = normal_damping_ratio(c);
  m.damping = 2.0 * zeta * std::sqrt(c.stiffness * mass_per_point);
  m.tangential_stiffness = c.tangential_stiffness;
  m.tangential_damping = 2.0 * zeta * std::sqrt(c.tangential_stiffness * mass_per_point);
  m.law = friction_law(f);
  m.spring_slider = tangential == "spring-slider";
  m.stick_relaxation_time = c.stick_relaxation_time;
  m.stick_creep_velocity = c.stick_creep_velocity;
  m.stick_creep_length = c.stick_creep_length;
  return m;
}

// Explicit stability of an undamped oscillator is omega dt < 2; damping ratio z lowers it to
// 2 (sqrt(1 + z^2) - z).
double critical_step(double omega_sq, double zeta) {
  if (!(omega_sq > 0)) return std::numeric_limits<double>::infinity();
  return 2.0 / std::sqrt(omega_sq) * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

// Stiffness a rigid block sees, as a 6 x 6 matrix on (translation, rotation) in its principal
// frame: a spring k along unit n at body point r adds k J^T J with J = [n^T, (r x n)^T].
using Mat6 = Eigen::Matrix<double, 6, 6>;
void add_spring(Mat6& K, const Vec3& r, const Vec3& n, double k) {
  Eigen::Matrix<double, 6, 1> J;
  J << n, r.cross(n);
  K += k * J * J.transpose();
}
// A contact point: its normal spring and the two tangential springs of the spring-slider.
void add_contact(Mat6& K, const Vec3& r, const Vec3& n, double kn, double kt) {
  add_spring(K, r, n, kn);
  Vec3 t1 = n.unitOrthogonal(), t2 = n.cross(t1);
  add_spring(K, r, t1, kt);
  add_spring(K, r, t2, kt);
}

// Highest natural frequency squared of the block on all its contacts, every contact closed. A
// spring to a neighbour of the same kind counts twice (in the fastest mode the neighbour moves
// the opposite way); the ring side counts twice too (its nodes are lighter than the block).
double block_omega_sq(const Model& m) {
  const BlockModel& b = m.block;
  Mat6 K = Mat6::Zero();
  const double sb = std::sin(b.geom.flank_angle), cb = std::cos(b.geom.flank_angle);
  for (std::size_t j = 0; j < b.flank_points.size(); ++j) {
    const Vec3 n = b.R_gb.transpose() * Vec3(0.0, sb, -b.flank_side[j] * cb);  // the sheave pushes along this
    add_contact(K, b.flank_points[j], n, m.block_pulley.stiffness, m.block_pulley.tangential_stiffness);
  }
  const Vec3 run = b.running_axis;
  for (const Vec3& p : b.front_points) {
    add_contact(K, p, -run, 2.0 * m.block_block.stiffness, 2.0 * m.block_block.tangential_stiffness);
    add_contact(K, p + b.back_plane_point - b.body_point(Vec3::Zero()), run, 2.0 * m.block_block.stiffness,
                2.0 * m.block_block.tangential_stiffness);
  }
  for (const Vec3& sp : b.saddle_points) {
    add_contact(K, sp, b.radial_axis, 2.0 * m.block_saddle.stiffness, 2.0 * m.block_saddle.tangential_stiffness);
  }
  for (int p = 0; p < 2; ++p) {
    add_contact(K, b.head_points[p], -b.radial_axis, 2.0 * m.block_ring.stiffness, 2.0 * m.block_ring.tangential_stiffness);
  }
  for (const Vec3& lateral : {b.radial_axis, b.axial_axis}) {
    add_spring(K, b.nose_point, lateral, 2.0 * 2.0 * m.nose.stiffness);
  }
  // Neck walls: every layer of a pack on its wall at once, halfway up the slot.
  if (m.ring_pillar_on) {
    for (double side : {+1.0, -1.0}) {
      const Vec3 wall = b.body_point(Vec3(-0.5 * b.geom.thickness, b.geom.saddle_height + 0.5 * b.geom.slot_height, side * 0.5 * b.geom.neck_width));
      add_spring(K, wall, b.axial_axis, 2.0 * m.ring.layers * m.ring_pillar.stiffness);
    }
  }
  Eigen::Matrix<double, 6, 1> inv_sqrt_mass;
  inv_sqrt_mass << Vec3::Constant(1.0 / std::sqrt(b.mass)), b.principal_inertia.cwiseSqrt().cwiseInverse();
  const Mat6 A = inv_sqrt_mass.asDiagonal() * K * inv_sqrt_mass.asDiagonal();
  return Eigen::SelfAdjointEigenSolver<Mat6>(A, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
}

void choose_time_step(const Scenario& s, Model& m) {
  const BlockModel& b = m.block;
  const RingModel& r = m.ring;
  struct Candidate {
    double dt;
    std::string what;
  };
  std::vector<Candidate> c;
  const double zeta_block = std::max({normal_damping_ratio(s.contact.block_pulley), normal_damping_ratio(s.contact.block_block),
                                      normal_damping_ratio(s.contact.block_ring), normal_damping_ratio(s.contact.nose)});
  c.push_back({critical_step(block_omega_sq(m), zeta_block), "block on its contacts (flanks, faces, saddles)"});
  // Ring node: along the layer the axial springs (4 EA/l in the fastest, alternating mode) and the
  // tangential springs of its contacts; across it the normal springs. Contacts count twice, as
  // the partner moves the opposite way in the fastest mode.
  const double blocks_per_node = double(b.count) / r.nodes;
  const double zeta_contact = std::max(normal_damping_ratio(s.contact.ring_ring), normal_damping_ratio(s.contact.block_ring));
  for (int k = 0; k < r.layers; ++k) {
    const double k_axial = r.EA / r.segment_rest[k];
    // The layer beneath and the one above (or the saddles / the heads for the end layers).
    const double below_n = k == 0 ? blocks_per_node * m.block_ring.stiffness : m.ring_ring.stiffness;
    const double below_t = k == 0 ? blocks_per_node * m.block_ring.tangential_stiffness : m.ring_ring.tangential_stiffness;
    const double above_n = k + 1 == r.layers ? blocks_per_node * m.block_ring.stiffness : m.ring_ring.stiffness;
    const double above_t = k + 1 == r.layers ? blocks_per_node * m.block_ring.tangential_stiffness : m.ring_ring.tangential_stiffness;
    // Implicit axial springs (belt/ring_axial_implicit.hpp) are stable at any step: only the
    // contacts' tangential springs remain along the layer.
    const double k_along = r.implicit_axial ? 0.0 : 4.0 * k_axial;
    const double along = k_along + 2.0 * (below_t + above_t);
    const double across = 2.0 * (below_n + above_n);
    // Along the layer the axial spring dominates, with its own damping; across, the contacts.
    const double zeta_along = (k_along * s.belt.rings.axial_damping_ratio + 2.0 * (below_t + above_t) * zeta_contact) / along;
    c.push_back({critical_step(along / r.node_mass[k], zeta_along), "ring node along its layer (axial springs, contact friction)"});
    c.push_back({critical_step(across / r.node_mass[k], zeta_contact), "ring node across its layer (layer contacts)"});
    if (m.ring_pillar_on) {
      c.push_back({critical_step(2.0 * blocks_per_node * m.ring_pillar.stiffness / r.node_mass[k], s.contact.ring_pillar.damping_ratio),
                   "ring node across the belt (neck walls)"});
    }
  }
  // Modal sheave deflection on the blocks of a full groove.
  for (int p = 0; p < 2; ++p) {
    if (std::isfinite(m.pulley[p].sheave_critical_dt)) c.push_back({m.pulley[p].sheave_critical_dt, "sheave plate modes on the blocks"});
  }
  // Moveable sheave against all blocks in its wrap.
  for (int p = 0; p < 2; ++p) {
    const double wrap = p == primary ? m.path.wrap_primary : m.path.wrap_secondary;
    const double blocks_in_wrap = b.count * wrap * (p == primary ? m.path.Rp : m.path.Rs) / s.belt.length;
    const double k = blocks_in_wrap * 0.5 * b.flank_points.size() * m.block_pulley.stiffness * m.pulley[p].cos_beta *
                     m.pulley[p].cos_beta;
    c.push_back({critical_step(k / m.pulley[p].sheave_mass, 0.0), "moveable sheave on the blocks"});
  }
  const auto best = std::min_element(c.begin(), c.end(), [](const Candidate& a, const Candidate& b) { return a.dt < b.dt; });
  for (const Candidate& x : c) {
    auto same = std::find_if(m.opt.step_limits.begin(), m.opt.step_limits.end(), [&](const auto& p) { return p.first == x.what; });
    if (same == m.opt.step_limits.end()) {
      m.opt.step_limits.emplace_back(x.what, x.dt);
    } else {
      same->second = std::min(same->second, x.dt);
    }
  }
  m.opt.critical_dt = best->dt;
  m.opt.critical_what = best->what;
  if (s.simulation.time_step) {
    if (*s.simulation.time_step > m.opt.critical_dt) {
      throw InputError(s.source, 0, "simulation.time_step",
                       num(*s.simulation.time_step) + " s exceeds the critical step " + num(m.opt.critical_dt) + " s (" +
                           m.opt.critical_what + "): the explicit integration would diverge",
                       "auto or value <= " + num(m.opt.critical_dt) + " s");
    }
    m.opt.dt = *s.simulation.time_step;
  } else {
    m.opt.dt = s.simulation.time_step_safety * m.opt.critical_dt;
  }
}

}  // namespace

Model build_model(const Scenario& s) {
  Model m;
  m.source = s.source;
  m.dims = s.variator_dims();
  m.path = belt_path_for_ratio(m.dims, s.operation.ratio);
  const BeltPath aligned = belt_path_for_ratio(m.dims, s.variator.aligned_ratio);
  m.block = make_block(s);
  // The rocking edge keeps the sharp edge's pitch length in the strands (no relative pitch) and,
  // summed over the arcs' blocks at theta = t / R on each, on the arcs at the run's ratio
  // (belt/block_geometry.hpp): so belt.play stays the play of the belt as it runs.
  {
    const double t = m.block.geom.thickness;
    const double reference = rocking_edge_reference_pitch(m.path.wrap_primary * m.path.Rp / t, t / m.path.Rp,
                                                          m.path.wrap_secondary * m.path.Rs / t, t / m.path.Rs);
    // A mesh's own rolling edge (make_block) stays; else the keys' edge, sharp or a cylinder.
    if (m.block.rocking_edge.profile.empty()) m.block.rocking_edge = rocking_edge(m.block.geom, s.belt.rocking_edge_radius, reference);
  }
  if (m.block.count < 10 || m.block.play < 0) {
    throw InputError(s.source, 0, "belt.play", "the belt cannot be assembled: " + std::to_string(m.block.count) + " blocks",
                     "0 <= value < belt.length - 10 * belt.block.thickness");
  }
  m.ring = make_ring(s, m.block, m.path);
  // A C1 spline through the ring nodes cannot follow the curvature jump where an arc meets a
  // strand: it misses the true curve by about 0.3 l^2 / (8 R) there (l the node spacing). Beyond
  // three quarters of a layer's thickness that miss crushes the contacts at assembly.
  {
    const double R = std::min(m.path.Rp, m.path.Rs);
    const double l = s.belt.length / m.ring.nodes;
    const double miss = 0.3 * l * l / (8.0 * R);
    const double allowed = 0.75 * m.ring.thickness;
    if (miss > allowed) {
      const int needed = int(std::ceil(s.belt.length / std::sqrt(allowed * 8.0 * R / 0.3)));
      throw InputError(s.source, 0, "belt.rings.nodes_per_layer",
                       std::to_string(m.ring.nodes) + " nodes are too coarse for the " + num(R * 1e3) +
                           " mm running radius: the layer's spline would miss the arc-strand junction by " + num(miss * 1e6) + " um",
                       "value >= " + std::to_string(needed) + " at this ratio");
    }
  }
  m.pulley[primary] = make_pulley(s, m.path, aligned, primary);
  m.pulley[secondary] = make_pulley(s, m.path, aligned, secondary);

  const double flank_pts = double(m.block.flank_points.size());
  const double ring_mass_per_block = m.ring.node_mass[0] * m.ring.nodes / m.block.count;
  // The scenario's flank stiffness is per level and a saddle's per saddle: split over the points
  // that sample them, so the block's total stiffness (and damping) does not depend on how many.
  ContactParams flank = s.contact.block_pulley;
  flank.stiffness /= s.contact.flank_rows;
  flank.tangential_stiffness /= s.contact.flank_rows;
  ContactParams saddle = s.contact.block_ring;
  saddle.stiffness /= m.block.saddle_per_pack;
  saddle.tangential_stiffness /= m.block.saddle_per_pack;
  m.block_pulley = make_contact(flank, s.friction.block_pulley, s.contact.tangential, m.block.mass / flank_pts);
  m.block_pulley.creep_free_running = s.contact.flank_creep_bound == "radial";
  m.block_saddle = make_contact(saddle, s.friction.block_ring, s.contact.tangential, ring_mass_per_block / m.block.saddle_per_pack);
  m.block_block = make_contact(s.contact.block_block, s.friction.block_block, s.contact.tangential, 0.5 * m.block.mass / 4.0);
  m.block_ring = make_contact(s.contact.block_ring, s.friction.block_ring, s.contact.tangential, ring_mass_per_block);
  m.ring_ring = make_contact(s.contact.ring_ring, s.friction.ring_ring, s.contact.tangential, 0.5 * m.ring.node_mass[0]);
  m.nose = make_contact(s.contact.nose, s.friction.block_block, s.contact.tangential, 0.5 * m.block.mass);
  // The layer edge slides on the neck as the layer slides on the saddle: the same lubricated steel
  // pair, so mu1's law (friction.block_ring); the damping is set on one layer's share of a block.
  m.ring_pillar = make_contact(s.contact.ring_pillar, s.friction.block_ring, s.contact.tangential,
                               ring_mass_per_block);
  m.ring_pillar_on = s.contact.ring_pillar_enabled;
  m.ring_ring_normal_from_blocks = s.contact.ring_ring_normal == "blocks";
  if (!m.block_pulley.spring_slider) {
    for (const FrictionParams* f : {&s.friction.block_pulley, &s.friction.block_ring, &s.friction.ring_ring, &s.friction.block_block}) {
      if (is_set_valued(friction_law(*f).model)) {
        throw InputError(s.source, 0, "contact.tangential",
                         "'law' needs continuous friction laws; '" + f->model + "' is set-valued at zero speed",
                         "spring-slider, or law with viscous, viscoplastic or continuous-stribeck friction");
      }
    }
  }

  m.opt.end_time = s.simulation.end_time;
  m.opt.ramp_time = s.simulation.ramp_time;
  m.opt.average_window = s.simulation.average_window;
  m.opt.steady_tolerance = s.simulation.steady_tolerance;
  m.opt.stop_at_steady_state = s.simulation.stop_at_steady_state;
  m.opt.sample_interval = s.simulation.sample_interval;
  m.opt.wrap_bins = s.simulation.wrap_bins;
  m.opt.threads = s.simulation.threads;
  m.opt.slip_target = s.operation.slip;
  m.opt.zero_load_reference = s.operation.slip_reference == "zero-load";
  m.opt.zero_load_max_time = s.operation.zero_load_max_time;
  m.opt.zero_load_tolerance = s.operation.zero_load_tolerance;
  m.opt.zero_load_second_force = s.operation.zero_load_second_force;
  m.opt.ratio = s.operation.ratio;
  m.opt.disabled = disabled_parts(s.simulation.disable, s.source);
  build_sheave_deflection(s, m);
  build_clamping_control(s, m);
  choose_time_step(s, m);
  build_warm_start(s, m);
  return m;
}

}  // namespace pushbelt
