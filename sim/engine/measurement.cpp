#include "sim/engine/measurement.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/engine/belt_assembly.hpp"
#include "sim/engine/groove.hpp"
#include "sim/engine/stages.hpp"
#include "sim/engine/step.hpp"

namespace pushbelt {
namespace {

// The belt's axial force on a moveable sheave, positive when it pushes the sheave open.
double clamping_force(const Model& m, const Data& d, int p) {
  return m.pulley[p].moveable_side() * d.pulley[p].axial_force_moveable;
}

double relative_change(double now, double before, double floor) {
  return std::fabs(now - before) / std::max(std::fabs(before), floor);
}

}  // namespace

// Geometric ratio as a pulley-position sensor reads it: the primary running radius from the
// sheave position (the groove as wide as the block's pitch width), the rest from the belt length.
BeltPath measured_path(const Model& m, const Data& d) {
  const double Rp = m.pulley[primary].radius_for_c(d.pulley[primary].c);
  try {
    return belt_path_for_primary_radius(m.dims, Rp);
  } catch (const std::domain_error&) {
    return m.path;  // outside the geometry's range: report the held ratio
  }
}

double band_tension(const Model& m, const Data& d) {
  double tension = 0;
  for (double t : d.segment_tension) tension += t;
  return tension / m.ring.nodes;
}

StrandCompression strand_compression(const Model& m, const Data& d) {
  const BeltCurve curve = pitch_curve(m);
  StrandCompression c;
  double lower = 0, upper = 0;
  const Vec3 edge = m.block.body_point(Vec3::Zero());
  for (int b = 0; b < m.block.count; ++b) {
    const PathPoint w = curve.locate(d.blocks.pos[b] + d.block_rot[b] * edge, m.pulley[primary].outer_radius,
                                     m.pulley[secondary].outer_radius);
    double q = 0;
    for (int j = 0; j < 4; ++j) q += d.face[std::size_t(b) * 4 + j].normal_force;
    if (w.segment == PathSegment::lower_strand) {
      lower += q;
      ++c.lower_blocks;
      if (q > 0) ++c.lower_touching;
    } else if (w.segment == PathSegment::upper_strand) {
      upper += q;
      ++c.upper_blocks;
      if (q > 0) ++c.upper_touching;
    }
  }
  c.lower = c.lower_blocks ? lower / c.lower_blocks : 0.0;
  c.upper = c.upper_blocks ? upper / c.upper_blocks : 0.0;
  return c;
}

Sample measure(const Model& m, const Data& d) {
  Sample s;
  s.time = d.time;
  s.Tp = -d.pulley[primary].belt_torque;
  s.Ts = d.pulley[secondary].belt_torque;
  s.Fp = clamping_force(m, d, primary);
  s.Fs = clamping_force(m, d, secondary);
  s.omega_p = d.pulley[primary].omega;
  s.omega_s = d.pulley[secondary].omega;
  const BeltPath path = measured_path(m, d);
  s.ratio_geometric = path.ratio;
  s.ratio_zero_load = zero_load_ratio(m, d);
  s.Rs = path.Rs;
  s.Rp_sheave = m.pulley[primary].radius_for_c(d.pulley[primary].c);
  s.Rs_sheave = m.pulley[secondary].radius_for_c(d.pulley[secondary].c);
  s.power_p = s.Tp * s.omega_p;
  s.power_s = s.Ts * s.omega_s;
  derive(s, m.pulley[secondary].cos_beta);

  s.band_tension = band_tension(m, d);

  const StrandCompression strands = strand_compression(m, d);
  s.compression_lower = strands.lower;
  s.compression_upper = strands.upper;

  const Energy& e = d.energy;
  s.input_work = e.input_work;
  s.output_work = e.output_work;
  s.dissipated = e.total_dissipated();
  s.stored = kinetic_energy(m, d) + elastic_energy(m, d);
  const double residual = s.input_work - s.output_work - s.dissipated - (s.stored - e.initial_stored);
  s.energy_balance_error = s.input_work > 0 ? residual / s.input_work : 0.0;
  return s;
}

void derive(Sample& s, double cos_beta) {
  s.ratio_speed = s.omega_p != 0 ? s.omega_s / s.omega_p : 0.0;
  const double reference = slip_reference_ratio(s);
  s.slip = reference > 0 ? 1.0 - s.ratio_speed / reference : 0.0;
  const double fmin = std::min(s.Fp, s.Fs);
  s.traction = fmin > 0 ? s.Ts * cos_beta / (2.0 * fmin * s.Rs) : 0.0;
  s.psi = s.Fs > 0 ? s.Fp / s.Fs : 0.0;
  // Power flows from the primary when Tp wp > 0, from the secondary otherwise.
  s.efficiency = 0.0;
  if (s.power_p > 0 && s.power_s > 0) {
    s.efficiency = s.power_s / s.power_p;
  } else if (s.power_p < 0 && s.power_s < 0) {
    s.efficiency = s.power_p / s.power_s;
  }
}

std::array<double, averaged_count> averaged_values(const Sample& s) {
  return {s.Tp, s.Ts, s.Fp, s.Fs, s.omega_p, s.omega_s, s.ratio_geometric, s.Rs, s.power_p, s.power_s, s.band_tension,
          s.compression_lower, s.compression_upper};
}

const char* averaged_name(int i) {
  static const char* names[averaged_count] = {"Tp",      "Ts",      "Fp",           "Fs",           "omega_p",
                                              "omega_s", "ratio_geometric", "Rs", "power_p", "power_s",
                                              "band_tension", "compression_lower", "compression_upper"};
  return names[i];
}

SteadyState::SteadyState(double window, double tolerance, double earliest, double cos_beta)
    : window_(window), tolerance_(tolerance), earliest_(earliest), cos_beta_(cos_beta) {}

void SteadyState::add(const Sample& s, double clock_start) {
  last_ = s;
  const auto v = averaged_values(s);
  if (steady_) {
    for (int i = 0; i < averaged_count; ++i) steady_sum_[i] += v[i];
    ++steady_count_;
  }
  if (s.time >= window_start_ + window_ && count_ > 0) {
    std::array<double, averaged_count> mean{};
    for (int i = 0; i < averaged_count; ++i) mean[i] = sum_[i] / count_;
    recent_[windows_ % 3] = mean;
    if (windows_ >= 2) {
      // Torques, forces and speeds, each against a floor so near-zero values do not block it.
      const double floors[6] = {1.0, 1.0, 100.0, 100.0, 1.0, 1.0};
      last_change_ = 0;
      for (int i = 0; i < 6; ++i) {
        for (int a = 0; a < 3; ++a) {
          for (int b = 0; b < 3; ++b) last_change_ = std::max(last_change_, relative_change(recent_[a][i], recent_[b][i], floors[i]));
        }
      }
      if (!steady_ && last_change_ < tolerance_ && window_start_ >= earliest_ + clock_start) {
        steady_ = true;
        steady_since_ = s.time;
      }
    }
    last_mean_ = mean;
    ++windows_;
    sum_.fill(0);
    count_ = 0;
    window_start_ = s.time;
  }
  for (int i = 0; i < averaged_count; ++i) sum_[i] += v[i];
  ++count_;
}

Sample SteadyState::average() const {
  Sample out = last_;
  std::array<double, averaged_count> v{};
  if (steady_ && steady_count_ > 0) {
    for (int i = 0; i < averaged_count; ++i) v[i] = steady_sum_[i] / steady_count_;
  } else if (windows_ > 0) {
    v = last_mean_;
  } else if (count_ > 0) {
    for (int i = 0; i < averaged_count; ++i) v[i] = sum_[i] / count_;  // the window still open
  } else {
    v = averaged_values(last_);
  }
  double* fields[averaged_count] = {&out.Tp,      &out.Ts, &out.Fp,      &out.Fs,           &out.omega_p,
                                    &out.omega_s, &out.ratio_geometric, &out.Rs, &out.power_p, &out.power_s,
                                    &out.band_tension, &out.compression_lower, &out.compression_upper};
  for (int i = 0; i < averaged_count; ++i) *fields[i] = v[i];
  derive(out, cos_beta_);
  return out;
}

std::vector<BlockRecord> block_records(const Model& m, const Data& d) {
  const int nb = m.block.count;
  const std::size_t np = m.block.flank_points.size();
  const BeltCurve curve = pitch_curve(m);
  const Vec3 edge = m.block.body_point(Vec3::Zero());
  std::vector<BlockRecord> out(nb);
  for (int b = 0; b < nb; ++b) {
    BlockRecord& r = out[b];
    const Mat3& R = d.block_rot[b];
    r.rocking_edge = d.blocks.pos[b] + R * edge;
    r.where = curve.locate(r.rocking_edge, m.pulley[primary].outer_radius, m.pulley[secondary].outer_radius);
    if (r.where.segment == PathSegment::primary_arc || r.where.segment == PathSegment::secondary_arc) {
      const Vec3& axis = m.pulley[r.where.segment == PathSegment::primary_arc ? primary : secondary].axis;
      r.radial_position = std::hypot(r.rocking_edge.x() - axis.x(), r.rocking_edge.y() - axis.y());
    }
    for (int j = 0; j < 4; ++j) r.compression += d.face[std::size_t(b) * 4 + j].normal_force;
    if (r.compression == 0) {
      const int a = (b + 1) % nb;
      const Vec3 plane = d.blocks.pos[a] + d.block_rot[a] * m.block.back_plane_point;
      r.gap = std::max(0.0, (plane - r.rocking_edge).dot(d.block_rot[a] * m.block.running_axis));
    }
    const Vec3 run = R * m.block.running_axis, up = R * m.block.radial_axis;
    // The rocking edge's own speed (centre of mass plus omega x offset): on the arcs the centre of
    // mass, off the edge, runs faster than the stack it moves with.
    const Vec3 omega = R * d.blocks.omega_body[b];
    r.running_speed = (d.blocks.vel[b] + omega.cross(r.rocking_edge - d.blocks.pos[b])).dot(run);
    int active = 0;
    for (std::size_t j = 0; j < np; ++j) {
      const ContactPoint& c = d.flank[b * np + j];
      if (!c.active) continue;
      ++active;
      r.flank_normal_force += c.normal_force;
      r.friction_tangential += c.friction.dot(run);
      r.friction_radial += c.friction.dot(up);
      r.slip_speed += c.slip_speed;
    }
    if (active) r.slip_speed /= active;
    r.sliding_angle = sliding_angle(r.friction_tangential, r.friction_radial);
  }
  return out;
}

Distributions::Distributions(const Model& m) : bins_per_segment_(m.opt.wrap_bins) {
  bins_.resize(4 * std::size_t(bins_per_segment_));
  for (Bin& b : bins_) b.layer_tension.assign(2 * m.ring.layers, 0.0);  // sum and count per layer
  const BeltCurve curve = pitch_curve(m);
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    const PathSegment seg = PathSegment(i / bins_per_segment_);
    const double f = (i % bins_per_segment_ + 0.5) / bins_per_segment_;
    const Vec3 at = curve.at(curve.segment_start(seg) + f * curve.segment_length(seg)).position;
    const Vec3& axis = m.pulley[seg == PathSegment::secondary_arc ? secondary : primary].axis;
    const double r = std::hypot(at.x() - axis.x(), at.y() - axis.y());
    bin_cos_.push_back((at.x() - axis.x()) / r);
    bin_sin_.push_back((at.y() - axis.y()) / r);
  }
}

