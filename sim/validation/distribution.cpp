// Case 2, band tension S(theta) and block compression Q(theta) in the four regimes (thesis fig
// 2.14), and the question the element level settles for the pushbelt model: do the bands run
// faster or slower than the blocks on the pulley where they slip (reduced.pushbelt.band_slip)?
#include <algorithm>
#include <cmath>
#include <fstream>

#include "sim/core/csv.hpp"
#include "sim/core/tools.hpp"
#include "sim/validation/cases.hpp"
#include "sim/validation/family.hpp"

namespace pushbelt {
namespace {

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << text;
}

// A model profile at the element level's bin angles: S (with the centrifugal tension added) and Q.
struct ProfileAtBins {
  std::vector<double> S, Q;
};
ProfileAtBins at_bins(const ArcProfile& arc, const std::vector<double>& theta, double centrifugal) {
  ProfileAtBins p;
  for (double t : theta) {
    p.S.push_back(interpolate(arc.theta, arc.tension, t) + centrifugal);
    p.Q.push_back(interpolate(arc.theta, arc.compression, t));
  }
  return p;
}

// RMS of a - b relative to `scale`.
double rms_relative(const std::vector<double>& a, const std::vector<double>& b, double scale) {
  return difference_stats(a, b).rms / scale;
}

// Both pulleys' bins in one list: the element level's and a model's.
struct Profiles {
  std::vector<double> S_dem, Q_dem, S_model, Q_model;
};
Profiles profiles(const VariatorForces& f, const WrapProfile& prim, const WrapProfile& sec, double centrifugal) {
  Profiles p;
  const ProfileAtBins mp = at_bins(f.primary, prim.theta, centrifugal), ms = at_bins(f.secondary, sec.theta, centrifugal);
  p.S_dem = prim.band_tension;
  p.S_dem.insert(p.S_dem.end(), sec.band_tension.begin(), sec.band_tension.end());
  p.Q_dem = prim.compression;
  p.Q_dem.insert(p.Q_dem.end(), sec.compression.begin(), sec.compression.end());
  p.S_model = mp.S;
  p.S_model.insert(p.S_model.end(), ms.S.begin(), ms.S.end());
  p.Q_model = mp.Q;
  p.Q_model.insert(p.Q_model.end(), ms.Q.begin(), ms.Q.end());
  return p;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / double(v.size());
}

}  // namespace

