#include "sim/run/wear_maps.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pushbelt {
namespace {

constexpr double two_pi = 2 * std::numbers::pi;

double angle_about(const PulleyModel& p, const Vec3& x) {
  const double a = std::atan2(x.y() - p.axis.y(), x.x() - p.axis.x());
  return a < 0 ? a + two_pi : a;
}

}  // namespace

WearMaps::WearMaps(const Model& m) {
  const BlockGeometry& g = m.block.geom;
  // The flanks reach from below the rocking edge (bottom_y < 0) to the saddles.
  r_lo_ = std::max(0.0, std::min(m.pulley[0].min_radius, m.pulley[1].min_radius) + g.bottom_y() - 2e-3);
  r_hi_ = std::max(m.pulley[0].outer_radius, m.pulley[1].outer_radius);
  if (!(r_hi_ > r_lo_)) r_hi_ = r_lo_ + 0.1;
  cos_beta_ = m.pulley[0].cos_beta;
  points_ = int(m.block.flank_points.size());
  const int per_side = std::max(1, points_ / 2);
  flank_point_area_ = g.flank_height / std::max(1e-9, std::cos(g.flank_angle)) * g.thickness / per_side;
  const std::size_t cells = std::size_t(radial_bins) * angle_bins;
  sheave_power_.assign(4, std::vector<double>(cells, 0.0));
  sheave_work_ = sheave_normal_ = sheave_power_;
  flank_power_.assign(std::size_t(2 * points_), 0.0);
  flank_work_ = flank_normal_ = flank_power_;
  block_samples_.assign(2, 0.0);
  passes_in_window_.assign(2, 0.0);
  last_work_.assign(std::size_t(m.block.count) * points_, 0.0);
  pass_count_.assign(std::size_t(m.block.count), 0);
  open_.assign(std::size_t(m.block.count), BlockPass{});
  for (BlockPass& p : open_) p.pulley = -1;
  pass_last_work_.assign(std::size_t(m.block.count), 0.0);
}

int WearMaps::cell(const Model& m, int pulley, const Vec3& x) const {
  const PulleyModel& p = m.pulley[pulley];
  const double r = std::hypot(x.x() - p.axis.x(), x.y() - p.axis.y());
  if (!(r >= r_lo_ && r < r_hi_)) return -1;
  const int ri = std::min(radial_bins - 1, int((r - r_lo_) / (r_hi_ - r_lo_) * radial_bins));
  const int ai = std::min(angle_bins - 1, int(angle_about(p, x) / two_pi * angle_bins));
  return ri * angle_bins + ai;
}

namespace {

// A block's flank contacts at one instant: both flanks' normal force, the mean slip speed of its
// closed points, the friction power, and its counters' friction work.
struct FlankState {
  double force = 0, slip = 0, power = 0, work = 0;
  int closed = 0;
};

FlankState flank_state(const Data& d, int b, int np) {
  FlankState f;
  const ContactPoint* cps = &d.flank[std::size_t(b) * np];
  for (int j = 0; j < np; ++j) {
    f.work += cps[j].friction_work;
    if (!(cps[j].normal_force > 0)) continue;
    f.force += cps[j].normal_force;
    f.slip += cps[j].slip_speed;
    f.power += cps[j].friction_power;
    ++f.closed;
  }
  if (f.closed > 0) f.slip /= f.closed;
  return f;
}

}  // namespace

void WearMaps::track_passes(const Model& m, const Data& d, std::vector<BlockPass>& passes) {
  for (int b = 0; b < m.block.count; ++b) {
    const FlankState f = flank_state(d, b, points_);
    const int on = f.closed > 0 ? d.block_pulley[std::size_t(b)] : -1;
    BlockPass& open = open_[std::size_t(b)];
    if (open.pulley >= 0) open.friction_work += f.work - pass_last_work_[std::size_t(b)];
    pass_last_work_[std::size_t(b)] = f.work;
    // A block leaving its groove (or crossing to the other) ends its pass.
    if (open.pulley >= 0 && open.pulley != on) {
      open.exit_time = d.time;
      passes.push_back(open);
      open = BlockPass{};
      open.pulley = -1;
    }
    if (on < 0) continue;
    if (open.pulley < 0) {
      open.block = b;
      open.pulley = on;
      open.pass = pass_count_[std::size_t(b)]++;
      open.entry_time = d.time;
    }
    if (f.force > open.peak_normal_force) {
      open.peak_normal_force = f.force;
      open.slip_at_peak_force = f.slip;
    }
    if (f.slip > open.peak_slip_speed) {
      open.peak_slip_speed = f.slip;
      open.force_at_peak_slip = f.force;
    }
  }
}

void WearMaps::fv_samples(const Model& m, const Data& d, std::vector<FvSample>& samples) const {
  for (int b = 0; b < m.block.count; ++b) {
    const FlankState f = flank_state(d, b, points_);
    const int on = f.closed > 0 ? d.block_pulley[std::size_t(b)] : -1;
    if (on < 0) continue;
    const BlockPass& open = open_[std::size_t(b)];
    FvSample s;
    s.time = d.time;
    s.block = b;
    s.pulley = on;
    s.pass = open.pulley == on ? open.pass : pass_count_[std::size_t(b)];
    s.angle = angle_about(m.pulley[on], d.blocks.pos[b]);
    s.normal_force = f.force;
    s.slip_speed = f.slip;
    s.friction_power = f.power;
    samples.push_back(s);
  }
}

