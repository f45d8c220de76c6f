# Overdrive ratio of the thesis figures 2.15-2.19 (rg = 2.25); the rest is the P811 reference.
operation:
  ratio: 2.25
