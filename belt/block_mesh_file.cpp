#include "belt/block_mesh_file.hpp"

#include <Eigen/Geometry>

#include <cstdio>
#include <filesystem>

#include "contact/mesh_io.hpp"

namespace pushbelt {
namespace {

constexpr const char* allowed_text =
    "'parametric' or a closed, outward-oriented triangle mesh file (OBJ, STL, glTF) in metres in the block frame, "
    "relative paths from the scenario file's folder";

}  // namespace

std::string resolve_block_mesh_path(const std::string& value, const std::string& written_in) {
  namespace fs = std::filesystem;
  const fs::path p(value);
  if (p.is_absolute()) return value;
  std::error_code ec;
  fs::path base = fs::current_path(ec);
  if (!written_in.empty() && fs::is_regular_file(written_in, ec)) base = fs::absolute(fs::path(written_in), ec).parent_path();
  // Absolute, so resolving the result again (from another folder) names the same file.
  return (base / p).lexically_normal().string();
}

BlockMeshFile load_block_mesh_file(const std::string& value, const BlockGeometry& geometry, const std::string& scenario_file) {
  BlockMeshFile out;
  out.path = resolve_block_mesh_path(value, scenario_file);
  auto fail = [&](const std::string& problem) -> void {
    throw BlockMeshError(problem, allowed_text);
  };
  try {
    out.mesh = load_mesh(out.path);
  } catch (const MeshFileError& e) {
    fail(e.what());
  }
  if (!is_closed(out.mesh)) {
    fail("'" + out.path + "' is not a closed surface (some edge is not shared by exactly two triangles of opposite direction)");
  }
  Eigen::Vector3d lo = out.mesh.vertices.front(), hi = lo;
  for (const auto& v : out.mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double extent = (hi - lo).maxCoeff();
  if (!(extent >= block_mesh_min_extent && extent <= block_mesh_max_extent)) {
    char text[160];
    std::snprintf(text, sizeof text, "'%s' is %.4g m across, not a block size (is it in millimetres?)", out.path.c_str(), extent);
    fail(text);
  }
  out.mass = mesh_mass_properties(out.mesh, geometry.density);
  if (!(out.mass.volume > 0)) {
    fail("'" + out.path + "' encloses no positive volume (are its triangles inward-facing?)");
  }
  out.parametric = block_mass_properties(geometry);
  out.volume_difference = (out.mass.volume - out.parametric.volume) / out.parametric.volume;
  out.center_of_mass_difference = (out.mass.center_of_mass - out.parametric.center_of_mass).norm() / (geometry.top_y() - geometry.bottom_y());
  out.inertia_difference = (out.mass.inertia - out.parametric.inertia).norm() / out.parametric.inertia.norm();
  return out;
}

std::string block_mesh_comparison_text(const BlockMeshFile& m) {
  char text[512];
  std::snprintf(text, sizeof text,
                "block mesh %s: %zu triangles, mass %.4g g; vs parametric: volume %+.3g %%, centre of mass %.3g %% of the height, "
                "inertia %.3g %%",
                m.path.c_str(), m.mesh.triangles.size(), m.mass.mass * 1e3, 100 * m.volume_difference, 100 * m.center_of_mass_difference,
                100 * m.inertia_difference);
  return text;
}

}  // namespace pushbelt
