// Case 8, slip control (thesis ch. 7, figs 5.4, 5.5, 7.7): the slip-control experiment
// (`pushbelt experiment slip-control`, run by `make validate-slip-control` into DIR/slip-control,
// its quick plan by `make validate-quick`) read back. Checked: the controller holds its setpoint
// within +-0.3 % of slip over every 10 ms of the steady window with less secondary force than
// safety-factor clamping at the same torque (the criteria), recovers its setpoint after the
// torque shock, and its setpoint step rises within 30 % of the time the linearised slip dynamics
// predict at the same point. Reported: the efficiency gain per ratio and torque, the shock's peak
// slip and its passes beyond the F-v boundary (an example boundary, so nothing to check against).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "sim/validation/cases.hpp"

namespace pushbelt {
namespace {

constexpr double hold_band = 0.003;  // +-0.3 % of slip

ReportSection not_run(const std::string& why) {
  ReportSection s;
  s.heading = "8. Slip control (thesis ch. 7): not run";
  s.markdown = "**Not run.** " + why +
               " The slip-control experiment is its own command, `pushbelt experiment slip-control` (docs/control.md), because its "
               "runs close the loop on the clamping force rather than hold an operating point: `make validate-slip-control` (part "
               "of `make validate`) writes it to DIR/slip-control, `make validate-quick` its quick plan, and the report picks it "
               "up from there.\n";
  return s;
}

std::string pct(double v) { return format_value(100 * v) + " %"; }

}  // namespace

ReportSection validate_slip_control(ValidationContext& c) {
  const std::string dir = (std::filesystem::path(c.out_dir) / "slip-control").string();
  const std::string summary = dir + "/summary.json";
  if (!std::filesystem::exists(summary)) return not_run("There is no slip-control experiment in " + dir + ".");
  YAML::Node root;
  try {
    root = YAML::LoadFile(summary);  // JSON is YAML
  } catch (const YAML::Exception& e) {
    return not_run(summary + " cannot be read (" + std::string(e.what()) + ").");
  }
  if (!root["efficiency"] || !root["shock"]) {
    return not_run(summary + " is incomplete (a run is missing or failed; a rerun resumes the experiment).");
  }
  const double min_force = root["minimum_clamping_force"].as<double>();
  std::string md = "From the slip-control experiment in `slip-control/` (`pushbelt experiment slip-control`, docs/control.md): every "
                   "case an element-level run at " + format_value(root["primary_speed"].as<double>()) + " rad/s, clamped either by "
                   "eq 5.3 with safety factor " + format_value(root["safety_factor"].as<double>()) + " or by the gain-scheduled PI on "
                   "the slip, both above the CK2's minimum clamping force of " + format_value(min_force) + " N (0.66 MPa on the "
                   "secondary cylinder, thesis 7.3). Means over " + format_value(root["hold_start"].as<double>()) + "-" +
                   format_value(root["hold_end"].as<double>()) + " s; the efficiency is the mean belt power on the secondary over that on the primary "
                   "(eq 4.1); 'with pump' counts the reduced pump's power (eq 4.5) at the measured cylinder pressures as "
                   "input, the actuation the element level does not model.\n\n";

  // 1. Efficiency against torque, and the hold at each slip-controlled point.
  // Thesis 7.3: where eq 5.3 and the slip controller both ask less than the actuator's minimum, the
  // strategies clamp alike; a large primary radius (OD) puts that torque high, so OD gains little.
  md += "'Minimum below' is the torque under which the strategy clamps at the actuator's minimum force (eq 5.3 inverted, or the "
        "reduced traction curve at the setpoint, with the smaller force at the measured Psi): where both strategies are below it they "
        "clamp alike, and a large primary radius (OD) puts it high (thesis 7.3).\n\n";
  md += "| ratio | torque [N m] | strategy | slip (10 ms band) | Fs [N] | at minimum force | minimum below [N m] | efficiency | with pump | "
        "slip control's gain (with pump) |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& e : root["efficiency"]) {
    const std::string ratio = e["ratio"].as<std::string>();
    const double T = e["torque"].as<double>(), set = e["setpoint"].as<double>();
    const YAML::Node strategies = e["strategies"], sl = strategies["slip"];
    if (!sl) continue;
    const std::string key = "control." + ratio + ".T" + format_value(T);
    for (const auto& kv : strategies) {
      const std::string name = kv.first.as<std::string>();
      const YAML::Node h = kv.second;
      std::string gain = "-";
      if (name != "slip") {
        const double g = sl["efficiency"].as<double>() - h["efficiency"].as<double>();
        const double gp = sl["efficiency_with_pump"].as<double>() - h["efficiency_with_pump"].as<double>();
        gain = format_value(g) + " (" + format_value(gp) + ")";
        c.metrics.add({key + ".efficiency_gain_over_" + name, g, "-", std::nullopt, std::nullopt,
                       "slip control's variator efficiency over " + name + " clamping at the same torque (reported)"});
        c.metrics.add({key + ".efficiency_gain_with_pump_over_" + name, gp, "-", std::nullopt, std::nullopt,
                       "the same with the reduced pump's power (eq 4.5) at the measured pressures counted as input (reported)"});
      }
      md += table_row({ratio, format_value(T), name == "slip" ? "slip " + pct(set) : name,
                       pct(h["slip"].as<double>()) + " (" + pct(h["slip_low"].as<double>()) + "-" + pct(h["slip_high"].as<double>()) + ")",
                       format_value(h["Fs"].as<double>()), format_value(h["at_minimum_force"].as<double>()),
                       h["minimum_force_torque"] ? format_value(h["minimum_force_torque"].as<double>()) : std::string("-"),
                       format_value(h["efficiency"].as<double>()), format_value(h["efficiency_with_pump"].as<double>()), gain});
    }
    // Where the actuator sat at its minimum the slip is whatever that force leaves: no setpoint to hold.
    if (sl["at_minimum_force"].as<double>() > 0.01) continue;
    const double band = std::max(std::fabs(sl["slip_high"].as<double>() - set), std::fabs(sl["slip_low"].as<double>() - set));
    c.metrics.add({key + ".hold_band", band, "-", std::nullopt, hold_band,
                   "largest deviation of a 10 ms mean slip from the setpoint over the steady window: within +-0.3 % (issue 19)"});
    if (const YAML::Node sf = strategies["safety-factor"]) {
      c.metrics.add({key + ".force_over_safety_factor", sl["Fs"].as<double>() / sf["Fs"].as<double>(), "-", std::nullopt, 1.0,
                     "slip control clamps with less than the safety factor's force at the same torque (issue 19)"});
    }
  }

