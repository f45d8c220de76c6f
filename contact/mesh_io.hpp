// Triangle meshes from and to files: OBJ, STL and glTF in through assimp, OBJ and STL out (for
// the mesh generator). Mesh files hold coordinates in metres in the body's own frame.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "contact/mesh.hpp"

namespace pushbelt {

// Why a mesh file could not be used; the message says what is wrong with the file, callers add
// which input named it.
class MeshFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads every mesh of the file (node transforms applied), triangulated, with vertices that share a
// position merged, so is_closed() can tell a watertight surface. Throws MeshFileError when the
// file is missing, unreadable, not a mesh format assimp knows, or holds no triangles.
TriangleMesh load_mesh(const std::string& path);

// One named part of a mesh file: an OBJ object ('o name'), a glTF node or any mesh of the file,
// named by its node (or, for an unnamed node, by its mesh).
struct NamedMesh {
  std::string name;
  TriangleMesh mesh;
};

// Reads every part of the file separately, each with its node transforms applied and its
// coincident vertices merged. Throws MeshFileError as load_mesh does.
std::vector<NamedMesh> load_named_meshes(const std::string& path);

// The parts as one mesh, each still closed on its own (no vertices merged across parts): for mass
// properties and pictures.
TriangleMesh joined(const std::vector<NamedMesh>& parts);

// Writes the parts as one OBJ file, each an object of its name.
void write_named_obj(const std::vector<NamedMesh>& parts, const std::string& path);

// Merges vertices closer than `tolerance` (same grid cell of that size), drops triangles that
// collapse, and returns how many vertices were merged away.
int merge_duplicate_vertices(TriangleMesh& mesh, double tolerance);

// Writes the mesh as OBJ (text) or binary STL, chosen by the extension (.obj, .stl). Throws
// MeshFileError for another extension or a file that cannot be written.
void write_mesh(const TriangleMesh& mesh, const std::string& path);

}  // namespace pushbelt
