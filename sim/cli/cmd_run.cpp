// `pushbelt run`: the element-level simulation of a scenario, written to a run directory.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "render/camera.hpp"
#include "render/fields.hpp"
#include "render/frame_sequence.hpp"
#include "render/renderer.hpp"
#include "render/simulated_scene.hpp"
#include "sim/engine/belt_assembly.hpp"
#include "sim/cli/cli.hpp"
#include "sim/engine/model.hpp"
#include "sim/scenario/build_model.hpp"
#include "sim/core/input_error.hpp"
#include "sim/core/output_file.hpp"
#include "sim/run/interrupt.hpp"
#include "sim/run/run.hpp"
#include "sim/run/run_directory.hpp"
#include "sim/run/run_files.hpp"

namespace pushbelt {
namespace {

// Exit status of a run that diverged (its files stay, summary.json says why).
constexpr int exit_diverged = 3;

struct RunOptions {
  ScenarioArgs scenario;
  std::string out;
  std::optional<int> threads;
  bool quiet = false;
  bool force = false;
  int render_every = 0;  // samples between frames
  std::string render_field = "compression";
  std::string render_camera = "side";
  int render_width = 960, render_height = 540;
  std::string video;
  double checkpoint_every = 0;  // simulated seconds between checkpoints
  std::string resume;           // a run folder to go on from
  double history_interval = 0;  // simulated seconds between results.h5 records (0: the end state only)
  std::string history_blocks;   // "0-20,100": the blocks whose contacts the records hold (empty: all)
  std::string history_pulley;   // "primary" or "secondary": only contacts there (empty: both)
};

// --history-blocks: comma-separated ids and ranges a-b, each within the belt's blocks.
std::vector<int> parse_block_list(const std::string& text, int blocks) {
  std::vector<int> ids;
  const std::string allowed = "comma-separated block ids and ranges a-b, 0 <= id <= " + std::to_string(blocks - 1);
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    int a = 0, b = 0;
    char extra = 0;
    const int n = std::sscanf(item.c_str(), "%d-%d%c", &a, &b, &extra);
    if (n == 1) b = a;
    if (!(n == 1 || n == 2) || a < 0 || b >= blocks || a > b) bad_option("--history-blocks", "'" + item + "' is not a block id or range", allowed);
    for (int i = a; i <= b; ++i) ids.push_back(i);
  }
  if (ids.empty()) bad_option("--history-blocks", "no block given", allowed);
  return ids;
}

// The history options of the command line, checked against the Model.
HistoryOptions history_options(const RunOptions& o, const Model& m) {
  HistoryOptions h;
  if (!std::isfinite(o.history_interval) || o.history_interval < 0 || o.history_interval > m.opt.end_time) {
    bad_option("--history-interval", "out of range", "0 (the end state only) or dt <= value <= simulation.end_time [s]");
  }
  if (o.history_interval > 0 && o.history_interval < m.opt.dt) {
    bad_option("--history-interval", "shorter than the time step " + std::to_string(m.opt.dt) + " s", "dt <= value <= simulation.end_time [s], or 0");
  }
  h.interval = o.history_interval;
  if (!o.history_blocks.empty()) h.contacts.blocks = parse_block_list(o.history_blocks, m.block.count);
  if (o.history_pulley == "primary") {
    h.contacts.pulley = primary;
  } else if (o.history_pulley == "secondary") {
    h.contacts.pulley = secondary;
  } else if (!o.history_pulley.empty()) {
    bad_option("--history-pulley", "unknown pulley '" + o.history_pulley + "'", "primary or secondary");
  }
  return h;
}

// Frames of the run: every frame with the colour range of the first, so they compare.
struct FrameWriter {
  Scenario scenario;
  Field field;
  CameraPreset camera;
  RenderOptions options;
  FrameSequence frames;
  std::optional<FieldRange> range;

