#include "sim/scenario/scenario.hpp"

#include <sys/stat.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "belt/belt_path.hpp"
#include "belt/block_mesh_file.hpp"
#include "contact/restitution.hpp"
#include "sim/core/csv.hpp"
#include "sim/core/excerpt.hpp"
#include "sim/core/input_error.hpp"
#include "sim/core/number_text.hpp"
#include "sim/engine/model.hpp"
#include "sim/scenario/schema.hpp"

namespace pushbelt::embedded {
extern const std::string_view reference_scenario;
}

namespace pushbelt {
namespace {

constexpr const char* reference_name = "<reference p811>";

// Largest stick stiffness of a contact, as a multiple of its normal stiffness (an elastic contact's
// tangential stiffness is below its normal one; the reference's are 0.1 to 0.7 of it).
constexpr double max_tangential_to_normal = 10.0;
// Largest contact stiffness: twelve decades above the reference's; beyond it the explicit step
// falls below 1e-11 s (or the stiffness overflows the critical-step estimate).
constexpr double max_contact_stiffness = 1e20;

// Largest scenario file: far above any real one, so /dev/zero or a wrong file is refused at once.
constexpr std::size_t max_scenario_bytes = std::size_t(16) << 20;

// One value as written, with where it was written.
struct Entry {
  std::string text;   // the scalar as written
  bool null = false;  // "key:" with nothing after it
  std::string file;
  int line = 0;
};

using Entries = std::map<std::string, Entry>;

std::string join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

[[noreturn]] void unknown_key(const std::string& file, int line, const std::string& path) {
  const std::string hint = suggest_key(path);
  throw InputError(file, line, excerpt(path), "unknown key" + (hint.empty() ? std::string() : "; did you mean '" + hint + "'?"),
                   "the keys listed in docs/scenario.md");
}

// Walks a YAML mapping, checking every key against the schema, and records the leaf values.
void flatten(const YAML::Node& node, const std::string& prefix, const std::string& file, Entries& out,
             std::set<std::string>& seen) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    const int line = it->first.Mark().line + 1;
    if (!it->first.IsScalar()) throw InputError(file, line, prefix, "a key must be a plain name");
    const std::string path = join(prefix, it->first.Scalar());
    if (!seen.insert(path).second) throw InputError(file, line, excerpt(path), "key given twice");
    const YAML::Node value = it->second;  // a copy: it-> yields a temporary (yaml-cpp), a reference would dangle
    if (find_key(path) != nullptr) {
      if (value.IsMap() || value.IsSequence()) {
        throw InputError(file, line, path, std::string("expected a single value, got a ") + (value.IsMap() ? "section" : "list"));
      }
      Entry e;
      e.null = !value.IsDefined() || value.IsNull();
      if (!e.null) e.text = value.Scalar();
      e.file = file;
      e.line = line;
      out[path] = e;
    } else if (is_section(path)) {
      if (value.IsNull()) continue;  // an empty section changes nothing
      if (!value.IsMap()) throw InputError(file, line, path, "expected a section of keys, got a single value");
      flatten(value, path, file, out, seen);
    } else {
      unknown_key(file, line, path);
    }
  }
}

// Line ends as YAML reads them: CR LF and a lone CR (old Mac files) become LF, so a file with
// any of them is read the same and its line numbers are right.
std::string unix_line_ends(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\r') {
      out += '\n';
      if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
    } else {
      out += text[i];
    }
  }
  return out;
}

void overlay_text(const std::string& raw, const std::string& file, Entries& out) {
  const std::string text = unix_line_ends(raw);
  // A scenario is text: a NUL byte means a binary file (yaml-cpp would stop reading there).
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    throw InputError(file, int(std::count(text.begin(), text.begin() + long(nul), '\n')) + 1, "",
                     "holds a NUL byte: not a text file", "a YAML text file");
  }
  YAML::Node root;
  try {
    const std::vector<YAML::Node> docs = YAML::LoadAll(text);
    if (docs.size() > 1) {
      throw InputError(file, docs[1].Mark().line + 1, "", "a second YAML document (after '---')", "one document per scenario file");
    }
    if (!docs.empty()) root = docs[0];
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line + 1, "", "not valid YAML: " + excerpt(e.msg, 120));
  }
  if (!root.IsDefined() || root.IsNull()) return;  // an empty file changes nothing
  if (!root.IsMap()) throw InputError(file, 1, "", "a scenario must be a mapping of sections (variator:, belt:, ...)");
  std::set<std::string> seen;
  flatten(root, "", file, out, seen);
}

// Only a regular file of at most max_scenario_bytes: a device, a FIFO or a directory is refused
// before anything is read from it.
std::string read_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec)) || !std::filesystem::exists(path, ec)) {
    throw InputError(path, 0, "", "cannot read the scenario file (missing or not readable)", "an existing regular file");
  }
  return read_text_file(path, max_scenario_bytes);
}