void WearMaps::add(const Model& m, const Data& d) {
  const int np = points_;
  if (!started_) {
    // The window's work starts here: each counter's value now is its zero.
    for (std::size_t i = 0; i < last_work_.size(); ++i) last_work_[i] = d.flank[i].friction_work;
    started_ = true;
    window_start_ = window_end_ = d.time;
    return;
  }
  ++samples_;
  window_end_ = d.time;
  std::array<double, 2> entering{0, 0};
  for (int b = 0; b < m.block.count; ++b) {
    const int pi = d.block_pulley[std::size_t(b)];
    bool in_groove = false;
    for (int j = 0; j < np; ++j) {
      const std::size_t i = std::size_t(b) * np + j;
      const ContactPoint& cp = d.flank[i];
      const double work = cp.friction_work - last_work_[i];
      last_work_[i] = cp.friction_work;
      if (pi < 0 || (!cp.active && work == 0)) continue;
      in_groove = in_groove || cp.active;
      const std::size_t fj = std::size_t(pi * np + j);
      flank_power_[fj] += cp.friction_power;
      flank_work_[fj] += work;
      flank_normal_[fj] += cp.normal_force;
      // Where on the sheave: the point's position when it was last recorded.
      const Vec3 side_normal = d.block_rot[b] * (m.block.flank_side[j] > 0 ? m.block.axial_axis : Vec3(-m.block.axial_axis));
      const int face = face_index(pi, side_normal.z() > 0 ? +1 : -1);
      const Vec3 x = d.blocks.pos[b] + d.block_rot[b] * m.block.flank_points[j];
      const int c = cell(m, pi, x);
      if (c < 0) continue;
      sheave_power_[face][c] += cp.friction_power;
      sheave_work_[face][c] += work;
      sheave_normal_[face][c] += cp.normal_force;
    }
    if (in_groove && pi >= 0) block_samples_[pi] += 1;
    // A pass is counted when it starts inside the window.
    const BlockPass& open = open_[std::size_t(b)];
    if (open.pulley >= 0 && open.entry_time == d.time) entering[open.pulley] += 1;
  }
  for (int p = 0; p < 2; ++p) passes_in_window_[p] += entering[p];
}

std::vector<double> WearMaps::radial_edges() const {
  std::vector<double> e(radial_bins + 1);
  for (int i = 0; i <= radial_bins; ++i) e[i] = r_lo_ + (r_hi_ - r_lo_) * i / radial_bins;
  return e;
}

std::vector<double> WearMaps::angle_edges() const {
  std::vector<double> e(angle_bins + 1);
  for (int i = 0; i <= angle_bins; ++i) e[i] = two_pi * i / angle_bins;
  return e;
}

// Sums over cells divided by each cell's area on the cone face (r dr dtheta / cos beta) and `per`.
std::vector<double> WearMaps::per_area(const std::vector<double>& sums, double per) const {
  std::vector<double> out(sums.size(), 0.0);
  const double dr = (r_hi_ - r_lo_) / radial_bins, da = two_pi / angle_bins;
  for (int ri = 0; ri < radial_bins; ++ri) {
    const double area = (r_lo_ + (ri + 0.5) * dr) * dr * da / cos_beta_;
    for (int ai = 0; ai < angle_bins; ++ai) {
      const std::size_t c = std::size_t(ri) * angle_bins + ai;
      out[c] = per > 0 ? sums[c] / (area * per) : 0.0;
    }
  }
  return out;
}

std::vector<double> WearMaps::sheave_power_density(int face) const { return per_area(sheave_power_[face], samples_); }
std::vector<double> WearMaps::sheave_work_density(int face) const { return per_area(sheave_work_[face], 1.0); }
std::vector<double> WearMaps::sheave_pressure(int face) const { return per_area(sheave_normal_[face], samples_); }

std::vector<double> WearMaps::flank_heights(const Model& m) const {
  std::vector<double> h(std::size_t(2 * points_));
  for (int p = 0; p < 2; ++p) {
    for (int j = 0; j < points_; ++j) {
      const Vec3 g = m.block.R_gb * m.block.flank_points[j] + m.block.com_geom;
      h[std::size_t(p * points_ + j)] = g.y();
    }
  }
  return h;
}

// Per pulley and flank point: a sum over the window divided by that pulley's count (blocks in the
// groove, or passes) times `scale`; 0 where the count is.
std::vector<double> WearMaps::per_pulley(const std::vector<double>& sums, const std::vector<double>& counts, double scale) const {
  std::vector<double> out(sums.size(), 0.0);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double n = counts[i / std::size_t(points_)];
    out[i] = n > 0 ? sums[i] / (n * scale) : 0.0;
  }
  return out;
}

std::vector<double> WearMaps::flank_power_density() const { return per_pulley(flank_power_, block_samples_, flank_point_area_); }
std::vector<double> WearMaps::flank_work_per_pass() const { return per_pulley(flank_work_, passes_in_window_, 1.0); }
std::vector<double> WearMaps::flank_normal_force() const { return per_pulley(flank_normal_, block_samples_, 1.0); }

}  // namespace pushbelt
