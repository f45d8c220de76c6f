# MED ratio of the thesis figures 2.15-2.19 (rg = 1); the rest is the P811 reference.
operation:
  ratio: 1.0