Entries collect(const std::optional<std::string>& file, const std::vector<Override>& overrides) {
  Entries entries;
  overlay_text(std::string(embedded::reference_scenario), reference_name, entries);
  if (file) overlay_text(read_file(*file), *file, entries);
  for (const Override& o : overrides) {
    if (find_key(o.key) == nullptr) {
      if (is_section(o.key)) throw InputError("--set", 0, excerpt(o.key), "is a section; --set takes a single key", "key.path=value");
      unknown_key("--set", 0, o.key);
    }
    Entry e;
    e.file = "--set";
    try {
      const YAML::Node v = YAML::Load(o.value);
      if (v.IsMap() || v.IsSequence()) throw InputError("--set", 0, o.key, "expected a single value");
      e.null = !v.IsDefined() || v.IsNull();
      if (!e.null) e.text = v.Scalar();
    } catch (const YAML::Exception&) {
      e.text = o.value;
    }
    if (e.text.find('\0') != std::string::npos) throw InputError("--set", 0, o.key, "the value holds a NUL byte", "a value as in a scenario file");
    entries[o.key] = e;
  }
  return entries;
}

// Strict number parsing: the whole scalar must be a finite number ("1e-3", "0.155"), nothing else.
bool parse_real(const std::string& text, double& out) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size() && std::isfinite(out);
}

bool parse_int(const std::string& text, int& out) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || end != text.c_str() + text.size() || v < -1000000000L || v > 1000000000L) return false;
  out = static_cast<int>(v);
  return true;
}

std::string choices_text(const std::string& choices) {
  std::string out = choices;
  for (char& c : out) {
    if (c == '|') c = ',';
  }
  std::string spaced;
  for (char c : out) {
    spaced += c;
    if (c == ',') spaced += ' ';
  }
  return spaced;
}

bool in_choices(const std::string& value, const std::string& choices) {
  std::size_t start = 0;
  while (start <= choices.size()) {
    const std::size_t bar = choices.find('|', start);
    const std::string option = choices.substr(start, bar == std::string::npos ? std::string::npos : bar - start);
    if (option == value) return true;
    if (bar == std::string::npos) break;
    start = bar + 1;
  }
  return false;
}

// What a key takes, by its kind: a text key's choices, a switch's two values, a number's range.
std::string allowed_values(const KeySpec& key, const std::string& unit) {
  if (std::holds_alternative<TextField>(key.field)) return key.choices.empty() ? "any text" : choices_text(key.choices);
  if (std::holds_alternative<BoolField>(key.field)) return "true, false";
  if (std::holds_alternative<AutoRealField>(key.field)) return "auto or " + key.range.describe(unit);
  return key.range.describe(unit);
}

// Converts one entry by its schema row and stores it in the scenario.
void assign(const KeySpec& key, const Entry& e, Scenario& s) {
  if (e.null) throw InputError(e.file, e.line, key.path, "missing value", allowed_values(key, key.unit));
  std::visit(
      [&](const auto& field) {
        using F = std::decay_t<decltype(field)>;
        if constexpr (std::is_same_v<F, RealField>) {
          double v = 0;
          if (!parse_real(e.text, v)) {
            throw InputError(e.file, e.line, key.path, "expected a number, got '" + excerpt(e.text) + "'", key.range.describe(key.unit));
          }
          if (!key.range.contains(v)) {
            throw InputError(e.file, e.line, key.path, excerpt(e.text) + " is out of range", key.range.describe(key.unit));
          }
          field(s) = v * key.to_si;
        } else if constexpr (std::is_same_v<F, IntField>) {
          int v = 0;
          if (!parse_int(e.text, v)) {
            throw InputError(e.file, e.line, key.path, "expected a whole number, got '" + excerpt(e.text) + "'", key.range.describe(key.unit));
          }
          if (!key.range.contains(v)) {
            throw InputError(e.file, e.line, key.path, excerpt(e.text) + " is out of range", key.range.describe(key.unit));
          }
          field(s) = v;
        } else if constexpr (std::is_same_v<F, TextField>) {
          if (!key.choices.empty() && !in_choices(e.text, key.choices)) {
            throw InputError(e.file, e.line, key.path, "'" + excerpt(e.text) + "' is not a known choice", choices_text(key.choices));
          }
          field(s) = e.text;
        } else if constexpr (std::is_same_v<F, AutoRealField>) {
          double v = 0;
          if (e.text == "auto") {
            field(s) = std::nullopt;
          } else if (!parse_real(e.text, v)) {
            throw InputError(e.file, e.line, key.path, "expected 'auto' or a number, got '" + excerpt(e.text) + "'",
                             "auto or " + key.range.describe(key.unit));
          } else if (!key.range.contains(v)) {
            throw InputError(e.file, e.line, key.path, excerpt(e.text) + " is out of range", "auto or " + key.range.describe(key.unit));
          } else {
            field(s) = v * key.to_si;
          }
        } else {
          if (e.text == "true") {
            field(s) = true;
          } else if (e.text == "false") {
            field(s) = false;
          } else {
            throw InputError(e.file, e.line, key.path, "expected true or false, got '" + excerpt(e.text) + "'", "true, false");
          }
        }
      },
      key.field);
}

