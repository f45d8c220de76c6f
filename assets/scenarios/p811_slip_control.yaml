# The P811 reference under slip control (docs/control.md): the gain-scheduled PI of thesis ch. 7
# holds 2 % slip on the secondary clamping force. The secondary carries the beltbox's load motor
# (0.35 kg m^2 with the shaft, thesis fig 3.7, as reduced.dynamics.secondary_inertia): with the
# bare shaft's 0.02 kg m^2 the slip on the falling branch of the traction curve runs away faster
# than a 20 Hz actuator can follow, and the scenario is refused naming control.actuator_bandwidth.
variator:
  secondary:
    shaft_inertia: 0.35
control:
  clamping: slip
simulation:
  ramp_time: 0.03
  end_time: 0.4
