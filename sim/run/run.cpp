#include "sim/run/run.hpp"

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/core/json.hpp"
#include "sim/engine/step.hpp"
#include "sim/engine/stages.hpp"

namespace pushbelt {
namespace {

const char* timeseries_header =
    "time,Tp,Ts,Fp,Fs,omega_p,omega_s,ratio_geometric,ratio_speed,slip,traction,psi,efficiency,band_tension,"
    "compression_lower,compression_upper,drive_torque_p,drive_torque_s,input_work,output_work,dissipated,stored,"
    "energy_balance_error,Rp_sheave,Rs_sheave,dissipated_block_pulley,dissipated_block_block,dissipated_block_ring,"
    "dissipated_ring_ring,dissipated_ring_damping,dissipated_sheave_damping,dissipated_sheave_deflection\n";

void write_timeseries_row(std::ofstream& out, const Sample& s, const Data& d) {
  char line[1536];
  std::snprintf(line, sizeof line,
                "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,"
                "%.12g,%.12g",
                s.time, s.Tp, s.Ts, s.Fp, s.Fs, s.omega_p, s.omega_s, s.ratio_geometric, s.ratio_speed, s.slip, s.traction, s.psi,
                s.efficiency, s.band_tension, s.compression_lower, s.compression_upper, d.pulley[primary].drive_torque,
                d.pulley[secondary].drive_torque, s.input_work, s.output_work, s.dissipated, s.stored, s.energy_balance_error,
                s.Rp_sheave, s.Rs_sheave);
  out << line;
  // The dissipation by contact type, so the loss split of any stretch of the run can be formed.
  const Energy& e = d.energy;
  std::snprintf(line, sizeof line, ",%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", e.dissipated_block_pulley, e.dissipated_block_block,
                e.dissipated_block_ring, e.dissipated_ring_ring, e.dissipated_ring_damping, e.dissipated_sheave_damping,
                e.dissipated_sheave_deflection);
  out << line;
  out.flush();
}

void write_file(const std::string& dir, const std::string& name, const std::string& text) {
  std::ofstream f(std::filesystem::path(dir) / name);
  if (!f) throw std::runtime_error("cannot write " + (std::filesystem::path(dir) / name).string());
  f << text;
}

void progress_bar(double fraction, const Sample& s, double wall, double eta) {
  const int width = 30;
  const int filled = std::clamp(int(fraction * width), 0, width);
  std::fprintf(stderr, "\r[%.*s%.*s] %3.0f%%  t=%.4f s  Tp=%7.2f N m  Fp/Fs=%6.3f  slip=%7.4f%%  %5.0f s left ", filled,
               "##############################", width - filled, "..............................", 100 * fraction, s.time, s.Tp,
               s.psi, 100 * s.slip, eta);
  (void)wall;
}

// Elastic energy of the assembled state: one force evaluation on a copy, so the run itself is not
// touched.
double stored_energy_at_start(const Model& m, const Data& d) {
  Data probe = d;
  evaluate_forces(m, probe);
  return kinetic_energy(m, probe) + elastic_energy(m, probe);
}

}  // namespace

RunReport run_simulation(const Model& m, Data& d, const RunConfig& cfg) {
  if (m.opt.threads > 0) omp_set_num_threads(m.opt.threads);
  RunReport report;
  const double wall0 = omp_get_wtime();
  d.energy.initial_stored = stored_energy_at_start(m, d);

  std::ofstream ts;
  if (!cfg.out_dir.empty()) {
    std::filesystem::create_directories(cfg.out_dir);
    write_file(cfg.out_dir, "scenario.yaml", cfg.scenario_yaml);
    ts.open(std::filesystem::path(cfg.out_dir) / "timeseries.csv");
    if (!ts) throw std::runtime_error("cannot write " + cfg.out_dir + "/timeseries.csv");
    ts << timeseries_header;
  }

  const long steps_per_sample = std::max(1L, std::lround(m.opt.sample_interval / m.opt.dt));
  const long total_steps = std::lround(m.opt.end_time / m.opt.dt);
  SteadyState steady(m.opt.average_window, m.opt.steady_tolerance, m.opt.ramp_time, m.pulley[secondary].cos_beta);
  Distributions steady_dist(m), tail_dist(m);
  double next_progress = wall0;
  int frame = 0;
  report.status = "end_time";

  for (long k = 1; k <= total_steps; ++k) {
    step(m, d);
    if (k % 100 == 0 || k % steps_per_sample == 0) {
      if (std::string why = check_health(m, d); !why.empty()) {
        report.status = "diverged";
        report.diagnosis = "t = " + std::to_string(d.time) + " s: " + why;
        break;
      }
    }
    if (k % steps_per_sample != 0) continue;

    const Sample s = measure(m, d);
    report.last = s;
    ++report.samples;
    // Energy appearing from nowhere is the signature of an unstable integration.
    const double scale = std::max({s.input_work, d.energy.initial_stored, 1e-3});
    if (s.stored - d.energy.initial_stored - (s.input_work - s.output_work) > 0.5 * scale && s.time > 1e-4) {
      report.status = "diverged";
      report.diagnosis = "t = " + std::to_string(d.time) + " s: stored energy grows beyond the work put in (" +
                         std::to_string(s.stored) + " J stored, " + std::to_string(s.input_work) +
                         " J input): the integration is unstable; lower simulation.time_step_safety";
      break;
    }
    steady.add(s);
    if (ts.is_open()) write_timeseries_row(ts, s, d);
    if (steady.steady()) steady_dist.add(m, d);
    if (d.time >= m.opt.end_time - m.opt.average_window) tail_dist.add(m, d);
    if (cfg.frame_every > 0 && cfg.on_frame && report.samples % cfg.frame_every == 0) cfg.on_frame(m, d, frame++);

    const double now = omp_get_wtime();
    if (cfg.progress && now >= next_progress) {
      const double fraction = d.time / m.opt.end_time;
      progress_bar(fraction, s, now - wall0, fraction > 0 ? (now - wall0) * (1 - fraction) / fraction : 0);
      next_progress = now + 0.5;
    }
    if (m.opt.stop_at_steady_state && steady.steady() && d.time - steady.steady_since() >= m.opt.average_window) {
      report.status = "steady";
      break;
    }
  }
  if (cfg.progress) std::fprintf(stderr, "\n");
  if (report.status == "end_time" && steady.steady()) report.status = "steady";
  report.average = steady.average();
  report.steady_since = steady.steady_since();
  report.wall_time = omp_get_wtime() - wall0;

  if (!cfg.out_dir.empty()) {
    write_file(cfg.out_dir, "summary.json", summary_json(m, d, report));
    write_file(cfg.out_dir, "blocks.csv", blocks_csv(m, d));
    write_file(cfg.out_dir, "rings.csv", rings_csv(m, d));
    write_file(cfg.out_dir, "wrap.csv", (steady.steady() ? steady_dist : tail_dist).csv(m));
  }
  return report;
}

std::string summary_json(const Model& m, const Data& d, const RunReport& r) {
  const Sample& a = r.average;
  const Energy& e = d.energy;
  JsonWriter j;
  j.begin_object();
  j.field("status", r.status);
  if (!r.diagnosis.empty()) j.field("diagnosis", r.diagnosis);
  j.field("scenario", m.source);
  // Measurements: null where a diverged run left them undefined.
  const std::pair<const char*, double> measured[] = {
      {"Tp", a.Tp}, {"Ts", a.Ts}, {"Fp", a.Fp}, {"Fs", a.Fs}, {"omega_p", a.omega_p}, {"omega_s", a.omega_s},
      {"ratio_geometric", a.ratio_geometric}, {"ratio_speed", a.ratio_speed}, {"slip", a.slip}, {"traction", a.traction},
      {"psi", a.psi}, {"efficiency", a.efficiency}, {"band_tension", a.band_tension},
      {"compression_lower_strand", a.compression_lower}, {"compression_upper_strand", a.compression_upper},
      {"energy_balance_error", r.last.energy_balance_error}};
  for (const auto& [name, value] : measured) j.measurement(name, value);
  j.field("blocks", m.block.count).field("ring_layers", m.ring.layer_count()).field("ring_nodes_per_layer", m.ring.nodes);
  j.field("play", m.block.play).field("block_mass", m.block.mass).field("block_mass_source", m.block.mass_source);
  j.field("dt", m.opt.dt).field("critical_dt", m.opt.critical_dt).field("critical_dt_set_by", m.opt.critical_what);
  j.key("step_limits").begin_object();
  for (const auto& [what, dt] : m.opt.step_limits) j.field(what, dt);
  j.end_object();
  j.field("steps", static_cast<long long>(d.step)).field("sim_time", d.time).field("wall_time", r.wall_time);
  j.field("steady_since", r.steady_since).field("samples", r.samples);
  j.field("threads", omp_get_max_threads());
  j.key("energy").begin_object();
  j.field("input_work", e.input_work).field("output_work", e.output_work);
  j.field("dissipated_block_pulley", e.dissipated_block_pulley).field("dissipated_block_block", e.dissipated_block_block);
  j.field("dissipated_block_ring", e.dissipated_block_ring).field("dissipated_ring_ring", e.dissipated_ring_ring);
  j.field("dissipated_ring_damping", e.dissipated_ring_damping).field("dissipated_sheave_damping", e.dissipated_sheave_damping);
  j.field("dissipated_sheave_deflection", e.dissipated_sheave_deflection);
  j.measurement("stored_start", e.initial_stored).measurement("stored_end", r.last.stored);
  j.end_object();
  j.key("stage_seconds").begin_object();
  for (int i = 0; i < StageTimers::count; ++i) j.field(StageTimers::name(i), d.timers.seconds[i]);
  j.end_object();
  j.end_object();
  return j.str();
}

std::string blocks_csv(const Model& m, const Data& d) {
  std::ostringstream out;
  out.precision(10);
  out << "index,x,y,z,segment,s,wrap_angle,radial_position,compression,gap,flank_normal_force,friction_tangential,"
         "friction_radial,slip_speed,speed,qw,qx,qy,qz,sliding_angle\n";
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
  out << "layer,pack,layer_in_pack,node,x,y,z,tension\n";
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
