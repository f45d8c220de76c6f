# The P811 reference with every feature of the element-level physics work switched on, as the
# defaults would be if all of them became the defaults (docs/element_model.md, docs/performance.md):
# the configuration `make bench` times as BM_AllFeaturesStep and scripts/bench_steady.sh runs to a
# steady state. The embedded reference has the creeping flank stick of these; it keeps the
# earlier defaults of the others until the validation is rerun with them.
variator:
  primary:
    sheave:
      model: plate              # deformable sheaves on both pulleys (docs/sheaves.md)
  secondary:
    sheave:
      model: plate

belt:
  block:
    rocking_edge_radius: 0.005  # m, a convex rocking edge that rolls on its neighbour
  rings:
    node_placement: per_block   # one ring node per block: the ring follows the blocks
    axial_integration: implicit # the ring's axial stiffness does not set the time step

contact:
  flank_rows: 2                 # two rows of flank points across the thickness: pitch stiffness
  saddle_points: 2              # two saddle points per pack, across the thickness
  ring_ring:                    # per node at a node per block: the same stiffness per length of
    stiffness: 7.5e6            # belt as 3e7 N/m per node at 90 nodes (docs/element_model.md)
    tangential_stiffness: 5.0e6
  ring_pillar:
    enabled: true               # the packs against the blocks' necks
  ring_ring_normal: blocks      # the lower layer's surface across the nearest block
