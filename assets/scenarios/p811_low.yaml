# LOW ratio of the thesis figures 2.15-2.19 (rg = 0.45); the rest is the P811 reference.
operation:
  ratio: 0.45
