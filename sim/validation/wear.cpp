// The wear pictures of the report (docs/outputs.md): the F-v diagram of thesis fig 5.4 and the
// sheave faces' friction power density, from the results.h5 of the MED run at the largest
// positive torque of the Psi case. Nothing is checked here: the thesis gives the diagram's
// boundary of adhesive wear only as a sketch, and no measured map to compare with. What is
// reported is what a wear study reads first: the peak element normal force and slip speed of the
// passes, and the friction energy per block pass on each pulley.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/core/hdf5_file.hpp"
#include "sim/core/output_file.hpp"
#include "sim/run/run_files.hpp"
#include "sim/validation/cases.hpp"

namespace pushbelt {
namespace {

// The MED point of the Psi case with the largest positive torque ratio (none: nullptr).
const OperatingPoint* wear_point(const ValidationContext& c) {
  const OperatingPoint* best = nullptr;
  for (const OperatingPoint* p : c.plan->points_of(ValidationCase::psi)) {
    if (std::fabs(p->ratio - 1.0) > 1e-9 || !(p->tau > 0)) continue;
    if (!best || p->tau > best->tau) best = p;
  }
  return best;
}

double max_of(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

}  // namespace

ReportSection validate_wear(ValidationContext& c) {
  ReportSection sec;
  sec.heading = "Wear: the F-v diagram and the sheaves' friction power";
  const OperatingPoint* p = wear_point(c);
  std::ostringstream md;
  if (!p || !c.results.count(p->id)) {
    md << "No MED point with positive torque in this plan: no wear pictures.\n";
    sec.markdown = md.str();
    return sec;
  }
  const PointResult& r = c.result(*p);
  const std::string h5 = (std::filesystem::path(r.dir) / run_files::results).string();
  std::error_code ec;
  if (!r.usable() || !std::filesystem::is_regular_file(h5, ec)) {
    md << "The run " << p->id << " has no usable results.h5 (" << r.status << "): no wear pictures.\n";
    sec.markdown = md.str();
    return sec;
  }
  const std::string dir = c.case_dir("wear");
  atomic_write_file((std::filesystem::path(dir) / "source.txt").string(), std::filesystem::absolute(h5).string() + "\n");

  // The passes' peaks and energies, per pulley.
  const H5File f = H5File::open(h5, false);
  const std::vector<int> pulley = f.read_ints("/wear/passes/pulley");
  const std::vector<double> peak_force = f.read_doubles("/wear/passes/peak_normal_force"),
                            peak_slip = f.read_doubles("/wear/passes/peak_slip_speed"),
                            work = f.read_doubles("/wear/passes/friction_work");
  md << "From the run `" << p->id << "` (MED, tau " << p->tau << "), its `results.h5`: every pass of a block through a "
     << "pulley in the run, its peak normal force on both flanks against its absolute slip speed at that moment, and its peak "
     << "slip speed against the force then (thesis fig 5.4); and the mean friction power density mu p v_s on each pulley's "
     << "sheave faces over the averaging window (angle fixed in space, so the wrap shows where it is). The thesis draws the "
     << "boundary of adhesive wear in the F-v diagram only as a sketch, so the diagram is shown, not checked.\n\n";
  md << "| pulley | passes | peak normal force [N] | peak slip speed [m/s] | friction work per pass [mJ] |\n|---|---|---|---|---|\n";
  const char* names[] = {"primary", "secondary"};
  for (int q = 0; q < 2; ++q) {
    std::vector<double> fq, vq, wq;
    for (std::size_t i = 0; i < pulley.size(); ++i) {
      if (pulley[i] != q) continue;
      fq.push_back(peak_force[i]);
      vq.push_back(peak_slip[i]);
      wq.push_back(work[i]);
    }
    double mean_work = 0;
    for (double w : wq) mean_work += w / double(wq.size());
    char row[200];
    std::snprintf(row, sizeof row, "| %s | %zu | %.1f | %.4f | %.3f |\n", names[q], fq.size(), max_of(fq), max_of(vq), 1e3 * mean_work);
    md << row;
    const std::string key = "wear.med." + std::string(names[q]);
    const std::string why = "reported: the thesis gives no measured value to compare with";
    c.metrics.add(Metric(key + ".peak_normal_force", max_of(fq), "N", std::nullopt, std::nullopt, why));
    c.metrics.add(Metric(key + ".friction_work_per_pass", mean_work, "J", std::nullopt, std::nullopt, why));
  }
  md << "\n![F-v diagram and sheave friction power](wear/wear.png)\n";
  sec.markdown = md.str();
  sec.plot_kind = "wear";
  sec.plot_dir = dir;
  return sec;
}

}  // namespace pushbelt
