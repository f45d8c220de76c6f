// The rigid belt path as a curve in space: two arcs and two straight strands (thesis fig 2.2),
// parametrised by arc length in the running direction. Used to assemble blocks and ring nodes,
// to bin results by wrap angle and to draw the belt.
//
// World frame (docs/design.md §1 conventions): primary axis at the origin, secondary axis at (a, 0, 0),
// both along z; the belt runs counter-clockwise seen from +z. Arc length s = 0 is where the belt
// enters the primary (top tangent point); then it wraps the primary, runs the lower strand to the
// secondary (the strand that leaves the primary: compression when the primary drives), wraps the
// secondary and returns along the upper strand.
#pragma once

#include <Eigen/Core>

#include "pulleys/variator_geometry.hpp"

namespace pushbelt {

enum class PathSegment { primary_arc = 0, lower_strand = 1, secondary_arc = 2, upper_strand = 3 };

const char* path_segment_name(PathSegment s);  // "primary", "lower_strand", "secondary", "upper_strand"

struct PathPoint {
  double s = 0;                                     // arc length from the primary entry [m]
  PathSegment segment = PathSegment::primary_arc;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d tangent = Eigen::Vector3d::UnitX();  // running direction
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();   // outward (away from the pulley axis on the arcs)
  double wrap_angle = 0;  // on an arc: angle travelled since its entry [rad]; on a strand: 0
};

class BeltCurve {
 public:
  // offset: distance outside the pitch line (ring layers run outside the rocking edge); z_primary
  // and z_secondary: axial position of the belt plane on each pulley (misalignment), the strands
  // join them linearly.
  BeltCurve(const BeltPath& path, double center_distance, double offset = 0.0, double z_primary = 0.0,
            double z_secondary = 0.0);

  // Total length: the pitch length plus 2 pi offset.
  double length() const { return length_; }
  // The point at arc length s (any real s, taken modulo the length).
  PathPoint at(double s) const;
  // Start of each segment along s, and its length.
  double segment_start(PathSegment seg) const { return start_[int(seg)]; }
  double segment_length(PathSegment seg) const { return span_[int(seg)]; }
  const BeltPath& path() const { return path_; }

  // Where a point lies relative to the path: the segment, the arc length of its projection and,
  // on an arc, its wrap angle from the entry. Points near a pulley (within `arc_reach` of its
  // axis) inside the angular sector of the wrap belong to that arc; the rest to the strand on
  // their side (lower for y < 0).
  PathPoint locate(const Eigen::Vector3d& x, double arc_reach_primary, double arc_reach_secondary) const;
  double offset() const { return offset_; }

 private:
  BeltPath path_;
  double a_ = 0;
  double offset_ = 0;
  double z_p_ = 0, z_s_ = 0;
  double start_[4] = {0, 0, 0, 0};
  double span_[4] = {0, 0, 0, 0};
  double length_ = 0;
};

}  // namespace pushbelt
