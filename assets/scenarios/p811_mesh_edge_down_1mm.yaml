# The P811 reference with the rocking edge 1 mm further in: the front face is flat down to 1 mm
# below the pitch line and tapers below that to the same bottom thickness
# (pushbelt mesh --part block-pieces --rocking-edge-shift-mm -1; docs/block_mesh.md). The blocks
# push one another on a circle 1 mm inside the one their flanks run on.
belt:
  block:
    mesh: ../meshes/block_p811_edge_down_1mm.obj
    contact: mesh
    rocking_edge_radius: 0      # the mesh's front face is the rocking edge (the reference's 5 mm is the parametric block's)