ReportSection validate_distribution(ValidationContext& c) {
  const Scenario& s = *c.scenario;
  const std::string dir = c.case_dir("distribution");
  CsvTable bins({"regime", "id", "pulley", "theta", "S_dem", "Q_dem", "S_model", "S_model_centrifugal", "Q_model"});
  CsvTable lines({"regime", "pulley", "theta", "S", "S_centrifugal", "Q"});
  std::string rows;
  for (const OperatingPoint* p : c.plan->points_of(ValidationCase::distribution)) {
    const PointResult& res = c.result(*p);
    const std::string name = ratio_name(p->ratio) + (p->tau >= 0 ? "_positive_torque" : "_negative_torque");
    if (!res.usable() || !res.wrap) {
      rows += table_row({name, "-", "-", "-", "-", status_note(res)});
      continue;
    }
    const RunAverages& a = *res.averages;
    const ModelFamily family = pushbelt_family(s, p->ratio);
    const std::optional<VariatorForces> fit = family.fit.solve(a.Tp.mean, a.Fs.mean);
    if (!fit) {
      rows += table_row({name, "-", "-", "-", "-", "beyond the model's capacity"});
      continue;
    }
    const BeltPath path = belt_path_for_ratio(s.variator_dims(), p->ratio);
    const double centrifugal = belt_mass_per_length(s, *res.summary) * std::pow(a.omega_p.mean * path.Rp, 2);
    const WrapProfile prim = wrap_profile(*res.wrap, "primary"), sec = wrap_profile(*res.wrap, "secondary");
    const Profiles pr = profiles(*fit, prim, sec, centrifugal);
    const double S_scale = mean(pr.S_model), Q_scale = std::fabs(a.Tp.mean) / path.Rp;
    const double S_dev = rms_relative(pr.S_dem, pr.S_model, S_scale), Q_dev = rms_relative(pr.Q_dem, pr.Q_model, Q_scale);

    // The family's spread of the same measures, plus the averaging noise of the force levels
    // (S scales with Fs, Q with Tp).
    double S_tol = 0, Q_tol = 0;
    for (const PsiSolver& v : family.variants) {
      const std::optional<VariatorForces> f = v.solve(a.Tp.mean, a.Fs.mean);
      if (!f) continue;
      const Profiles pv = profiles(*f, prim, sec, centrifugal);
      S_tol = std::max(S_tol, rms_relative(pv.S_model, pr.S_model, S_scale));
      Q_tol = std::max(Q_tol, rms_relative(pv.Q_model, pr.Q_model, Q_scale));
    }
    S_tol += 3.0 * a.Fs.standard_error / a.Fs.mean;
    Q_tol += 3.0 * a.Tp.standard_error / std::max(std::fabs(a.Tp.mean), 1e-9);

    // The same without radial friction (mu2 = mu, gamma = 0) at the radial load the secondary carries
    // with the wedging the run measured: Fs over its wedge factor.
    const double mu_s = std::max(s.friction.block_pulley.mu, s.friction.block_pulley.mu_static);
    const double use_s = radial_friction_use(sec, mu_s), k_s = wedge_factor(use_s, mu_s, s.variator.wedge_angle);
    const std::optional<VariatorForces> wedged =
        pushbelt_without_radial_friction(s, p->ratio, s.reduced.pushbelt.band_slip, s.friction.block_pulley.mu).solve(a.Tp.mean, a.Fs.mean / k_s);
    double S_dev_w = std::nan(""), Q_dev_w = std::nan("");
    if (wedged) {
      const Profiles pw = profiles(*wedged, prim, sec, centrifugal);
      S_dev_w = rms_relative(pr.S_dem, pw.S_model, S_scale);
      Q_dev_w = rms_relative(pr.Q_dem, pw.Q_model, Q_scale);
    }

    // Both measured differences together: the wedging (Fs / k_s) and the band slip direction the
    // run's own strands show (S_A - S_B nearer the pushbelt model with the bands faster or slower).
    const StrandMeans A = strand_means(*res.wrap, "lower_strand"), B = strand_means(*res.wrap, "upper_strand");
    const std::optional<VariatorForces> ff = pushbelt_with_band_slip(s, p->ratio, "faster").solve(a.Tp.mean, a.Fs.mean);
    const std::optional<VariatorForces> fsl = pushbelt_with_band_slip(s, p->ratio, "slower").solve(a.Tp.mean, a.Fs.mean);
    std::string measured_slip = s.reduced.pushbelt.band_slip;
    if (ff && fsl) measured_slip = nearer_band_slip(A.band_tension - B.band_tension, ff->tension_a - ff->tension_b, fsl->tension_a - fsl->tension_b);
    const std::optional<VariatorForces> wedged_slip =
        pushbelt_without_radial_friction(s, p->ratio, measured_slip, s.friction.block_pulley.mu).solve(a.Tp.mean, a.Fs.mean / k_s);
    double S_dev_ws = std::nan("");
    // The secondary's residual compression: where its arc carries compression the model has not
    // (the blocks leave the groove still pressed together, docs/validation.md), its radial balance
    // S - Q - m' v^2 = 2 tan(beta) Fs / (k_s wrap) holds S above the model's by as much at the same
    // radial load, and S is one level around the loop. So the model above, S raised by the
    // secondary's mean compression over the model's, is what the three measured differences
    // together leave. The element level's own radial balance gives its k, to set beside k_s.
    double S_dev_wsq = std::nan(""), Q_excess_s = std::nan("");
    const double k_balance = radial_balance_factor(sec, centrifugal, s.variator.wedge_angle, a.Fs.mean);
    if (wedged_slip) {
      const Profiles pws = profiles(*wedged_slip, prim, sec, centrifugal);
      S_dev_ws = rms_relative(pr.S_dem, pws.S_model, S_scale);
      Q_excess_s = difference_stats(sec.compression, at_bins(wedged_slip->secondary, sec.theta, centrifugal).Q).mean;
      std::vector<double> raised = pws.S_model;
      for (double& x : raised) x += Q_excess_s;
      S_dev_wsq = rms_relative(pr.S_dem, raised, S_scale);
    }

    const std::string regime = fit->regime;
    const bool dem_positive = a.compression_lower.mean > a.compression_upper.mean;
    const bool model_positive = regime.find("positive") != std::string::npos;
    const std::string key = "distribution." + regime;
    c.metrics.add({key + ".S_rms_rel", S_dev, "-", {}, {}, "RMS of S_dem - (S_pushbelt + m' v^2) over both wraps, relative to the mean S"});
    c.metrics.add({key + ".S_dev_over_tol", deviation_over_tolerance(S_dev, S_tol), "-", {}, 1.0,
                   "the pushbelt family's spread of S plus 3 standard errors of Fs; the centrifugal tension m' v^2 added to the model"});
    c.metrics.add({key + ".Q_rms_rel", Q_dev, "-", {}, {}, "RMS of Q_dem - Q_pushbelt over both wraps, relative to |Tp| / Rp"});
    c.metrics.add({key + ".Q_dev_over_tol", deviation_over_tolerance(Q_dev, Q_tol), "-", {}, 1.0, "the pushbelt family's spread of Q plus 3 standard errors of Tp"});
    c.metrics.add({key + ".secondary_wedge_factor", k_s, "-", {}, {},
                   "reported: the secondary's axial force per radial load over cot(beta), from its measured radial friction use " +
                       format_value(use_s)});
    c.metrics.add({key + ".S_rms_rel_wedged", S_dev_w, "-", {}, {}, "reported: as S_rms_rel, the model without radial friction at Fs / wedge factor"});
    c.metrics.add({key + ".Q_rms_rel_wedged", Q_dev_w, "-", {}, {}, "reported: as Q_rms_rel, the model without radial friction at Fs / wedge factor"});
    c.metrics.add({key + ".S_rms_rel_wedged_measured_band_slip", S_dev_ws, "-", {}, {},
                   "reported: as S_rms_rel_wedged, with the bands " + measured_slip +
                       " on the slipping pulley, the direction whose S_A - S_B is nearer the run's"});
    c.metrics.add({key + ".S_rms_rel_wedged_measured_band_slip_secondary_compression", S_dev_wsq, "-", {}, {},
                   "reported: as S_rms_rel_wedged_measured_band_slip, S raised by the secondary's mean compression over that model's (" +
                       format_value(Q_excess_s) + " N)"});
    c.metrics.add({key + ".secondary_balance_factor", k_balance, "-", {}, {},
                   "reported: 2 tan(beta) Fs over the integral of S - Q - m' v^2 along the secondary's wrap, the element level's own radial "
                   "balance (the wedge factor it implies)"});
    // The torque share of bands and blocks: Tp ~ Rp ((Q_A - Q_B) - (S_A - S_B)) (the blocks push out of
    // the primary, the bands pull into it), so at the same torque a band tension difference other
    // than the model's moves the compression difference by as much.
    const double dQ_excess = (A.compression - B.compression) - (fit->compression_a - fit->compression_b);
    const double dS_excess = (A.band_tension - B.band_tension) - (fit->tension_a - fit->tension_b);
    c.metrics.add({key + ".strand_dQ_excess", dQ_excess, "N", {}, {}, "reported: (Q_A - Q_B) of the element level minus the model's"});
    c.metrics.add({key + ".strand_dS_excess", dS_excess, "N", {}, {}, "reported: (S_A - S_B) of the element level minus the model's"});
    if (!(Q_dev_w <= 0.5 * Q_dev) && std::fabs(dQ_excess - dS_excess) <= 0.5 * std::fabs(dQ_excess)) {
      c.metrics.diagnose(key + ".Q_dev_over_tol",
                        "the bands carry a different share of the torque than the model's ring-block friction (mu1 over the pack) gives: "
                        "the element level's strand compression difference Q_A - Q_B is " + format_value(dQ_excess) +
                            " N off the model's and its band tension difference S_A - S_B " + format_value(dS_excess) +
                            " N off the model's: the same amount, as the torque balance Tp ~ Rp ((Q_A - Q_B) - (S_A - S_B)) requires at the same "
                            "torque (see the band-slip section)");
    }
    // What is left of S after the wedging: the strands' tension difference other than the model's
    // spreads S by up to half of it about the mean along the wrap.
    const double S_left_by_dS = 0.5 * std::fabs(dS_excess) / S_scale;
    if (!(S_dev_w <= 0.5 * S_dev) && S_dev_w <= S_left_by_dS) {
      c.metrics.diagnose(key + ".S_dev_over_tol",
                        "two measured differences together: the blocks' wedging in the secondary groove (radial friction use " +
                            format_value(use_s) + ", wedge factor " + format_value(k_s) + "; the model at Fs / " + format_value(k_s) +
                            " leaves RMS " + format_value(S_dev_w) + " of the mean S against " + format_value(S_dev) +
                            ") and the strands' tension difference S_A - S_B, " + format_value(dS_excess) +
                            " N off the model's, which moves S along the wrap by up to half of that (" + format_value(S_left_by_dS) +
                            " of the mean S)");
    }
    // The band slip direction: where the run's strands say the bands run the other way than the
    // scenario's model has them, S moves along the wrap the other way and the torque balance moves
    // the strand compression, and with it (radial balance S - Q - m' v^2 = 2 tan(beta) Fs / (k_s
    // wrap)) the mean S on the secondary. Criterion: the model with both measured differences
    // removes at least half of the RMS difference.
    auto dS_of = [&](const std::string& band_slip) { return band_slip == "slower" ? fsl->tension_a - fsl->tension_b : ff->tension_a - ff->tension_b; };
    if (measured_slip != s.reduced.pushbelt.band_slip && S_dev_ws <= 0.5 * S_dev) {
      c.metrics.diagnose(key + ".S_dev_over_tol",
                        "two measured differences together: the blocks' wedging in the secondary groove (radial friction use " +
                            format_value(use_s) + ", wedge factor " + format_value(k_s) + ") and the band slip direction: the run's strands have "
                            "S_A - S_B = " + format_value(A.band_tension - B.band_tension) + " N, nearer the pushbelt model with the bands " +
                            measured_slip + " on the slipping pulley (" + format_value(dS_of(measured_slip)) + " N) than the scenario's " +
                            s.reduced.pushbelt.band_slip + " (" + format_value(dS_of(s.reduced.pushbelt.band_slip)) +
                            " N; the rings ride on the saddles above the rocking edge, so on the smaller pulley the saddles outrun a ring that "
                            "sticks on the larger one). The model without radial friction, bands " + measured_slip + ", at Fs / " + format_value(k_s) +
                            " leaves RMS " + format_value(S_dev_ws) + " of the mean S against " + format_value(S_dev) + " (wedging alone: " +
                            format_value(S_dev_w) + ")");
    }
    // The same with the secondary's residual compression as the third measured difference, where the
    // first two leave more than half.
    if (measured_slip != s.reduced.pushbelt.band_slip && !(S_dev_ws <= 0.5 * S_dev) && S_dev_wsq <= 0.5 * S_dev) {
      c.metrics.diagnose(key + ".S_dev_over_tol",
                        "three measured differences together: the band slip direction (the run's strands have S_A - S_B = " +
                            format_value(A.band_tension - B.band_tension) + " N, nearer the pushbelt model with the bands " + measured_slip +
                            " on the slipping pulley, " + format_value(dS_of(measured_slip)) + " N, than the scenario's " +
                            s.reduced.pushbelt.band_slip + ", " + format_value(dS_of(s.reduced.pushbelt.band_slip)) +
                            " N), the blocks' wedging in the secondary groove (radial friction use " + format_value(use_s) + ", wedge factor " +
                            format_value(k_s) + "; the run's own radial balance gives " + format_value(k_balance) +
                            ") and the compression the secondary's arc carries beyond the model's, " + format_value(Q_excess_s) +
                            " N on the mean, which its radial balance adds to S at the same radial load. The model without radial friction, "
                            "bands " + measured_slip + ", at Fs / " + format_value(k_s) + ", S raised by that compression, leaves RMS " +
                            format_value(S_dev_wsq) + " of the mean S against " + format_value(S_dev) + " (without the compression: " +
                            format_value(S_dev_ws) + ")");
    }
    for (const auto& [name, dev, dev_w] : {std::tuple{"S", S_dev, S_dev_w}, std::tuple{"Q", Q_dev, Q_dev_w}}) {
      if (!(dev_w <= 0.5 * dev)) continue;
      c.metrics.diagnose(key + "." + name + "_dev_over_tol",
                        std::string("the blocks' wedging in the secondary groove: its measured radial friction use ") + format_value(use_s) +
                            " (of mu_static N, inward positive) makes the sheave's axial force per radial load " + format_value(k_s) +
                            " times that without radial friction, so the same Fs carries a different radial load; the model at Fs / " +
                            format_value(k_s) + " is within RMS " + format_value(dev_w) + " (relative) of the element level against " +
                            format_value(dev) + " (see section 1)");
    }
    c.metrics.add({key + ".compression_strand_agrees", dem_positive == model_positive ? 1.0 : 0.0, "-", 1.0, {},
                   "1 when the element level carries the compression in the strand the model's regime says"});
    rows += table_row({regime, format_value(a.Tp.mean), format_value(S_dev) + " (tol " + format_value(S_tol) + ")",
                       format_value(Q_dev) + " (tol " + format_value(Q_tol) + ")", dem_positive ? "A (out of the primary)" : "B (into the primary)",
                       status_note(res)});

    for (const auto& [pulley, w, arc] : {std::tuple{"primary", &prim, &fit->primary}, std::tuple{"secondary", &sec, &fit->secondary}}) {
      const ProfileAtBins m = at_bins(*arc, w->theta, centrifugal);
      for (std::size_t i = 0; i < w->theta.size(); ++i) {
        bins.add({regime, p->id, std::string(pulley), w->theta[i], w->band_tension[i], w->compression[i], m.S[i] - centrifugal, m.S[i], m.Q[i]});
      }
      for (std::size_t i = 0; i < arc->size(); ++i) {
        lines.add({regime, std::string(pulley), arc->theta[i], arc->tension[i], arc->tension[i] + centrifugal, arc->compression[i]});
      }
    }
  }
  write_text(dir + "/distribution_bins.csv", bins.text());
  write_text(dir + "/distribution_models.csv", lines.text());

  ReportSection sec;
  sec.heading = "2. Band tension and block compression along the belt (thesis fig 2.14)";
  sec.plot_kind = "distribution";
  sec.plot_dir = dir;
  sec.markdown =
      "The Psi runs at LOW and OD with positive and negative torque: the four regimes of fig 2.14. S is the tension of all ring "
      "layers of both packs, Q the block compression, both over the wrap angle from each pulley's entry (element level: the "
      "distributions of wrap.csv, averaged over the steady state). The pushbelt model is evaluated at the run's measured Tp and Fs; "
      "the centrifugal tension m' v^2 of the belt (blocks and rings, which the thesis neglects) is added to its S, since the bands "
      "carry the blocks' centrifugal load too.\n\n![S and Q along the wrap](distribution/distribution.png)\n\n"
      "| regime | Tp [N m] | S: RMS / mean S | Q: RMS / (Tp/Rp) | compressed strand (element level) | run |\n|---|---|---|---|---|---|\n" +
      rows + "\n" + c.metrics.markdown_table("distribution.") +
      "\nTables: `distribution/distribution_bins.csv` (element level and model at each bin), `distribution/distribution_models.csv`.\n";
  return sec;
}

