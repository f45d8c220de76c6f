// Case 5: efficiency against slip at LOW, MED, OD (thesis fig 4.1), the loss split by contact type,
// and the torque-loss model (eqs 4.2, 4.4). The traction runs at the base speed are the points.
//
// What can be checked: the element level's energy account over the averaging stretch (work in =
// work out + dissipation + change of stored energy, within the integrator's error); what is
// reported: the efficiency against (4.4) with the scenario's torque-loss estimates (a test rig's
// bearings, seals and belt, which the element level has only the belt of) and against (4.4) with
// the element level's own mean torque loss (how well a slip-independent torque loss describes it,
// the thesis's finding of fig 4.4).
#include <algorithm>
#include <cmath>
#include <fstream>

#include "pulleys/efficiency_model.hpp"
#include "sim/core/csv.hpp"
#include "sim/core/tools.hpp"
#include "sim/scenario/reduced_scenario.hpp"
#include "sim/validation/cases.hpp"
#include "sim/validation/family.hpp"

namespace pushbelt {
namespace {

// The integrator's energy error the simulator allows a whole run (tests/validation): the account
// over a stretch of a steady run closes as well.
constexpr double energy_closure_tolerance = 0.01;

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << text;
}

double total_loss(const RunAverages& a) {
  double sum = 0;
  for (const auto& [type, power] : a.loss_power) sum += power;
  return sum;
}

}  // namespace

ReportSection validate_efficiency(ValidationContext& c) {
  const std::string dir = c.case_dir("efficiency");
  std::vector<std::string> columns = {"ratio_name", "id", "status", "slip", "eta", "eta_44_scenario", "eta_44_own_loss", "Tp", "Ts",
                                      "Tloss", "Tloss_scenario", "input_power", "loss_power", "closure"};
  for (const std::string& t : loss_types()) columns.push_back("loss_" + t);
  CsvTable table(columns);
  std::string rows;

  for (const NamedRatio& r : validation_ratios()) {
    std::vector<const PointResult*> results;
    for (const OperatingPoint* p : c.plan->points_of(ValidationCase::efficiency)) {
      if (p->ratio == r.ratio && c.result(*p).usable()) results.push_back(&c.result(*p));
    }
    if (results.empty()) continue;
    std::sort(results.begin(), results.end(), [](const PointResult* a, const PointResult* b) { return a->averages->slip < b->averages->slip; });
    // The element level's own torque loss (4.2), its mean over the ratio's points for (4.4).
    std::vector<double> tloss;
    for (const PointResult* res : results) {
      const RunAverages& a = *res->averages;
      tloss.push_back(a.Tp.mean / a.ratio_geometric - a.Ts.mean);
    }
    double tloss_mean = 0;
    for (double t : tloss) tloss_mean += t / double(tloss.size());

    std::vector<double> eta, eta_scen, eta_own, closure;
    std::map<std::string, double> share_sum;
    for (std::size_t i = 0; i < results.size(); ++i) {
      const PointResult& res = *results[i];
      const RunAverages& a = *res.averages;
      const double rg = a.ratio_geometric, Tp = a.Tp.mean;
      const double tloss_scen = torque_loss(torque_loss_params(res.scenario), a.Fs.mean, a.omega_p.mean);
      const double e_scen = variator_efficiency(rg, Tp, tloss_scen, a.slip);
      const double e_own = variator_efficiency(rg, Tp, tloss_mean, a.slip);
      const double loss = total_loss(a);
      const double cl = a.work_in_rate > 0 ? (a.work_in_rate - a.work_out_rate - loss - a.stored_change_rate) / a.work_in_rate : 0.0;
      eta.push_back(a.efficiency);
      eta_scen.push_back(e_scen);
      eta_own.push_back(e_own);
      closure.push_back(std::fabs(cl));
      std::vector<CsvCell> row = {r.name, res.point->id, res.status, a.slip, a.efficiency, e_scen, e_own, Tp, a.Ts.mean, tloss[i],
                                  tloss_scen, a.input_power, loss, cl};
      std::string split;
      for (const std::string& t : loss_types()) {
        const auto it = a.loss_power.find(t);
        const double w = it == a.loss_power.end() ? 0.0 : it->second;
        row.emplace_back(std::in_place_type<double>, w);
        if (loss > 0) share_sum[t] += w / loss / double(results.size());
        if (loss > 0 && w / loss >= 0.005) split += (split.empty() ? "" : ", ") + t + " " + format_value(100 * w / loss) + " %";
      }
      table.add(row);
      rows += table_row({r.name, format_value(100 * a.slip), format_value(a.efficiency), format_value(e_scen), format_value(e_own),
                         format_value(tloss[i]), format_value(loss), split, status_note(res)});
    }
    const std::string key = "efficiency." + r.name;
    c.metrics.add({key + ".energy_closure_max", *std::max_element(closure.begin(), closure.end()), "-", {}, energy_closure_tolerance,
                   "|work in - work out - dissipation - change of stored energy| / work in over the averaging stretch; the bound the "
                   "simulator's own tests allow its integrator"});
    c.metrics.add({key + ".vs_4_4_scenario.max_abs_diff", difference_stats(eta, eta_scen).max_abs, "-", {}, {},
                   "reported: eq 4.4 with reduced.efficiency's torque loss, estimates of a test rig's bearings, seals and belt"});
    c.metrics.add({key + ".vs_4_4_own_loss.rms_diff", difference_stats(eta, eta_own).rms, "-", {}, {},
                   "reported: eq 4.4 with the element level's mean torque loss (a slip-independent loss, thesis fig 4.4)"});
    c.metrics.add({key + ".torque_loss_mean", tloss_mean, "N m", {}, {}, "reported: Tp / rg - Ts (eq 4.2), mean over the points"});
    for (const std::string& t : loss_types()) {
      c.metrics.add({key + ".loss_share." + t, share_sum[t], "-", {}, {}, "reported: share of the dissipated power, mean over the points"});
    }
  }
  write_text(dir + "/efficiency_points.csv", table.text());

  ReportSection sec;
  sec.heading = "5. Efficiency against slip and the loss split (thesis figs 4.1, 4.4)";
  sec.plot_kind = "efficiency";
  sec.plot_dir = dir;
  sec.markdown =
      "The traction runs at the base speed. eta = Ts ws / (Tp wp) (eq 4.1) from the averaged shaft powers; the dissipated power per "
      "contact type from the time series' energy account over the averaging stretch. The torque-loss model (4.4), eta = (1 - rg Tloss / "
      "Tp)(1 - nu), at the measured Tp and nu, once with the scenario's torque loss (reduced.efficiency: a test rig's estimates) and once "
      "with the element level's own mean torque loss Tp / rg - Ts (4.2).\n\n![efficiency](efficiency/efficiency.png)\n\n"
      "| ratio | slip [%] | eta element level | eta (4.4), scenario loss | eta (4.4), own mean loss | Tloss [N m] | loss [W] | split | run |\n"
      "|---|---|---|---|---|---|---|---|---|\n" +
      rows + "\n" + c.metrics.markdown_table("efficiency.") + "\nTable: `efficiency/efficiency_points.csv`.\n";
  return sec;
}

}  // namespace pushbelt