// The centre distances at which this belt has a path within the running-radius limits: a scan
// over the possible ones (from the pulleys touching to the belt stretched straight), each end of
// the feasible stretch refined by bisection. Empty when none is found.
std::string center_distance_range(const Scenario& s) {
  VariatorDims dims = s.variator_dims();
  const auto& v = s.variator;
  const double overlap = std::max(v.primary.max_running_radius + v.secondary.min_running_radius,
                                  v.secondary.max_running_radius + v.primary.min_running_radius);
  auto feasible = [&](double a) {
    dims.center_distance = a;
    try {
      const LengthRange r = feasible_belt_lengths(dims);
      if (!(r.min <= s.belt.length && s.belt.length <= r.max)) return false;
      const RatioRange q = ratio_limits(dims);
      return std::isfinite(q.min) && std::isfinite(q.max) && q.min <= q.max;
    } catch (const std::exception&) {
      return false;
    }
  };
  const double lo = overlap, hi = std::max(0.5 * s.belt.length, overlap);
  const int n = 400;
  int first = -1, last = -1;
  for (int i = 1; i < n; ++i) {
    if (feasible(lo + (hi - lo) * i / n)) {
      if (first < 0) first = i;
      last = i;
    }
  }
  if (first < 0) return {};
  auto edge = [&](double in, double out) {
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (in + out);
      (feasible(mid) ? in : out) = mid;
    }
    return in;
  };
  const double a_lo = edge(lo + (hi - lo) * first / n, lo + (hi - lo) * (first - 1) / n);
  const double a_hi = edge(lo + (hi - lo) * last / n, lo + (hi - lo) * (last + 1) / n);
  return short_number(a_lo) + " m <= value <= " + short_number(a_hi) + " m for belt.length " + short_number(s.belt.length) + " m";
}