int Distributions::bin_of(const Model& m, const PathPoint& p) const {
  const BeltCurve curve = pitch_curve(m);
  const int seg = int(p.segment);
  const double f = (p.s - curve.segment_start(p.segment)) / curve.segment_length(p.segment);
  const int bin = std::clamp(int(f * bins_per_segment_), 0, bins_per_segment_ - 1);
  return seg * bins_per_segment_ + bin;
}

void Distributions::add(const Model& m, const Data& d) {
  for (const BlockRecord& r : block_records(m, d)) {
    Bin& b = bins_[bin_of(m, r.where)];
    b.count += 1;
    b.compression += r.compression;
    b.flank_normal_force += r.flank_normal_force;
    b.friction_tangential += r.friction_tangential;
    b.friction_radial += r.friction_radial;
    b.radial_position += r.radial_position;
    b.gap += r.gap;
    b.slip_speed += r.slip_speed;
    b.running_speed += r.running_speed;
  }
  // The groove along each wrap at the running radius the sheave position gives.
  for (int p = 0; p < 2; ++p) {
    const PathSegment seg = p == primary ? PathSegment::primary_arc : PathSegment::secondary_arc;
    const double R = m.pulley[p].radius_for_c(d.pulley[p].c);
    for (int i = 0; i < bins_per_segment_; ++i) {
      const std::size_t k = std::size_t(seg) * bins_per_segment_ + i;
      const GrooveSample g = groove_at(m, d, p, R, bin_cos_[k], bin_sin_[k]);
      bins_[k].groove_width += g.width;
      bins_[k].deflection_fixed += g.deflection_fixed;
      bins_[k].deflection_moveable += g.deflection_moveable;
    }
  }
  const BeltCurve curve = pitch_curve(m);
  const int n = m.ring.nodes;
  for (int l = 0; l < m.ring.layer_count(); ++l) {
    const int k = l % m.ring.layers;
    for (int i = 0; i < n; ++i) {
      const std::size_t idx = std::size_t(l) * n + i;
      const Vec3 mid = 0.5 * (d.rings.pos[idx] + d.rings.pos[std::size_t(l) * n + (i + 1) % n]);
      Bin& b = bins_[bin_of(m, curve.locate(mid, m.pulley[primary].outer_radius, m.pulley[secondary].outer_radius))];
      b.layer_tension[2 * k] += d.segment_tension[idx];
      b.layer_tension[2 * k + 1] += 1;
    }
  }
  ++samples_;
}

