#include "render/camera.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>

namespace pushbelt {
namespace {

struct PresetName {
  CameraPreset preset;
  const char* name;
};
constexpr std::array<PresetName, 4> preset_names = {{{CameraPreset::side, "side"},
                                                     {CameraPreset::isometric, "isometric"},
                                                     {CameraPreset::primary_entry, "primary-entry"},
                                                     {CameraPreset::wrap, "wrap"}}};

// A preset before framing: the viewing direction, the up hint, the perspective angle (0 for
// orthographic) and the region that must fit in the view.
struct Aim {
  Eigen::Vector3d toward_eye;  // from the target to the eye (unit)
  Eigen::Vector3d up;
  double fov_y = 0;
  std::vector<Eigen::Vector3d> region;  // points to fit
};

std::vector<Eigen::Vector3d> corners(const Bounds& b) {
  std::vector<Eigen::Vector3d> c;
  for (int i = 0; i < 8; ++i) c.emplace_back(i & 1 ? b.hi.x() : b.lo.x(), i & 2 ? b.hi.y() : b.lo.y(), i & 4 ? b.hi.z() : b.lo.z());
  return c;
}

// A ball of points (the 8 corners of a cube) around `c`: the region of a close-up.
std::vector<Eigen::Vector3d> ball(const Eigen::Vector3d& c, double r) {
  Bounds b;
  b.add(c - Eigen::Vector3d::Constant(r));
  b.add(c + Eigen::Vector3d::Constant(r));
  return corners(b);
}

Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& forward, const Eigen::Vector3d& up,
                        const Eigen::Vector3d& right) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = right.transpose();
  m.block<1, 3>(1, 0) = up.transpose();
  m.block<1, 3>(2, 0) = -forward.transpose();
  m(0, 3) = -right.dot(eye);
  m(1, 3) = -up.dot(eye);
  m(2, 3) = forward.dot(eye);
  return m;
}

Eigen::Matrix4d perspective(double fov_y, double aspect, double n, double f) {
  const double t = 1.0 / std::tan(0.5 * fov_y);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (f + n) / (n - f);
  p(2, 3) = 2 * f * n / (n - f);
  p(3, 2) = -1;
  return p;
}

Eigen::Matrix4d orthographic(double half_w, double half_h, double n, double f) {
  Eigen::Matrix4d p = Eigen::Matrix4d::Identity();
  p(0, 0) = 1 / half_w;
  p(1, 1) = 1 / half_h;
  p(2, 2) = -2 / (f - n);
  p(2, 3) = -(f + n) / (f - n);
  return p;
}

