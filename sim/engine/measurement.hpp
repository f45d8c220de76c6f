// Measurements of the element-level simulator, as a test rig would take them: shaft torques and
// speeds, clamping forces, the geometric ratio from the sheave positions, slip (eq 3.3), traction
// (eq 3.1), Psi = Fp/Fs (eq 2.32), efficiency; sliding averages and the steady-state check; and
// the distributions along the belt (block compression, flank forces, friction, radial position,
// ring tension per layer; the sliding angle, groove width and sheave deflection), binned by wrap angle on each pulley and by position on each strand.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "belt/belt_path.hpp"
#include "sim/engine/data.hpp"
#include "sim/engine/model.hpp"

namespace pushbelt {

class StateArchive;  // sim/engine/state_archive.hpp: checkpoints save the private state below

struct Sample {
  double time = 0;
  double Tp = 0;  // torque the belt takes from the primary shaft [N m]
  double Ts = 0;  // torque the belt gives the secondary shaft [N m]
  double Fp = 0;  // axial force of the belt on the primary moveable sheave [N]
  double Fs = 0;  // the same on the secondary [N]
  double omega_p = 0, omega_s = 0;
  double ratio_geometric = 0;  // from the primary sheave position and the belt length (eq 2.3)
  double ratio_speed = 0;      // rs = omega_s / omega_p
  double ratio_zero_load = 0;  // rs0 of the zero-load phase once measured (ZeroLoadState), else 0
  double slip = 0;             // nu = 1 - rs / r_ref: r_ref is rs0 once measured, else rg (eq 3.3, 3.28)
  double traction = 0;         // mu_eff = Ts cos(beta) / (2 min(Fp, Fs) Rs)
  double psi = 0;              // Fp / Fs
  double efficiency = 0;       // output over input shaft power (0 when no power flows)
  double band_tension = 0;     // mean over the belt of the tension of all layers together [N]
  double Rs = 0;               // secondary running radius of the measured path [m]
  double Rp_sheave = 0, Rs_sheave = 0;  // running radius where each groove is as wide as the block [m]
  double power_p = 0, power_s = 0;  // Tp omega_p and Ts omega_s [W]
  double compression_lower = 0, compression_upper = 0;  // mean block compression of each strand [N]
  double input_work = 0, output_work = 0, dissipated = 0, stored = 0;
  double energy_balance_error = 0;  // (input - output - dissipated - change of stored) / input
};

// Geometric ratio as a pulley-position sensor reads it: the primary running radius from the
// sheave position, the rest from the belt length (the held ratio's path outside the geometry).
BeltPath measured_path(const Model& m, const Data& d);

// The instantaneous measurement of the state. It evaluates elastic energies from the last force
// evaluation (the records in d).
// The block-block force on each strand, mean over its blocks (a block's four face points against
// the block ahead), and how many of them push at all.
struct StrandCompression {
  double lower = 0, upper = 0;  // [N]
  int lower_blocks = 0, lower_touching = 0, upper_blocks = 0, upper_touching = 0;
};
StrandCompression strand_compression(const Model& m, const Data& d);

// The rings' tension, both packs together, as the mean over the nodes of every layer's segment
// tensions [N].
double band_tension(const Model& m, const Data& d);

Sample measure(const Model& m, const Data& d);

// The slip the clamping controller reads (filtered) once it has engaged, the sample's before.
inline double control_slip(const Data& d, const Sample& s) { return d.control.engaged != 0 ? d.control.slip : s.slip; }

// The ratio the sample's slip counts from: rs0 once the zero-load phase has measured it, else rg.
inline double slip_reference_ratio(const Sample& s) { return s.ratio_zero_load > 0 ? s.ratio_zero_load : s.ratio_geometric; }

// Fills the derived quantities of a sample (ratio_speed, slip, traction, psi, efficiency) from
// its base ones, so averages derive them from averaged torques, forces, speeds and powers.
void derive(Sample& s, double cos_beta);

// The base quantities averaged over the windows of the steady-state check.
inline constexpr int averaged_count = 13;
std::array<double, averaged_count> averaged_values(const Sample& s);
const char* averaged_name(int i);

// Window averages of the samples; steady when the last three windows agree: a slow drift (a
// creeping clamping force) shows over three windows where two consecutive ones hide it.
class SteadyState {
 public:
  SteadyState(double window, double tolerance, double earliest, double cos_beta);
  // clock_start: when the run's operating clock started (the end of a zero-load phase, else 0);
  // the earliest steady window counts from it.
  void add(const Sample& s, double clock_start = 0);
  bool steady() const { return steady_; }
  double steady_since() const { return steady_since_; }
  // Mean of the samples since the run became steady (or of the last full window when it never did,
  // or of the samples so far when no window has closed yet).
  Sample average() const;
  // Largest relative spread over the last three windows (what the tolerance is compared with).
  double last_change() const { return last_change_; }

