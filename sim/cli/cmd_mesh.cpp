// `pushbelt mesh`: writes the block or a sheave of a scenario as a closed triangle mesh (OBJ or
// STL, metres, the part's own frame), from the parametric geometry, or the block as named convex
// pieces (OBJ objects) for belt.block.contact: mesh, with a crowned flank or a moved rocking edge
// if asked. assets/meshes/ holds the reference belt's meshes made by this command.
#include <cstdio>
#include <iostream>

#include <cmath>
#include <optional>

#include "belt/block_pieces.hpp"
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
  double crown_radius_mm = 0;
  std::optional<double> crown_height_mm;  // not given: the flank's middle
  double rocking_edge_shift_mm = 0;
  double rocking_edge_radius_mm = 0;
};

constexpr const char* part_choices = "block, block-pieces, primary-sheave, secondary-sheave";

// The block's convex pieces with the asked-for variant, written as one OBJ object per piece.
int write_block_pieces(const MeshOptions& o, const Scenario& sc) {
  const BlockGeometry& g = sc.belt.block;
  if (o.out.size() < 4 || o.out.substr(o.out.size() - 4) != ".obj") bad_option("--out", "'" + o.out + "': pieces are written as OBJ objects", "a path ending in .obj");
  BlockPieceShape shape;
  if (!(o.crown_radius_mm == 0 || (o.crown_radius_mm >= 5 && o.crown_radius_mm <= 10000))) {
    bad_option("--crown-radius-mm", std::to_string(o.crown_radius_mm) + " is out of range", "0 (flat) or 5 <= value <= 10000");
  }
  shape.flank_crown_radius = o.crown_radius_mm * 1e-3;
  const double y0 = g.bottom_y() * 1e3, y1 = g.saddle_height * 1e3;
  if (o.crown_height_mm && !(*o.crown_height_mm >= y0 && *o.crown_height_mm <= y1)) {
    bad_option("--crown-height-mm", std::to_string(*o.crown_height_mm) + " is not on the flank",
               std::to_string(y0) + " <= value <= " + std::to_string(y1) + " (block frame, the rocking edge at 0)");
  }
  if (o.crown_height_mm) shape.flank_crown_height = *o.crown_height_mm * 1e-3;
  if (!(o.rocking_edge_shift_mm > y0 && o.rocking_edge_shift_mm < y1)) {
    bad_option("--rocking-edge-shift-mm", std::to_string(o.rocking_edge_shift_mm) + " moves the edge off the flank",
               std::to_string(y0) + " < value < " + std::to_string(y1) + " (bottom to saddle)");
  }
  shape.rocking_edge_shift = o.rocking_edge_shift_mm * 1e-3;
  // The keys' own range for a cylinder edge (belt.block.rocking_edge_radius), from a tenth of a
  // millimetre: below it the arc's facets are shorter than a micrometre.
  if (!(o.rocking_edge_radius_mm == 0 || (o.rocking_edge_radius_mm >= 0.1 && o.rocking_edge_radius_mm <= 50))) {
    bad_option("--rocking-edge-radius-mm", std::to_string(o.rocking_edge_radius_mm) + " is out of range", "0 (sharp) or 0.1 <= value <= 50");
  }
  shape.rocking_edge_radius = o.rocking_edge_radius_mm * 1e-3;
  std::vector<NamedMesh> pieces;
  try {
    pieces = reference_block_pieces(g, shape);
  } catch (const std::invalid_argument& e) {
    const char* option = shape.flank_crown_radius > 0 ? "--crown-radius-mm" : shape.rocking_edge_radius > 0 ? "--rocking-edge-radius-mm" : "--rocking-edge-shift-mm";
    if (std::string(e.what()).rfind("a saddle crown", 0) == 0) {
      bad_option("belt.block.saddle_crown_radius_mm", e.what(), "a crown whose ends stay above the rocking edge");
    }
    bad_option(option, e.what(), "a crown and an edge that leave the flank a flank");
  }
  try {
    write_named_obj(pieces, o.out);
  } catch (const MeshFileError& e) {
    bad_option("--out", e.what(), "a writable path ending in .obj");
  }
  const MassProperties m = mesh_mass_properties(joined(pieces), g.density);
  std::printf("Wrote %s: %zu convex pieces (", o.out.c_str(), pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) std::printf("%s%s", i ? ", " : "", pieces[i].name.c_str());
  std::printf("), volume %.6g m^3, mass %.6g kg at %.0f kg/m^3\n", m.volume, m.mass, g.density);
  if (shape.flank_crown_radius > 0) std::printf("  flanks crowned: radius %.6g mm\n", o.crown_radius_mm);
  if (g.saddle_crown_radius > 0) std::printf("  saddles crowned across the belt: radius %.6g mm (belt.block.saddle_crown_radius_mm)\n", g.saddle_crown_radius * 1e3);
  if (shape.rocking_edge_shift != 0) std::printf("  rocking edge moved %+.6g mm radially\n", o.rocking_edge_shift_mm);
  if (shape.rocking_edge_radius > 0) std::printf("  rocking edge rounded: radius %.6g mm in %d facets\n", o.rocking_edge_radius_mm, shape.edge_facets);
  return 0;
}

int run_mesh(const MeshOptions& o) {
  if (o.part != "block" && o.part != "block-pieces" && o.part != "primary-sheave" && o.part != "secondary-sheave") {
    bad_option("--part", "unknown part '" + o.part + "'", part_choices);
  }
  if (o.segments < 8 || o.segments > 4096) bad_option("--segments", std::to_string(o.segments) + " is out of range", "8 <= value <= 4096");
  const bool variant = o.crown_radius_mm != 0 || o.crown_height_mm || o.rocking_edge_shift_mm != 0 || o.rocking_edge_radius_mm != 0;
  if (variant && o.part != "block-pieces") bad_option("--part", "the crown and rocking-edge options shape the block's pieces", "--part block-pieces with them");
  const Scenario sc = o.scenario.load();
  if (o.part == "block-pieces") return write_block_pieces(o, sc);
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
  app->add_option("--crown-radius-mm", o->crown_radius_mm, "block-pieces: flanks crowned over their height with this radius (default 0: flat)");
  app->add_option("--crown-height-mm", o->crown_height_mm, "block-pieces: height of the crown's top in the block frame (default: the flank's middle)");
  app->add_option("--rocking-edge-shift-mm", o->rocking_edge_shift_mm, "block-pieces: the rocking edge moved radially, outward > 0 (default 0)");
  app->add_option("--rocking-edge-radius-mm", o->rocking_edge_radius_mm,
                  "block-pieces: the rocking edge rounded to an arc of this radius, tangent to the front face and the taper (default 0: sharp)");
  return {app, [o] { return run_mesh(*o); }};
}

}  // namespace pushbelt
