// What wear studies read off a run (results.h5's /wear, docs/outputs.md):
//   - each sheave face's friction power density mu p v_s, friction work and contact pressure over
//     (r, theta), theta fixed in space about the pulley axis from the world x axis, averaged over
//     the run's averaging window;
//   - the same on the block flank over its height, per pulley and flank point (the points are the
//     flank's contact levels: each stands for its share of the flank's area);
//   - the F-v diagram of thesis fig 5.4: one row per finished pass of a block through a pulley
//     with its peaks of flank normal force and absolute slip speed (every pass of the run), and
//     at every history record every block in a groove with its normal force and slip speed.
// The maps take the friction energy from each contact point's counter (ContactPoint::friction_work),
// so their work is the dissipation of the window exactly; power and pressure are sample means.
#pragma once

#include <string>
#include <vector>

#include "sim/engine/data.hpp"
#include "sim/engine/model.hpp"

namespace pushbelt {

class StateArchive;

// One F-v sample: a block on a pulley at one instant.
struct FvSample {
  double time = 0;
  double angle = 0;  // of the block's centre about the pulley axis, from the world x axis [rad]
  double normal_force = 0, slip_speed = 0, friction_power = 0;  // both flanks [N], mean over its closed points [m/s], [W]
  int block = 0, pulley = 0, pass = 0;
};

// One finished pass of a block through a pulley.
struct BlockPass {
  int block = 0, pulley = 0, pass = 0;
  double entry_time = 0, exit_time = 0;
  double peak_normal_force = 0, slip_at_peak_force = 0;  // [N], [m/s]
  double peak_slip_speed = 0, force_at_peak_slip = 0;    // [m/s], [N]
  double friction_work = 0;                              // both flanks over the pass [J]
};

class WearMaps {
 public:
  static constexpr int radial_bins = 32, angle_bins = 144;
  explicit WearMaps(const Model& m);

  // Follows every block through the pulleys (every sample of the run): the passes that ended are
  // appended to `passes`, which the caller writes and clears.
  void track_passes(const Model& m, const Data& d, std::vector<BlockPass>& passes);
  // The F-v samples of the state in d (a history record): every block in a groove, numbered by the
  // pass track_passes() has open for it.
  void fv_samples(const Model& m, const Data& d, std::vector<FvSample>& samples) const;
  // One sample of the averaging window into the maps. The window's first call only marks its start.
  void add(const Model& m, const Data& d);
  int samples() const { return samples_; }
  double window_start() const { return window_start_; }
  double window_end() const { return window_end_; }

  // Radial edges of the sheave maps [m] (radial_bins + 1) and the angle bins' edges [rad].
  std::vector<double> radial_edges() const;
  std::vector<double> angle_edges() const;
  // Face f (face_index), C order (radial bin, angle bin): mean friction power density [W/m^2],
  // friction work density over the window [J/m^2], mean pressure [Pa].
  std::vector<double> sheave_power_density(int face) const;
  std::vector<double> sheave_work_density(int face) const;
  std::vector<double> sheave_pressure(int face) const;
  // Per pulley, per flank point (C order pulley, point): the point's height above the rocking edge
  // [m], its side (+1/-1), mean friction power density over the blocks in the groove [W/m^2],
  // friction work per block and pass [J], mean normal force per block in the groove [N].
  std::vector<double> flank_heights(const Model& m) const;
  std::vector<double> flank_power_density() const;
  std::vector<double> flank_work_per_pass() const;
  std::vector<double> flank_normal_force() const;
  double flank_point_area() const { return flank_point_area_; }

 private:
  friend void io(StateArchive& a, WearMaps& w);
  int cell(const Model& m, int pulley, const Vec3& x) const;  // radial * angle_bins + angle, -1 outside
  std::vector<double> per_area(const std::vector<double>& sums, double per) const;
  std::vector<double> per_pulley(const std::vector<double>& sums, const std::vector<double>& counts, double scale) const;

  double r_lo_ = 0, r_hi_ = 1;
  double flank_point_area_ = 0;      // flank area each contact level stands for [m^2]
  double cos_beta_ = 1;
  int points_ = 0;                   // flank points per block
  // Sums over the window's samples: [face][cell].
  std::vector<std::vector<double>> sheave_power_, sheave_work_, sheave_normal_;
  // [pulley * points + j]: sums over samples of the blocks in the groove.
  std::vector<double> flank_power_, flank_work_, flank_normal_;
  std::vector<double> block_samples_;  // per pulley: blocks in the groove, summed over the samples
  std::vector<double> passes_in_window_;  // per pulley: block passes the window's work is spread over
  std::vector<double> last_work_;      // every flank point's counter at the window's last sample
  int samples_ = 0;
  bool started_ = false;
  double window_start_ = 0, window_end_ = 0;
  // Pass tracking: per block, the pulley it is on (-1 none) and its open pass.
  std::vector<int> pass_count_;
  std::vector<BlockPass> open_;
  std::vector<double> pass_last_work_;  // per block: both flanks' counters at its last sample
};

}  // namespace pushbelt
