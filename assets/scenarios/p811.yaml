# Reference scenario: the P811 beltbox of Bonsen (2006), ch. 6.1, at medium ratio.
# Every key of the schema is here with its reference value; other scenario files state only what
# differs (docs/scenario.md explains each key). SI units; angles in degrees where the key says _deg.

variator:
  center_distance: 0.155        # m, thesis 6.1
  wedge_angle_deg: 11           # deg, thesis 6.1
  aligned_ratio: 1.0            # belt without misalignment at medium
  primary:
    min_running_radius: 0.030   # m, gives rg from about 0.41
    max_running_radius: 0.0745  # m, to about 2.45
    cylinder_area: 0.02598      # m^2, 259.8 cm^2, thesis 6.1
    shaft_inertia: 0.02         # kg m^2, shaft and sheaves (estimate)
    moveable_sheave_mass: 2.0   # kg (estimate)
    moveable_sheave_damping: 5.0e4  # N s/m, hydraulic cylinder (estimate)
    sheave_outer_radius: 0.080  # m
    shaft_radius: 0.020         # m
    sheave:                     # deformable sheaves, docs/sheaves.md (estimates for a sheave of this size)
      model: none               # rigid; plate or table make the faces give way under the belt
      youngs_modulus: 2.1e11    # Pa, steel
      poisson_ratio: 0.3
      density: 7850             # kg/m^3
      hub_radius: 0.025         # m, where the disc is held by its hub
      hub_thickness: 0.015      # m, disc thickness at the hub
      rim_thickness: 0.008      # m, at the outer radius
      fixed_tilt_stiffness: 2.0e6     # N m/rad, shaft bending and bearings
      moveable_tilt_stiffness: 1.0e6  # N m/rad, sliding bush on the shaft
      fixed_tilt_clearance_deg: 0.0
      moveable_tilt_clearance_deg: 0.015  # deg, about 15 um of bush clearance over 60 mm
      fourier_order: 3          # modes cos(n theta), sin(n theta) up to n = 3
      radial_nodes: 17
      table: ''                 # CSV influence table for model: table
      response: quasi-static
      modal_damping_ratio: 0.05
  secondary:
    min_running_radius: 0.030   # m
    max_running_radius: 0.0745  # m
    cylinder_area: 0.0124       # m^2, 124.0 cm^2, thesis 6.1
    shaft_inertia: 0.02         # kg m^2, shaft and sheaves (estimate)
    moveable_sheave_mass: 2.0   # kg (estimate)
    moveable_sheave_damping: 5.0e4  # N s/m, hydraulic cylinder (estimate)
    sheave_outer_radius: 0.080  # m
    shaft_radius: 0.020         # m
    sheave:                     # deformable sheaves, docs/sheaves.md (estimates for a sheave of this size)
      model: none               # rigid; plate or table make the faces give way under the belt
      youngs_modulus: 2.1e11    # Pa, steel
      poisson_ratio: 0.3
      density: 7850             # kg/m^3
      hub_radius: 0.025         # m, where the disc is held by its hub
      hub_thickness: 0.015      # m, disc thickness at the hub
      rim_thickness: 0.008      # m, at the outer radius
      fixed_tilt_stiffness: 2.0e6     # N m/rad, shaft bending and bearings
      moveable_tilt_stiffness: 1.0e6  # N m/rad, sliding bush on the shaft
      fixed_tilt_clearance_deg: 0.0
      moveable_tilt_clearance_deg: 0.015  # deg, about 15 um of bush clearance over 60 mm
      fourier_order: 3          # modes cos(n theta), sin(n theta) up to n = 3
      radial_nodes: 17
      table: ''                 # CSV influence table for model: table
      response: quasi-static
      modal_damping_ratio: 0.05

