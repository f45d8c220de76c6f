// Case 9: the block's own shape (belt.block.contact: mesh, docs/block_mesh.md). Three runs at MED
// with the same eight contact levels per flank:
//   - the parametric contact;
//   - the same block as named convex pieces, written to an OBJ file and read back, the round trip
//     of a researcher who edits the pieces in a CAD tool;
//   - those pieces with crowned flanks (an arc over the flank's height, its top at the middle).
// What is checked: the pieces of the scenario's own block give the parametric contact's Psi, slip
// and efficiency within 2 % and compress the same strand (the pieces only place the contact points,
// so any larger difference is an error of the mesh path); the crowned flank gathers the sheaves'
// pressure about its crown's top. The flank pressure over the height of both blocks is the
// picture of the section.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include <unistd.h>

#include "belt/block_pieces.hpp"
#include "contact/mesh_io.hpp"
#include "sim/core/csv.hpp"
#include "sim/core/hdf5_file.hpp"
#include "sim/core/output_file.hpp"
#include "sim/run/run_files.hpp"
#include "sim/validation/cases.hpp"

namespace pushbelt {
namespace {

namespace fs = std::filesystem;

const char* const case_name = "block-shape";

// The crowned variant: the radius of the shipped asset (assets/meshes/block_p811_crowned_flank.obj),
// 9 um of recess at the reference flank's ends, and its top at the flank's middle.
constexpr double crown_radius = 0.5;  // [m]

// The bound for the reference block's pieces against the parametric contact.
constexpr double parity_tolerance = 0.02;

BlockPieceShape crowned_shape(const BlockGeometry& g) {
  BlockPieceShape s;
  s.flank_crown_radius = crown_radius;
  s.flank_crown_height = 0.5 * (g.bottom_y() + g.saddle_height);
  return s;
}

std::string pieces_path(const std::string& out_dir, const std::string& pieces) {
  return fs::absolute(fs::path(out_dir) / case_name / ("block_" + pieces + ".obj")).string();
}

double relative_difference(double a, double reference) { return reference != 0 ? std::fabs(a / reference - 1.0) : std::fabs(a); }

const PointResult* find_result(const ValidationContext& c, const std::string& pieces) {
  for (const OperatingPoint* p : c.plan->points_of(ValidationCase::block_shape)) {
    if (p->block_pieces == pieces && c.results.count(p->id)) return &c.result(*p);
  }
  return nullptr;
}

// The flank pressure of a run's results.h5, per level, both pulleys (empty without the file).
std::optional<FlankPressureProfile> read_flank_pressure(const PointResult& r) {
  const std::string h5 = (fs::path(r.dir) / run_files::results).string();
  std::error_code ec;
  if (!r.usable() || !fs::is_regular_file(h5, ec)) return std::nullopt;
  const H5File f = H5File::open(h5, false);
  if (!f.exists("/wear/flank/height") || !f.exists("/wear/flank/normal_force")) return std::nullopt;
  return flank_pressure_profile(f.read_doubles("/wear/flank/height"), f.read_doubles("/wear/flank/normal_force"));
}

std::string strand_name(const RunAverages& a) { return a.compression_lower.mean >= a.compression_upper.mean ? "lower" : "upper"; }

}  // namespace

FlankPressureProfile flank_pressure_profile(const std::vector<double>& heights, const std::vector<double>& forces) {
  if (heights.size() != forces.size()) throw std::runtime_error("flank heights and forces differ in length");
  // Points at one height (the two flanks, the rows across the thickness, both pulleys) form a level.
  std::map<long long, std::pair<double, double>> by_height;  // nm -> (height, force)
  for (std::size_t i = 0; i < heights.size(); ++i) {
    auto& level = by_height[std::llround(heights[i] * 1e9)];
    level.first = heights[i];
    level.second += forces[i];
  }
  FlankPressureProfile p;
  double fy = 0, fyy = 0;
  for (const auto& [nm, level] : by_height) {
    const auto [y, f] = level;
    p.heights.push_back(y);
    p.forces.push_back(f);
    p.total += f;
    fy += f * y;
    fyy += f * y * y;
  }
  if (p.total > 0) {
    p.centre = fy / p.total;
    p.spread = std::sqrt(std::max(0.0, fyy / p.total - p.centre * p.centre));
  }
  return p;
}

std::vector<Override> block_shape_mesh_sets(const Scenario& s, const OperatingPoint& p, const std::string& out_dir) {
  if (p.block_pieces.empty()) return {};
  const std::string path = pieces_path(out_dir, p.block_pieces);
  fs::create_directories(fs::path(path).parent_path());
  const BlockGeometry& g = s.belt.block;
  // Written on every call, from the scenario alone, so a resumed validation reads the same file;
  // renamed into place, so a run of another MPI rank never reads half a file.
  const std::string part = path + ".part" + std::to_string(::getpid());
  write_named_obj(reference_block_pieces(g, p.block_pieces == "crowned_flank" ? crowned_shape(g) : BlockPieceShape{}), part);
  fs::rename(part, path);
  return {{"belt.block.mesh", path}};
}

ReportSection validate_block_shape(ValidationContext& c) {
  ReportSection sec;
  sec.heading = "9. The block's own shape: contact on its convex pieces (belt.block.contact: mesh)";
  const std::string dir = c.case_dir(case_name);
  std::ostringstream md;
  md << "Three runs at MED with eight contact levels per flank: the parametric contact; the scenario's block as named convex "
        "pieces (`pushbelt mesh --part block-pieces`), written to `block-shape/block_reference.obj` and read back; and the same "
        "pieces with flanks crowned to a "
     << format_value(crown_radius * 1e3)
     << " mm arc over their height, its top at the flank's middle (`block-shape/block_crowned_flank.obj`). The pieces only "
        "place the contact points (docs/block_mesh.md), so the reference pieces must give the parametric contact's results: "
        "within 2 % in Psi, slip and efficiency, and the same compressed strand.\n\n";

  const PointResult* par = find_result(c, "");
  const PointResult* ref = find_result(c, "reference");
  const PointResult* crown = find_result(c, "crowned_flank");
  md << "| run | Psi | slip [%] | efficiency | Q lower strand [N] | Q upper strand [N] | run |\n|---|---|---|---|---|---|---|\n";
  for (const PointResult* r : {par, ref, crown}) {
    if (!r) continue;
    if (!r->usable()) {
      md << table_row({"`" + r->point->id + "`", "-", "-", "-", "-", "-", status_note(*r)});
      continue;
    }
    const RunAverages& a = *r->averages;
    md << table_row({"`" + r->point->id + "`", format_value(a.psi), format_value(100 * a.slip), format_value(a.efficiency),
                     format_value(a.compression_lower.mean), format_value(a.compression_upper.mean), status_note(*r)});
  }
  md << "\n";

  if (par && ref && par->usable() && ref->usable()) {
    const RunAverages &a = *par->averages, &b = *ref->averages;
    // The 2 % plus three standard errors of the two time averages, the rule of every check
    // of the report: a run that has not settled cannot show a difference smaller than its own noise.
    const std::string why = "2 % (the pieces of the parametric block place its contact points to 1e-9 m) plus three standard errors "
                            "of the two runs' time averages, relative: ";
    const double psi_noise = 3 * std::hypot(a.psi_error, b.psi_error) / a.psi, slip_noise = 3 * std::hypot(a.slip_error, b.slip_error) / a.slip;
    c.metrics.add({"block_shape.med.psi_rel_diff", relative_difference(b.psi, a.psi), "-", {}, parity_tolerance + psi_noise,
                   why + format_value(psi_noise)});
    c.metrics.add({"block_shape.med.slip_rel_diff", relative_difference(b.slip, a.slip), "-", {}, parity_tolerance + slip_noise,
                   why + format_value(slip_noise)});
    c.metrics.add({"block_shape.med.efficiency_rel_diff", relative_difference(b.efficiency, a.efficiency), "-", {}, parity_tolerance,
                   "2 %, the issue's bound (the time series give no standard error of the efficiency)"});
    c.metrics.add({"block_shape.med.same_compressed_strand", strand_name(a) == strand_name(b) ? 1.0 : 0.0, "-", 1.0, {},
                   "the strand with the larger mean compression (" + strand_name(a) + " with the parametric contact) is the same"});
    c.metrics.add({"block_shape.med.compression_rel_diff", relative_difference(std::max(b.compression_lower.mean, b.compression_upper.mean),
                                                                               std::max(a.compression_lower.mean, a.compression_upper.mean)),
                   "-", {}, {}, "reported: the compressed strand's mean compression, pieces against parametric"});
  } else {
    md << "The parametric or the reference-pieces run has no usable result: no comparison.\n\n";
  }

  // The flank pressure over the height: the picture, and the crown's check.
  const std::optional<FlankPressureProfile> flat = ref ? read_flank_pressure(*ref) : std::nullopt;
  const std::optional<FlankPressureProfile> crowned = crown ? read_flank_pressure(*crown) : std::nullopt;
  if (flat && crowned && flat->heights.size() == crowned->heights.size() && flat->total > 0 && crowned->total > 0) {
    const double top = crowned_shape(crown->scenario.belt.block).flank_crown_height;
    CsvTable table({"block", "height", "normal_force"});
    for (const auto& [name, p] : {std::pair{"flat", &*flat}, std::pair{"crowned", &*crowned}}) {
      for (std::size_t i = 0; i < p->heights.size(); ++i) table.add({std::string(name), p->heights[i], p->forces[i]});
    }
    atomic_write_file(dir + "/flank_pressure.csv", table.text());
    atomic_write_file(dir + "/crown.txt", std::to_string(top) + "\n");
    // Moved at least half way from the flat flank's centre to the crown's top (within a twentieth of
    // a millimetre, the flat flank's own centre being at the middle already), and gathered about it.
    const double flat_offset = std::fabs(flat->centre - top), crowned_offset = std::fabs(crowned->centre - top);
    c.metrics.add({"block_shape.crowned.centre_of_pressure_offset", crowned_offset, "m", {}, 0.5 * flat_offset + 0.05e-3,
                   "at most half the flat flank's offset from the crown's top (" + format_value(flat_offset) +
                       " m) plus 0.05 mm: the crown pulls the pressure to its top"});
    c.metrics.add({"block_shape.crowned.spread_ratio", crowned->spread / flat->spread, "-", {}, 0.6,
                   "the pressure's spread over the height against the flat flank's: gathered about the crown"});
    c.metrics.add({"block_shape.crowned.force_ratio", crowned->total / flat->total, "-", {}, {},
                   "reported: the flank normal force per block in a groove, both pulleys, crowned over flat (the primary's follows "
                   "its Psi, which the crown changes)"});
    md << "Flank pressure over the height (mean normal force per level of a block in a groove, both pulleys, both flanks): the "
          "flat flank's centre of pressure at "
       << format_value(flat->centre * 1e3) << " mm (spread " << format_value(flat->spread * 1e3) << " mm), the crowned one's at "
       << format_value(crowned->centre * 1e3) << " mm (spread " << format_value(crowned->spread * 1e3) << " mm), the crown's top at "
       << format_value(top * 1e3) << " mm (heights in the block frame, the rocking edge at 0).\n\n"
       << "![flank pressure over the height](block-shape/block_shape.png)\n\n";
    sec.plot_kind = "block_shape";
    sec.plot_dir = dir;
  } else {
    md << "The reference-pieces or the crowned run has no usable flank pressure in its results.h5: no picture.\n\n";
  }
  md << c.metrics.markdown_table("block_shape.");
  sec.markdown = md.str();
  return sec;
}

}  // namespace pushbelt
