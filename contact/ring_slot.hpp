// Geometry of a ring pack in its slot of a block: the crowned saddle under the pack and the side
// wall of the neck (pillar) beside it. Pure functions in the block's frame, reduced to the plane
// across the belt (height h along the saddle normal, lateral e along the block's z axis); the
// running direction plays no part, as the crown is a cylinder about the running axis.
#pragma once

namespace pushbelt {

// A point at (height, lateral) from the saddle's top line (the crown's highest line, under the
// pack centre), above a saddle crowned to radius crown_radius across the belt: the crown is the
// cylinder of that radius whose axis runs along the belt at height -crown_radius, lateral 0.
// crown_radius 0 is a flat saddle.
struct SaddleGap {
  double gap = 0;             // distance from the saddle surface, > 0 clear of it [m]
  double normal_height = 1;   // outward surface normal at the nearest surface point: height part
  double normal_lateral = 0;  // and lateral part (unit vector)
  double contact_height = 0;  // the nearest surface point [m]
  double contact_lateral = 0;
};
SaddleGap crowned_saddle_gap(double height, double lateral, double crown_radius);

// The pack's inner edge against the neck's side wall: the pack centre sits `offset` from the
// neck face's mid-plane distance, measured away from the neck (lateral position of the pack
// centre from the block's mid-plane, taken positive on the pack's own side). Returns the
// penetration of the edge into the wall (> 0 in contact): neck_half_width + half_width - offset.
double pillar_penetration(double offset, double half_width, double neck_half_width);

}  // namespace pushbelt
