// Per-contact records of one instant (results.h5's /contacts, docs/outputs.md): every contact
// point of the element level that is closed, or that dissipated friction energy since its last
// record, as one row of columns. A row names its pair (kind, first and second body, which point of
// the first body), where it acts, its normal, penetration and rate, the slip velocity, the friction
// coefficient of its law at that slip, the forces, the powers, and the friction energy since the
// previous record (all of it, and the friction's part), so that the rows of a run sum to the
// energy books.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "sim/engine/data.hpp"
#include "sim/engine/model.hpp"

namespace pushbelt {

// The contact pair types, the `kind` column's values.
enum class ContactKind : int {
  block_sheave = 0,  // first: block, second: sheave face (face_index), point: flank point
  block_block = 1,   // first: block b, second: block b + 1, point: face point 0-3
  nose = 2,          // first: block b, second: block b + 1 (its hole), point: 0
  saddle = 3,        // first: block, second: ring node (segment start of the inner layer), point: pack * saddle_per_pack + i
  head = 4,          // first: block, second: ring node (segment start of the outer layer), point: pack
  pillar = 5,        // first: block, second: ring node (segment start of the layer), point: pack * layers + layer
  ring_ring = 6,     // first: ring node of layer k >= 1, second: node (segment start) of layer k - 1, point: its layer
};
inline constexpr int contact_kind_count = 7;
const char* contact_kind_name(ContactKind k);  // "block_sheave", "block_block", ...

// Which contacts a record holds: those of the selected blocks (ring-ring ones by the block nearest
// the outer node), optionally only those on one pulley (its flanks, and the contacts of blocks in
// its groove). Empty `blocks`: every block.
struct ContactSelection {
  std::vector<int> blocks;  // block ids
  int pulley = -1;          // 0 primary, 1 secondary, -1 both
};

// The rows of one record, column by column (vectors: 3 values per row).
struct ContactRows {
  std::vector<int> kind, first, second, point;
  std::vector<double> position, normal, slip_velocity, friction;  // [m], [-], [m/s], [N]
  std::vector<double> penetration, penetration_rate, mu, normal_force, friction_power, power, dissipated, friction_work;
  std::vector<double> creep;  // the spring-slider's creep since the contact closed (a law with stick_creep_length) [m]
  long long size() const { return (long long)kind.size(); }
  void clear();
};

// Forms the records; keeps each contact point's friction-work counter of its last record, so
// friction_work is the energy since then.
class ContactRecorder {
 public:
  ContactRecorder(const Model& m, const ContactSelection& selection);
  // The rows of the state in d; d.capture must have been on during the step that made it.
  void collect(const Model& m, const Data& d, ContactRows& out);
  // The counters (a checkpoint keeps them, so a resumed run's first record is not a double count):
  // per kind, each point's work and friction work at its last row.
  std::array<std::vector<double>, contact_kind_count>& counters() { return last_work_; }
  std::array<std::vector<double>, contact_kind_count>& friction_counters() { return last_friction_; }

 private:
  bool block_selected(const Data& d, int b) const;
  int nearest_block(const Data& d, std::size_t node);
  std::vector<char> block_on_;
  bool everything_ = true;  // every block on both pulleys: no selection to apply
  int pulley_ = -1;
  std::vector<int> nearest_;  // per ring node: the block nearest it at the last record
  bool nearest_known_ = false;  // false: found by a search over every block (the first record)
  std::array<std::vector<double>, contact_kind_count> last_work_, last_friction_;
};

}  // namespace pushbelt