// Checks between keys: each error names the key whose value is the one to change, at the place
// that value was written.
void check_consistency(const Scenario& s, const Entries& entries) {
  auto fail = [&](const std::string& key, const std::string& problem, const std::string& allowed) {
    const Entry& e = entries.at(key);
    throw InputError(e.file, e.line, key, problem, allowed);
  };
  {
    const Entry& e = entries.at("simulation.disable");
    disabled_parts(s.simulation.disable, e.file, e.line);
  }
  const auto& v = s.variator;
  if (v.primary.min_running_radius >= v.primary.max_running_radius) {
    fail("variator.primary.max_running_radius", "must exceed variator.primary.min_running_radius",
         "value > " + short_number(v.primary.min_running_radius) + " m");
  }
  if (v.secondary.min_running_radius >= v.secondary.max_running_radius) {
    fail("variator.secondary.max_running_radius", "must exceed variator.secondary.min_running_radius",
         "value > " + short_number(v.secondary.min_running_radius) + " m");
  }
  if (v.primary.max_running_radius + v.secondary.min_running_radius >= v.center_distance ||
      v.secondary.max_running_radius + v.primary.min_running_radius >= v.center_distance) {
    fail("variator.center_distance", "the pulleys overlap: a largest radius plus the other pulley's smallest reaches the centre distance",
         "value > " + short_number(std::max(v.primary.max_running_radius + v.secondary.min_running_radius,
                                      v.secondary.max_running_radius + v.primary.min_running_radius)) + " m");
  }

  const VariatorDims dims = s.variator_dims();
  // The rigid-path geometry of the variator; a centre distance far out of scale has none (the
  // solver fails or its lengths overflow): that is the value to change, in the schema's range.
  LengthRange lengths{};
  RatioRange ratios{};
  const KeySpec* cd = find_key("variator.center_distance");
  auto cd_range = [&] {
    const std::string r = center_distance_range(s);
    return r.empty() ? cd->range.describe(cd->unit) : r;
  };
  auto no_path = [&](const std::exception& ex) {
    fail("variator.center_distance", "no belt path for this centre distance and these running radii (" + excerpt(ex.what(), 80) + ")",
         cd_range());
  };
  try {
    lengths = feasible_belt_lengths(dims);
  } catch (const std::exception& ex) {
    no_path(ex);
  }
  if (!std::isfinite(lengths.min) || !std::isfinite(lengths.max)) {
    fail("variator.center_distance", "no finite belt length fits this centre distance", cd_range());
  }
  // Belt and centre distance must fit each other: the one the user changed (the reference's
  // belt with another centre distance) is the one named.
  if ((s.belt.length < lengths.min || s.belt.length > lengths.max) && entries.at("belt.length").file == reference_name &&
      entries.at("variator.center_distance").file != reference_name) {
    fail("variator.center_distance", std::string("the belt (belt.length ") + short_number(s.belt.length) + " m) is too " +
                                         (s.belt.length < lengths.min ? "short" : "long") + " for this centre distance",
         cd_range());
  }
  if (s.belt.length < lengths.min) {
    fail("belt.length", "belt too short for the centre distance and the smallest running radii",
         short_number(lengths.min) + " m <= value <= " + short_number(lengths.max) + " m");
  }
  if (s.belt.length > lengths.max) {
    fail("belt.length", "belt too long for the centre distance and the largest running radii",
         short_number(lengths.min) + " m <= value <= " + short_number(lengths.max) + " m");
  }
  try {
    ratios = ratio_limits(dims);
  } catch (const std::exception& ex) {
    no_path(ex);
  }
  if (!std::isfinite(ratios.min) || !std::isfinite(ratios.max)) {
    fail("variator.center_distance", "no finite ratio range for this centre distance", cd_range());
  }
  if (s.operation.ratio < ratios.min || s.operation.ratio > ratios.max) {
    fail("operation.ratio", short_number(s.operation.ratio) + " is outside the reachable range of this variator",
         short_number(ratios.min) + " <= value <= " + short_number(ratios.max));
  }
  if (v.aligned_ratio < ratios.min || v.aligned_ratio > ratios.max) {
    fail("variator.aligned_ratio", short_number(v.aligned_ratio) + " is outside the reachable range of this variator",
         short_number(ratios.min) + " <= value <= " + short_number(ratios.max));
  }
  if (s.belt.play >= s.belt.length) fail("belt.play", "play must be less than the belt length", "0 <= value < belt.length");
  if (const std::string problem = block_geometry_problem(s.belt.block); !problem.empty()) {
    // The message starts with the parameter's key name.
    const std::string leaf = problem.substr(0, problem.find(' '));
    fail("belt.block." + leaf, problem.substr(leaf.size() + 1), "see docs/scenario.md, belt.block");
  }
  if (s.belt.block_contact == "mesh") {
    // The mesh's front face is the rocking edge: a cylinder put on it would hide it. The
    // reference's own edge is the parametric block's, so a scenario that only switches to a mesh
    // is named where it does so, and told which key to zero.
    if (s.belt.rocking_edge_radius > 0) {
      const bool reference_edge = entries.at("belt.block.rocking_edge_radius").file == reference_name;
      const std::string problem = "a convex rocking edge of the keys cannot be laid over the mesh's own front face";
      const std::string allowed = "0 with belt.block.contact: mesh (model the edge's shape in the mesh)";
      if (reference_edge) {
        fail("belt.block.contact",
             "mesh needs belt.block.rocking_edge_radius: 0; the reference scenario's " + short_number(s.belt.rocking_edge_radius * 1e3) +
                 " mm edge is the parametric block's, and " + problem,
             "belt.block.rocking_edge_radius " + allowed);
      }
      fail("belt.block.rocking_edge_radius", problem, allowed);
    }
    const Entry& e = entries.at(s.belt.block_mesh == "parametric" ? "belt.block.contact" : "belt.block.mesh");
    const BlockContactFeatures f = load_block_contact(s, e.file, e.line);  // InputError when unusable
    // The mesh is the block's shape: a saddle crown of the key that the mesh does not have would
    // be silently dropped.
    const double key = s.belt.block.saddle_crown_radius, mesh = f.saddle_crown_radius;
    if (!same_saddle_crown(key, mesh)) {
      const auto crown = [](double r) { return r > 0 ? "crowned to " + short_number(r * 1e3) + " mm" : std::string("level"); };
      fail("belt.block.saddle_crown_radius_mm", "the key says " + crown(key) + ", the saddles of the mesh are " + crown(mesh),
           "the mesh's own crown, " + short_number(mesh * 1e3) + " mm (within 1 %), with belt.block.contact: mesh (pushbelt mesh --part block-pieces writes the key's crown)");
    }
  } else if (s.belt.block_mesh != "parametric") {
    const Entry& e = entries.at("belt.block.mesh");
    load_block_mesh(s.belt.block_mesh, s.belt.block, e.file, e.line);  // InputError when unusable
  }
  const double pack = s.belt.rings.layers * s.belt.rings.thickness;
  if (pack >= s.belt.block.slot_height) {
    fail("belt.rings.layers", "the ring pack (" + short_number(pack * 1e3) + " mm) does not fit the slot height (" +
                                  short_number(s.belt.block.slot_height * 1e3) + " mm)",
         "layers * thickness < belt.block.slot_height");
  }
  if (s.belt.rings.width > s.belt.block.saddle_width()) {
    fail("belt.rings.width", "a ring pack is wider than the saddle (" + short_number(s.belt.block.saddle_width() * 1e3) + " mm)",
         "value <= " + short_number(s.belt.block.saddle_width()) + " m");
  }
  // A crown tighter than the saddle is wide is no longer a slightly convex saddle.
  if (s.belt.block.saddle_crown_radius > 0 && s.belt.block.saddle_crown_radius < s.belt.block.saddle_width()) {
    fail("belt.block.saddle_crown_radius_mm", "a crown tighter than the saddle is wide (" + short_number(s.belt.block.saddle_width() * 1e3) + " mm)",
         "0 (flat) or value >= " + short_number(s.belt.block.saddle_width() * 1e3) + " mm");
  }
  if (s.belt.block.thickness >= s.belt.length / 10) {
    fail("belt.block.thickness", "a belt needs at least ten blocks", "0 < value < " + short_number(s.belt.length / 10) + " m");
  }
  auto check_friction = [&](const std::string& pair, const FrictionParams& f) {
    if (f.mu_static < f.mu) {
      fail(pair + ".mu_static", "static friction below sliding friction (" + pair + ".mu = " + short_number(f.mu) + ")",
           "value >= " + short_number(f.mu));
    }
  };
  check_friction("friction.block_pulley", s.friction.block_pulley);
  check_friction("friction.block_ring", s.friction.block_ring);
  check_friction("friction.ring_ring", s.friction.ring_ring);
  check_friction("friction.block_block", s.friction.block_block);
  auto check_pulley = [&](const std::string& p, const PulleySetParams& set) {
    const double flank_top = set.max_running_radius + s.belt.block.saddle_height;
    if (set.sheave_outer_radius <= flank_top) {
      fail(p + ".sheave_outer_radius", "the block flanks run off the sheaves at the largest running radius",
           "value > " + short_number(flank_top) + " m");
    }
    const double bottom = set.min_running_radius + s.belt.block.bottom_y();
    if (set.shaft_radius >= bottom) {
      fail(p + ".shaft_radius", "the block bottoms hit the shaft at the smallest running radius", "value < " + short_number(bottom) + " m");
    }
  };
  check_pulley("variator.primary", v.primary);
  check_pulley("variator.secondary", v.secondary);
  auto check_sheaves = [&](const std::string& p, const PulleySetParams& set) {
    const SheaveParams& sh = set.sheave;
    if (sh.model == "none") return;
    if (sh.hub_radius < set.shaft_radius || sh.hub_radius >= set.sheave_outer_radius) {
      fail(p + ".sheave.hub_radius", "the hub must lie between the shaft and the rim of the sheave",
           short_number(set.shaft_radius) + " m <= value < " + short_number(set.sheave_outer_radius) + " m");
    }
    if (sh.model == "table" && sh.table.empty()) fail(p + ".sheave.table", "model 'table' needs an influence table file", "a CSV file path");
    if (sh.response == "modal" && sh.model != "plate") {
      fail(p + ".sheave.response", "modal response needs the plate model's modes", "quasi-static (or model: plate)");
    }
    if ((sh.fixed_tilt_stiffness > 0 || sh.moveable_tilt_stiffness > 0) && sh.fourier_order < 1) {
      fail(p + ".sheave.fourier_order", "a tilt of the sheave is a first-order Fourier term", "value >= 1, or both tilt stiffnesses 0");
    }
  };
  check_sheaves("variator.primary", v.primary);
  check_sheaves("variator.secondary", v.secondary);
  // The stick spring of the spring-slider works inside the step the normal contacts allow; one far
  // stiffer than the contact itself would chatter unstably (or overflow), so it is bounded by it.
  for (const auto& [pair, c] : {std::pair{"contact.block_pulley", &s.contact.block_pulley}, std::pair{"contact.block_block", &s.contact.block_block},
                                std::pair{"contact.block_ring", &s.contact.block_ring}, std::pair{"contact.ring_ring", &s.contact.ring_ring},
                                std::pair{"contact.nose", &s.contact.nose}, std::pair{"contact.ring_pillar", &s.contact.ring_pillar}}) {
    if (c->stiffness > max_contact_stiffness) {
      fail(std::string(pair) + ".stiffness", "far out of scale: the critical step would collapse (the reference's are about 1e8 N/m)",
           "0 < value <= " + short_number(max_contact_stiffness) + " N/m");
    }
    if (c->tangential_stiffness > max_tangential_to_normal * c->stiffness) {
      fail(std::string(pair) + ".tangential_stiffness",
           "more than " + short_number(max_tangential_to_normal) + " times the normal stiffness (" + std::string(pair) + ".stiffness = " +
               short_number(c->stiffness) + " N/m)",
           "0 < value <= " + short_number(max_tangential_to_normal * c->stiffness) + " N/m");
    }
  }
  // A head wider than the block at the pitch line would stand out of the groove into the sheaves.
  if (s.belt.block.head_width > s.belt.block.width) {
    fail("belt.block.head_width", "the head is wider than the block (belt.block.width = " + short_number(s.belt.block.width) + " m)",
         "belt.block.neck_width < value <= " + short_number(s.belt.block.width) + " m");
  }
  // The traction curve of the reduced models: micro-slip up to the knee, then the transition to the peak.
  if (s.reduced.traction.peak_slip <= s.reduced.traction.knee_slip) {
    fail("reduced.traction.peak_slip", "must exceed reduced.traction.knee_slip (" + short_number(s.reduced.traction.knee_slip) + ")",
         short_number(s.reduced.traction.knee_slip) + " < value < 1");
  }
  // A run samples at least once and averages over a window it can reach.
  if (s.simulation.sample_interval > s.simulation.end_time) {
    fail("simulation.sample_interval", "longer than simulation.end_time (" + short_number(s.simulation.end_time) + " s): the run would take no sample",
         "0 < value <= " + short_number(s.simulation.end_time) + " s");
  }
  // The zero-load ratio is measured over whole windows, with the primary held at its speed.
  if (s.operation.slip_reference == "zero-load") {
    if (s.operation.zero_load_max_time < 3 * s.simulation.average_window) {
      fail("operation.zero_load.max_time", "shorter than three windows of simulation.average_window (" + short_number(s.simulation.average_window) + " s)",
           ">= " + short_number(3 * s.simulation.average_window) + " s");
    }
    if (s.operation.primary_drive != "speed") {
      fail("operation.slip_reference", "'zero-load' runs the belt by the speed-held primary while the secondary is free; this primary is torque-driven",
           "geometric (or operation.primary_drive: speed)");
    }
  }
  // rs0 at a second force: the phase sets that force on the secondary's actuator, and a line
  // through two points needs them apart (a tenth of the scenario's force at least).
  if (const double F2 = s.operation.zero_load_second_force; F2 > 0) {
    const double F1 = s.operation.secondary_clamping_force;
    if (s.operation.slip_reference != "zero-load") {
      fail("operation.zero_load.second_clamping_force", "is a force of the zero-load phase, and operation.slip_reference is not 'zero-load'",
           "0 (or operation.slip_reference: zero-load)");
    }
    if (s.operation.secondary_sheave != "force") {
      fail("operation.zero_load.second_clamping_force", "needs a force-controlled secondary sheave (operation.secondary_sheave: force)", "0");
    }
    if (std::fabs(F2 - F1) < 0.1 * F1) {
      fail("operation.zero_load.second_clamping_force",
           "within a tenth of operation.secondary_clamping_force (" + short_number(F1) + " N): two forces that close give no slope",
           "0, or value <= " + short_number(0.9 * F1) + " N, or value >= " + short_number(1.1 * F1) + " N");
    }
  }
  if (s.operation.primary_drive == "torque" && s.operation.secondary_load == "torque") {
    fail("operation.secondary_load", "with a torque-driven primary the secondary must be speed-controlled (else nothing sets the speed)",
         "speed");
  }
}

}  // namespace

