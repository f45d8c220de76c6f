# The P811 reference with a rounded rocking edge: an arc of 5 mm radius tangent to the flat front
# face and to the taper, in 16 facets (pushbelt mesh --part block-pieces --rocking-edge-radius-mm 5;
# docs/block_mesh.md). Neighbours roll on it: the contact point follows their relative pitch over
# the taper's 7.1 deg, 0.6 mm of height, where the sharp edge pivots on one line.
belt:
  block:
    mesh: ../meshes/block_p811_rounded_edge_5mm.obj
    contact: mesh
    rocking_edge_radius: 0      # the mesh's front face is the rocking edge (the reference's 5 mm is the parametric block's)
