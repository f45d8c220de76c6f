# Thesis fig 2.19 on the element level, MED: Psi at 19 torque ratios tau = -0.9..0.9 (step 0.1),
# Tp = tau Tmax of the reduced pushbelt model at 20 kN (Tmax 176.402 / 176.402 N m for tau > 0 / < 0).
# The runs as the validation's Psi points run them (docs/validation.md): about 10 m/s of belt
# speed, the primary sheave held at the ratio, the secondary clamped with 20 kN; the bounded
# creep across the running direction (docs/element_model.md) and the warm start from the reduced
# model (no load ramp); stopped when steady, at the latest after 3 revolutions (0.0601 s each),
# averaged over windows of a quarter revolution. docs/performance.md, "Fig 2.19", has the timing.
scenario: ../scenarios/p811_med.yaml
set:
  operation.primary_speed: 200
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
  simulation.average_window: 0.01503
  simulation.end_time: 0.1803
vary:
  operation.primary_torque: [-158.761, -141.121, -123.481, -105.841, -88.201, -70.561, -52.92, -35.28, -17.64, 0.0, 17.64, 35.28, 52.92, 70.561, 88.201, 105.841, 123.481, 141.121, 158.761]
