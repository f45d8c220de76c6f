# Thesis fig 2.19 on the element level, LOW: Psi at 19 torque ratios tau = -0.9..0.9 (step 0.1),
# Tp = tau Tmax of the reduced pushbelt model at 20 kN (Tmax 84.918 / 67.278 N m for tau > 0 / < 0).
# The runs as the validation's Psi points run them (docs/validation.md): about 10 m/s of belt
# speed, the primary sheave held at the ratio, the secondary clamped with 20 kN; the bounded
# creep across the running direction (docs/element_model.md) and the warm start from the reduced
# model (no load ramp); stopped when steady, at the latest after 3 revolutions (0.0665 s each),
# averaged over windows of a quarter revolution. docs/performance.md, "Fig 2.19", has the timing.
scenario: ../scenarios/p811_low.yaml
set:
  operation.primary_speed: 300
  operation.primary_drive: speed
  operation.primary_sheave: position
  operation.secondary_sheave: force
  operation.secondary_load: torque
  contact.block_pulley.stick_relaxation_time: 3.0e-5
  contact.block_pulley.stick_creep_length: 2.0e-5
  contact.block_pulley.stick_creep_bound: radial
  simulation.warm_start: reduced
  simulation.ramp_time: 0
  simulation.stop_at_steady_state: true
  simulation.threads: 1
  simulation.average_window: 0.01663
  simulation.end_time: 0.1995
vary:
  operation.primary_torque: [-60.55, -53.822, -47.095, -40.367, -33.639, -26.911, -20.183, -13.456, -6.728, 0.0, 8.492, 16.984, 25.476, 33.967, 42.459, 50.951, 59.443, 67.935, 76.427]
