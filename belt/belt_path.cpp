#include "belt/belt_path.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pushbelt {
namespace {

constexpr double pi = std::numbers::pi;

Eigen::Vector3d radial(double angle) { return {std::cos(angle), std::sin(angle), 0.0}; }
// Direction of counter-clockwise motion at `angle` on a circle.
Eigen::Vector3d ccw_tangent(double angle) { return {-std::sin(angle), std::cos(angle), 0.0}; }

}  // namespace

const char* path_segment_name(PathSegment s) {
  switch (s) {
    case PathSegment::primary_arc: return "primary";
    case PathSegment::lower_strand: return "lower_strand";
    case PathSegment::secondary_arc: return "secondary";
    case PathSegment::upper_strand: return "upper_strand";
  }
  return "?";
}

// Tangent points (Rp - Rs = a sin(phi)): on the primary the arc runs from angle pi/2 - phi through
// pi to 3 pi/2 + phi (wrap pi + 2 phi), on the secondary from -(pi/2 - phi) through 0 to
// pi/2 - phi (wrap pi - 2 phi); both strands have length a cos(phi).
BeltCurve::BeltCurve(const BeltPath& path, double center_distance, double offset, double z_primary, double z_secondary)
    : path_(path), a_(center_distance), offset_(offset), z_p_(z_primary), z_s_(z_secondary) {
  span_[0] = (path.Rp + offset) * path.wrap_primary;
  span_[1] = a_ * std::cos(path.phi);
  span_[2] = (path.Rs + offset) * path.wrap_secondary;
  span_[3] = span_[1];
  start_[0] = 0.0;
  for (int i = 1; i < 4; ++i) start_[i] = start_[i - 1] + span_[i - 1];
  length_ = start_[3] + span_[3];
}

PathPoint BeltCurve::at(double s) const {
  double u = std::fmod(s, length_);
  if (u < 0) u += length_;
  PathPoint p;
  p.s = u;
  const double phi = path_.phi;
  const double rp = path_.Rp + offset_, rs = path_.Rs + offset_;
  const Eigen::Vector3d secondary_axis(a_, 0.0, 0.0);
  const Eigen::Vector3d zp(0, 0, z_p_), zs(0, 0, z_s_);
  // Strands: from the primary's bottom tangent point to the secondary's, and back on top.
  const Eigen::Vector3d p_bottom = rp * radial(1.5 * pi + phi), p_top = rp * radial(0.5 * pi - phi);
  const Eigen::Vector3d s_bottom = secondary_axis + rs * radial(-0.5 * pi + phi);
  const Eigen::Vector3d s_top = secondary_axis + rs * radial(0.5 * pi - phi);
  if (u < start_[1]) {
    const double angle = 0.5 * pi - phi + u / rp;
    p.segment = PathSegment::primary_arc;
    p.wrap_angle = u / rp;
    p.position = rp * radial(angle) + zp;
    p.tangent = ccw_tangent(angle);
    p.normal = radial(angle);
  } else if (u < start_[2]) {
    const double f = (u - start_[1]) / span_[1];
    p.segment = PathSegment::lower_strand;
    p.position = p_bottom + f * (s_bottom - p_bottom) + zp + f * (zs - zp);
    p.tangent = (s_bottom - p_bottom).normalized();
    p.normal = radial(1.5 * pi + phi);
  } else if (u < start_[3]) {
    const double w = (u - start_[2]) / rs;
    const double angle = -0.5 * pi + phi + w;
    p.segment = PathSegment::secondary_arc;
    p.wrap_angle = w;
    p.position = secondary_axis + rs * radial(angle) + zs;
    p.tangent = ccw_tangent(angle);
    p.normal = radial(angle);
  } else {
    const double f = (u - start_[3]) / span_[3];
    p.segment = PathSegment::upper_strand;
    p.position = s_top + f * (p_top - s_top) + zs + f * (zp - zs);
    p.tangent = (p_top - s_top).normalized();
    p.normal = radial(0.5 * pi - phi);
  }
  return p;
}

PathPoint BeltCurve::locate(const Eigen::Vector3d& x, double reach_p, double reach_s) const {
  const double phi = path_.phi;
  auto wrapped = [](double a) {
    a = std::fmod(a, 2 * pi);
    return a < 0 ? a + 2 * pi : a;
  };
  const double rp = std::hypot(x.x(), x.y());
  const double w_p = wrapped(std::atan2(x.y(), x.x()) - (0.5 * pi - phi));
  if (rp < reach_p && w_p <= path_.wrap_primary) return at(start_[0] + w_p * (path_.Rp + offset_));
  const double rs = std::hypot(x.x() - a_, x.y());
  const double w_s = wrapped(std::atan2(x.y(), x.x() - a_) + (0.5 * pi - phi));
  if (rs < reach_s && w_s <= path_.wrap_secondary) return at(start_[2] + w_s * (path_.Rs + offset_));
  // On a strand: the projection onto it from its start.
  const PathSegment seg = x.y() < 0 ? PathSegment::lower_strand : PathSegment::upper_strand;
  const PathPoint start = at(start_[int(seg)]);
  double along = (x - start.position).dot(start.tangent);
  along = std::clamp(along, 0.0, span_[int(seg)] * (1.0 - 1e-12));
  return at(start_[int(seg)] + along);
}

}  // namespace pushbelt
