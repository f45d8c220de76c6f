// The Data of the element-level simulator (MuJoCo's mjData idea): the state of every body, the
// contact history and records, force accumulators, measurements and timers, all preallocated
// when the run starts so the step allocates nothing. Fields are grouped by the stage that writes
// them; hot per-body arrays are kept apart from cold bookkeeping.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "belt/ring_axial_implicit.hpp"
#include "sim/engine/model.hpp"
#include "sim/engine/work_partition.hpp"

namespace pushbelt {

using Quat = Eigen::Quaterniond;

// Per-block state (structure of arrays). Positions are of the centre of mass; q turns body into
// world coordinates; omega_body is the angular velocity in the body (principal) frame.
struct BlockState {
  std::vector<Vec3> pos, vel, omega_body;
  std::vector<Quat> q;
};

struct RingState {
  std::vector<Vec3> pos, vel;  // node l * nodes + i
};

struct PulleyState {
  double angle = 0, omega = 0;         // shaft rotation about +z
  double c = 0, c_rate = 0;            // moveable sheave face constant and its rate
  double drive_torque = 0;             // torque the motor applies to the shaft (+ along +z)
  double speed_error_integral = 0;     // PI state
  double mean_speed = 0;               // slowly tracked speed the load damping works around
  double clamping_force_applied = 0;   // actuator force on the moveable sheave [N]
  // Belt reaction on this pulley (stage: sheave contacts).
  double belt_torque = 0;              // about +z [N m]
  double axial_force_moveable = 0;     // blocks pushing the moveable sheave outward [N]
  double axial_force_fixed = 0;        // blocks pushing the fixed sheave outward [N]
};

// The clamping controller's state (sim/engine/clamping_control.cpp), checkpointed with the rest.
struct ClampingControlState {
  double engaged = 0;        // 1 once the controller has taken over the secondary force
  double next_sample = 0;    // time of its next sample [s]
  double slip = 0;           // measured slip, filtered [-]
  double psi = 0;            // measured Fp / Fs, filtered [-]
  double command = 0;        // the force it asks the actuator for [N]
  double force = 0;          // the actuator's force on the secondary sheave [N]
  double integral = 0;       // the PI's integral part [N]
  double kp = 0, ki = 0;     // the gains of the last sample (scheduled)
};

// The zero-load phase of a run (operation.slip_reference: zero-load; thesis Definition 11, eq
// 3.26-3.28): the secondary runs free until the speed ratio of its windows settles, and that
// zero-load ratio rs0 is what a held slip, the measured slip and the slip controller count from.
// Under deflecting sheaves the belt runs on other radii than the rigid geometry gives, so rs0
// differs from rg.
struct ZeroLoadState {
  double measured = 0;              // 1 once the phase has ended
  double window_start = 0;          // [s]
  double sum_ws = 0, sum_wp = 0;    // the shaft speeds integrated over the open window [rad]
  std::array<double, 3> recent{};   // ratio of the last three closed windows (cyclic)
  double windows = 0;               // closed windows
  double ratio = 0;                 // rs0: the mean of the last three windows [-]
  double spread = 0;                // their largest relative spread when the phase ended [-]
  double end_time = 0;              // when the phase ended [s]
  double settled = 0;               // 1 when the spread met the tolerance, 0 when the phase hit its cap
  // With operation.zero_load.second_clamping_force the phase has two stages: first at that force,
  // then at the scenario's. Each has its own windows and cap.
  double stage = 0;                 // 0: at the second force (when there is one), 1: at the scenario's
  double stage_start = 0;           // when the stage began [s]
  double ratio_second = 0;          // rs0 at the second force [-]
  double spread_second = 0, settled_second = 0;  // that stage's spread and whether it settled
};

// Where a point found its partner on a ring layer: segment (node index in the layer) and the
// spline parameter, carried from step to step so the search walks instead of searching.
struct SplineHint {
  int segment = 0;
  double u = 0.5;
};

// Contact history and the last result of one contact point.
struct ContactPoint {
  Vec3 xi = Vec3::Zero();        // spring-slider elastic displacement (world)
  double creep = 0;              // creep the stuck spring has made since the contact closed [m]
  Vec3 normal = Vec3::Zero();    // from the first body to the second (force on the second)
  Vec3 friction = Vec3::Zero();  // friction force on the first body
  double normal_force = 0;
  double penetration = 0;
  double slip_speed = 0;
  double power = 0;    // dissipation rate of this contact (normal damping and friction) [W]
  double friction_power = 0;  // the friction's part of it [W]
  double elastic = 0;  // elastic energy in its normal and tangential springs [J]
  // Energy this contact point has dissipated since the run started, all of it and the friction's
  // part [J]: counters the outputs difference (results.h5's per-contact records, the wear maps),
  // kept while the contact is open.
  double work = 0, friction_work = 0;
  bool active = false;
  bool sliding = false;
};

// Where a contact point acted and the relative velocity it saw, kept only for the steps whose
// contacts an output records (results.h5): the step itself does not need them.
struct ContactDetail {
  Vec3 at = Vec3::Zero();     // world position of the contact point [m]
  Vec3 v_rel = Vec3::Zero();  // first body relative to the second there [m/s]
};

// The details of every contact point, laid out as Data's contact records (flank[i] belongs to
// Data::flank[i]); filled by the contact stages while `on`, empty and untouched otherwise.
struct ContactCapture {
  bool on = false;
  std::vector<ContactDetail> flank, face, nose, saddle, head, ring_ring, pillar;
};

// A force on a ring layer at a spline point, spread over the four support nodes of its segment
// (contact/ring_spline.hpp) by the spline weights; written in parallel per contact, added to the
// nodes in a fixed order afterwards. One cache line each: the thread that writes it and the one
// that gathers it are often on different cores, and a line moves between them as a whole.
struct alignas(64) RingCoupling {
  std::array<double, 4> weight{};
  Vec3 force = Vec3::Zero();
  int segment = 0;  // in the layer the force acts on
};

// What one block's flank contacts did to the pulley it touches.
struct SheaveReaction {
  int pulley = -1;
  double torque = 0;          // about the pulley axis (+z) [N m]
  double axial_fixed = 0;     // force on the fixed sheave along +z [N]
  double axial_moveable = 0;  // force on the moveable sheave along +z [N]
};

// The axial load one flank point put on a deformable sheave face this step (read by the sheave
// deflection stage, in point order).
struct FlankLoad {
  int face = -1;           // face_index(pulley, side); -1: no load
  double radius = 0;       // from the pulley axis [m]
  double cos_t = 1, sin_t = 0;  // direction of the point about the axis
  double axial = 0;        // pushing the face away from the belt [N]
};

// Forces and torques gathered per body (stage outputs, cleared each step).
struct Accumulators {
  std::vector<Vec3> block_force, block_torque;  // world frame
  std::vector<Vec3> node_force;
  // Per-pair results of the block-block and nose contacts (pair b: block b and b+1), gathered by
  // both neighbours: force and torque on block b; block b+1 gets -force and its own torque.
  std::vector<Vec3> pair_force, pair_torque_front, pair_torque_back;
  // Per saddle point and head (pack p, block b, saddle point i: (p * blocks + b) * saddle_per_pack
  // + i, heads p * blocks + b, so each pack's are contiguous and in belt order) and per outer-node
  // contact (the node's index).
  std::vector<RingCoupling> saddle, head, layer;
  // Per layer edge on a neck (layer l, block b: l * blocks + b, so each layer's are contiguous).
  std::vector<RingCoupling> pillar;
  std::vector<SheaveReaction> sheave;             // per block
};

// Dissipation rate of each body's contacts this step [W], summed by the body's own thread, so the
// energy bookkeeping adds a few hundred numbers in a fixed order instead of reading every contact.
struct ContactPowers {
  std::vector<double> flank;       // block b's flank points
  std::vector<double> pair;        // front faces and nose of pair b (block b with b+1)
  std::vector<double> block_ring;  // saddles, heads and neck walls (ring_pillar) of block b
  std::vector<double> ring_ring;   // node of layer k >= 1 on the layer beneath (0 for k = 0)
};

// Energy bookkeeping: works in and out, dissipation by where it happens, and stored energy.
struct Energy {
  double input_work = 0;        // motors and clamping actuators on the system [J]
  double output_work = 0;       // taken out by the load [J]
  double dissipated_block_pulley = 0, dissipated_block_block = 0, dissipated_block_ring = 0,
         dissipated_ring_ring = 0, dissipated_ring_damping = 0, dissipated_sheave_damping = 0,
         dissipated_sheave_deflection = 0;  // the relaxation (or modal damping) of deformable sheaves
  double kinetic = 0, elastic = 0;  // at the last evaluation [J]
  double initial_stored = 0;        // kinetic + elastic after assembly [J]
  double total_dissipated() const {
    return dissipated_block_pulley + dissipated_block_block + dissipated_block_ring + dissipated_ring_ring +
           dissipated_ring_damping + dissipated_sheave_damping + dissipated_sheave_deflection;
  }
};

// The timed stages of a step, in the order of summary.json's stage_seconds.
enum class Stage : int {
  kinematics,         // clear, ring segments and tangent factors
  block_sheave,
  block_block,
  block_ring,
  ring_ring,
  ring_gather,
  pulleys,            // shafts, actuators and the energy books
  integrate,
  sheave_deflection,
  count
};

struct StageTimers {
  static constexpr int count = int(Stage::count);
  std::array<double, count> seconds{};
  double& operator[](Stage s) { return seconds[std::size_t(s)]; }
  double operator[](Stage s) const { return seconds[std::size_t(s)]; }
  static const char* name(int i);
};

struct Data {
  double time = 0;
  long long step = 0;
  BlockState blocks;
  RingState rings;
  std::array<PulleyState, 2> pulley;
  ClampingControlState control;
  ZeroLoadState zero_load;

