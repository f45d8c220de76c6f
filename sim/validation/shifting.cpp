// Case 6, shifting (thesis figs 2.20, 2.21): the shift experiment of the deformable sheaves
// (`pushbelt shift-experiment`, run by `make validate-shift` into DIR/shift) read back and set
// against the trends of the thesis and the CMM law. The experiment is its own command because it
// runs force-controlled shifts rather than the held-ratio operating points of the other cases.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "sim/validation/cases.hpp"

namespace pushbelt {
namespace {

ReportSection not_run(const std::string& why) {
  ReportSection s;
  s.heading = "6. Shifting (thesis figs 2.20, 2.21): not run";
  s.markdown = "**Not run.** " + why +
               " Creep-mode shifting exists only because the sheaves deflect (Carbone, Mangialardi, Mantriota 2005: rigid pulleys "
               "show no creep mode), so this case comes from the shift experiment with deformable sheaves: `make validate-shift` "
               "(part of `make validate`) writes it to DIR/shift, and the report picks it up from there. The reduced shift laws "
               "themselves are `pushbelt reduced shift` (docs/reduced_models.md).\n";
  return s;
}

}  // namespace

ReportSection validate_shifting(ValidationContext& c) {
  const std::string dir = (std::filesystem::path(c.out_dir) / "shift").string();
  const std::string summary = dir + "/summary.json";
  if (!std::filesystem::exists(summary)) return not_run("There is no shift experiment in " + dir + ".");
  YAML::Node root;
  try {
    root = YAML::LoadFile(summary);  // JSON is YAML
  } catch (const YAML::Exception& e) {
    return not_run(summary + " cannot be read (" + std::string(e.what()) + ").");
  }
  if (!root["cmm_kappa_psi_zero_shift"] || !root["speed_doubling_factor"] || !root["cmm_by_ratio"]) {
    return not_run(summary + " is incomplete (the experiment was interrupted; a rerun resumes it).");
  }

  const double kappa = root["cmm_kappa_psi_zero_shift"].as<double>();
  const double r2 = root["cmm_r2_psi_zero_shift"].as<double>();
  const double speed = root["speed_doubling_factor"].as<double>();
  const double force = root["clamping_force_factor_30_over_20kN"] ? root["clamping_force_factor_30_over_20kN"].as<double>() : std::nan("");
  // A field of the summary, or nothing (an experiment written before the Ide and Shafai fits).
  auto number = [](const YAML::Node& n, const char* key) { return n[key] ? format_value(n[key].as<double>()) : std::string("-"); };
  double r2_min = 1.0;
  std::string rows =
      "| rg | shifts | CMM kappa | R2 | Ide kappa [1/N] | R2 | Shafai c_r [N s/m] | R2 |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : root["cmm_by_ratio"]) {
    const double rr2 = r["cmm_r2_psi_zero_shift"].as<double>();
    r2_min = std::min(r2_min, rr2);
    rows += "| " + format_value(r["ratio"].as<double>()) + " | " + std::to_string(r["shifts"].as<int>()) + " | " +
            format_value(r["cmm_kappa_psi_zero_shift"].as<double>()) + " | " + format_value(rr2) + " | " +
            number(r, "ide_kappa_psi_zero_shift") + " | " + number(r, "ide_r2_psi_zero_shift") + " | " +
            number(r, "shafai_damping_psi_zero_shift") + " | " + number(r, "shafai_r2_psi_zero_shift") + " |\n";
  }
  rows += "| all | " + std::to_string(root["shifts"].as<int>()) + " | " + format_value(kappa) + " | " + format_value(r2) + " | " +
          number(root, "ide_kappa_psi_zero_shift") + " | " + number(root, "ide_r2_psi_zero_shift") + " | " +
          number(root, "shafai_damping_psi_zero_shift") + " | " + number(root, "shafai_r2_psi_zero_shift") + " |\n";

