// What a belt picture shows, independent of the simulator's internals: block meshes placed by
// pose, ring layers as closed node polylines, the pulleys' sheaves as cones, one scalar field
// with its label and unit, and the camera. Fill it from per-block poses and field arrays and from
// ring node arrays (build_initial_belt_scene does so for the assembled belt); the renderer only
// reads it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "contact/mesh.hpp"

namespace pushbelt {

inline constexpr double no_value = std::numeric_limits<double>::quiet_NaN();

// One block: its mesh (Scene::block_meshes) in the block frame of belt/block_geometry.hpp, placed
// by the pose of that frame.
struct BlockInstance {
  int mesh = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();     // block-frame origin (rocking edge, mid-plane) [m]
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // columns: the block's x, y, z axes in the world
  double value = no_value;                                 // field value [SI]; NaN: drawn in steel
};

// A block placed by a unit quaternion, as the simulator stores orientations.
BlockInstance block_at(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation, double value = no_value, int mesh = 0);

// One ring layer: a closed loop of nodes in belt order, drawn as a band of the given width and
// thickness centred on the node line.
struct RingLayer {
  std::vector<Eigen::Vector3d> nodes;                 // [m]
  std::vector<double> values;                         // per node [SI]; empty or NaN: steel
  Eigen::Vector3d across = Eigen::Vector3d::UnitZ();  // direction of the band's width
  double width = 0;                                   // [m]
  double thickness = 0;                               // [m]
};

// One sheave as drawn: a disc whose groove-side face is a cone (pulleys/sheave_mesh.hpp).
// Axial coordinates are measured along `axis` from the pulley's axis_point.
struct SheaveDrawing {
  double face_at_inner = 0;  // axial position of the face at the inner radius [m]
  int facing = 1;            // +1: the face looks along +axis (body behind it), -1: along -axis
  double inner_radius = 0;   // [m]
  double outer_radius = 0;   // [m]
  double wedge_angle = 0;    // beta [rad]
  double back_thickness = 0; // body behind the face at the rim [m]
};

// A pulley: its axis, the belt's running radius on it (for camera framing) and its two sheaves.
struct PulleyDrawing {
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();  // on the axis, in the belt plane [m]
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double running_radius = 0;                             // [m]
  std::vector<SheaveDrawing> sheaves;
};

enum class CameraPreset { side, isometric, primary_entry, wrap, custom };

// The camera: a preset framed from the scene's extent when drawn, or a custom view.
struct Camera {
  CameraPreset preset = CameraPreset::isometric;
  // custom only:
  Eigen::Vector3d eye = Eigen::Vector3d(0, 0, 1);
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  double fov_y = 0.5;             // vertical field of view [rad]; 0: orthographic
  double ortho_half_height = 0.1; // orthographic only [m]
};

struct Scene {
  std::vector<TriangleMesh> block_meshes;
  std::vector<BlockInstance> blocks;
  std::vector<RingLayer> rings;
  std::vector<PulleyDrawing> pulleys;  // [0] primary, [1] secondary (the close-up presets need both)

  // The field the values belong to, for the colour bar.
  std::string field_label;           // "Radial position"
  std::string field_unit;            // shown unit, "mm"
  double field_display_scale = 1.0;  // SI value * scale = shown value
  // Fixed colour range [SI] (frame sequences keep one scale); otherwise the values' own range.
  std::optional<double> field_min, field_max;

  std::string caption;  // one line at the bottom: what this picture is
  Camera camera;
};

struct Bounds {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  bool empty() const { return !(lo.x() <= hi.x()); }
  void add(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  Eigen::Vector3d center() const { return 0.5 * (lo + hi); }
};

// Extent of everything drawn (block meshes at their poses, ring bands, sheave rims).
Bounds scene_bounds(const Scene& scene);

// The colour range of the scene's field [SI]: the fixed range when set, else the finite values'
// range, widened when all values are equal (so one value still maps to the bottom of the bar).
// Empty when nothing carries a value.
struct FieldRange {
  double lo = 0, hi = 1;
};
std::optional<FieldRange> field_range(const Scene& scene);

// The world transform of a sheave's own frame (pulleys/sheave_mesh.hpp) for drawing.
Eigen::Matrix4d sheave_transform(const PulleyDrawing& pulley, const SheaveDrawing& sheave);

}  // namespace pushbelt
