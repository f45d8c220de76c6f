// Scenario files: the researcher's description of a variator, a belt and an operating point.
//
// A scenario file is YAML. It states what differs from the embedded reference scenario (the P811
// beltbox, assets/scenarios/p811.yaml, compiled into the binary); every key is checked against the
// schema in scenario_schema.cpp for type and range, and `pushbelt scenario` prints the resolved
// values with where each came from. At this edge angles are in degrees and named *_deg; inside the
// program everything is SI, angles in radians.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "belt/block_geometry.hpp"
#include "belt/block_mesh_file.hpp"
#include "belt/block_pieces.hpp"
#include "contact/friction.hpp"
#include "pulleys/sheave_deflection.hpp"
#include "pulleys/variator_geometry.hpp"

namespace pushbelt {

// Parameters of one friction law of thesis fig 2.4 (see contact/friction.hpp for the laws).
struct FrictionParams {
  std::string model;                 // coulomb|static|viscous|viscoplastic|stribeck|continuous-stribeck
  double mu = 0;                     // Coulomb (sliding) coefficient mu_c, a0 of eq 2.13 [-]
  double mu_static = 0;              // static coefficient mu_s = a0 + a1 of eq 2.13 [-]
  double stribeck_velocity = 0;      // v1 of eq 2.13 [m/s]
  double viscous_slope = 0;          // c0 of eq 2.13/2.15, friction per normal force per speed [s/m]
  double viscous_damping = 0;        // c0 of eqs 2.11/2.12, force per speed [N s/m]
  double regularization_velocity = 0;  // arctan smoothing of eq 2.15: 2/pi atan(v / v_reg) [m/s]
};

// The law these parameters describe (the model name was checked when the scenario loaded).
FrictionLaw friction_law(const FrictionParams& p);

struct PulleySetParams {
  double min_running_radius = 0;       // [m]
  double max_running_radius = 0;       // [m]
  double cylinder_area = 0;            // hydraulic piston area [m^2]
  double shaft_inertia = 0;            // shaft with both sheaves, about its axis [kg m^2]
  double moveable_sheave_mass = 0;     // axially moving mass [kg]
  double moveable_sheave_damping = 0;  // axial damping of the moveable sheave (hydraulics) [N s/m]
  double sheave_outer_radius = 0;      // [m]
  double shaft_radius = 0;             // [m]
  SheaveParams sheave;                 // deformable sheaves (pulleys/sheave_deflection.hpp)
};

// Penalty contact of one pair type of the element-level simulator.
struct ContactParams {
  double stiffness = 0;             // normal stiffness per contact point [N/m]
  double damping_ratio = 0;         // normal damping as a fraction of critical [-]
  double restitution = 0;           // instead of damping_ratio where the pair's keys give it (> 0) [-]
  double tangential_stiffness = 0;  // stick stiffness of the spring-slider per point [N/m]
  double stick_relaxation_time = 0; // creep of the stuck spring-slider, xi' = v - xi / tau; 0: none [s]
  double stick_creep_velocity = 0;  // creep speed of a stuck contact loaded to its sliding limit; 0: none [m/s]
  double stick_creep_length = 0;    // most creep of a stuck contact between its closing and opening; 0: no bound [m]
};

// The pair's normal damping ratio: its own, or the one that gives its restitution.
double normal_damping_ratio(const ContactParams& c);

struct Scenario {
  struct Variator {
    double center_distance = 0;  // a [m]
    double wedge_angle = 0;      // beta [rad] (file: wedge_angle_deg)
    double aligned_ratio = 1;    // ratio without belt misalignment [-]
    PulleySetParams primary;
    PulleySetParams secondary;
  } variator;

  struct Belt {
    double length = 0;  // pitch length L [m]
    double play = 0;    // total play between the blocks of the unloaded belt [m]
    BlockGeometry block;      // the belt.block.* keys (belt/block_geometry.hpp)
    std::string block_mesh;   // "parametric" or a mesh file for the block's mass properties (or its pieces)
    std::string block_contact = "parametric";  // "parametric" or "mesh": where the contact geometry comes from
    double rocking_edge_radius = 0;  // convex rocking edge [m]; 0: sharp
    struct Rings {
      int layers = 0;                  // layers per pack
      double thickness = 0;            // one layer [m]
      double width = 0;                // one pack [m]
      double youngs_modulus = 0;       // [Pa]
      double density = 0;              // [kg/m^3]
      int nodes_per_layer = 0;         // nodes of each layer's closed loop (node_placement count)
      std::string node_placement;      // "count" (nodes_per_layer) or "per_block" (one node per block)
      std::string axial_integration;   // "explicit" or "implicit" (belt/ring_axial_implicit.hpp)
      double implicit_theta = 1;       // where in the step the implicit axial force is taken [-]
      double fit_clearance = 0;        // length of a layer over 2 pi t plus the one beneath [m]
      double fit_clamping_force = 0;   // clamping force whose assembly tension sets the free lengths [N]
      double axial_damping_ratio = 0;  // of the axial springs between nodes [-]
    } rings;
  } belt;