double normal_damping_ratio(const ContactParams& c) {
  return c.restitution > 0 ? damping_ratio_for_restitution(c.restitution) : c.damping_ratio;
}

FrictionLaw friction_law(const FrictionParams& p) {
  FrictionLaw law;
  law.model = friction_model_from_name(p.model).value();
  law.mu = p.mu;
  law.mu_static = p.mu_static;
  law.stribeck_velocity = p.stribeck_velocity;
  law.viscous_slope = p.viscous_slope;
  law.viscous_damping = p.viscous_damping;
  law.regularization_velocity = p.regularization_velocity;
  return law;
}

VariatorDims Scenario::variator_dims() const {
  VariatorDims d;
  d.center_distance = variator.center_distance;
  d.belt_length = belt.length;
  d.wedge_angle = variator.wedge_angle;
  d.primary_min_radius = variator.primary.min_running_radius;
  d.primary_max_radius = variator.primary.max_running_radius;
  d.secondary_min_radius = variator.secondary.min_running_radius;
  d.secondary_max_radius = variator.secondary.max_running_radius;
  d.aligned_ratio = variator.aligned_ratio;
  return d;
}

Override parse_override(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set", 0, excerpt(arg), "expected key.path=value", "key.path=value, keys as in docs/scenario.md");
  }
  return {arg.substr(0, eq), arg.substr(eq + 1)};
}

