// How closely the inner ring layer's radial position follows the blocks' saddles.
//
// At a saddle the ring's mid-surface sits half a layer thickness above the saddle point, less the
// contact's penetration. A ring that follows the blocks has a penetration that varies smoothly
// with the ring pressure along the belt (and drops with it at the arc-strand junction); where the
// layer's spline cannot bend as the saddles do (nodes several blocks apart), some saddles are
// crushed and their neighbours lifted off. The follow error of saddle b is therefore its
// penetration less the median of the penetrations of the five saddles b-2..b+2 of its pack: the
// median keeps a step (the junction's) and a smooth trend, and takes out what a single saddle or
// a pair does against its neighbours. Where neither the saddle nor that median is in contact (a
// loose block in a strand, inside its slot's clearance) the ring has nothing to follow and the
// error is 0. In metres, radial, per saddle.
//
// Saddles are grouped by where the block's rocking edge is: a junction (within 3 block
// thicknesses of an arc-strand junction along the pitch curve), an arc, or a strand. Per sample
// the largest |error| of each group and the mean square of all; over the samples, the mean of the
// per-sample largest (max), the largest of all (peak) and the rms.
#pragma once

#include "sim/engine/data.hpp"
#include "sim/engine/model.hpp"

namespace pushbelt {

class StateArchive;

struct RingFollow {
  int samples = 0;
  double arc_max = 0, junction_max = 0, strand_max = 0;     // mean over samples of the largest |error| [m]
  double arc_peak = 0, junction_peak = 0, strand_peak = 0;  // largest |error| of any sample [m]
  double rms = 0;                                           // over every saddle of every sample [m]
};

// Follow error of every saddle (index b * 2 + pack), as the header defines it.
std::vector<double> ring_follow_errors(const Model& m, const Data& d);

class RingFollowMeter {
 public:
  void add(const Model& m, const Data& d);
  RingFollow result() const;

 private:
  friend void io(StateArchive& a, RingFollowMeter& s);  // sim/engine/checkpoint.cpp
  int samples_ = 0;
  double sum_max_[3] = {0, 0, 0}, peak_[3] = {0, 0, 0};
  double sum_sq_ = 0;
  long count_ = 0;
};

}  // namespace pushbelt
