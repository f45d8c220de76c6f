#include "sim/run/run.hpp"
#include "sim/run/checkpoint_file.hpp"
#include "sim/run/run_files.hpp"
#include "sim/run/xdmf.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/core/csv.hpp"
#include "sim/core/input_error.hpp"
#include "sim/core/json.hpp"
#include "sim/core/output_file.hpp"
#include "sim/engine/health.hpp"
#include "sim/engine/step.hpp"
#include "sim/engine/stages.hpp"

namespace pushbelt {
namespace {

// The cells of one row of timeseries.csv, in the order of timeseries_columns() (results.h5's
// /series takes the same values).
std::vector<double> timeseries_values(const Sample& s, const Data& d) {
  const Energy& e = d.energy;
  return {s.time, s.Tp, s.Ts, s.Fp, s.Fs, s.omega_p, s.omega_s, s.ratio_geometric, s.ratio_speed, slip_reference_ratio(s), s.slip, s.traction,
          s.psi, s.efficiency, s.band_tension, s.compression_lower, s.compression_upper, d.pulley[primary].drive_torque,
          d.pulley[secondary].drive_torque, s.input_work, s.output_work, s.dissipated, s.stored, s.energy_balance_error, s.Rp_sheave,
          s.Rs_sheave,
          // What the clamping actuator applies, and the slip its controller sees (docs/control.md).
          d.pulley[secondary].clamping_force_applied, control_slip(d, s),
          // The dissipation by contact type, so the loss split of any stretch of the run can be formed.
          e.dissipated_block_pulley, e.dissipated_block_block, e.dissipated_block_ring, e.dissipated_ring_ring,
          e.dissipated_ring_damping, e.dissipated_sheave_damping, e.dissipated_sheave_deflection};
}

// The row, built whole in a buffer; the sheave radii with more digits (they differ in the 10th).
std::string timeseries_row(const std::vector<double>& v) {
  std::string row;
  char cell[40];
  for (std::size_t i = 0; i < v.size(); ++i) {
    const bool fine = i == 23 || i == 24;
    const int n = std::snprintf(cell, sizeof cell, fine ? "%.12g" : "%.9g", v[i]);
    if (i > 0) row += ',';
    row.append(cell, std::size_t(std::clamp(n, 0, int(sizeof cell) - 1)));
  }
  row += '\n';
  return row;
}

std::string path_in(const std::string& dir, const char* name) { return (std::filesystem::path(dir) / name).string(); }

void progress_bar(double fraction, const Sample& s, double wall, double eta) {
  const int width = 30;
  const int filled = std::clamp(int(fraction * width), 0, width);
  std::fprintf(stderr, "\r[%.*s%.*s] %3.0f%%  t=%.4f s  Tp=%7.2f N m  Fp/Fs=%6.3f  slip=%7.4f%%  %5.0f s left ", filled,
               "##############################", width - filled, "..............................", 100 * fraction, s.time, s.Tp,
               s.psi, 100 * s.slip, eta);
  (void)wall;
}

// What a diverged run tells the user to try.
constexpr const char* divergence_hint =
    "hint: a value of the scenario (a stiffness, mass, speed or load) is far outside what the model was built for, or the "
    "step is too large: check the scenario against the reference (pushbelt scenario) and lower simulation.time_step_safety";

std::string at_step(const Data& d) {
  char where[96];
  std::snprintf(where, sizeof where, "step %lld (t = %.9g s): ", static_cast<long long>(d.step), d.time);
  return where;
}

}  // namespace

std::string first_non_finite_cell(const std::string& row, const std::vector<std::string>& columns) {
  std::size_t start = 0, column = 0;
  while (start <= row.size()) {
    std::size_t end = row.find_first_of(",\n", start);
    if (end == std::string::npos) end = row.size();
    const std::string cell = row.substr(start, end - start);
    double v = 0;
    if (parse_csv_number(cell, v) && !std::isfinite(v)) return column < columns.size() ? columns[column] : "column " + std::to_string(column);
    if (end >= row.size() || row[end] == '\n') break;
    start = end + 1;
    ++column;
  }
  return {};
}

std::string drop_non_finite_rows(const std::string& csv, const std::vector<std::string>& columns, int& dropped) {
  dropped = 0;
  std::string out;
  std::size_t start = 0;
  bool header = true;
  while (start < csv.size()) {
    std::size_t end = csv.find('\n', start);
    end = end == std::string::npos ? csv.size() : end + 1;
    const std::string line = csv.substr(start, end - start);
    if (header || first_non_finite_cell(line, columns).empty()) {
      out += line;
    } else {
      ++dropped;
    }
    header = false;
    start = end;
  }
  return out;
}

void check_run_plan(const Model& m) {
  const double dt = m.opt.dt;
  const std::string set_by = "the critical step " + std::to_string(m.opt.critical_dt) + " s is set by the " + m.opt.critical_what;
  if (!std::isfinite(dt) || dt <= 0) {
    throw InputError(m.source, 0, "simulation.time_step", "the time step is not a positive number (" + set_by + ")",
                     "a scenario whose stiffnesses and masses give a positive critical step");
  }
  // An estimate that is not a number: a stiffness or mass of those contacts overflowed.
  for (const auto& [what, limit] : m.opt.step_limits) {
    if (!std::isfinite(limit) || limit <= 0) {
      throw InputError(m.source, 0, "contact", "the critical step of the " + what + " is not a positive number: a stiffness or mass of it is out of scale",
                       "contact stiffnesses and masses within a few decades of the reference (pushbelt scenario --reference)");
    }
  }
  const double steps = m.opt.end_time / dt;
  if (!(steps <= max_run_steps)) {
    char text[160];
    std::snprintf(text, sizeof text, "%.3g s at a step of %.3g s is %.3g steps, more than a run can take", m.opt.end_time, dt, steps);
    char allowed[160];
    std::snprintf(allowed, sizeof allowed, "value <= %.3g s at this step, or stiffnesses and masses nearer the reference", max_run_steps * dt);
    throw InputError(m.source, 0, "simulation.end_time", std::string(text) + " (" + set_by + ")", allowed);
  }
}

RunPlan plan_run(const Model& m) {
  RunPlan p;
  p.dt = m.opt.dt;
  p.steps_per_sample = std::max(1L, std::lround(m.opt.sample_interval / m.opt.dt));
  p.total_steps = std::lround(m.opt.end_time / m.opt.dt);
  return p;
}

RunReport run_simulation(const Model& m, Data& d, const RunConfig& cfg) {
  if (m.opt.threads > 0) omp_set_num_threads(m.opt.threads);
  RunReport report;
  const double wall0 = omp_get_wtime();
  RunPlan plan = plan_run(m);
  const long steps_per_sample = plan.steps_per_sample;
  const long total_steps = plan.total_steps;
  const long checkpoint_steps = cfg.checkpoint_every > 0 ? std::max(1L, std::lround(cfg.checkpoint_every / m.opt.dt)) : 0;
  const std::string checkpoint_path = cfg.out_dir.empty() ? std::string() : path_in(cfg.out_dir, run_files::checkpoint);

  SteadyState steady(m.opt.average_window, m.opt.steady_tolerance, m.opt.ramp_time, m.pulley[secondary].cos_beta);
  Distributions steady_dist(m), tail_dist(m);
  RingFollowMeter steady_follow, tail_follow;
  RunLoopState loop;
  loop.source = m.source;
  std::string results_state;
  const CheckpointParts parts{loop, d, steady, steady_dist, tail_dist, steady_follow, tail_follow, results_state};
  std::unique_ptr<ResultsFile> results;
  if (cfg.resume) {
    read_checkpoint(checkpoint_path, cfg.scenario_yaml, parts);
    // The rows the checkpoint covers must all be there: a shorter file is another run's.
    const std::string ts_path = path_in(cfg.out_dir, run_files::timeseries);
    std::error_code ec;
    const auto have = std::filesystem::file_size(ts_path, ec);
    if (ec || (long long)have < loop.timeseries_bytes) {
      throw InputError(ts_path, 0, "", "holds fewer rows than the checkpoint beside it covers (" + std::to_string(loop.samples) + ")",
                       "the timeseries.csv the run wrote up to its checkpoint");
    }
    report.samples = loop.samples;
    report.last = loop.last;
    if (!results_state.empty()) {
      results = std::make_unique<ResultsFile>(m, path_in(cfg.out_dir, run_files::results), results_state);
    }
    // The interrupted run's summary goes first: a resumed run killed again leaves none.
    std::filesystem::remove(path_in(cfg.out_dir, run_files::summary), ec);
  }
  report.source = loop.source;
  // One force evaluation costs about what a step costs: the first estimate of the run's length.
  plan.eta_seconds = (omp_get_wtime() - wall0) * double(total_steps - loop.next_step + 1);

  AppendFile ts;
  if (!cfg.out_dir.empty()) {
    std::filesystem::create_directories(cfg.out_dir);
    if (cfg.resume) {
      ts.open_at(path_in(cfg.out_dir, run_files::timeseries), loop.timeseries_bytes);
    } else {
      if (!cfg.scenario_yaml.empty()) atomic_write_file(path_in(cfg.out_dir, run_files::scenario), cfg.scenario_yaml);
      ts.open(path_in(cfg.out_dir, run_files::timeseries));
      ts.append(run_files::header_line(run_files::timeseries_columns()));
      if (cfg.write_results) {
        results = std::make_unique<ResultsFile>(m, path_in(cfg.out_dir, run_files::results), cfg.history, cfg.scenario_yaml);
      }
    }
  }
  // The contact details only where records need them (a copy of Data per sample carries them).
  if (results && results->records_history()) allocate_capture(d);
  if (cfg.on_start) cfg.on_start(plan);
  // The whole state after step k, timeseries.csv's rows on the disk first (the checkpoint counts them).
  auto save_checkpoint = [&](long k) {
    if (checkpoint_path.empty()) return;
    const double t0 = omp_get_wtime();
    ts.sync();
    loop.next_step = k + 1;
    loop.samples = report.samples;
    loop.last = report.last;
    loop.timeseries_bytes = ts.size();
    if (results) results_state = results->save_state();
    loop.wall_time += t0 - wall0;
    write_checkpoint(checkpoint_path, cfg.scenario_yaml, parts);
    loop.wall_time -= t0 - wall0;
    report.checkpoints++;
    report.checkpoint_seconds += omp_get_wtime() - t0;
    std::error_code ec;
    report.checkpoint_bytes = (long long)std::filesystem::file_size(checkpoint_path, ec);
  };

  double next_progress = wall0;
  report.status = run_files::status::end_time;
  // The state of the last healthy sample: what a diverged run's end files and summary show, so
  // nothing non-finite reaches an output.
  Data last_good = d;
  auto diverge = [&](const std::string& why) {
    report.status = run_files::status::diverged;
    report.diagnosis = at_step(d) + why + "; " + divergence_hint;
    report.diverged_at_step = d.step;
  };
  if (std::string why = check_health(m, d); !why.empty()) {
    diverge("the assembled belt: " + why);
  } else if (!std::isfinite(d.energy.initial_stored)) {
    diverge("the stored energy of the assembled belt is not finite");
  }

  for (long k = long(loop.next_step); k <= total_steps && report.status != run_files::status::diverged; ++k) {
    const bool record_step = results && results->records_step(k);
    d.capture.on = record_step;
    step(m, d);
    d.capture.on = false;
    const bool sample_step = k % steps_per_sample == 0;
    if (k % 100 == 0 || sample_step) {
      if (std::string why = check_health(m, d); !why.empty()) {
        diverge(why);
        break;
      }
    }
    if (sample_step) {
      const Sample s = measure(m, d);
      // Energy appearing from nowhere is the signature of an unstable integration.
      const double scale = std::max({s.input_work, d.energy.initial_stored, 1e-3});
      if (s.stored - d.energy.initial_stored - (s.input_work - s.output_work) > 0.5 * scale && s.time > 1e-4) {
        diverge("stored energy grows beyond the work put in (" + std::to_string(s.stored) + " J stored, " +
                std::to_string(s.input_work) + " J input): the integration is unstable");
        break;
      }
      // Every cell of the row finite before it is written.
      const std::vector<double> values = timeseries_values(s, d);
      const std::string row = timeseries_row(values);
      if (const std::string bad = first_non_finite_cell(row, run_files::timeseries_columns()); !bad.empty()) {
        diverge("the measured " + bad + " is not finite");
        break;
      }
      report.last = s;
      ++report.samples;
      // The steady state is the operating point's: the zero-load phase before it is not part of it.
      // Its earliest window counts from the start of the operating clock (0 without a phase).
      if (!zero_load_phase(m, d)) steady.add(s, d.time - operating_time(m, d));
      if (ts.is_open()) ts.append(row);
      if (results) results->add_sample(m, d, values);
      if (steady.steady()) {
        steady_dist.add(m, d);
        steady_follow.add(m, d);
        if (results) results->add_window_sample(m, d, true);
      }
      if (d.time >= m.opt.end_time - m.opt.average_window) {
        tail_dist.add(m, d);
        tail_follow.add(m, d);
        if (results) results->add_window_sample(m, d, false);
      }
      last_good = d;
      if (cfg.on_sample) cfg.on_sample(m, d, s);
      if (cfg.frame_every > 0 && cfg.on_frame && report.samples % cfg.frame_every == 0) cfg.on_frame(m, d, loop.frame++);

      const double now = omp_get_wtime();
      if (cfg.progress && now >= next_progress) {
        const double fraction = d.time / m.opt.end_time;
        progress_bar(fraction, s, now - wall0, fraction > 0 ? (now - wall0) * (1 - fraction) / fraction : 0);
        next_progress = now + 0.5;
      }
      if (m.opt.stop_at_steady_state && steady.steady() && d.time - steady.steady_since() >= m.opt.average_window) {
        report.status = run_files::status::steady;
        break;
      }
    }
    if (record_step) results->add_record(m, d, true);
    // A signal ends the run after the step (and its sample), with a checkpoint to go on from.
    if (cfg.interrupt && *cfg.interrupt != 0) {
      report.interrupted_by = int(*cfg.interrupt);
      if (std::string why = check_health(m, d); !why.empty()) {
        diverge(why);
      } else {
        report.status = run_files::status::interrupted;
        report.diagnosis = at_step(d) + "interrupted by signal " + std::to_string(report.interrupted_by) +
                           "; the rows and averages so far are kept" +
                           (checkpoint_path.empty() ? "" : "; pushbelt run --resume " + cfg.out_dir + " goes on");
        last_good = d;
        save_checkpoint(k);
      }
      break;
    }
    if (checkpoint_steps > 0 && k % checkpoint_steps == 0 && k < total_steps) save_checkpoint(k);
  }
  if (cfg.progress) std::fprintf(stderr, "\n");
  // The end state is checked like every sample; a diverged run shows its last healthy sample.
  if (report.status != run_files::status::diverged) {
    if (std::string why = check_health(m, d); !why.empty()) diverge(why);
  }
  if (report.status == run_files::status::diverged) d = last_good;
  if (report.status == run_files::status::end_time && steady.steady()) report.status = run_files::status::steady;
  report.average = steady.average();
  report.steady_since = steady.steady_since();
  report.steady_drift = steady.last_change();
  report.ring_follow = (steady.steady() ? steady_follow : tail_follow).result();
  // Far outside the operating point: the belt slips through (|slip| above 50 %).
  if ((report.status == run_files::status::steady || report.status == run_files::status::end_time) && report.samples > 0 &&
      std::fabs(report.average.slip) > runaway_slip) {
    report.status = run_files::status::runaway;
    char why[256];
    std::snprintf(why, sizeof why,
                  "the slip is %.3g %% over the last window (more than %.0f %%): the belt slips through; the operating point "
                  "(operation.primary_torque, operation.secondary_clamping_force) is far outside what the belt can carry",
                  100 * report.average.slip, 100 * runaway_slip);
    report.diagnosis = why;
  }
  report.wall_time = loop.wall_time + omp_get_wtime() - wall0;
  report.wrap_csv = (steady.steady() ? steady_dist : tail_dist).csv(m);

  if (!cfg.out_dir.empty()) {
    ts.close();
    // summary.json last: its presence means the run ended and every other file is whole.
    auto end_file = [&](const char* name, const std::string& text, const std::vector<std::string>& columns) {
      int dropped = 0;
      const std::string kept = drop_non_finite_rows(text, columns, dropped);
      if (dropped > 0) report.rows_left_out.emplace_back(name, dropped);
      atomic_write_file(path_in(cfg.out_dir, name), kept);
    };
    end_file(run_files::blocks, blocks_csv(m, d), run_files::blocks_columns());
    end_file(run_files::rings, rings_csv(m, d), run_files::rings_columns());
    end_file(run_files::wrap, report.wrap_csv, run_files::wrap_columns(m.ring.layers));
    if (results) {
      results->finish(m, d, steady.steady());
      results.reset();
      write_xdmf(path_in(cfg.out_dir, run_files::results), path_in(cfg.out_dir, run_files::xdmf));
    }
    atomic_write_file(path_in(cfg.out_dir, run_files::summary), summary_json(m, d, report));
    // A checkpoint stays only beside a run that can go on: an interrupted one.
    if (report.status != run_files::status::interrupted) std::filesystem::remove(checkpoint_path);
  }
  return report;
}

std::string summary_json(const Model& m, const Data& d, const RunReport& r) {
  const Sample& a = r.average;
  const Energy& e = d.energy;
  JsonWriter j;
  j.begin_object();
  j.field(run_files::key::status, r.status);
  if (!r.diagnosis.empty()) j.field(run_files::key::diagnosis, r.diagnosis);
  j.field("scenario", r.source.empty() ? m.source : r.source);
  // Measurements: the steady-state averages (or those of the last window). A diverged run, a run
  // without a sample, or averages that are not all finite leave them out and say why, so a reader
  // never takes a number of a broken state for a result.
  const std::pair<const char*, double> measured[] = {
      {"Tp", a.Tp}, {"Ts", a.Ts}, {"Fp", a.Fp}, {run_files::key::Fs, a.Fs}, {"omega_p", a.omega_p}, {"omega_s", a.omega_s},
      {"ratio_geometric", a.ratio_geometric}, {"ratio_speed", a.ratio_speed}, {"slip", a.slip}, {"traction", a.traction},
      {"psi", a.psi}, {"efficiency", a.efficiency}, {"band_tension", a.band_tension},
      {"compression_lower_strand", a.compression_lower}, {"compression_upper_strand", a.compression_upper},
      {run_files::key::energy_balance_error, r.last.energy_balance_error}};
  std::string left_out;
  if (r.status == run_files::status::diverged) {
    left_out = "the run diverged: averages over a state that ran away mean nothing (timeseries.csv has every healthy sample)";
  } else if (r.samples == 0) {
    left_out = "the run ended before its first sample";
  } else {
    for (const auto& [name, value] : measured) {
      if (!std::isfinite(value) && left_out.empty()) left_out = std::string("the average of ") + name + " is not finite";
    }
  }
  if (left_out.empty()) {
    for (const auto& [name, value] : measured) j.measurement(name, value);
  } else {
    j.field(run_files::key::averages_left_out, left_out);
  }
  // What the slip counts from, and for the zero-load ratio how it was measured (ZeroLoadState).
  j.field("slip_reference", m.opt.zero_load_reference ? "zero-load" : "geometric");
  if (m.opt.zero_load_reference) {
    const ZeroLoadState& z = d.zero_load;
    j.key("zero_load").begin_object();
    j.field("measured", z.measured != 0);
    if (z.measured != 0) {
      j.measurement("ratio", z.ratio).measurement("slip_against_geometric", 1.0 - z.ratio / m.opt.ratio);
      j.field("settled", z.settled != 0).measurement("spread", z.spread).measurement("end_time", z.end_time);
    }
    // The first stage's rs0 at the second force, and the line's slope through the two (eq 3.29).
    if (const double F2 = m.opt.zero_load_second_force; F2 > 0 && z.stage != 0) {
      j.key("second_force").begin_object().field("clamping_force", F2).measurement("ratio", z.ratio_second);
      j.field("settled", z.settled_second != 0).measurement("spread", z.spread_second).measurement("stage_end_time", z.stage_start);
      if (z.measured != 0) j.measurement("ratio_per_newton", zero_load_ratio_slope(m, d));
      j.end_object();
    }
    j.end_object();
  }
  // The state a warm start assembled in (WarmStartModel), so a reader can hold the run's own
  // start against the reduced model's.
  if (m.warm.on) {
    const WarmStartModel& w = m.warm;
    j.key("warm_start").begin_object();
    j.field("model", "pushbelt").measurement("Tp", w.forces.Tp).measurement("Fs", w.forces.Fs).measurement("psi", w.forces.psi);
    j.field("regime", w.forces.regime).measurement("band_tension_mean", w.band_tension);
    j.measurement("tension_lower_strand", w.forces.tension_a).measurement("tension_upper_strand", w.forces.tension_b);
    j.measurement("compression_lower_strand", w.forces.compression_a).measurement("compression_upper_strand", w.forces.compression_b);
    j.measurement("Rp", w.path.Rp).measurement("Rs", w.path.Rs);
    j.measurement("sink_primary", w.sink[primary]).measurement("sink_secondary", w.sink[secondary]);
    j.measurement("assembled_Fp", w.assembled_Fp).measurement("assembled_Fs", w.assembled_Fs);
    j.measurement("assembled_band_tension", w.assembled_band_tension);
    j.measurement("slip", w.slip);
    j.end_object();
  }
  if (r.diverged_at_step >= 0) j.field("diverged_at_step", r.diverged_at_step);
  if (r.interrupted_by != 0) j.field("interrupted_by_signal", r.interrupted_by);
  if (!r.rows_left_out.empty()) {
    // Rows of the end files with a cell that is not finite: left out, never written as nan.
    j.key("rows_left_out").begin_object();
    for (const auto& [file, rows] : r.rows_left_out) j.field(file, rows);
    j.end_object();
  }
  j.field(run_files::key::blocks, m.block.count).field("ring_layers", m.ring.layer_count()).field("ring_nodes_per_layer", m.ring.nodes);
  j.field(run_files::key::play, m.block.play).field(run_files::key::block_mass, m.block.mass).field("block_mass_source", m.block.mass_source);
  j.field("dt", m.opt.dt).field("critical_dt", m.opt.critical_dt).field("critical_dt_set_by", m.opt.critical_what);
  j.key("step_limits").begin_object();
  for (const auto& [what, dt] : m.opt.step_limits) j.measurement(what, dt);
  j.end_object();
  // How closely the inner layers follow the saddles (sim/engine/ring_follow.hpp), over the samples
  // of the averages (or of the last window).
  {
    const RingFollow& f = r.ring_follow;
    j.key("ring_follow").begin_object();
    j.field("samples", f.samples);
    j.measurement("arc_max", f.arc_max).measurement("junction_max", f.junction_max).measurement("strand_max", f.strand_max);
    j.measurement("arc_peak", f.arc_peak).measurement("junction_peak", f.junction_peak).measurement("strand_peak", f.strand_peak);
    j.measurement("rms", f.rms);
    j.end_object();
  }
  j.field("steps", static_cast<long long>(d.step)).field(run_files::key::sim_time, d.time).field(run_files::key::wall_time, r.wall_time);
  j.field(run_files::key::steady_since, r.steady_since).field("steady_drift", r.steady_drift).field("samples", r.samples);
  j.field("threads", omp_get_max_threads());
  // Energies of the state the files show (for a diverged run its last healthy sample).
  bool energies_finite = true;
  for (double v : {e.input_work, e.output_work, e.dissipated_block_pulley, e.dissipated_block_block, e.dissipated_block_ring,
                   e.dissipated_ring_ring, e.dissipated_ring_damping, e.dissipated_sheave_damping, e.dissipated_sheave_deflection,
                   e.initial_stored, r.last.stored}) {
    energies_finite = energies_finite && std::isfinite(v);
  }
  if (!energies_finite) {
    j.field("energy_left_out", "an energy of the run is not finite (the state it was formed from ran away)");
  } else {
    j.key("energy").begin_object();
    j.measurement("input_work", e.input_work).measurement("output_work", e.output_work);
    j.measurement("dissipated_block_pulley", e.dissipated_block_pulley).measurement("dissipated_block_block", e.dissipated_block_block);
    j.measurement("dissipated_block_ring", e.dissipated_block_ring).measurement("dissipated_ring_ring", e.dissipated_ring_ring);
    j.measurement("dissipated_ring_damping", e.dissipated_ring_damping).measurement("dissipated_sheave_damping", e.dissipated_sheave_damping);
    j.measurement("dissipated_sheave_deflection", e.dissipated_sheave_deflection);
    j.measurement("stored_start", e.initial_stored).measurement("stored_end", r.last.stored);
    j.end_object();
  }
  j.key(run_files::key::stage_seconds).begin_object();
  for (int i = 0; i < StageTimers::count; ++i) j.field(StageTimers::name(i), d.timers.seconds[i]);
  j.end_object();
  j.end_object();
  return j.str();
}

std::string blocks_csv(const Model& m, const Data& d) {
  std::ostringstream out;
  out.precision(10);
  out << run_files::header_line(run_files::blocks_columns());
  const auto records = block_records(m, d);
  for (int b = 0; b < m.block.count; ++b) {
    const BlockRecord& r = records[b];
    out << b << "," << r.rocking_edge.x() << "," << r.rocking_edge.y() << "," << r.rocking_edge.z() << ","
        << path_segment_name(r.where.segment) << "," << r.where.s << "," << r.where.wrap_angle << "," << r.radial_position << ","
        << r.compression << "," << r.gap << "," << r.flank_normal_force << "," << r.friction_tangential << ","
        << r.friction_radial << "," << r.slip_speed << "," << d.blocks.vel[b].norm();
    // Orientation of the block frame (belt/block_geometry.hpp) in the world, for pictures.
    const Quat q(d.block_rot[b] * m.block.R_gb.transpose());
    out << "," << q.w() << "," << q.x() << "," << q.y() << "," << q.z() << "," << r.sliding_angle << "\n";
  }
  return out.str();
}

std::string rings_csv(const Model& m, const Data& d) {
  std::ostringstream out;
  out.precision(10);
  out << run_files::header_line(run_files::rings_columns());
  const int n = m.ring.nodes;
  for (int l = 0; l < m.ring.layer_count(); ++l) {
    for (int i = 0; i < n; ++i) {
      const std::size_t idx = std::size_t(l) * n + i;
      const Vec3& x = d.rings.pos[idx];
      out << l << "," << l / m.ring.layers << "," << l % m.ring.layers << "," << i << "," << x.x() << "," << x.y() << "," << x.z()
          << "," << d.segment_tension[idx] << "\n";
    }
  }
  return out.str();
}

}  // namespace pushbelt
