#include "render/belt_scene.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>

#include "belt/belt_path.hpp"
#include "belt/block_mesh_file.hpp"
#include "belt/block_pieces.hpp"
#include "belt/block_surface_mesh.hpp"

namespace pushbelt {
namespace {

// Distance from the nearer pulley axis in the belt plane.
double radial_position(const Eigen::Vector3d& p, double center_distance) {
  const double to_primary = p.head<2>().norm();
  const double to_secondary = (p.head<2>() - Eigen::Vector2d(center_distance, 0)).norm();
  return std::min(to_primary, to_secondary);
}

// Belt-plane positions on each pulley: each moveable sheave moves the plane by half its travel,
// on opposite sides (pulleys/variator_geometry.hpp), zero at the aligned ratio.
struct BeltPlanes {
  double primary = 0, secondary = 0;
};
BeltPlanes belt_planes(const VariatorDims& d, const BeltPath& path) {
  const SheavePositions now = sheave_positions(d, path);
  const SheavePositions aligned = sheave_positions(d, belt_path_for_ratio(d, d.aligned_ratio));
  return {0.5 * (now.xp - aligned.xp), -0.5 * (now.xs - aligned.xs)};
}

}  // namespace

SheaveShape sheave_shape(const Scenario& s, PulleyRole pulley) {
  const PulleySetParams& p = pulley == PulleyRole::primary ? s.variator.primary : s.variator.secondary;
  SheaveShape shape;
  shape.inner_radius = std::max(0.004, p.min_running_radius + s.belt.block.bottom_y() - 0.003);
  // Rims just above the saddles at the largest radius, and clear of the other pulley's rim.
  const double rim_p = s.variator.primary.max_running_radius + s.belt.block.saddle_height + 0.001;
  const double rim_s = s.variator.secondary.max_running_radius + s.belt.block.saddle_height + 0.001;
  const double fit = std::min(1.0, (s.variator.center_distance - 0.002) / (rim_p + rim_s));
  shape.outer_radius = fit * (pulley == PulleyRole::primary ? rim_p : rim_s);
  shape.wedge_angle = s.variator.wedge_angle;
  shape.back_thickness = 0.006;
  return shape;
}

std::vector<PulleyDrawing> pulley_drawings(const Scenario& s) {
  const VariatorDims d = s.variator_dims();
  const BeltPath path = belt_path_for_ratio(d, s.operation.ratio);
  const BeltPlanes planes = belt_planes(d, path);
  std::vector<PulleyDrawing> out;
  for (PulleyRole role : {PulleyRole::primary, PulleyRole::secondary}) {
    const bool primary = role == PulleyRole::primary;
    PulleyDrawing p;
    p.axis_point = Eigen::Vector3d(primary ? 0.0 : d.center_distance, 0.0, primary ? planes.primary : planes.secondary);
    p.running_radius = primary ? path.Rp : path.Rs;
    const SheaveShape shape = sheave_shape(s, role);
    // The groove's half-width at radius r is half the pitch width plus (r - R) tan(beta).
    const double half_gap_inner = 0.5 * s.belt.block.width + (shape.inner_radius - p.running_radius) * std::tan(shape.wedge_angle);
    for (int side : {1, -1}) {
      SheaveDrawing sh;
      sh.facing = -side;  // the sheave at +z looks towards -z
      sh.face_at_inner = side * half_gap_inner;
      sh.inner_radius = shape.inner_radius;
      sh.outer_radius = shape.outer_radius;
      sh.wedge_angle = shape.wedge_angle;
      sh.back_thickness = shape.back_thickness;
      p.sheaves.push_back(sh);
    }
    out.push_back(p);
  }
  return out;
}

TriangleMesh scenario_block_mesh(const Scenario& s) {
  // With mesh contact the picture shows the pieces the contacts were read off, each closed on its own.
  if (s.belt.block_contact == "mesh") {
    return joined(s.belt.block_mesh == "parametric" ? reference_block_pieces(s.belt.block) : load_named_meshes(s.belt.block_mesh));
  }
  if (s.belt.block_mesh == "parametric") return block_surface_mesh(s.belt.block);
  return load_block_mesh(s.belt.block_mesh, s.belt.block, s.source).mesh;
}

void set_scene_field(Scene& scene, Field field) {
  const FieldSpec& f = field_spec(field);
  scene.field_label = f.label;
  scene.field_unit = f.display_unit;
  scene.field_display_scale = f.display_scale;
}

Scene build_initial_belt_scene(const Scenario& s, Field field, CameraPreset camera) {
  const VariatorDims d = s.variator_dims();
  const BeltPath path = belt_path_for_ratio(d, s.operation.ratio);
  const BeltPlanes planes = belt_planes(d, path);
  const FieldSpec& spec = field_spec(field);
  Scene scene;
  set_scene_field(scene, field);
  scene.camera.preset = camera;
  scene.block_meshes.push_back(scenario_block_mesh(s));
  scene.pulleys = pulley_drawings(s);

  // Blocks: front faces (rocking edges) at even spacing on the pitch line.
  const BeltCurve pitch(path, d.center_distance, 0.0, planes.primary, planes.secondary);
  const int n_blocks = block_count(s.belt.length, s.belt.play, s.belt.block.thickness);
  for (int i = 0; i < n_blocks; ++i) {
    const PathPoint p = pitch.at(pitch.length() * i / n_blocks);
    BlockInstance b;
    b.position = p.position;
    b.rotation.col(0) = p.tangent;
    b.rotation.col(1) = p.normal;
    b.rotation.col(2) = p.tangent.cross(p.normal);
    if (spec.on_blocks) b.value = field == Field::radial_position ? radial_position(p.position, d.center_distance) : 0.0;
    scene.blocks.push_back(b);
  }

  // Ring layers: belt.rings.nodes_per_layer nodes evenly spaced on each layer's offset curve.
  const double across = 0.5 * (s.belt.block.neck_width + s.belt.rings.width);
  for (int side : {1, -1}) {
    for (int k = 0; k < s.belt.rings.layers; ++k) {
      const double offset = s.belt.block.saddle_height + (k + 0.5) * s.belt.rings.thickness;
      const BeltCurve curve(path, d.center_distance, offset, planes.primary + side * across, planes.secondary + side * across);
      const int n_nodes = std::max(16, s.belt.rings.nodes_per_layer);
      RingLayer ring;
      ring.width = s.belt.rings.width;
      ring.thickness = s.belt.rings.thickness;
      for (int j = 0; j < n_nodes; ++j) {
        const PathPoint p = curve.at(curve.length() * j / n_nodes);
        ring.nodes.push_back(p.position);
        if (spec.on_rings) ring.values.push_back(field == Field::radial_position ? radial_position(p.position, d.center_distance) : 0.0);
      }
      scene.rings.push_back(std::move(ring));
    }
  }

  char caption[512];
  std::snprintf(caption, sizeof caption, "pushbelt  |  %s  |  rg = %.3f  |  %d blocks, 2 x %d ring layers  |  assembled belt on the rigid path%s",
                s.source.c_str(), path.ratio, n_blocks, s.belt.rings.layers,
                field == Field::radial_position ? "" : " (field zero until simulated)");
  scene.caption = caption;
  return scene;
}

}  // namespace pushbelt