 private:
  friend void io(StateArchive& a, SteadyState& s);  // sim/engine/checkpoint.cpp
  double window_, tolerance_, earliest_, cos_beta_;
  double window_start_ = 0;
  std::array<double, averaged_count> sum_{}, steady_sum_{};
  std::array<std::array<double, averaged_count>, 3> recent_{};  // the last three window means
  int count_ = 0, steady_count_ = 0, windows_ = 0;
  bool steady_ = false;
  double steady_since_ = -1, last_change_ = 1;
  Sample last_window_mean_, last_;
  std::array<double, averaged_count> last_mean_{};
};

// Per-block quantities at one instant (also the rows of blocks.csv).
struct BlockRecord {
  Vec3 rocking_edge = Vec3::Zero();  // world position of the rocking-edge centre
  PathPoint where;                   // segment, arc length, wrap angle
  double radial_position = 0;        // rocking edge from the axis of its pulley, 0 on the strands [m]
  double compression = 0;            // face force on the next block [N]
  double gap = 0;                    // to the next block at the rocking edge, 0 when touching [m]
  double flank_normal_force = 0;     // both flanks [N]
  double friction_tangential = 0;    // flank friction along the running direction, on the block [N]
  double friction_radial = 0;        // flank friction along the block's radial axis [N]
  double slip_speed = 0;             // mean over its active flank points [m/s]
  double running_speed = 0;          // of the rocking edge along the block's running direction [m/s]
  double sliding_angle = 0;          // of its sliding on the sheaves out of the running direction (sim/engine/groove.hpp) [rad]
};
std::vector<BlockRecord> block_records(const Model& m, const Data& d);

// Sums over time of the distributions along the belt.
class Distributions {
 public:
  explicit Distributions(const Model& m);
  void add(const Model& m, const Data& d);
  int samples() const { return samples_; }
  // wrap.csv text: one row per bin of each segment.
  std::string csv(const Model& m) const;

 private:
  friend void io(StateArchive& a, Distributions& s);  // sim/engine/checkpoint.cpp
  struct Bin {
    double count = 0, compression = 0, flank_normal_force = 0, friction_tangential = 0, friction_radial = 0,
           radial_position = 0, gap = 0, slip_speed = 0, running_speed = 0;
    double ring_count = 0, band_tension = 0;
    std::vector<double> layer_tension;  // per layer k, both packs averaged
    // The groove at the bin's angle and the running radius of the moment (arc bins only).
    double groove_width = 0, deflection_fixed = 0, deflection_moveable = 0;
  };
  int bin_of(const Model& m, const PathPoint& p) const;
  int bins_per_segment_;
  std::vector<Bin> bins_;  // segment * bins + bin
  std::vector<double> bin_cos_, bin_sin_;  // direction of each arc bin's centre about its pulley axis
  int samples_ = 0;
};

}  // namespace pushbelt
