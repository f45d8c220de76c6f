// The comparisons of the validation report, one function per case: each reads the element-level
// results of its points, evaluates the reduced models at the same operating points (the torque
// and clamping force the run measured), writes its CSV tables into DIR/<case>/, adds its metrics
// and returns its section of report.md (plots are drawn afterwards from the CSV tables).
//
// Tolerances follow one rule: a reduced model is a family of models over the parameters it leaves
// open or neglects (the friction coefficient between the Stribeck law's sliding and static values,
// the slip angle over the range of the thesis's fits, the compliances and centrifugal forces it
// leaves out); the element-level result must lie within that family's spread plus three standard
// errors of its own time average. A metric "max_dev_over_tol" is the largest deviation over its
// points divided by the point's tolerance, and passes at or below 1.
#pragma once

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/scenario.hpp"
#include "sim/validation/io.hpp"
#include "sim/validation/metrics.hpp"
#include "sim/validation/plan.hpp"

namespace pushbelt {

// What one element-level point produced.
struct PointResult {
  const OperatingPoint* point = nullptr;
  Scenario scenario;  // the resolved scenario of the run (the researcher's with the point's keys)
  std::string dir;
  std::string status;  // steady, end_time, diverged; "missing" when the run wrote no summary
  std::optional<RunSummary> summary;
  std::optional<RunAverages> averages;  // over the point's averaging stretch
  std::optional<CsvColumns> wrap;
  // Least-squares slope of Fp over the averaging stretch, times one belt revolution, over the mean
  // Fp: how far the primary clamping force still moves per revolution (NaN without data).
  double fp_drift_per_revolution = std::nan("");
  // Why an output file of the run could not be used (empty when all could): the point is compared
  // without it, and the report says so.
  std::string unreadable;
  // A run that did not diverge and has averages: the comparisons use it.
  bool usable() const { return averages.has_value() && status != "diverged" && status != "missing"; }
};

// Reads a point's run directory (whatever is there; nothing throws for a missing or diverged run).
// `point_scenario`: the scenario the run was given.
PointResult read_point_result(const Scenario& point_scenario, const OperatingPoint& p, const std::string& dir);

struct ValidationContext {
  const Scenario* scenario = nullptr;  // the researcher's scenario with the plan's common keys
  const ValidationPlan* plan = nullptr;
  std::map<std::string, PointResult> results;  // by point id
  std::string out_dir;
  MetricSet metrics;

  const PointResult& result(const OperatingPoint& p) const { return results.at(p.id); }
  // DIR/<name>/, created.
  std::string case_dir(const std::string& name) const;
};

// A section of report.md: a heading, Markdown text with the figures it embeds (paths relative to
// the report), and the plot the script draws for it.
struct ReportSection {
  std::string heading;
  std::string markdown;
  std::string plot_kind;  // argument of scripts/validation_plots.py; empty: no plot
  std::string plot_dir;   // the case directory the plot reads and writes
};

ReportSection validate_psi(ValidationContext& c);
ReportSection validate_distribution(ValidationContext& c);
ReportSection validate_band_slip(ValidationContext& c);
ReportSection validate_traction(ValidationContext& c);
ReportSection validate_play(ValidationContext& c);
ReportSection validate_efficiency(ValidationContext& c);
// The F-v diagram and the sheave friction power map of the MED run at the largest positive torque
// of the Psi case, from its results.h5 (reported, not checked).
ReportSection validate_wear(ValidationContext& c);
// Case 6 reads the shift experiment in DIR/shift (make validate-shift); without one, a section that says so.
ReportSection validate_shifting(ValidationContext& c);
// Case 8 reads the slip-control experiment in DIR/slip-control (make validate-slip-control, and its
// quick plan in make validate-quick); without one, a section that says so.
ReportSection validate_slip_control(ValidationContext& c);
// Case 9: the block's convex pieces against the parametric contact, and a crowned flank's pressure
// over its height (block_shape.cpp).
ReportSection validate_block_shape(ValidationContext& c);
// The keys a block-shape point adds to its sets: the pieces file it names (OperatingPoint::
// block_pieces), written from the scenario's block into DIR/block-shape/; none for other points.
std::vector<Override> block_shape_mesh_sets(const Scenario& s, const OperatingPoint& p, const std::string& out_dir);

// The flank pressure of a block over its height: the normal forces of the points at one height
// summed into a level, levels by height, with the force-weighted centre and spread.
struct FlankPressureProfile {
  std::vector<double> heights;  // [m], increasing
  std::vector<double> forces;   // [N]
  double total = 0;             // [N]
  double centre = 0, spread = 0;  // [m]; 0 when no force
};
// heights and forces of the same points (any order; heights equal to 1 nm form one level).
FlankPressureProfile flank_pressure_profile(const std::vector<double>& heights, const std::vector<double>& forces);

// Shared by the case files: mass of the belt per unit length (blocks and rings) [kg/m], for the
// centrifugal tension m' v^2 the thesis's models leave out.
double belt_mass_per_length(const Scenario& s, const RunSummary& summary);
// One line of a Markdown table.
std::string table_row(const std::vector<std::string>& cells);
std::string status_note(const PointResult& r);
// Inward radial flank friction over mu_static times the normal force, summed over a wrap: how
// firmly the blocks are wedged in the groove (0: no radial friction, 1: the friction limit).
double radial_friction_use(const WrapProfile& w, double mu_static);
// The radial load per radian a wrap's sheaves carry, flank normal force times sin(beta) plus the
// radial friction, summed over the block samples (so in block samples per radian: compare two
// wraps of the same run). The ratio of the two pulleys' is 1 for a belt of one tension on both.
double radial_load_per_radian(const WrapProfile& w, double wedge_angle);
// The wrap angle of a profile of equal bins [rad]; NaN for fewer than two bins.
double wrap_angle(const WrapProfile& w);
// The running radius at the wrap's exit minus at its entry [m]: the spiral of deflecting sheaves.
double spiral(const WrapProfile& w);
// A wrap's radial balance: its sheaves' axial force F holds the blocks' radial load, the integral of
// S - Q - m' v^2 over the wrap, as 2 tan(b) F / k, with k 1 without radial friction (the wedge
// factor the element level's own forces imply). centrifugal: m' v^2 [N]; NaN for fewer than two
// bins or no radial load.
double radial_balance_factor(const WrapProfile& w, double centrifugal, double wedge_angle, double axial_force);
// How much the radial friction of a wrap multiplies its sheave's axial force at a given radial load:
// (cos b + x sin b) / (sin b - x cos b) over cot b, x the in-plane radial friction over the normal
// force (use * mu_static / cos b), b the wedge angle. 1 without radial friction.
double wedge_factor(double use, double mu_static, double wedge_angle);

}  // namespace pushbelt
