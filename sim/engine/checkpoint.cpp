#include "sim/engine/checkpoint.hpp"

#include <cstring>
#include <type_traits>

namespace pushbelt {

// A tripwire for forgotten members: the size of each saved struct as it was when its list below
// was written (gcc's libstdc++ on x86-64, where the project builds). A changed size means a member
// was added or removed: put it in the list below, then update the size here.
#if defined(__GLIBCXX__) && defined(__x86_64__)
static_assert(sizeof(Data) == 2992, "Data changed: add the new member to io(StateArchive&, Data&) in sim/engine/checkpoint.cpp");
static_assert(sizeof(PulleyState) == 11 * 8, "PulleyState changed: update io(StateArchive&, PulleyState&)");
static_assert(sizeof(ClampingControlState) == 9 * 8, "ClampingControlState changed: update io(StateArchive&, ClampingControlState&)");
static_assert(sizeof(ZeroLoadState) == 17 * 8, "ZeroLoadState changed: update io(StateArchive&, ZeroLoadState&)");
static_assert(sizeof(ContactPoint) == 152, "ContactPoint changed: update io(StateArchive&, ContactPoint&)");
static_assert(sizeof(Energy) == 12 * 8, "Energy changed: update io(StateArchive&, Energy&)");
static_assert(sizeof(Accumulators) == 11 * 24, "Accumulators changed: update io(StateArchive&, Accumulators&)");
static_assert(sizeof(ContactPowers) == 4 * 24, "ContactPowers changed: update io(StateArchive&, ContactPowers&)");
static_assert(sizeof(SheaveFaceState) == 232, "SheaveFaceState changed: update io(StateArchive&, SheaveFaceState&)");
#endif

// Bodies and their controllers.
void io(StateArchive& a, BlockState& s) { io_all(a, s.pos, s.vel, s.omega_body, s.q); }
void io(StateArchive& a, RingState& s) { io_all(a, s.pos, s.vel); }
void io(StateArchive& a, PulleyState& s) {
  io_all(a, s.angle, s.omega, s.c, s.c_rate, s.drive_torque, s.speed_error_integral, s.mean_speed, s.clamping_force_applied,
         s.belt_torque, s.axial_force_moveable, s.axial_force_fixed);
}

void io(StateArchive& a, ClampingControlState& s) {
  io_all(a, s.engaged, s.next_sample, s.slip, s.psi, s.command, s.force, s.integral, s.kp, s.ki);
}

void io(StateArchive& a, ZeroLoadState& s) {
  io_all(a, s.measured, s.window_start, s.sum_ws, s.sum_wp, s.recent, s.windows, s.ratio, s.spread, s.end_time, s.settled);
  io_all(a, s.stage, s.stage_start, s.ratio_second, s.spread_second, s.settled_second);
}

// Contact history and results.
void io(StateArchive& a, SplineHint& h) { io_all(a, h.segment, h.u); }
void io(StateArchive& a, ContactPoint& c) {
  io_all(a, c.xi, c.creep, c.normal, c.friction, c.normal_force, c.penetration, c.slip_speed, c.power, c.friction_power, c.elastic, c.work, c.friction_work,
         c.active, c.sliding);
}
void io(StateArchive& a, RingCoupling& c) { io_all(a, c.weight, c.force, c.segment); }
void io(StateArchive& a, SheaveReaction& r) { io_all(a, r.pulley, r.torque, r.axial_fixed, r.axial_moveable); }
void io(StateArchive& a, FlankLoad& f) { io_all(a, f.face, f.radius, f.cos_t, f.sin_t, f.axial); }
void io(StateArchive& a, Accumulators& s) {
  io_all(a, s.block_force, s.block_torque, s.node_force, s.pair_force, s.pair_torque_front, s.pair_torque_back, s.saddle, s.head,
         s.layer, s.pillar, s.sheave);
}
void io(StateArchive& a, ContactPowers& p) { io_all(a, p.flank, p.pair, p.block_ring, p.ring_ring); }

// Deformable sheaves.
void io(StateArchive& a, SheaveField& f) {
  io_all(a, f.nodes, f.terms, f.radius, f.even, f.inv_spacing, f.table, f.largest_deflection);
}
void io(StateArchive& a, SheaveFaceState& s) {
  io_all(a, s.field, s.load, s.held, s.modal_q, s.modal_v, s.held_moment, s.tilt, s.stored, s.last_work, s.last_stored_change);
}

// Books and timers.
void io(StateArchive& a, Energy& e) {
  io_all(a, e.input_work, e.output_work, e.dissipated_block_pulley, e.dissipated_block_block, e.dissipated_block_ring,
         e.dissipated_ring_ring, e.dissipated_ring_damping, e.dissipated_sheave_damping, e.dissipated_sheave_deflection, e.kinetic,
         e.elastic, e.initial_stored);
}
void io(StateArchive& a, StageTimers& t) { io(a, t.seconds); }

// Every member of Data in the order of sim/engine/data.hpp, one line each, but `partition`,
// `ring_solve_scratch` and `ring_axial_coefficients` (the implicit ring solve's work space and
// coefficients, both written each step before they are read) and
// `capture` (the recorded steps' contact details, refilled by the step before a record reads them).
void io(StateArchive& a, Data& d) {
  io(a, d.time);
  io(a, d.step);
  io(a, d.blocks);
  io(a, d.rings);
  io(a, d.pulley);
  io(a, d.control);
  io(a, d.zero_load);
  io(a, d.flank);
  io(a, d.face);
  io(a, d.nose);
  io(a, d.saddle);
  io(a, d.head);
  io(a, d.ring_ring);
  io(a, d.saddle_hint);
  io(a, d.head_hint);
  io(a, d.ring_hint);
  io(a, d.pillar);
  io(a, d.pillar_hint);
  io(a, d.pillar_clear);
  io(a, d.pillar_touching);
  io(a, d.node_block);
  io(a, d.block_pulley);
  io(a, d.flank_load);
  io(a, d.sheave_face);
  io(a, d.block_rot);
  io(a, d.block_omega);
  io(a, d.segment_tension);
  io(a, d.segment_rate);
  io(a, d.ring_scale);
  io(a, d.segment_dir);
  io(a, d.segment_power);
  io(a, d.segment_elastic);
  io(a, d.ring_tau);
  io(a, d.acc);
  io(a, d.power);
  io(a, d.energy);
  io(a, d.timers);
  io(a, d.diagnosis);
}

// A Sample is doubles only: saved as its array of doubles, so a new quantity is saved with it.
void io(StateArchive& a, Sample& s) {
  static_assert(std::is_trivially_copyable_v<Sample> && sizeof(Sample) % sizeof(double) == 0);
  std::array<double, sizeof(Sample) / sizeof(double)> v;
  std::memcpy(v.data(), &s, sizeof s);
  io(a, v);
  std::memcpy(static_cast<void*>(&s), v.data(), sizeof s);
}

void io(StateArchive& a, SteadyState& s) {
  io_all(a, s.window_, s.tolerance_, s.earliest_, s.cos_beta_, s.window_start_, s.sum_, s.steady_sum_, s.recent_, s.count_,
         s.steady_count_, s.windows_, s.steady_, s.steady_since_, s.last_change_, s.last_window_mean_, s.last_, s.last_mean_);
}

void io(StateArchive& a, Distributions& s) {
  io_all(a, s.bins_per_segment_, s.bin_cos_, s.bin_sin_, s.samples_);
  const std::size_t n = a.count(s.bins_.size(), 8);
  if (a.reading()) s.bins_.resize(n);
  for (Distributions::Bin& b : s.bins_) {
    io_all(a, b.count, b.compression, b.flank_normal_force, b.friction_tangential, b.friction_radial, b.radial_position, b.gap,
           b.slip_speed, b.running_speed, b.ring_count, b.band_tension, b.layer_tension, b.groove_width, b.deflection_fixed,
           b.deflection_moveable);
  }
}

void io(StateArchive& a, RingFollowMeter& s) {
  io(a, s.samples_);
  for (double& x : s.sum_max_) io(a, x);
  for (double& x : s.peak_) io(a, x);
  io_all(a, s.sum_sq_, s.count_);
}

std::string save_data(const Data& d) {
  StateArchive a = StateArchive::writer();
  // A writing archive only reads its argument; io() takes one signature for both directions.
  io(a, const_cast<Data&>(d));
  return a.bytes();
}

void load_data(std::string_view bytes, Data& d) {
  StateArchive a = StateArchive::reader(bytes);
  io(a, d);
  if (!a.at_end()) throw ArchiveError("bytes are left over after the state");
}

}  // namespace pushbelt