  struct Friction {
    FrictionParams block_pulley;  // mu2 of the thesis
    FrictionParams block_ring;    // mu1 of the thesis
    FrictionParams ring_ring;
    FrictionParams block_block;   // front face against back face of neighbours
  } friction;

  struct Contact {
    ContactParams block_pulley;
    ContactParams block_block;
    ContactParams block_ring;     // saddles and head underside against the packs
    ContactParams ring_ring;
    ContactParams nose;           // nose in the neighbour's hole, beyond the clearance
    ContactParams ring_pillar;    // each layer's inner edge against the neck's side wall
    bool ring_pillar_enabled = false;
    std::string ring_ring_normal; // "blocks" (the layer beneath as a band across the blocks) or "belt-plane"
    std::string tangential;       // "spring-slider" or "law"
    std::string flank_creep_bound; // "all" or "radial": what contact.block_pulley's creep bound counts
    int flank_points = 0;         // contact points per flank, over its height
    int flank_rows = 0;           // rows of them across the block thickness
    int saddle_points = 0;        // contact points per saddle, across the thickness
  } contact;

  struct Operation {
    double ratio = 1;                     // geometric ratio rg = Rp/Rs [-]
    double secondary_clamping_force = 0;  // Fs [N]
    double primary_speed = 0;             // omega_p [rad/s]
    double primary_torque = 0;            // Tp [N m], positive when the primary drives
    std::string primary_drive;            // "speed" (PI to primary_speed) or "torque" (primary_torque)
    double primary_torque_limit = 0;      // of the speed controller [N m]
    double speed_control_bandwidth = 0;   // of the speed controllers [Hz]
    std::string secondary_load;           // "torque" (primary_torque / ratio) or "speed"
    double slip = 0;                      // target slip when the secondary is speed-controlled [-]
    std::string slip_reference;           // "geometric" (rg) or "zero-load" (rs0, thesis eq 3.26-3.28)
    double zero_load_max_time = 0;        // cap of the zero-load phase [s]
    double zero_load_tolerance = 0;       // spread of its last three windows' speed ratios [-]
    double zero_load_second_force = 0;    // a second Fs at which rs0 is measured first (eq 3.29); 0: none [N]
    std::string primary_sheave;           // "position" (ratio held) or "force"
    std::string secondary_sheave;         // "force" or "position"
    double primary_clamping_force = 0;    // Fp when the primary sheave is force-controlled [N]
    double load_damping = 0;              // of a torque-controlled shaft around its mean speed [N m s/rad]
    double load_damping_time = 0;         // time constant of that mean speed [s]
    // A torque shock on the secondary load (thesis fig 5.5, a road-surface transition): the load
    // torque times a raised-cosine pulse up to shock_factor, from shock_start over shock_duration.
    double shock_factor = 1;              // [-], 1: none
    double shock_start = 0;               // [s]
    double shock_duration = 0;            // [s]
  } operation;

  // Clamping-force control of the secondary sheave (docs/control.md).
  struct Control {
    std::string clamping;                 // fixed|safety-factor|slip
    double sample_time = 0;               // [s]
    double actuator_bandwidth = 0;        // [Hz] (first-order lag)
    double minimum_clamping_force = 0;    // [N]
    double maximum_clamping_force = 0;    // [N]
    double safety_factor = 0;             // S_f (eq 5.2) [-]
    double safety_torque = 0;             // T_sf (eq 5.1) [N m]
    double slip_setpoint = 0;             // [-]
    double slip_step = 0;                 // setpoint step [-]
    double slip_step_time = 0;            // [s]
    double slip_closed_loop_bandwidth = 0;  // [Hz]
    double slip_damping_ratio = 0;        // [-]
    double slip_filter_time = 0;          // [s]
  } control;

  // Wear criteria the experiments judge element loads against (examples, not material laws).
  struct Wear {
    double fv_boundary_power = 0;  // F-v boundary F_N v = P of thesis fig 5.4 [W]
  } wear;

  struct Simulation {
    double end_time = 0;                 // [s]
    std::optional<double> time_step;     // nullopt: automatic (critical-step estimate) [s]
    double time_step_safety = 0;         // fraction of the critical step the automatic step uses [-]
    double ramp_time = 0;                // load and clamping force ramp from assembly [s]
    double average_window = 0;           // sliding-average window of the measurements [s]
    double steady_tolerance = 0;         // relative change between windows that counts as steady [-]
    bool stop_at_steady_state = false;   // end the run once steady (after the ramp)
    double sample_interval = 0;          // time series sampling [s]
    int wrap_bins = 0;                   // bins per pulley for the distributions along the wrap
    int threads = 0;                     // OpenMP threads, 0: all cores
    std::string disable = "none";        // parts of the step switched off: "none" or names of Part, comma-separated
    std::string warm_start = "none";     // "none" (zero load on the rigid path) or "reduced" (the pushbelt model's state)
  } simulation;