double zero_load_phase_cap(const Scenario& s, double second_force) {
  if (s.operation.slip_reference != "zero-load") return 0.0;
  return (second_force > 0 ? 2.0 : 1.0) * s.operation.zero_load_max_time;
}

double zero_load_phase_cap(const Scenario& s) { return zero_load_phase_cap(s, s.operation.zero_load_second_force); }

std::vector<Override> three_layer_rings(const Scenario& s, int nodes_per_layer) {
  const double thickness = s.belt.rings.thickness * s.belt.rings.layers / 3.0;
  return {{"belt.rings.layers", "3"}, {"belt.rings.thickness", exact_number(thickness)},
          {"belt.rings.nodes_per_layer", std::to_string(nodes_per_layer)}};
}

Scenario load_scenario(const std::optional<std::string>& file, const std::vector<Override>& overrides) {
  const Entries entries = collect(file, overrides);
  Scenario s;
  for (const KeySpec& key : scenario_schema()) {
    const auto it = entries.find(key.path);
    if (it == entries.end()) throw InputError(reference_name, 0, key.path, "key missing from the reference scenario");
    assign(key, it->second, s);
  }
  check_consistency(s, entries);
  // An influence table named in a scenario file lives next to it.
  for (const auto& [key, set] : {std::pair{"variator.primary.sheave.table", &s.variator.primary},
                                 std::pair{"variator.secondary.sheave.table", &s.variator.secondary}}) {
    const Entry& e = entries.at(key);
    if (!set->sheave.table.empty() && e.file != "--set" && e.file != reference_name &&
        std::filesystem::path(set->sheave.table).is_relative()) {
      set->sheave.table = (std::filesystem::path(e.file).parent_path() / set->sheave.table).string();
    }
  }
  if (s.belt.block_mesh != "parametric") s.belt.block_mesh = resolve_block_mesh_path(s.belt.block_mesh, entries.at("belt.block.mesh").file);
  s.source = file ? *file : std::string(reference_name);
  return s;
}

