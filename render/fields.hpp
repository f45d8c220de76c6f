// The fields a belt picture can be coloured by: name on the command line, label and unit on the
// colour bar, and whether blocks or ring nodes carry it. Values are SI inside; display_scale
// converts to the unit shown (radial position in mm).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace pushbelt {

enum class Field { radial_position, block_compression, flank_normal_force, slip_speed, ring_tension };

struct FieldSpec {
  Field field;
  const char* name;          // command-line name: "radial-position"
  const char* label;         // colour-bar title: "Radial position"
  const char* display_unit;  // "mm"
  double display_scale;      // SI value * display_scale = shown value
  bool on_blocks;            // blocks carry it (else they are drawn in steel)
  bool on_rings;             // ring nodes carry it
  const char* meaning;       // one line for --help
};

std::span<const FieldSpec> all_fields();
const FieldSpec& field_spec(Field f);
std::optional<Field> field_from_name(std::string_view name);
// "radial-position, compression, ..." for messages that list what is allowed.
std::string field_names_text();

}  // namespace pushbelt
