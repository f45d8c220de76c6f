// Checkpoint and restart (issue 16): a run interrupted and resumed, on another thread count, ends
// bit for bit where the run without the break ends: every CSV, scenario.yaml, summary.json but its
// wall-clock entries, and the whole final state. A checkpoint that cannot be this run's is refused
// with exit 2 and a message naming the file.
#include "sim/run/checkpoint_file.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "sim/core/hdf5_file.hpp"
#include "sim/engine/belt_assembly.hpp"
#include "sim/engine/checkpoint.hpp"
#include "sim/run/run.hpp"
#include "sim/run/run_files.hpp"
#include "tests/support/process.hpp"
#include "tests/support/scenes.hpp"

namespace pushbelt {
namespace {

namespace fs = std::filesystem;
namespace rf = run_files;

std::string fresh(const std::string& name) {
  const std::string dir = "/tmp/pushbelt_checkpoint_test_" + name;
  fs::remove_all(dir);
  return dir;
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// summary.json without what the wall clock and the team size decide (wall_time, threads and the
// stage timers, the last object of the file).
std::string summary_without_clocks(const std::string& dir) {
  std::istringstream in(test::slurp(dir + "/" + rf::summary));
  std::string out, line;
  while (std::getline(in, line)) {
    if (line.find("\"stage_seconds\"") != std::string::npos) break;
    if (line.find("\"wall_time\"") != std::string::npos || line.find("\"threads\"") != std::string::npos) continue;
    out += line + "\n";
  }
  return out;
}

std::string state_bits(Data d) {
  d.timers = StageTimers{};
  return save_data(d);
}

volatile std::sig_atomic_t stop_flag = 0;

TEST(CheckpointFile, ResumedRunEndsBitForBitWhereTheStraightRunEnds) {
  // A loaded belt over 1.6 ms (2240 steps), so friction, the ring contacts, the PI controller and
  // the load damping all carry history across the break.
  const std::vector<Override> sets = {{"simulation.end_time", "0.0016"}, {"simulation.ramp_time", "0.0003"},
                                      {"operation.primary_torque", "60"}, {"simulation.average_window", "0.0005"}};
  auto with_threads = [&](int n) {
    std::vector<Override> s = sets;
    s.push_back({"simulation.threads", std::to_string(n)});
    return scenes::reference_model(s);
  };
  const Model one = with_threads(1), two = with_threads(2);
  const std::string yaml = resolved_scenario_yaml(std::nullopt, sets);

  // Straight through, one thread.
  const std::string straight = fresh("straight");
  Data ds = make_data(one);
  assemble_belt(one, ds);
  RunConfig cs;
  cs.out_dir = straight;
  cs.scenario_yaml = yaml;
  cs.history.interval = 0.0001;  // results.h5 records every 140 steps, across the breaks
  const RunReport rs = run_simulation(one, ds, cs);
  ASSERT_EQ(rs.status, rf::status::end_time) << rs.diagnosis;
  EXPECT_FALSE(fs::exists(straight + "/" + rf::checkpoint)) << "an ended run keeps no checkpoint";

  // The same, with a checkpoint every 0.4 ms, interrupted at 0.9 ms; the first checkpoint is kept
  // aside as it was when a crash could have struck (the rows after it are in timeseries.csv).
  const std::string broken = fresh("broken"), crashed = fresh("crashed");
  Data db = make_data(one);
  assemble_belt(one, db);
  stop_flag = 0;
  RunConfig cb = cs;
  cb.out_dir = broken;
  cb.checkpoint_every = 0.0004;
  cb.interrupt = &stop_flag;
  cb.frame_every = 1;
  bool kept = false;
  cb.on_frame = [&](const Model&, const Data& d, int) {
    if (!kept && d.time > 0.0005) {
      fs::copy_file(broken + "/" + rf::checkpoint, broken + ".first.bin", fs::copy_options::overwrite_existing);
      kept = true;
    }
    if (d.time >= 0.0009) stop_flag = SIGINT;
  };
  const RunReport rb = run_simulation(one, db, cb);
  ASSERT_EQ(rb.status, rf::status::interrupted) << rb.diagnosis;
  ASSERT_TRUE(kept);
  EXPECT_GE(rb.checkpoints, 3);  // at 0.4 ms, 0.8 ms and at the interrupt
  ASSERT_TRUE(fs::exists(broken + "/" + rf::checkpoint));
  fs::copy(broken, crashed, fs::copy_options::recursive);
  fs::copy_file(broken + ".first.bin", crashed + "/" + rf::checkpoint, fs::copy_options::overwrite_existing);

  // Resumed from the interrupt on two threads, and from the first checkpoint on one.
  auto resume = [&](const Model& m, const std::string& dir) {
    Data d = make_data(m);
    RunConfig c;
    c.out_dir = dir;
    c.scenario_yaml = yaml;
    c.resume = true;
    const RunReport r = run_simulation(m, d, c);
    EXPECT_EQ(r.status, rf::status::end_time) << r.diagnosis;
    EXPECT_EQ(r.samples, rs.samples);
    return d;
  };
  const Data resumed = resume(two, broken);
  omp_set_num_threads(1);
  const Data from_crash = resume(one, crashed);
  omp_set_num_threads(omp_get_num_procs());

  for (const std::string& dir : {broken, crashed}) {
    for (const char* f : {rf::timeseries, rf::blocks, rf::rings, rf::wrap, rf::scenario, rf::xdmf}) {
      const std::string a = test::slurp(straight + "/" + f), b = test::slurp(dir + "/" + f);
      EXPECT_FALSE(a.empty()) << f;
      EXPECT_TRUE(a == b) << dir << "/" << f << " differs from the straight run's";
    }
    EXPECT_EQ(summary_without_clocks(straight), summary_without_clocks(dir)) << dir;
    // results.h5: every table cut back to the checkpoint and gone on with, as if never broken.
    const H5File a = H5File::open(straight + "/" + rf::results, false), b = H5File::open(dir + "/" + rf::results, false);
    for (const char* name : {"/series/time", "/series/Tp", "/series/dissipated_block_pulley", "/blocks/time", "/blocks/position",
                             "/rings/tension", "/contacts/first_row", "/contacts/normal_force", "/contacts/friction_work",
                             "/wear/fv/normal_force", "/wear/passes/friction_work", "/wear/sheave/friction_work_density",
                             "/wear/flank/friction_power_density"}) {
      EXPECT_EQ(a.shape(name), b.shape(name)) << dir << " " << name;
      EXPECT_TRUE(a.read_doubles(name) == b.read_doubles(name)) << dir << " " << name << " differs from the straight run's";
    }
    EXPECT_GT(a.shape("/blocks/time")[0], 10);
    EXPECT_FALSE(fs::exists(dir + "/" + rf::checkpoint));
  }
  EXPECT_TRUE(state_bits(ds) == state_bits(resumed)) << "the final state of the resumed run differs";
  EXPECT_TRUE(state_bits(ds) == state_bits(from_crash)) << "the final state of the run resumed from the first checkpoint differs";
  // The run did carry load: torque and sliding were in its history.
  EXPECT_GT(std::fabs(rs.last.Tp), 5.0);
  for (const std::string& dir : {straight, broken, crashed}) fs::remove_all(dir);
  fs::remove(broken + ".first.bin");
}

// A run folder holding the reference scenario and a checkpoint of a fresh state (no step needed
// to refuse one).
struct RefusalFolder {
  std::string dir, yaml, checkpoint;
  explicit RefusalFolder(const std::string& name, const std::string& written_for = {}) : dir(fresh(name)) {
    fs::create_directories(dir);
    yaml = resolved_scenario_yaml(std::nullopt, {});
    write_text(dir + "/" + rf::scenario, yaml);
    write_text(dir + "/" + rf::timeseries, rf::header_line(rf::timeseries_columns()));
    const Model m = scenes::reference_model();
    Data d = make_data(m);
    SteadyState steady(m.opt.average_window, m.opt.steady_tolerance, m.opt.ramp_time, m.pulley[secondary].cos_beta);
    Distributions a(m), b(m);
    RingFollowMeter fa, fb;
    RunLoopState loop;
    loop.timeseries_bytes = (long long)rf::header_line(rf::timeseries_columns()).size();
    checkpoint = dir + "/" + rf::checkpoint;
    std::string results;
    write_checkpoint(checkpoint, written_for.empty() ? yaml : written_for, {loop, d, steady, a, b, fa, fb, results});
  }
  ~RefusalFolder() { fs::remove_all(dir); }
  std::string bytes() const { return test::slurp(checkpoint); }
  void set_bytes(const std::string& b) const { write_text(checkpoint, b); }
};

void expect_refused(const std::string& dir, const std::string& file, const std::string& why) {
  const auto r = test::run_pushbelt("run --quiet --resume " + dir);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/" + rf::summary));
}

TEST(CheckpointFile, AMissingCheckpointIsRefused) {
  const RefusalFolder f("missing");
  fs::remove(f.checkpoint);
  expect_refused(f.dir, f.checkpoint, "no checkpoint to resume from");
}

TEST(CheckpointFile, AFolderWithoutScenarioIsRefused) {
  const RefusalFolder f("noscenario");
  fs::remove(f.dir + "/" + rf::scenario);
  expect_refused(f.dir, f.dir + "/" + rf::scenario, "not the folder of a run");
}

TEST(CheckpointFile, AnotherFileIsRefused) {
  const RefusalFolder f("garbage");
  f.set_bytes("time,Tp\n0,1\n");
  expect_refused(f.dir, f.checkpoint, "not a pushbelt checkpoint");
}

TEST(CheckpointFile, AnotherFormatVersionIsRefused) {
  const RefusalFolder f("version");
  std::string b = f.bytes();
  b[8] = char(checkpoint_version + 1);
  f.set_bytes(b);
  expect_refused(f.dir, f.checkpoint, "format version " + std::to_string(checkpoint_version + 1));
}

TEST(CheckpointFile, ACheckpointOfAnotherScenarioIsRefused) {
  const RefusalFolder f("other", resolved_scenario_yaml(std::nullopt, {{"operation.primary_torque", "30"}}));
  expect_refused(f.dir, f.checkpoint, "another scenario");
}

TEST(CheckpointFile, ADamagedCheckpointIsRefused) {
  const RefusalFolder f("damaged");
  const std::string good = f.bytes();
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x10;  // one bit in the middle of the payload
  f.set_bytes(flipped);
  expect_refused(f.dir, f.checkpoint, "checksum");
  f.set_bytes(good.substr(0, good.size() - 3));  // cut short
  expect_refused(f.dir, f.checkpoint, "damaged");
}

TEST(CheckpointFile, ATimeseriesShorterThanTheCheckpointIsRefused) {
  const RefusalFolder f("short");
  write_text(f.dir + "/" + rf::timeseries, "time\n");
  expect_refused(f.dir, f.dir + "/" + rf::timeseries, "fewer rows");
}

TEST(CheckpointFile, ResumeTakesNoScenarioOfItsOwn) {
  const auto r = test::run_pushbelt("run --quiet --resume /tmp/nowhere --set simulation.end_time=1");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace pushbelt
