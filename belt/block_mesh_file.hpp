// A block mesh given in the scenario (belt.block.mesh: a file instead of "parametric"): loaded,
// checked, and used for the block's mass properties, compared with the parametric block so a
// researcher sees how far the two differ.
#pragma once

#include <stdexcept>
#include <string>

#include "belt/block_geometry.hpp"
#include "contact/mesh.hpp"

namespace pushbelt {

// Sizes a block mesh may have: coordinates are metres in the block frame, so a block of 1 mm to
// 100 mm across; anything else is a unit or export mistake (a mesh in millimetres is 1000x too big).
inline constexpr double block_mesh_min_extent = 1e-3;  // [m]
inline constexpr double block_mesh_max_extent = 0.1;   // [m]

struct BlockMeshFile {
  std::string path;            // the file read (relative paths resolved)
  TriangleMesh mesh;           // block frame, metres, coincident vertices joined
  MassProperties mass;         // from the closed mesh at belt.block.density
  MassProperties parametric;   // block_mass_properties of the belt.block.* keys
  // Relative differences mesh vs parametric: (mesh - parametric) / parametric for the volume,
  // |com difference| / block height for the centre of mass, Frobenius norm of the inertia
  // difference over that of the parametric inertia.
  double volume_difference = 0;
  double center_of_mass_difference = 0;
  double inertia_difference = 0;
};

// The file a belt.block.mesh value names: absolute as given; relative to the folder of the
// scenario file it was written in; relative to the working directory when it came from the
// command line or the embedded reference (written_in not an existing file's path).
std::string resolve_block_mesh_path(const std::string& value, const std::string& written_in);

// A block mesh that cannot be used: what is wrong with it and what is allowed (the scenario layer
// turns it into an input error naming the file, line and key).
class BlockMeshError : public std::runtime_error {
 public:
  BlockMeshError(const std::string& problem, std::string allowed)
      : std::runtime_error(problem + " (allowed: " + allowed + ")"), problem_(problem), allowed_(std::move(allowed)) {}
  const std::string& problem() const { return problem_; }
  const std::string& allowed() const { return allowed_; }

 private:
  std::string problem_, allowed_;
};

// Loads and checks the block mesh: the file must exist and be readable, be a mesh format assimp
// reads, form a closed consistently oriented surface, enclose a positive volume and be 1 mm to
// 100 mm across. Relative paths are resolved from `scenario_file`'s folder. Any failure throws
// BlockMeshError.
BlockMeshFile load_block_mesh_file(const std::string& value, const BlockGeometry& geometry, const std::string& scenario_file);

// One line for reports: "block mesh FILE: volume +0.12 %, centre of mass 0.3 %, inertia 0.5 % vs parametric".
std::string block_mesh_comparison_text(const BlockMeshFile& m);

}  // namespace pushbelt