belt:
  length: 0.650                 # m, pitch length, thesis 6.1
  play: 0.0002                  # m, total play of the new belt: 361 blocks of 1.8 mm
  block:                        # estimates for a 24 mm block of this belt class, except where noted
    thickness: 0.0018           # m, thesis 3.1.2 (one block removed adds 1.8 mm of play)
    bottom_thickness: 0.0012    # m, taper lets neighbours pivot down to about 14 mm radius
    width: 0.024                # m, at the pitch line
    flank_angle_deg: 11         # deg, as the sheaves
    flank_height: 0.0060        # m
    saddle_height: 0.0012       # m, rings run this much outside the rocking edge (thesis 2.2.3)
    neck_width: 0.0040          # m
    slot_height: 0.0026         # m, room for 12 layers of 0.185 mm
    head_width: 0.022           # m
    head_height: 0.0030         # m
    nose_diameter: 0.0025       # m
    nose_length: 0.0010         # m
    nose_clearance: 0.00005     # m
    density: 7850               # kg/m^3, steel
    saddle_crown_radius_mm: 0   # mm, flat; real crowns are 100-200 mm, but on string rings a crown
                                # only destabilises (no band tracking; docs/element_model.md)
    mesh: parametric            # or a mesh file in the block frame
    contact: parametric         # or mesh: contacts read off the block's convex pieces (docs/block_mesh.md)
    rocking_edge_radius: 0.005  # m, convex rocking edge that rolls on its neighbour (docs/element_model.md); 0: sharp
  rings:
    layers: 12                  # per pack
    thickness: 0.000185         # m per layer
    width: 0.0092               # m per pack
    youngs_modulus: 2.0e11      # Pa, maraging steel
    density: 8000               # kg/m^3, maraging steel
    nodes_per_layer: 90         # element-level simulator: nodes per layer loop (7.2 mm apart)
    node_placement: count       # count: nodes_per_layer; per_block: one node per block (1.8 mm)
    axial_integration: explicit # explicit springs, or implicit (cyclic tridiagonal solve per layer)
    implicit_theta: 1.0         # implicit only: 1 backward Euler, 0.5 midpoint
    fit_clearance: 0.0          # m, layers equally strained at assembly
    fit_clamping_force: 20000   # N: the rings are cut to carry this force's tension at assembly
    axial_damping_ratio: 0.05   # fraction of critical

friction:
  block_pulley:                 # mu2; thesis fits 0.08 (pushbelt model) and 0.1 (continuous model)
    model: continuous-stribeck
    mu: 0.08
    mu_static: 0.10
    stribeck_velocity: 0.1      # m/s, macro-slip range of thesis figs 3.1-3.2
    viscous_slope: 0.0          # s/m
    viscous_damping: 2.0e5      # N s/m per contact, viscous laws only (estimate)
    regularization_velocity: 0.001  # m/s
  block_ring:                   # mu1; thesis fit 0.03
    model: continuous-stribeck
    mu: 0.03
    mu_static: 0.035
    stribeck_velocity: 0.1
    viscous_slope: 0.0
    viscous_damping: 1.0e5
    regularization_velocity: 0.001
  ring_ring:                    # estimate: lubricated steel on steel
    model: continuous-stribeck
    mu: 0.03
    mu_static: 0.035
    stribeck_velocity: 0.1
    viscous_slope: 0.0
    viscous_damping: 1.0e5
    regularization_velocity: 0.001

  block_block:                  # estimate: lubricated steel faces
    model: continuous-stribeck
    mu: 0.05
    mu_static: 0.06
    stribeck_velocity: 0.1
    viscous_slope: 0.0
    viscous_damping: 1.0e5
    regularization_velocity: 0.001

