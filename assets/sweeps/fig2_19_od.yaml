# Thesis fig 2.19 on the element level, OD: Psi at 19 torque ratios tau = -0.9..0.9 (step 0.1),
# Tp = tau Tmax of the reduced pushbelt model at 20 kN (Tmax 231.497 / 232.894 N m for tau > 0 / < 0).
# The runs as the validation's Psi points run them (docs/validation.md): about 10 m/s of belt
# speed, the primary sheave held at the ratio, the secondary clamped with 20 kN; the bounded
# creep across the running direction (docs/element_model.md) and the warm start from the reduced
# model (no load ramp); stopped when steady, at the latest after 3 revolutions (0.0597 s each),
# averaged over windows of a quarter revolution. docs/performance.md, "Fig 2.19", has the timing.
scenario: ../scenarios/p811_od.yaml
set:
  operation.primary_speed: 150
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
  simulation.average_window: 0.01493
  simulation.end_time: 0.1791
vary:
  operation.primary_torque: [-209.605, -186.316, -163.026, -139.737, -116.447, -93.158, -69.868, -46.579, -23.289, 0.0, 23.15, 46.299, 69.449, 92.599, 115.749, 138.898, 162.048, 185.198, 208.347]
