# The P811 reference with every feature of the element-level physics work switched on, as the
# defaults would be if all of them became the defaults (docs/element_model.md, docs/performance.md):
# the configuration `make bench` times as BM_AllFeaturesStep and scripts/bench_steady.sh runs to a
# steady state. The embedded reference has the creeping flank stick, the pitch stiffness (two flank
# rows, two saddle points, a 5 mm rocking edge) and the lateral guidance of the packs (neck walls,
# ring-ring normals across the blocks) of these; it keeps rigid sheaves and 90 ring nodes per layer
# until the step is cheap enough (docs/performance.md).
variator:
  primary:
    sheave:
      model: plate              # deformable sheaves on both pulleys (docs/sheaves.md)
  secondary:
    sheave:
      model: plate

belt:
  rings:
    node_placement: per_block   # one ring node per block: the ring follows the blocks
    axial_integration: implicit # the ring's axial stiffness does not set the time step

contact:
  ring_ring:                    # per node at a node per block: the same stiffness per length of
    stiffness: 7.5e6            # belt as 3e7 N/m per node at 90 nodes (docs/element_model.md)
    tangential_stiffness: 5.0e6