ReportSection validate_band_slip(ValidationContext& c) {
  const Scenario& s = *c.scenario;
  const std::string dir = c.case_dir("band_slip");
  CsvTable table({"ratio_name", "id", "Tp", "S_A_dem", "S_B_dem", "dS_dem", "dS_faster", "dS_slower", "Q_A_dem", "Q_B_dem"});
  std::string rows;
  for (const NamedRatio& r : validation_ratios()) {
    const PsiSolver faster = pushbelt_with_band_slip(s, r.ratio, "faster"), slower = pushbelt_with_band_slip(s, r.ratio, "slower");
    std::vector<double> dem, fast, slow;
    for (const OperatingPoint* p : c.plan->points_of(ValidationCase::psi)) {
      if (p->ratio != r.ratio) continue;
      const PointResult& res = c.result(*p);
      if (!res.usable() || !res.wrap) continue;
      const RunAverages& a = *res.averages;
      const std::optional<VariatorForces> ff = faster.solve(a.Tp.mean, a.Fs.mean), fs = slower.solve(a.Tp.mean, a.Fs.mean);
      if (!ff || !fs) continue;
      // Strand A leaves the primary (the lower strand), B enters it (the upper strand).
      const StrandMeans A = strand_means(*res.wrap, "lower_strand"), B = strand_means(*res.wrap, "upper_strand");
      dem.push_back(A.band_tension - B.band_tension);
      fast.push_back(ff->tension_a - ff->tension_b);
      slow.push_back(fs->tension_a - fs->tension_b);
      table.add({r.name, p->id, a.Tp.mean, A.band_tension, B.band_tension, dem.back(), fast.back(), slow.back(), A.compression, B.compression});
      rows += table_row({r.name, format_value(a.Tp.mean), format_value(dem.back()), format_value(fast.back()), format_value(slow.back()),
                         format_value(A.compression), format_value(B.compression)});
    }
    if (dem.empty()) continue;
    const std::string key = "band_slip." + r.name;
    c.metrics.add({key + ".dS_dem_mean", mean(dem), "N", {}, {}, "mean over the Psi runs of S_A - S_B (strand out of minus strand into the primary)"});
    c.metrics.add({key + ".rms_vs_faster", difference_stats(dem, fast).rms, "N", {}, {}, "RMS of dS_dem - dS_pushbelt(faster)"});
    c.metrics.add({key + ".rms_vs_slower", difference_stats(dem, slow).rms, "N", {}, {}, "RMS of dS_dem - dS_pushbelt(slower)"});
  }
  write_text(dir + "/band_slip.csv", table.text());

  // The verdict, from the two ratios where the bands slip.
  std::string verdict;
  for (const char* r : {"low", "od"}) {
    const Metric* f = c.metrics.find(std::string("band_slip.") + r + ".rms_vs_faster");
    const Metric* sl = c.metrics.find(std::string("band_slip.") + r + ".rms_vs_slower");
    const Metric* d = c.metrics.find(std::string("band_slip.") + r + ".dS_dem_mean");
    if (!f || !sl || !d) continue;
    verdict += std::string("- ") + (std::string(r) == "low" ? "LOW" : "OD") + ": S_A - S_B = " + format_value(d->value) + " N on average; " +
               (f->value < sl->value ? "closer to **faster**" : "closer to **slower**") + " (RMS " + format_value(f->value) + " N against faster, " +
               format_value(sl->value) + " N against slower).\n";
  }

  ReportSection sec;
  sec.heading = "Band slip direction (reduced.pushbelt.band_slip)";
  sec.plot_kind = "";
  sec.markdown =
      "The rings ride on the saddles, above the rocking edge on which the blocks pivot, so on each pulley they would need to run faster "
      "than the blocks' pitch line by the ratio (R + h)/R; a closed ring runs at one speed, so it slips over the blocks on one pulley. "
      "The pushbelt model's open choice is the direction. With the bands faster on the slipping pulley its tension rises there "
      "(LOW: S_A > S_B; OD: S_A < S_B); slower gives the opposite signs and moves the switch torque T0 = Rp (S_B - S_A) to the other side "
      "of zero. The element level measures both strands' band tension (all layers, mean over each strand in wrap.csv) at the Psi runs:\n\n"
      "| ratio | Tp [N m] | S_A - S_B element level [N] | pushbelt faster [N] | pushbelt slower [N] | Q_A element level [N] | Q_B element level [N] |\n"
      "|---|---|---|---|---|---|---|\n" +
      rows + "\n" + (verdict.empty() ? std::string("No usable runs at LOW or OD.\n") : verdict) + "\n" + c.metrics.markdown_table("band_slip.") +
      "\nTable: `band_slip/band_slip.csv`.\n";
  return sec;
}

}  // namespace pushbelt
