# The P811 reference with crowned flanks: each flank an arc of 500 mm radius over its height, its
# top at the flank's middle, receding 1 um at 1 mm from it and 9 um at the flank's ends
# (pushbelt mesh --part block-pieces --crown-radius-mm 500; docs/block_mesh.md). Eight contact
# levels per flank resolve the pressure over the height.
belt:
  block:
    mesh: ../meshes/block_p811_crowned_flank.obj
    contact: mesh
    rocking_edge_radius: 0      # the mesh's front face is the rocking edge (the reference's 5 mm is the parametric block's)
contact:
  flank_points: 8
