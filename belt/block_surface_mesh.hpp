// The block as one watertight surface with shared vertices: the form mesh files need. block_mesh()
// of block_geometry.hpp builds the block from separate closed pieces, which is right for its mass
// properties but not a single surface once a file reader joins coincident vertices; this mesh is
// what `pushbelt mesh --part block` writes and what the renderer draws.
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

#include "belt/block_geometry.hpp"
#include "contact/mesh.hpp"

namespace pushbelt {

// The block's outline across the belt as (y, z) points in the block frame, counter-clockwise seen
// from +x: bottom, flanks through the rocking edge to the saddles, neck, head. Index 1 and the
// second to last are the two ends of the rocking edge (y = 0).
std::vector<Eigen::Vector2d> block_outline(const BlockGeometry& g);

// Closed, outward-oriented surface of the block (nose and hole left out, as in block_mesh): the
// outline extruded from the back face x = -thickness to the front face, which is flat above the
// rocking edge and tapered below it. Same solid as block_mesh, so the same mass properties.
TriangleMesh block_surface_mesh(const BlockGeometry& g);

// Triangles of a simple polygon given counter-clockwise (ear clipping): index triples into
// `polygon`, counter-clockwise. Vertices lying on a candidate ear's edge block that ear, so a
// polygon with collinear vertices gets no T-junctions.
std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<Eigen::Vector2d>& polygon);

}  // namespace pushbelt
