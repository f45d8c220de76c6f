# The P811 reference with deformable sheaves on both pulleys (annular-plate compliance, tilt on the
# shaft, Fourier modes up to n = 3; docs/sheaves.md): spiral running and creep-mode shifting.
variator:
  primary:
    sheave:
      model: plate
  secondary:
    sheave:
      model: plate
# A held slip counts from the zero-load ratio: on these sheaves the free belt runs 0.3 % (LOW) to
# 2.8 % (OD) slower than the rigid geometry's rg (docs/sheaves.md, "Held slip on deflecting sheaves").
operation:
  slip_reference: zero-load