std::string Distributions::csv(const Model& m) const {
  std::ostringstream out;
  out.precision(10);
  out << "segment,bin,coordinate,s,block_samples,compression,flank_normal_force,friction_tangential,friction_radial,"
         "radial_position,gap,slip_speed,sliding_angle,running_speed,groove_width,deflection_fixed,deflection_moveable,band_tension";
  for (int k = 0; k < m.ring.layers; ++k) out << ",tension_layer_" << k;
  out << "\n";
  const BeltCurve curve = pitch_curve(m);
  for (int seg = 0; seg < 4; ++seg) {
    const PathSegment ps = PathSegment(seg);
    const bool arc = ps == PathSegment::primary_arc || ps == PathSegment::secondary_arc;
    const double wrap = ps == PathSegment::primary_arc ? m.path.wrap_primary : m.path.wrap_secondary;
    for (int i = 0; i < bins_per_segment_; ++i) {
      const Bin& b = bins_[std::size_t(seg) * bins_per_segment_ + i];
      const double f = (i + 0.5) / bins_per_segment_;
      const double coordinate = arc ? f * wrap : f * curve.segment_length(ps);
      const double s = curve.segment_start(ps) + f * curve.segment_length(ps);
      const double c = b.count > 0 ? b.count : 1.0;
      out << path_segment_name(ps) << "," << i << "," << coordinate << "," << s << "," << b.count << "," << b.compression / c << ","
          << b.flank_normal_force / c << "," << b.friction_tangential / c << "," << b.friction_radial / c << ","
          << b.radial_position / c << "," << b.gap / c << "," << b.slip_speed / c << ","
          << sliding_angle(b.friction_tangential / c, b.friction_radial / c) << "," << b.running_speed / c;
      const double ns = samples_ > 0 ? samples_ : 1.0;
      out << "," << b.groove_width / ns << "," << b.deflection_fixed / ns << "," << b.deflection_moveable / ns;
      double band = 0;
      std::ostringstream layers;
      layers.precision(10);
      for (int k = 0; k < m.ring.layers; ++k) {
        const double count = b.layer_tension[2 * k + 1];
        const double t = count > 0 ? b.layer_tension[2 * k] / count : 0.0;
        band += 2.0 * t;  // both packs
        layers << "," << t;
      }
      out << "," << band << layers.str() << "\n";
    }
  }
  return out.str();
}

}  // namespace pushbelt