  void operator()(const Model& m, const Data& d) {
    Scene scene = build_simulated_scene(scenario, m, d, field, camera);
    if (!range) {
      range = field_range(scene);
      // Room for the field to grow past its first value.
      if (range) range->hi += 0.5 * (range->hi - range->lo);
    }
    if (range) {
      scene.field_min = range->lo;
      scene.field_max = range->hi;
    }
    frames.write(render_scene(scene, options));
  }
};

// The header, before the first step: what runs, at which step, for how long.
void print_header(const Model& m, const RunPlan& p) {
  std::printf("pushbelt run: %s, %d blocks, %d ring layers x %d nodes, dt %.3g s (critical %.3g s), %ld steps, ETA about %.0f s\n",
              m.source.c_str(), m.block.count, m.ring.layer_count(), m.ring.nodes, m.opt.dt, m.opt.critical_dt, p.total_steps,
              p.eta_seconds);
  std::fflush(stdout);
}

void print_summary(const RunReport& r, const std::string& out) {
  const Sample& a = r.average;
  std::printf("  status %s%s%s\n", r.status.c_str(), r.diagnosis.empty() ? "" : ": ", r.diagnosis.c_str());
  if (r.status == run_files::status::diverged) {
    std::printf("  no averages: the run diverged (the files show its last healthy sample)\n");
    if (!out.empty()) std::printf("  written: %s/{summary.json,timeseries.csv,results.h5,results.xmf,blocks.csv,rings.csv,wrap.csv,scenario.yaml}\n", out.c_str());
    return;
  }
  std::printf("  averages %s\n", r.status == "steady" ? "over the steady state" : "over the last window (not steady)");
  std::printf("  Tp %9.3f N m    Ts %9.3f N m    Fp %9.1f N    Fs %9.1f N    Psi %.4f\n", a.Tp, a.Ts, a.Fp, a.Fs, a.psi);
  std::printf("  wp %9.3f rad/s  ws %9.3f rad/s  rg %.5f  rs %.5f  slip %.4f %%%s\n", a.omega_p, a.omega_s, a.ratio_geometric,
              a.ratio_speed, 100 * a.slip, a.ratio_zero_load > 0 ? " (against rs0)" : "");
  if (a.ratio_zero_load > 0) std::printf("  zero-load ratio rs0 %.5f (%.4f %% below rg)\n", a.ratio_zero_load, 100 * (1 - a.ratio_zero_load / a.ratio_geometric));
  std::printf("  traction %.4f   efficiency %.4f   band tension %.1f N   energy balance error %.3g\n", a.traction, a.efficiency,
              a.band_tension, r.last.energy_balance_error);
  if (r.samples == 0) std::printf("  (no sample was taken: the run stopped before the first sample interval)\n");
  std::printf("  simulated %.4f s in %.1f s wall\n", r.last.time, r.wall_time);
  if (!out.empty()) std::printf("  written: %s/{summary.json,timeseries.csv,results.h5,results.xmf,blocks.csv,rings.csv,wrap.csv,scenario.yaml}\n", out.c_str());
}

void print_checkpoints(const RunReport& r) {
  if (r.checkpoints == 0) return;
  std::printf("  checkpoints: %d written, %.3g s, the last %.3g MB\n", r.checkpoints, r.checkpoint_seconds, 1e-6 * double(r.checkpoint_bytes));
}

int exit_status(const RunReport& r) {
  print_checkpoints(r);
  if (r.status == run_files::status::runaway) std::fprintf(stderr, "pushbelt run: warning: %s\n", r.diagnosis.c_str());
  if (r.status == run_files::status::interrupted) return interrupted_exit_status(r.interrupted_by);
  return r.status == run_files::status::diverged ? exit_diverged : 0;
}

// `run --resume DIR`: the scenario is DIR/scenario.yaml as the run wrote it (its text is what the
// checkpoint's hash covers); only the thread count may differ, it changes no bit.
int resume_command(const RunOptions& o, const std::vector<Override>& sets) {
  namespace fs = std::filesystem;
  const std::string dir = o.resume;
  const std::string scenario_path = (fs::path(dir) / run_files::scenario).string();
  std::error_code ec;
  if (!fs::is_regular_file(scenario_path, ec)) {
    throw InputError(scenario_path, 0, "--resume", "no scenario.yaml: not the folder of a run", "a folder `pushbelt run --out` wrote");
  }
  std::ifstream in(scenario_path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string scenario_yaml = text.str();
  const Scenario s = load_scenario(scenario_path, sets);
  const Model m = build_model(s);
  check_run_plan(m);

  Data d = make_data(m);
  RunConfig cfg;
  cfg.out_dir = dir;
  cfg.progress = !o.quiet;
  cfg.scenario_yaml = scenario_yaml;
  cfg.checkpoint_every = o.checkpoint_every;
  cfg.resume = true;
  cfg.on_start = [&m](const RunPlan& p) { print_header(m, p); };
  const InterruptFlag interrupt;
  cfg.interrupt = interrupt.flag();
  const RunReport r = run_simulation(m, d, cfg);
  print_summary(r, dir);
  return exit_status(r);
}

int run_command(const RunOptions& o) {
  // The command line first: its errors need no scenario and touch no folder.
  std::vector<Override> sets = o.scenario.overrides();
  if (o.threads) {
    if (*o.threads < 0 || *o.threads > 256) bad_option("--threads", "out of range", "0 <= value <= 256 (0: one per core)");
    sets.push_back({"simulation.threads", std::to_string(*o.threads)});
  }
  if (o.render_every < 0) bad_option("--render-every", "must not be negative", "value >= 1 (samples between frames), 0 for none");
  if (!o.video.empty() && o.render_every == 0) bad_option("--video", "a video needs frames", "--render-every N with --video");
  for (int size : {o.render_width, o.render_height}) {
    if (size < 16 || size > 8192) bad_option("--render-size", std::to_string(size) + " px is out of range", "16 <= value <= 8192");
  }
  const auto field = field_from_name(o.render_field);
  if (o.render_every > 0 && !field) bad_option("--render-field", "unknown field '" + o.render_field + "'", field_names_text());
  const auto camera = camera_preset_from_name(o.render_camera);
  if (o.render_every > 0 && !camera) bad_option("--render-camera", "unknown camera '" + o.render_camera + "'", camera_preset_names_text());
  if (o.checkpoint_every < 0 || !std::isfinite(o.checkpoint_every)) {
    bad_option("--checkpoint-every", "must be a positive number of seconds", "value > 0 [s of simulated time], or 0 for none");
  }
  if (!o.resume.empty()) {
    if (!o.scenario.file.empty() || !o.scenario.sets.empty()) {
      bad_option("--resume", "a resumed run takes its scenario from the folder's scenario.yaml", "--resume DIR without a scenario or --set");
    }
    if (!o.out.empty() && std::filesystem::path(o.out).lexically_normal() != std::filesystem::path(o.resume).lexically_normal()) {
      bad_option("--out", "a resumed run writes into the folder it resumes", "--resume DIR alone (or with --out DIR)");
    }
    if (o.render_every > 0) bad_option("--render-every", "frames are not resumed", "--resume DIR without --render-every");
    if (o.history_interval != 0 || !o.history_blocks.empty() || !o.history_pulley.empty()) {
      bad_option("--history-interval", "a resumed run records as its checkpoint says", "--resume DIR without --history-*");
    }
    return resume_command(o, sets);
  }
  if (o.out.empty()) bad_option("--out", "a run needs an output directory", "a writable directory path");

  // The scenario and everything the run needs of it, before the folder is touched.
  const Scenario s = load_scenario(o.scenario.file_or_reference(), sets);
  const Model m = build_model(s);
  check_run_plan(m);
  const HistoryOptions history = history_options(o, m);
  const std::string scenario_yaml = resolved_scenario_yaml(o.scenario.file_or_reference(), sets);
  prepare_run_directory(o.out, scenario_yaml, o.force);

  Data d = make_data(m);
  assemble_belt(m, d);
  RunConfig cfg;
  cfg.out_dir = o.out;
  cfg.progress = !o.quiet;
  cfg.scenario_yaml = scenario_yaml;
  cfg.checkpoint_every = o.checkpoint_every;
  cfg.history = history;
  cfg.on_start = [&m](const RunPlan& p) { print_header(m, p); };
  std::shared_ptr<FrameWriter> writer;
  if (o.render_every > 0) {
    RenderOptions ro;
    ro.width = o.render_width;
    ro.height = o.render_height;
    writer = std::make_shared<FrameWriter>(FrameWriter{s, *field, *camera, ro, FrameSequence((std::filesystem::path(o.out) / run_files::frames).string()), {}});
    cfg.frame_every = o.render_every;
    cfg.on_frame = [writer](const Model& mm, const Data& dd, int) { (*writer)(mm, dd); };
  }
  const InterruptFlag interrupt;
  cfg.interrupt = interrupt.flag();
  const RunReport r = run_simulation(m, d, cfg);
  print_summary(r, o.out);
  if (writer) {
    std::printf("  frames: %d in %s\n", writer->frames.count(), writer->frames.directory().c_str());
    if (!o.video.empty()) std::printf("  video: %s\n", assemble_video(writer->frames.directory(), o.video, 25.0).message.c_str());
  }
  return exit_status(r);
}

}  // namespace

Command add_run_command(CLI::App& parent) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* app = parent.add_subcommand("run", "Element-level simulation of every block and ring layer; writes a run directory");
  o->scenario.add_to(app);
  app->add_option("--out", o->out, "Output directory (summary.json, timeseries.csv, blocks.csv, rings.csv, wrap.csv)");
  app->add_option("--threads", o->threads, "OpenMP threads (0: one per core); results are identical for any count");
  app->add_flag("--quiet", o->quiet, "No progress bar");
  app->add_flag("--force", o->force, "Replace the run files of a folder that holds a run of another scenario");
  app->add_option("--render-every", o->render_every, "Write a picture every N samples (simulation.sample_interval) to DIR/frames");
  app->add_option("--render-field", o->render_field, "Field of the frames: " + field_names_text() + " (default compression)");
  app->add_option("--render-camera", o->render_camera, "Camera of the frames: " + camera_preset_names_text() + " (default side)");
  app->add_option("--render-width", o->render_width, "Frame width [px] (default 960)");
  app->add_option("--render-height", o->render_height, "Frame height [px] (default 540)");
  app->add_option("--video", o->video, "Assemble the frames into this MP4 with ffmpeg (when installed)");
  app->add_option("--checkpoint-every", o->checkpoint_every,
                  "Write the whole state to DIR/checkpoint.bin every T seconds of simulated time (a signal writes one too)");
  app->add_option("--resume", o->resume,
                  "Go on from DIR/checkpoint.bin with DIR/scenario.yaml, appending to the run's files (--threads may differ)");
  app->add_option("--history-interval", o->history_interval,
                  "Record every block, ring node and contact into DIR/results.h5 every T seconds of simulated time (default 0: the end state only)");
  app->add_option("--history-blocks", o->history_blocks, "Contacts of these blocks only in the records: ids and ranges, e.g. 0-20,100");
  app->add_option("--history-pulley", o->history_pulley, "Contacts on this pulley only in the records: primary or secondary");
  return {app, [o] { return run_command(*o); }};
}

}  // namespace pushbelt