contact:                        # element-level simulator penalty contacts (estimates)
  tangential: spring-slider     # elastic stick, the friction law as sliding limit
  flank_points: 3               # per flank, over its height: 6 per block
  flank_rows: 2                 # across the thickness, for pitch stiffness; 1: one point per level where the flank meets the cone
  saddle_points: 2              # per saddle, across the thickness, for pitch stiffness
  block_pulley:                 # per flank level (split over the rows): 3 give 1.5e8 N/m per flank, a steel line contact
    stiffness: 5.0e7            # of the flank's length (E* L / 4); stiffer flanks share the load
    damping_ratio: 0.2          # unevenly between blocks (rigid sheaves amplify um of play)
    tangential_stiffness: 3.0e7
    stick_relaxation_time: 3.0e-5  # s: a stuck flank creeps (an oil film's boundary contact), so the groove
                                # forgets a block's entry; 0 keeps the elastic stick (docs/element_model.md)
    stick_creep_velocity: 0     # m/s: creep whose Maxwell time follows the load (docs/element_model.md); 0: none
    stick_creep_length: 2.0e-5  # m: most creep between a contact's closing and opening, so rigid sheaves do
                                # not shift on creep alone; 0: no bound (docs/element_model.md)
    stick_creep_bound: radial   # radial: the bound counts only the creep across the running direction; all: all
  block_block:                  # per face point: 4 points give about 1e9 N/m
    stiffness: 2.5e8
    restitution: 0.57174        # damping ratio 0.2 (contact/restitution.hpp); docs/element_model.md
    tangential_stiffness: 1.0e8
    stick_relaxation_time: 0
    stick_creep_velocity: 0
    stick_creep_length: 0
  block_ring:                   # per saddle (split over its points) and per head: a few um under the ring pressure at medium
    stiffness: 3.0e7
    damping_ratio: 0.2
    tangential_stiffness: 2.0e7
    stick_relaxation_time: 0
    stick_creep_velocity: 0
    stick_creep_length: 0
  ring_ring:                    # per node: pack thinning a few um per layer
    stiffness: 3.0e7
    damping_ratio: 0.2
    tangential_stiffness: 2.0e7
    stick_relaxation_time: 0
    stick_creep_velocity: 0
    stick_creep_length: 0
  ring_pillar:                  # per layer edge on one block's neck: E* L / 4 of a 1.8 mm line is
    enabled: true               # 5e7 N/m; softer, so it never sets the step (0.1 um under 1 N)
                                # (docs/element_model.md)
    stiffness: 1.0e7
    damping_ratio: 0.2
    tangential_stiffness: 5.0e6
    stick_relaxation_time: 0
    stick_creep_velocity: 0
    stick_creep_length: 0
  ring_ring_normal: blocks      # the lower layer's surface across the nearest block; belt-plane: in the
                                # belt plane (docs/element_model.md)
  nose:
    stiffness: 1.0e8
    damping_ratio: 0.2
    tangential_stiffness: 1.0e7
    stick_relaxation_time: 0
    stick_creep_velocity: 0
    stick_creep_length: 0

operation:
  ratio: 1.0                    # MED
  secondary_clamping_force: 20000   # N
  primary_speed: 100            # rad/s
  primary_torque: 80            # N m, about half the torque capacity at 20 kN
  primary_drive: speed          # PI control to primary_speed
  primary_torque_limit: 400     # N m
  speed_control_bandwidth: 200  # Hz, stiff: the operating point holds
  secondary_load: torque        # load torque primary_torque / ratio
  slip: 0.01                    # used when secondary_load is speed
  slip_reference: geometric     # slip against rg; zero-load: rs0 measured with the secondary free first (eq 3.26-3.28)
  primary_sheave: position      # ratio held, Fp measured (Psi = Fp / Fs)
  secondary_sheave: force       # Fs applied
  primary_clamping_force: 20000 # N, used when primary_sheave is force
  load_damping: 2.0             # N m s/rad: a dynamometer's damping of the belt's slip oscillation
  load_damping_time: 0.05       # s: around a mean speed tracked this slowly
  zero_load:                    # the free phase of slip_reference zero-load
    max_time: 0.2               # s
    tolerance: 3.0e-4           # spread of the last three windows' speed ratios
    second_clamping_force: 0    # N; rs0 measured at this Fs too, linear in Fs (eq 3.29); 0: none
  torque_shock:                 # on the secondary load, thesis fig 5.5 (factor 1: none)
    factor: 1.0
    start_time: 0.2             # s
    duration: 0.02              # s

