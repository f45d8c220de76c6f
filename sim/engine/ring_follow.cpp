#include "sim/engine/ring_follow.hpp"

#include <algorithm>
#include <cmath>

#include "sim/engine/belt_assembly.hpp"
#include "sim/engine/measurement.hpp"

namespace pushbelt {

std::vector<double> ring_follow_errors(const Model& m, const Data& d) {
  const int nb = m.block.count;
  std::vector<double> out(std::size_t(nb) * 2, 0.0);
  for (int pack = 0; pack < 2; ++pack) {
    for (int b = 0; b < nb; ++b) {
      double w[5];
      for (int j = 0; j < 5; ++j) w[j] = d.saddle[std::size_t((b + j - 2 + nb) % nb) * 2 + pack].penetration;
      std::nth_element(w, w + 2, w + 5);
      const double own = d.saddle[std::size_t(b) * 2 + pack].penetration;
      // Where neither the saddle nor its neighbourhood touches the ring (a loose block in a
      // strand, within its slot's clearance), the ring has nothing to follow.
      out[std::size_t(b) * 2 + pack] = own <= 0 && w[2] <= 0 ? 0.0 : own - w[2];
    }
  }
  return out;
}

void RingFollowMeter::add(const Model& m, const Data& d) {
  const std::vector<double> e = ring_follow_errors(m, d);
  const std::vector<BlockRecord> records = block_records(m, d);
  const BeltCurve curve = pitch_curve(m);
  const double reach = 3.0 * m.block.geom.thickness;
  double largest[3] = {0, 0, 0};
  for (int b = 0; b < m.block.count; ++b) {
    const PathPoint& p = records[b].where;
    // Distance along the pitch curve to the nearest of the four junctions.
    double to_junction = curve.length();
    for (int seg = 0; seg < 4; ++seg) {
      double ds = std::fmod(std::fabs(p.s - curve.segment_start(PathSegment(seg))), curve.length());
      to_junction = std::min({to_junction, ds, curve.length() - ds});
    }
    const bool arc = p.segment == PathSegment::primary_arc || p.segment == PathSegment::secondary_arc;
    const int group = to_junction <= reach ? 1 : arc ? 0 : 2;
    for (int pack = 0; pack < 2; ++pack) {
      const double x = e[std::size_t(b) * 2 + pack];
      largest[group] = std::max(largest[group], std::fabs(x));
      sum_sq_ += x * x;
      ++count_;
    }
  }
  for (int g = 0; g < 3; ++g) {
    sum_max_[g] += largest[g];
    peak_[g] = std::max(peak_[g], largest[g]);
  }
  ++samples_;
}

RingFollow RingFollowMeter::result() const {
  RingFollow r;
  r.samples = samples_;
  if (samples_ == 0) return r;
  r.arc_max = sum_max_[0] / samples_;
  r.junction_max = sum_max_[1] / samples_;
  r.strand_max = sum_max_[2] / samples_;
  r.arc_peak = peak_[0];
  r.junction_peak = peak_[1];
  r.strand_peak = peak_[2];
  r.rms = std::sqrt(sum_sq_ / double(count_));
  return r;
}

}  // namespace pushbelt