// The presets. Lights and framing assume the DESIGN.md frame: shafts along z, belt in the x-y
// plane, primary at the origin running counter-clockwise seen from +z.
Aim aim_for(const Scene& scene, CameraPreset preset) {
  const Bounds b = scene_bounds(scene);
  Aim aim;
  aim.up = Eigen::Vector3d::UnitY();
  aim.region = b.empty() ? ball(Eigen::Vector3d::Zero(), 0.05) : corners(b);
  const bool have_pulleys = scene.pulleys.size() >= 2 && scene.pulleys[0].running_radius > 0 && scene.pulleys[1].running_radius > 0;
  if ((preset == CameraPreset::primary_entry || preset == CameraPreset::wrap) && !have_pulleys) preset = CameraPreset::isometric;
  switch (preset) {
    case CameraPreset::side:
      aim.toward_eye = Eigen::Vector3d::UnitZ();
      aim.fov_y = 0;
      break;
    case CameraPreset::isometric:
      aim.toward_eye = Eigen::Vector3d(-0.35, 0.6, 1.0).normalized();
      aim.fov_y = 0.45;
      break;
    case CameraPreset::primary_entry:
    case CameraPreset::wrap: {
      const PulleyDrawing& p = scene.pulleys[0];
      const PulleyDrawing& s = scene.pulleys[1];
      const Eigen::Vector3d c = s.axis_point - p.axis_point;
      const double a = c.head<2>().norm();
      const double phi = std::asin(std::clamp((p.running_radius - s.running_radius) / a, -1.0, 1.0));
      const Eigen::Vector3d ex = Eigen::Vector3d(c.x(), c.y(), 0).normalized(), ey = Eigen::Vector3d::UnitZ().cross(ex);
      if (preset == CameraPreset::primary_entry) {
        // The upper strand meets the primary at angle pi/2 - phi; look at it from +z, a little
        // from outside and from upstream, so the blocks are seen entering the groove.
        const double ang = 0.5 * M_PI - phi;
        const Eigen::Vector3d radial = std::cos(ang) * ex + std::sin(ang) * ey;
        const Eigen::Vector3d target = p.axis_point + p.running_radius * radial;
        const Eigen::Vector3d along = Eigen::Vector3d::UnitZ().cross(radial);  // running direction there
        aim.toward_eye = (0.55 * radial - 0.35 * along + Eigen::Vector3d(0, 0, 1.0)).normalized();
        aim.up = radial;
        aim.fov_y = 0.55;
        aim.region = ball(target, 0.32 * p.running_radius + 0.008);
      } else {
        // Half way round the primary wrap, close up, seen mostly along the shafts through the
        // translucent near sheave: the blocks fanned out on the arc (gaps open below the rocking
        // edges), the ring layers stacked on the saddles, the far cone face behind.
        const Eigen::Vector3d radial = -ex;
        const Eigen::Vector3d target = p.axis_point + (p.running_radius + 0.002) * radial;
        aim.toward_eye = (0.35 * radial + 0.12 * ey + Eigen::Vector3d(0, 0, 1.0)).normalized();
        aim.up = ey;
        aim.fov_y = 0.5;
        aim.region = ball(target, 0.2 * p.running_radius + 0.004);
      }
      break;
    }
    case CameraPreset::custom: break;
  }
  return aim;
}

}  // namespace

Layout layout_for(const Scene& scene, int width, int height) {
  Layout l;
  l.width = width;
  l.height = height;
  l.text_height = std::clamp(height / 48.0, 6.0, 40.0);
  int view_w = width, view_h = height;
  if (!scene.caption.empty()) {
    const int strip = std::min(height / 4, int(std::lround(l.text_height * 2.6)));
    l.caption_strip = PixelRect{0, height - strip, width, strip};
    view_h -= strip;
  }
  if (field_range(scene)) {
    const int panel = std::min(width / 3, int(std::lround(std::max(0.15 * width, l.text_height * 14))));
    l.colour_bar_panel = PixelRect{width - panel, 0, panel, view_h};
    view_w -= panel;
  }
  l.view = PixelRect{0, 0, std::max(1, view_w), std::max(1, view_h)};
  return l;
}

Eigen::Vector2d View::project(const Eigen::Vector3d& world) const {
  const Eigen::Vector4d clip = projection * view * world.homogeneous();
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  const PixelRect& v = layout.view;
  return {v.x + 0.5 * (ndc.x() + 1.0) * v.width, v.y + 0.5 * (1.0 - ndc.y()) * v.height};
}

