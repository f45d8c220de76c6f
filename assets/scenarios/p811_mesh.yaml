# The P811 reference with its contacts read off the block's convex pieces (belt.block.contact:
# mesh; docs/block_mesh.md): the reference block's own pieces, assets/meshes/block_p811_pieces.obj,
# so the run is the parametric one to rounding. Edit that file's pieces (or write a variant with
# pushbelt mesh --part block-pieces) and point belt.block.mesh at the result.
belt:
  block:
    mesh: ../meshes/block_p811_pieces.obj
    contact: mesh
