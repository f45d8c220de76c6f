// What a checkpoint saves of the engine: every member of Data and the private state of the
// measurements (the steady-state windows and the distributions along the belt). The member lists
// are in sim/engine/checkpoint.cpp, one line per member; a member added to Data or to one of its
// structs is added there too (a size check there fails the build until it is). The work partition
// is left out: it is the threads' timing, not state, and any partition gives the same bits.
#pragma once

#include "sim/engine/data.hpp"
#include "sim/engine/measurement.hpp"
#include "sim/engine/ring_follow.hpp"
#include "sim/engine/state_archive.hpp"

namespace pushbelt {

void io(StateArchive& a, Data& d);
void io(StateArchive& a, Sample& s);
void io(StateArchive& a, SteadyState& s);
void io(StateArchive& a, Distributions& s);
void io(StateArchive& a, RingFollowMeter& s);

// The bytes of a Data (timers included) and the inverse: `d` must be made for the same Model
// (make_data); throws ArchiveError when the bytes end early or are left over.
std::string save_data(const Data& d);
void load_data(std::string_view bytes, Data& d);

}  // namespace pushbelt
