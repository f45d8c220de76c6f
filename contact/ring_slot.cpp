#include "contact/ring_slot.hpp"

#include <cmath>

namespace pushbelt {

// The nearest point of a cylinder is along the radius through the point: a conforming band's
// pressure resultant at its centre then points along the crown's normal there, which is what tilts
// the saddle force of an off-centre pack towards the crown's top.
SaddleGap crowned_saddle_gap(double height, double lateral, double crown_radius) {
  SaddleGap g;
  if (!(crown_radius > 0)) {
    g.gap = height;
    g.contact_lateral = lateral;
    return g;
  }
  const double dy = height + crown_radius;
  const double r = std::hypot(dy, lateral);
  g.gap = r - crown_radius;
  g.normal_height = dy / r;
  g.normal_lateral = lateral / r;
  g.contact_height = crown_radius * g.normal_height - crown_radius;
  g.contact_lateral = crown_radius * g.normal_lateral;
  return g;
}

double pillar_penetration(double offset, double half_width, double neck_half_width) {
  return neck_half_width + half_width - offset;
}

}  // namespace pushbelt
