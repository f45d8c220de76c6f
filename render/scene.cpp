#include "render/scene.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace pushbelt {

BlockInstance block_at(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation, double value, int mesh) {
  BlockInstance b;
  b.mesh = mesh;
  b.position = position;
  b.rotation = orientation.normalized().toRotationMatrix();
  b.value = value;
  return b;
}

Bounds scene_bounds(const Scene& scene) {
  Bounds b;
  for (const BlockInstance& block : scene.blocks) {
    if (block.mesh < 0 || block.mesh >= int(scene.block_meshes.size())) continue;
    for (const auto& v : scene.block_meshes[block.mesh].vertices) b.add(block.position + block.rotation * v);
  }
  for (const RingLayer& ring : scene.rings) {
    const double pad = 0.5 * std::max(ring.width, ring.thickness);
    for (const auto& n : ring.nodes) {
      b.add(n - Eigen::Vector3d::Constant(pad));
      b.add(n + Eigen::Vector3d::Constant(pad));
    }
  }
  // Each sheave by its rim circle at the face and at the back.
  for (const PulleyDrawing& p : scene.pulleys) {
    const Eigen::Vector3d a = p.axis.normalized();
    const Eigen::Vector3d u = a.unitOrthogonal(), w = a.cross(u);
    for (const SheaveDrawing& s : p.sheaves) {
      const double drop = (s.outer_radius - s.inner_radius) * std::tan(s.wedge_angle);
      const double z_face = s.face_at_inner - s.facing * drop;
      const double z_back = z_face - s.facing * s.back_thickness;
      for (double z : {s.face_at_inner, z_face, z_back}) {
        for (int k = 0; k < 4; ++k) {
          const double ang = k * 0.5 * M_PI;
          b.add(p.axis_point + z * a + s.outer_radius * (std::cos(ang) * u + std::sin(ang) * w));
        }
      }
    }
  }
  return b;
}

std::optional<FieldRange> field_range(const Scene& scene) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto take = [&](double v) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  };
  for (const BlockInstance& b : scene.blocks) take(b.value);
  for (const RingLayer& r : scene.rings) {
    for (double v : r.values) take(v);
  }
  if (!(lo <= hi)) return std::nullopt;
  FieldRange r{scene.field_min.value_or(lo), scene.field_max.value_or(hi)};
  if (!(r.hi > r.lo)) {
    // One value everywhere: it sits at the bottom of a bar one display unit (or 10 %) tall.
    const double span = r.lo != 0 ? 0.1 * std::abs(r.lo) : 1.0 / scene.field_display_scale;
    r.hi = r.lo + span;
  }
  return r;
}

Eigen::Matrix4d sheave_transform(const PulleyDrawing& pulley, const SheaveDrawing& sheave) {
  const Eigen::Vector3d a = pulley.axis.normalized();
  // The sheave frame's +z is the direction its face looks.
  const Eigen::Vector3d face_dir = sheave.facing >= 0 ? a : Eigen::Vector3d(-a);
  const Eigen::Matrix3d r = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), face_dir).toRotationMatrix();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = r;
  m.topRightCorner<3, 1>() = pulley.axis_point + sheave.face_at_inner * a;
  return m;
}

}  // namespace pushbelt