std::string resolved_scenario_yaml(const std::optional<std::string>& file, const std::vector<Override>& overrides) {
  load_scenario(file, overrides);  // the same checks as every command
  const Entries entries = collect(file, overrides);
  std::ostringstream out;
  out << "# Resolved scenario: every key, with where its value came from.\n";
  std::vector<std::string> open;  // the section path currently open, segment by segment
  for (const KeySpec& key : scenario_schema()) {
    std::vector<std::string> parts;
    std::stringstream ss(key.path);
    for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
    std::size_t common = 0;
    while (common < open.size() && common + 1 < parts.size() && open[common] == parts[common]) ++common;
    open.resize(common);
    for (std::size_t i = common; i + 1 < parts.size(); ++i) {
      out << std::string(2 * i, ' ') << parts[i] << ":\n";
      open.push_back(parts[i]);
    }
    const Entry& e = entries.at(key.path);
    std::string where = e.file;
    if (e.line > 0) where += ":" + std::to_string(e.line);
    std::string text = e.text;
    if (std::holds_alternative<TextField>(key.field)) text = "'" + text + "'";
    out << std::string(2 * (parts.size() - 1), ' ') << parts.back() << ": " << text << "  # " << where;
    if (!key.unit.empty() && key.unit != "-") out << ", " << key.unit;
    out << "\n";
  }
  return out.str();
}

std::string scenario_documentation() {
  const Scenario ref = load_scenario(std::nullopt);
  const Entries entries = collect(std::nullopt, {});
  std::ostringstream out;
  out << "# Scenario files\n\n"
         "A scenario is a YAML file that describes a variator, a belt and an operating point. It states only\n"
         "what differs from the embedded reference scenario, the P811 beltbox of the thesis\n"
         "(`assets/scenarios/p811.yaml`, compiled into `pushbelt`); every command works without a file.\n"
         "`pushbelt scenario [FILE] [--set key=value ...]` prints the resolved scenario with the origin of\n"
         "every value. Every command takes `--set key.path=value` (repeatable) to override a key; an override\n"
         "is checked like a value in a file.\n\n"
         "Units are SI. Angles are in degrees at the file edge and their keys end in `_deg`; inside the\n"
         "program everything is SI with angles in radians.\n\n"
         "Bad input stops the command with exit status 2 and one message naming the file, the line, the key\n"
         "and the allowed range: unknown keys (with a suggestion), wrong types, missing values, values out of\n"
         "range, and combinations that cannot be built (a belt too short or too long for the centre distance\n"
         "and running radii, a ratio outside the reachable range, static friction below sliding friction).\n\n"
         "This file is generated by `pushbelt scenario --doc`; a test keeps it equal to the program.\n";
  std::string current_top;
  for (const KeySpec& key : scenario_schema()) {
    const std::string section = key.path.substr(0, key.path.rfind('.'));
    if (section != current_top) {
      current_top = section;
      out << "\n## `" << section << "`\n\n";
      for (const SectionDoc& sd : scenario_sections()) {
        if (sd.path == section) out << sd.doc << "\n\n";
      }
      out << "| key | unit | allowed | reference | meaning |\n|---|---|---|---|---|\n";
    }
    const std::string allowed = allowed_values(key, "");
    out << "| `" << key.path.substr(section.size() + 1) << "` | " << (key.unit.empty() ? "-" : key.unit) << " | " << allowed
        << " | " << entries.at(key.path).text << " | " << key.doc << " |\n";
  }
  return out.str();
}