  // 2. The torque shock.
  const auto field = [&](const char* k) { return root[k] ? format_value(root[k].as<double>()) : std::string("?"); };
  md += "\n**Torque shock** (thesis fig 5.5) at " + field("shock_torque") + " N m: the secondary load torque rises to " + field("shock_factor") +
        " times its nominal value and back in a raised-cosine pulse of " + field("shock_duration") + " s after the steady window. The "
        "F-v diagram takes every block pass from the pulse's start to 50 ms after its end, and the same window's length before the "
        "shock for comparison: passes beyond the boundary there are the blocks wedging into and leaving the grooves.\n\n"
        "| strategy | slip before | peak slip | slip at the end | recovered | block passes | beyond the F-v boundary | largest F v / P | "
        "the same window before the shock: beyond / largest |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : root["shock"]) {
    const std::string strategy = s["strategy"].as<std::string>();
    const bool recovered = s["recovered"].as<bool>();
    md += table_row({strategy, pct(s["slip_before"].as<double>()), pct(s["peak_slip"].as<double>()), pct(s["final_slip"].as<double>()),
                     recovered ? "after " + format_value(1e3 * s["recovery_time"].as<double>()) + " ms" : "no",
                     std::to_string(s["passes"].as<int>()), std::to_string(s["passes_beyond_boundary"].as<int>()),
                     format_value(s["peak_boundary_use"].as<double>()),
                     std::to_string(s["passes_beyond_boundary_before"].as<int>()) + " / " + format_value(s["peak_boundary_use_before"].as<double>())});
    const std::string key = "control.shock." + strategy;
    c.metrics.add({key + ".peak_slip", s["peak_slip"].as<double>(), "-", std::nullopt, std::nullopt, "reported"});
    c.metrics.add({key + ".passes_beyond_fv_boundary", s["passes_beyond_boundary"].as<double>(), "-", std::nullopt, std::nullopt,
                   "reported: the boundary (wear.fv_boundary_power) is an example, not a material law"});
    if (strategy == "slip") {
      c.metrics.add({key + ".recovered", recovered ? 1.0 : 0.0, "-", 1.0, std::nullopt,
                     "the controller brings the slip back within +-0.3 % of its setpoint by the end of the run"});
    }
  }

  // 3. The setpoint step against the linear loop (the full plan's).
  if (const YAML::Node st = root["step"]) {
    const double rise = st["rise_time"].as<double>(), predicted = st["predicted_rise_time"].as<double>();
    md += "\n**Setpoint step** of " + pct(st["step"].as<double>()) + " from " + pct(st["setpoint"].as<double>()) + " (case `" +
          st["case"].as<std::string>() + "`): the element level rises (10-90 %) in " + format_value(1e3 * rise) + " ms with " +
          pct(st["overshoot"].as<double>()) + " overshoot; the linearised slip dynamics with the same gains predict " +
          format_value(1e3 * predicted) + " ms and " + pct(st["predicted_overshoot"].as<double>()) + " on the reduced traction curve (slope " +
          format_value(st["curve_slope"].as<double>()) + ", plant a = " + format_value(st["plant_a"].as<double>()) + " 1/s), and " +
          format_value(1e3 * st["element_plant_rise_time"].as<double>()) + " ms and " + pct(st["element_plant_overshoot"].as<double>()) +
          " on the element level's own traction slope between the two steady states (" + format_value(st["element_slope"].as<double>()) +
          ", a = " + format_value(st["element_plant_a"].as<double>()) + " 1/s).\n\n";
    c.metrics.add({"control.step.rise_time_over_linear", rise / predicted, "-", 0.7, 1.3,
                   "rise time of the setpoint step within 30 % of the linearised slip dynamics' at the same point (issue 19)"});
    c.metrics.add({"control.step.rise_time_over_linear_on_element_slope", rise / st["element_plant_rise_time"].as<double>(), "-", std::nullopt,
                   std::nullopt, "the same with the element level's traction slope in the plant (reported: what the traction curve explains)"});
    c.metrics.add({"control.step.overshoot", st["overshoot"].as<double>(), "-", std::nullopt, std::nullopt,
                   "reported beside the linear loop's " + format_value(st["predicted_overshoot"].as<double>())});
  } else {
    md += "\nNo setpoint step in this plan (the full plan's, `make validate-slip-control`).\n\n";
  }
  md += "![slip control](slip-control/slip_control.png)\n\n" + c.metrics.markdown_table("control.");

  ReportSection s;
  s.heading = "8. Slip control (thesis ch. 7): efficiency, torque shock, setpoint step";
  s.markdown = md;
  return s;
}

}  // namespace pushbelt