View make_view(const Scene& scene, int width, int height) {
  View out;
  out.layout = layout_for(scene, width, height);
  const double aspect = double(out.layout.view.width) / out.layout.view.height;
  const Camera& cam = scene.camera;
  const Bounds bounds = scene_bounds(scene);
  const double size = bounds.empty() ? 0.1 : std::max(1e-4, (bounds.hi - bounds.lo).norm());

  if (cam.preset == CameraPreset::custom) {
    out.eye = cam.eye;
    out.forward = (cam.target - cam.eye).normalized();
    out.right = out.forward.cross(cam.up).normalized();
    out.up = out.right.cross(out.forward);
    const double dist = (cam.target - cam.eye).norm();
    out.near_plane = std::max(1e-4, dist - size);
    out.far_plane = dist + size;
    out.view = look_at(out.eye, out.forward, out.up, out.right);
    out.projection = cam.fov_y > 0 ? perspective(cam.fov_y, aspect, out.near_plane, out.far_plane)
                                   : orthographic(cam.ortho_half_height * aspect, cam.ortho_half_height, -size - dist, size + dist);
    return out;
  }

  const Aim aim = aim_for(scene, cam.preset);
  out.forward = -aim.toward_eye;
  out.right = out.forward.cross(aim.up).normalized();
  out.up = out.right.cross(out.forward);
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  for (const auto& p : aim.region) center += p;
  center /= double(aim.region.size());
  constexpr double fill = 0.92;  // share of the view the region may fill

  if (aim.fov_y <= 0) {
    // Orthographic: centre on the region's extent across the view, fit its larger side.
    double x0 = 1e30, x1 = -1e30, y0 = 1e30, y1 = -1e30;
    for (const auto& p : aim.region) {
      x0 = std::min(x0, out.right.dot(p - center)), x1 = std::max(x1, out.right.dot(p - center));
      y0 = std::min(y0, out.up.dot(p - center)), y1 = std::max(y1, out.up.dot(p - center));
    }
    center += 0.5 * (x0 + x1) * out.right + 0.5 * (y0 + y1) * out.up;
    const double half_h = std::max(0.5 * (y1 - y0), 0.5 * (x1 - x0) / aspect) / fill;
    out.eye = center + 2.0 * size * aim.toward_eye;
    out.near_plane = 0.5 * size;
    out.far_plane = 4.0 * size;
    out.view = look_at(out.eye, out.forward, out.up, out.right);
    out.projection = orthographic(half_h * aspect, half_h, out.near_plane, out.far_plane);
    return out;
  }

  // Perspective: the distance at which every region point lies inside the frustum, then the
  // target shifted so the region's image is centred, and the distance again.
  const double ty = std::tan(0.5 * aim.fov_y) * fill, tx = ty * aspect;
  double dist = 0;
  for (int pass = 0; pass < 3; ++pass) {
    dist = 0;
    for (const auto& p : aim.region) {
      const Eigen::Vector3d q = p - center;
      const double depth = aim.toward_eye.dot(q);
      dist = std::max({dist, depth + std::abs(out.right.dot(q)) / tx, depth + std::abs(out.up.dot(q)) / ty});
    }
    double sx0 = 1e30, sx1 = -1e30, sy0 = 1e30, sy1 = -1e30;
    for (const auto& p : aim.region) {
      const Eigen::Vector3d q = p - center;
      const double z = dist - aim.toward_eye.dot(q);
      sx0 = std::min(sx0, out.right.dot(q) / z), sx1 = std::max(sx1, out.right.dot(q) / z);
      sy0 = std::min(sy0, out.up.dot(q) / z), sy1 = std::max(sy1, out.up.dot(q) / z);
    }
    center += dist * (0.5 * (sx0 + sx1) * out.right + 0.5 * (sy0 + sy1) * out.up);
  }
  out.eye = center + dist * aim.toward_eye;
  // Near plane in front of everything drawn, far plane behind it.
  double nearest = 1e30, farthest = 0;
  for (const auto& p : corners(bounds.empty() ? Bounds{center, center} : bounds)) {
    const double z = out.forward.dot(p - out.eye);
    nearest = std::min(nearest, z);
    farthest = std::max(farthest, z);
  }
  out.near_plane = std::max(0.02 * dist, std::min(nearest * 0.9, 0.5 * dist));
  out.far_plane = std::max(farthest * 1.1, dist + size);
  out.view = look_at(out.eye, out.forward, out.up, out.right);
  out.projection = perspective(aim.fov_y, aspect, out.near_plane, out.far_plane);
  return out;
}

std::optional<CameraPreset> camera_preset_from_name(std::string_view name) {
  for (const PresetName& p : preset_names) {
    if (name == p.name) return p.preset;
  }
  return std::nullopt;
}

const char* camera_preset_name(CameraPreset preset) {
  for (const PresetName& p : preset_names) {
    if (p.preset == preset) return p.name;
  }
  return "custom";
}

std::string camera_preset_names_text() {
  std::string out;
  for (const PresetName& p : preset_names) out += (out.empty() ? "" : ", ") + std::string(p.name);
  return out;
}

}  // namespace pushbelt
