// The schema of scenario files: every key, its type, unit at the file edge, allowed range, meaning
// and where it goes in Scenario. One table, so loading, checking, printing and the documentation
// cannot disagree.
#pragma once

#include <functional>
#include <optional>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "sim/scenario/scenario.hpp"

namespace pushbelt {

enum class Bound { none, open, closed };

// Allowed interval of a number, in file units (degrees for *_deg keys).
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  Bound lo_kind = Bound::none;
  double hi = std::numeric_limits<double>::infinity();
  Bound hi_kind = Bound::none;

  bool contains(double v) const;
  std::string describe(std::string_view unit) const;  // "0 < value < 45 deg"
};

// Common ranges.
Range positive();       // (0, inf)
Range non_negative();   // [0, inf)
Range any_real();       // (-inf, inf)
Range open_interval(double lo, double hi);
Range closed_interval(double lo, double hi);
Range at_least(double lo);

using RealField = std::function<double&(Scenario&)>;
using IntField = std::function<int&(Scenario&)>;
using TextField = std::function<std::string&(Scenario&)>;
using BoolField = std::function<bool&(Scenario&)>;
// A number or the word "auto" (stored as nullopt): for values the program can choose itself.
using AutoRealField = std::function<std::optional<double>&(Scenario&)>;

struct KeySpec {
  std::string path;     // "variator.wedge_angle_deg"
  std::string unit;     // unit at the file edge: "m", "deg", "N", "rad/s", "-", ...
  Range range;          // numbers only
  std::string choices;  // text only: "a|b|c"; empty means any text
  std::string doc;      // one sentence: what the key means
  std::variant<RealField, IntField, TextField, BoolField, AutoRealField> field;
  double to_si = 1.0;   // file value times this is the SI value (pi/180 for degrees)
};

struct SectionDoc {
  std::string path;
  std::string doc;
};

// All keys, in the order of the documentation and of the reference file.
std::span<const KeySpec> scenario_schema();
std::span<const SectionDoc> scenario_sections();

// The key with this exact path, or nullptr.
const KeySpec* find_key(std::string_view path);

// True when some key lives below this section path ("variator", "friction.block_ring").
bool is_section(std::string_view path);

// The closest known key to a misspelt one, or empty when nothing is close.
std::string suggest_key(std::string_view unknown);

}  // namespace pushbelt