  // The CMM law d(rg)/dt = kappa wp ln(Fp / (Psi Fs)) is proportional to wp: doubling the speed
  // doubles the rate (fig 2.20c). The run-in and the slip, both speed dependent, move it by a
  // fifth either way at most in the thesis's measurements.
  c.metrics.add({"shifting.speed_doubling_factor", speed, "-", 1.6, 2.4,
                 "CMM law proportional to wp (factor 2); thesis fig 2.20c within a fifth of it"});
  // Fig 2.20b: the rate grows with Fs, but less than proportionally (1.5 for 30 over 20 kN).
  if (std::isfinite(force)) {
    c.metrics.add({"shifting.clamping_force_factor", force, "-", 1.0, 1.5,
                   "thesis fig 2.20b: faster at higher Fs, less than proportionally (30/20 kN = 1.5)"});
  }
  // Fig 2.21: at a given ratio the rate is close to linear in ln(Fp/Fs).
  c.metrics.add({"shifting.cmm_r2_min_over_ratios", r2_min, "-", 0.9, std::nullopt,
                 "thesis fig 2.21: rate close to linear in ln(Fp/Fs) at each ratio"});
  c.metrics.add({"shifting.cmm_kappa", kappa, "-", std::nullopt, std::nullopt, "one CMM gain over all ratios (reported)"});
  // Ide is CMM to first order in the force-ratio offset (eq 2.55); Shafai has no wp, so over both
  // speeds it cannot fit a rate that doubles with wp (reported, the comparison of the three laws).
  for (const char* law : {"ide", "shafai"}) {
    const std::string key = std::string(law) + "_r2_psi_zero_shift";
    if (root[key]) {
      c.metrics.add({"shifting." + std::string(law) + "_r2", root[key].as<double>(), "-", std::nullopt, std::nullopt,
                     std::string(law == std::string("ide") ? "Ide law (eq 2.50)" : "Shafai law (eqs 2.52-2.53)") +
                         ": one gain over all ratios and both speeds (reported)"});
    }
  }
  c.metrics.add({"shifting.cmm_r2", r2, "-", std::nullopt, std::nullopt,
                 "one CMM gain over all ratios: the gain grows with rg, so one kappa fits worse than one per ratio (reported)"});

  ReportSection s;
  s.heading = "6. Shifting (thesis figs 2.20, 2.21): deformable sheaves, force-controlled shifts";
  s.markdown =
      "From the shift experiment in `shift/` (`pushbelt shift-experiment`, docs/sheaves.md): the belt runs in at a held ratio, "
      "then both clamping forces are applied with the ratio free, at force ratios around the held Psi, and the shift rate is "
      "measured. " + std::to_string(root["shifts"].as<int>()) + " shifts. The CMM law (eq 2.54) fitted with the Psi at which "
      "the belt does not shift: one gain over all ratios kappa = " + format_value(kappa) + " (R2 " + format_value(r2) +
      "); per ratio:\n\n" + rows +
      "\nDoubling the primary speed multiplies the rate by " + format_value(speed) + " (fig 2.20c: about 2); Fs from 20 to 30 kN by " +
      format_value(force) +
      " (fig 2.20b: less than proportional, 1.5). The Ide law (eq 2.50) is CMM to first order in the force ratio (eq 2.55) "
      "but carries Fs, so where the rate grows with Fs it fits each ratio better than CMM; Shafai's (eqs 2.52-2.53) has no primary speed in it, so one damping c_r cannot follow a rate "
      "that doubles with wp, and its R2 over both speeds shows it. The gains above are least squares through the origin "
      "with each condition's Psi of zero shift; `pushbelt reduced shift` integrates the three laws.\n\n"
      "![shift rate against ln(Fp/Fs)](shift/shift_rate_vs_ln_force_ratio.png)\n\n" +
      c.metrics.markdown_table("shifting.");
  return s;
}

}  // namespace pushbelt
