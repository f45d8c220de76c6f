// `pushbelt mesh`: writes the block or a sheave of a scenario as a closed triangle mesh (OBJ or
// STL, metres, the part's own frame), from the parametric geometry. assets/meshes/ holds the
// reference belt's meshes made by this command.
#include <cstdio>
#include <iostream>

#include "belt/block_surface_mesh.hpp"
#include "contact/mesh_io.hpp"
#include "render/belt_scene.hpp"
#include "sim/cli/cli.hpp"

namespace pushbelt {
namespace {

struct MeshOptions {
  ScenarioArgs scenario;
  std::string part;
  std::string out;
  int segments = 120;
};

constexpr const char* part_choices = "block, primary-sheave, secondary-sheave";

int run_mesh(const MeshOptions& o) {
  if (o.part != "block" && o.part != "primary-sheave" && o.part != "secondary-sheave") {
    bad_option("--part", "unknown part '" + o.part + "'", part_choices);
  }
  if (o.segments < 8 || o.segments > 4096) bad_option("--segments", std::to_string(o.segments) + " is out of range", "8 <= value <= 4096");
  const Scenario sc = o.scenario.load();
  TriangleMesh mesh;
  double density = sc.belt.block.density;
  if (o.part == "block") {
    mesh = block_surface_mesh(sc.belt.block);
  } else {
    mesh = sheave_mesh(sheave_shape(sc, o.part == "primary-sheave" ? PulleyRole::primary : PulleyRole::secondary), o.segments);
  }
  try {
    write_mesh(mesh, o.out);
  } catch (const MeshFileError& e) {
    bad_option("--out", e.what(), "a writable path ending in .obj or .stl");
  }
  const MassProperties m = mesh_mass_properties(mesh, density);
  std::printf("Wrote %s: %s, %zu vertices, %zu triangles, %s, volume %.6g m^3, mass %.6g kg at %.0f kg/m^3\n", o.out.c_str(),
              o.part.c_str(), mesh.vertices.size(), mesh.triangles.size(), is_closed(mesh) ? "closed" : "NOT closed", m.volume,
              m.mass, density);
  if (o.part == "block") {
    const MassProperties p = block_mass_properties(sc.belt.block);
    std::printf("  parametric block: volume %.6g m^3 (mesh differs by %.2g %%)\n", p.volume, 100 * (m.volume - p.volume) / p.volume);
  }
  return 0;
}

}  // namespace

Command add_mesh_command(CLI::App& parent) {
  auto o = std::make_shared<MeshOptions>();
  CLI::App* app = parent.add_subcommand("mesh", "Write the block or a sheave as a closed triangle mesh (OBJ or STL, metres)");
  o->scenario.add_to(app);
  app->add_option("--part", o->part, std::string("Which part: ") + part_choices)->required();
  app->add_option("--out", o->out, "Output file (.obj or .stl)")->required();
  app->add_option("--segments", o->segments, "Sheaves: steps around the axis (default 120)");
  return {app, [o] { return run_mesh(*o); }};
}

}  // namespace pushbelt