  // Parameters of the reduced (lumped) models that are not friction laws (docs/reduced_models.md).
  struct Reduced {
    struct Continuous {
      double mu = 0;               // fitted Coulomb coefficient of the continuous belt model [-]
      double slip_angle = 0;       // gamma [rad] (file: gamma_deg)
      double axial_stiffness = 0;  // AE [N]
    } continuous;
    struct Pushbelt {
      double ratio_low = 0, ratio_od = 0;                          // where the fitted gammas hold [-]
      double slip_angle_low = 0, slip_angle_med = 0, slip_angle_od = 0;  // gamma [rad] (file: *_deg)
      std::string band_slip;                                       // faster|slower
      std::string inactive_arc;                                    // sheave-friction|stack
    } pushbelt;
    struct Shift {
      double ide_gain = 0;             // kappa_ide [1/N]
      double shafai_damping = 0;       // c_r [N s/m]
      double cmm_gain = 0;             // kappa_cmm [-]
      double cmm_force_exponent = 0;   // [-]
      double cmm_reference_force = 0;  // [N]
    } shift;
    struct Dynamics {
      double primary_inertia = 0, secondary_inertia = 0;  // Je, Js [kg m^2]
    } dynamics;
    struct Traction {
      double knee_slip = 0, peak_slip = 0;                           // [-]
      double micro_slope = 0, transition_slope = 0, macro_slope = 0;  // M_nu per piece [-]
    } traction;
    struct Efficiency {
      double torque_loss_constant = 0, torque_loss_per_clamping = 0, torque_loss_per_speed = 0;
    } efficiency;
    struct Pump {
      double displacement = 0, friction_torque = 0, speed_ratio = 0;
    } pump;
    struct Clamping {
      std::string strategy;  // factor|torque
      double safety_factor = 0, safety_torque = 0;
    } clamping;
  } reduced;

  // Where the scenario came from: "<reference>" or the file path, for messages and outputs.
  std::string source;

  // The rigid-path geometry inputs of this scenario.
  VariatorDims variator_dims() const;
};

// One `--set key.path=value` override from the command line.
struct Override {
  std::string key;
  std::string value;
};

// Parses "key.path=value"; throws InputError naming the argument when there is no '='.
Override parse_override(const std::string& arg);

// Loads the reference scenario, overlays `file` (when given) and the overrides, checks every key
// and the consistency between keys. Throws InputError (file, line, key, allowed range) on any
// problem; the first problem found is reported.
Scenario load_scenario(const std::optional<std::string>& file, const std::vector<Override>& overrides = {});

// The longest a zero-load phase runs before the operating clock starts [s]: 0 for slip against rg,
// operation.zero_load.max_time per stage otherwise (two with a second clamping force). A plan of
// runs adds it to each run's end. The second form takes the second force a plan gives the runs.
double zero_load_phase_cap(const Scenario& s);
double zero_load_phase_cap(const Scenario& s, double second_force);

// The overrides of a light belt for quick plans: three ring layers per pack, each as thick as
// `layers / 3` of the scenario's, so the pack keeps its stiffness, mass and height, and
// `nodes_per_layer` nodes. Thinner layers would stretch four times as much between the rings' fit
// force and a run's own force and lose the belt's play (docs/element_model.md).
std::vector<Override> three_layer_rings(const Scenario& s, int nodes_per_layer);

// The resolved scenario as YAML, every key with its value and a comment saying where it came from.
std::string resolved_scenario_yaml(const std::optional<std::string>& file, const std::vector<Override>& overrides = {});

// Markdown documentation of every key (docs/scenario.md is this text; a test keeps them equal).
std::string scenario_documentation();

// The embedded reference scenario text (assets/scenarios/p811.yaml at build time).
std::string_view reference_scenario_text();

// The Part bits (sim/engine/model.hpp) a simulation.disable value names: "none", or part names
// separated by commas. Throws InputError naming `file`, `line` and the key for an unknown name.
unsigned disabled_parts(const std::string& value, const std::string& file = {}, int line = 0);

// The block mesh a scenario names (belt.block.mesh), loaded and checked; an unusable one throws
// InputError naming `file` and `line` (where the key was written) and the key.
BlockMeshFile load_block_mesh(const std::string& value, const BlockGeometry& geometry, const std::string& file, int line = 0);

// With belt.block.contact: mesh, the block's contact features read off its convex pieces (the file
// belt.block.mesh, or the reference pieces of the belt.block.* keys; belt/block_pieces.hpp); an
// unusable pieces file throws InputError naming `file`, `line` and the key.
BlockContactFeatures load_block_contact(const Scenario& s, const std::string& file, int line = 0);

}  // namespace pushbelt