control:                        # clamping of the secondary sheave, docs/control.md
  clamping: fixed               # fixed | safety-factor | slip
  sample_time: 1.0e-3           # s
  actuator_bandwidth: 20        # Hz, the fast actuation of thesis fig 5.8
  minimum_clamping_force: 3720  # N: 3 bar on the 124 cm^2 secondary cylinder (thesis 6.3)
  maximum_clamping_force: 50000 # N
  safety_factor: 1.3            # production clamping, thesis 5.2
  safety_torque: 0              # N m, eq 5.1's absolute margin, added to the factor's capacity
  slip:
    setpoint: 0.02
    step: 0                     # setpoint step for a step response (0: none)
    step_time: 0.2              # s
    closed_loop_bandwidth: 4    # Hz
    damping_ratio: 0.8
    filter_time: 2.0e-3         # s

wear:                           # criteria for element loads (docs/control.md): examples, not material laws
  fv_boundary_power: 1600       # W: F-v boundary F_N v = P, shaped like thesis fig 5.4's sketch

simulation:
  end_time: 0.1                 # s
  time_step: auto               # critical-step estimate times time_step_safety
  time_step_safety: 0.8
  ramp_time: 0.01               # s
  average_window: 0.03          # s, a quarter of a belt revolution at 100 rad/s
  steady_tolerance: 0.01          # over three windows
  stop_at_steady_state: false
  sample_interval: 1.0e-4       # s
  wrap_bins: 36
  threads: 0                    # all cores
  disable: none                 # parts of the step switched off for an ablation, e.g. gyroscopic,ring_ring_friction
  warm_start: none              # none: zero load on the rigid path; reduced: the pushbelt model's force state

reduced:                        # reduced models, docs/reduced_models.md
  continuous:                   # thesis 2.2.1 fit (Coulomb): mu 0.1, gamma 0.8 rad
    mu: 0.1
    gamma_deg: 45.83662361046586  # 0.8 rad
    axial_stiffness: 8.17e6     # N: 2 packs x 12 layers x 0.185 mm x 9.2 mm x 200 GPa
  pushbelt:                     # thesis 2.2.3 fit: gamma 0.05 rad (r 0.5), 0 (r 1), 0.22 rad (r 2.5)
    ratio_low: 0.5
    gamma_low_deg: 2.864788975654116  # 0.05 rad
    gamma_med_deg: 0.0
    ratio_od: 2.5
    gamma_od_deg: 12.60507149287811  # 0.22 rad
    band_slip: faster
    inactive_arc: sheave-friction  # or stack: the band friction on sticking blocks goes into the stack
  shift:                        # estimates from the shift speeds of thesis fig 2.20
    ide_gain: 3.0e-7            # 1/N
    shafai_damping: 3.0e6       # N s/m
    cmm_gain: 6.0e-3
    cmm_force_exponent: 0.0
    cmm_reference_force: 20000  # N
  dynamics:                     # test rig of thesis fig 3.7, estimates
    primary_inertia: 0.25       # kg m^2
    secondary_inertia: 0.35     # kg m^2
  traction:                     # estimate shaped like thesis figs 3.1 and 4.5
    knee_slip: 0.01
    peak_slip: 0.025
    micro_slope: 5.0            # mu 0.05 at 1 % slip
    transition_slope: 1.6       # mu 0.074 at 2.5 %
    macro_slope: -0.5
  efficiency:                   # estimate of the size of thesis fig 4.4
    torque_loss_constant: 1.0   # N m
    torque_loss_per_clamping: 5.0e-5  # N m per N of Fs
    torque_loss_per_speed: 0.0
  pump:                         # estimate: 16 cm^3 per revolution
    displacement: 2.5e-6        # m^3/rad
    friction_torque: 0.5        # N m
    speed_ratio: 1.0
  clamping:
    strategy: factor
    safety_factor: 1.3
    safety_torque: 30           # N m, thesis 5.2