  // Contact history (one entry per contact point, fixed layout).
  std::vector<ContactPoint> flank;       // block b, point j: b * flank_points + j
  std::vector<ContactPoint> face;        // block b (front face, with block b+1), point j: b * 4 + j
  std::vector<ContactPoint> nose;        // block b with block b+1
  std::vector<ContactPoint> saddle;      // block b, pack p, point i: (b * 2 + p) * saddle_per_pack + i (inner layer)
  std::vector<ContactPoint> head;        // block b, pack p (outer layer)
  std::vector<ContactPoint> ring_ring;   // node of layer k >= 1 on layer k-1: index of the outer node
  std::vector<SplineHint> saddle_hint, head_hint, ring_hint;
  // Each layer's edge on each block's neck: block b, pack p, layer k at (b * 2 + p) * layers + k.
  std::vector<ContactPoint> pillar;
  std::vector<SplineHint> pillar_hint;
  std::vector<double> pillar_clear;      // block b, pack p (b * 2 + p): its layers' least clearance [m]
  std::vector<char> pillar_touching;     // and whether any of them has a force on the wall
  std::vector<int> node_block;           // per ring node: the block nearest it (walked like the hints)
  std::vector<int> block_pulley;         // which pulley a block touches this step: -1 none

  // Deformable sheaves: every flank point's load (only when a pulley is deformable) and the
  // deflection of each face, face_index(pulley, side).
  std::vector<FlankLoad> flank_load;
  std::array<SheaveFaceState, 4> sheave_face;