std::string_view reference_scenario_text() { return embedded::reference_scenario; }

unsigned disabled_parts(const std::string& value, const std::string& file, int line) {
  std::string allowed = "none, or a comma-separated list of";
  for (int i = 0; i < part_count; ++i) allowed += std::string(i ? ", " : " ") + part_names[i];
  if (value == "none") return 0;
  unsigned bits = 0;
  std::stringstream list(value);
  for (std::string item; std::getline(list, item, ',');) {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    int found = -1;
    for (int i = 0; i < part_count; ++i) {
      if (item == part_names[i]) found = i;
    }
    if (found < 0) throw InputError(file, line, "simulation.disable", "'" + item.substr(0, 60) + "' is not a part of the step", allowed);
    bits |= 1u << found;
  }
  if (bits == 0) throw InputError(file, line, "simulation.disable", "names no part", allowed);
  return bits;
}

namespace {

// Only an existing regular file below the size limit goes to the mesh reader: a FIFO would block
// it, a device feed it without end. A missing file is the reader's to report.
void check_mesh_file_kind(const std::string& path, const std::string& file, int line) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    const char* kind = S_ISREG(st.st_mode) ? nullptr : S_ISDIR(st.st_mode) ? "a directory" : S_ISFIFO(st.st_mode) ? "a FIFO" : "a device or special file";
    const std::string allowed = "'parametric' or a regular mesh file (OBJ, STL, glTF) of at most " + std::to_string(max_input_file_bytes) + " bytes";
    if (kind) throw InputError(file, line, "belt.block.mesh", "'" + excerpt(path) + "' is " + kind + ", not a regular file", allowed);
    if (std::size_t(st.st_size) > max_input_file_bytes) throw InputError(file, line, "belt.block.mesh", "'" + excerpt(path) + "' is too large", allowed);
  }
}

}  // namespace

BlockContactFeatures load_block_contact(const Scenario& s, const std::string& file, int line) {
  const bool from_file = s.belt.block_mesh != "parametric";
  const std::string key = from_file ? "belt.block.mesh" : "belt.block.contact";
  const std::string path = from_file ? resolve_block_mesh_path(s.belt.block_mesh, file) : "the reference block's pieces";
  std::vector<NamedMesh> parts;
  if (from_file) {
    check_mesh_file_kind(path, file, line);
    try {
      parts = load_named_meshes(path);
    } catch (const MeshFileError& e) {
      throw InputError(file, line, key, e.what(), "a mesh file (OBJ, STL, glTF) of named convex pieces, docs/block_mesh.md");
    }
    for (const NamedMesh& p : parts) {
      for (const Eigen::Vector3d& v : p.mesh.vertices) {
        if (!(v.cwiseAbs().maxCoeff() <= block_mesh_max_extent)) {
          throw InputError(file, line, key, "'" + excerpt(path) + "' piece '" + excerpt(p.name) + "' reaches beyond " +
                                                short_number(block_mesh_max_extent) + " m of the block's origin (is it in millimetres?)",
                           "coordinates in metres in the block frame");
        }
      }
    }
  } else {
    parts = reference_block_pieces(s.belt.block);
  }
  try {
    const BlockPieces pieces = make_block_pieces(parts, path);
    const double seat = belt_path_for_ratio(s.variator_dims(), s.operation.ratio).Rp;
    return block_contact_features(pieces, s.belt.block, s.contact.flank_points, s.contact.flank_rows, s.contact.saddle_points,
                                  s.belt.block.pack_center_z(), seat, s.variator.wedge_angle);
  } catch (const BlockMeshError& e) {
    const std::string problem = e.problem().rfind("'" + path + "'", 0) == 0 ? e.problem() : "'" + excerpt(path) + "' " + e.problem();
    throw InputError(file, line, key, problem, e.allowed());
  }
}

BlockMeshFile load_block_mesh(const std::string& value, const BlockGeometry& geometry, const std::string& file, int line) {
  const std::string path = resolve_block_mesh_path(value, file);
  check_mesh_file_kind(path, file, line);
  try {
    return load_block_mesh_file(value, geometry, file);
  } catch (const BlockMeshError& e) {
    throw InputError(file, line, "belt.block.mesh", e.problem(), e.allowed());
  }
}

}  // namespace pushbelt
