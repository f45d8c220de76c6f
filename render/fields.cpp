#include "render/fields.hpp"

#include <array>

namespace pushbelt {
namespace {

constexpr std::array<FieldSpec, 5> specs = {{
    {Field::radial_position, "radial-position", "Radial position", "mm", 1e3, true, true,
     "distance of the block's rocking edge (ring node) from the axis of the nearer pulley"},
    {Field::block_compression, "compression", "Block compression", "N", 1.0, true, false,
     "compressive force between a block and the next one"},
    {Field::flank_normal_force, "flank-force", "Flank normal force", "N", 1.0, true, false,
     "normal force of the sheaves on a block's two flanks together"},
    {Field::slip_speed, "slip-speed", "Slip speed", "m/s", 1.0, true, false,
     "sliding speed of a block's flanks over the sheaves"},
    {Field::ring_tension, "ring-tension", "Ring tension", "N", 1.0, false, true, "tension in a ring layer at each node"},
}};

}  // namespace

std::span<const FieldSpec> all_fields() { return specs; }

const FieldSpec& field_spec(Field f) {
  for (const FieldSpec& s : specs) {
    if (s.field == f) return s;
  }
  return specs[0];
}

std::optional<Field> field_from_name(std::string_view name) {
  for (const FieldSpec& s : specs) {
    if (name == s.name) return s.field;
  }
  return std::nullopt;
}

std::string field_names_text() {
  std::string out;
  for (const FieldSpec& s : specs) out += (out.empty() ? "" : ", ") + std::string(s.name);
  return out;
}

}  // namespace pushbelt
