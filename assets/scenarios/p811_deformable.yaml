# The P811 reference with deformable sheaves on both pulleys (annular-plate compliance, tilt on the
# shaft, Fourier modes up to n = 3; docs/sheaves.md): spiral running and creep-mode shifting.
variator:
  primary:
    sheave:
      model: plate
  secondary:
    sheave:
      model: plate
