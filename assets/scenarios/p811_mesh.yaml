# The P811 reference with its contacts read off the block's convex pieces (belt.block.contact:
# mesh; docs/block_mesh.md): the reference block's own pieces, assets/meshes/block_p811_pieces.obj,
# so the run is the parametric one with a sharp rocking edge (belt.block.rocking_edge_radius: 0) to
# rounding. Edit that file's pieces (or write a variant with
# pushbelt mesh --part block-pieces) and point belt.block.mesh at the result.
belt:
  block:
    mesh: ../meshes/block_p811_pieces.obj
    contact: mesh
    rocking_edge_radius: 0      # the mesh's front face is the rocking edge (the reference's 5 mm is the parametric block's)