  // Scratch: world positions of block features, ring segment tensions.
  std::vector<Mat3> block_rot;           // body to world
  std::vector<Vec3> block_omega;         // angular velocity in the world frame
  std::vector<double> segment_tension;   // per ring segment (node i to i+1) [N]
  std::vector<double> segment_rate;      // its elongation rate [m/s]
  std::vector<double> ring_scale;        // arc-correcting tangent factor of every node (contact/ring_spline.hpp)
  std::vector<Vec3> segment_dir;         // unit vector from node i to node i+1
  std::vector<double> segment_power;     // damping dissipation of the segment [W]
  std::vector<double> segment_elastic;   // elastic energy of the segment [J]
  std::vector<double> ring_tau;          // implicit axial update: tension increment of each segment [N]
  std::vector<double> ring_solve_scratch;  // implicit axial update: the solve's scratch, per layer
  std::vector<ImplicitAxial> ring_axial_coefficients;  // implicit axial update: each layer's, set by its thread
  Accumulators acc;
  ContactPowers power;
  ContactCapture capture;  // scratch of the recording steps (not checkpointed: the next one refills it)
  WorkPartition partition;  // which thread takes which bodies (sim/engine/work_partition.hpp)

  Energy energy;
  StageTimers timers;
  std::string diagnosis;  // why a run stopped early (empty while healthy)
};

// Allocates every array of Data for the Model (no state yet: see assemble_belt).
Data make_data(const Model& m);

// Sizes d.capture's arrays like the contact records, so the contact stages can fill them
// whenever d.capture.on is set.
void allocate_capture(Data& d);

// Total kinetic energy of blocks, ring nodes, shafts and moveable sheaves [J].
double kinetic_energy(const Model& m, const Data& d);

}  // namespace pushbelt
