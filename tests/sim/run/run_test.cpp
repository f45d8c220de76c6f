// A run never lies: a state that ran away stops the run with status diverged (exit 3) and a
// diagnosis naming the step and the body or quantity, and no non-finite number reaches a file; a
// run far outside its operating point says so (runaway); a run whose outputs cannot be written
// fails naming the file and leaves no summary.json. The cases run the binary, as a user would.
#include "sim/run/run.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "sim/core/csv.hpp"
#include "sim/core/output_file.hpp"
#include "sim/engine/belt_assembly.hpp"
#include "sim/run/run_files.hpp"
#include "tests/support/process.hpp"
#include "tests/support/scenes.hpp"

namespace pushbelt {
namespace {

namespace fs = std::filesystem;
namespace rf = run_files;

std::string fresh(const std::string& name) {
  const std::string dir = "/tmp/pushbelt_run_test_" + name;
  fs::remove_all(dir);
  return dir;
}

// Every number in every CSV of the run directory is finite, and the files are whole.
void expect_finite_csvs(const std::string& dir) {
  for (const char* name : {rf::timeseries, rf::blocks, rf::rings, rf::wrap}) {
    const std::string path = dir + "/" + name;
    if (!fs::exists(path)) continue;
    const CsvColumns c = CsvColumns::read(path, CsvShortRow::is_error);
    for (const std::string& col : c.header()) {
      for (std::size_t i = 0; i < c.rows(); ++i) {
        double v = 0;
        if (parse_csv_number(c.text(col)[i], v)) {
          ASSERT_TRUE(std::isfinite(v)) << path << " line " << c.line_of(i) << " column " << col;
        }
      }
    }
  }
}

void expect_clean_summary(const std::string& summary) {
  for (const char* bad : {"nan", "inf", "null"}) EXPECT_EQ(summary.find(bad), std::string::npos) << bad << " in\n" << summary;
}

struct DivergenceCase {
  std::string set;
};

class Divergence : public testing::TestWithParam<DivergenceCase> {};

// Values far out of scale: refused up front (exit 2 naming the key) or diverged (exit 3) with a
// summary that names the step and a hint, averages left out, and only finite rows.
TEST_P(Divergence, EndsWithADiagnosisAndOnlyFiniteNumbers) {
  const std::string key = GetParam().set.substr(0, GetParam().set.find('='));
  const std::string dir = fresh(key);
  const auto r = test::run_pushbelt("run --quiet --out " + dir + " --set simulation.end_time=0.002 --set " + GetParam().set);
  ASSERT_TRUE(r.status == 2 || r.status == 3) << r.status << "\n" << r.out << r.err;
  if (r.status == 2) {
    EXPECT_NE(r.err.find(key), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("allowed"), std::string::npos) << r.err;
    return;
  }
  const std::string summary = test::slurp(dir + "/" + rf::summary);
  EXPECT_NE(summary.find("\"status\": \"diverged\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"diagnosis\": \"step "), std::string::npos) << summary;
  EXPECT_NE(summary.find("hint"), std::string::npos) << summary;
  EXPECT_NE(summary.find("averages_left_out"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("\"Tp\""), std::string::npos) << summary;
  expect_clean_summary(summary);
  expect_finite_csvs(dir);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(FarOutOfScale, Divergence,
                         testing::Values(DivergenceCase{"operation.primary_speed=1e5"}, DivergenceCase{"contact.nose.stiffness=1e308"},
                                         DivergenceCase{"belt.block.density=1e308"},
                                         DivergenceCase{"contact.block_pulley.tangential_stiffness=1e308"},
                                         DivergenceCase{"variator.secondary.shaft_inertia=1e308"}));

// A torque a thousand times what the clamping can carry: the belt slips through. The run is not
// broken (exit 0) but its status and a warning say it ended far from its operating point.
TEST(Run, RunawaySlipIsReportedAsRunaway) {
  const std::string dir = fresh("runaway");
  const auto r = test::run_pushbelt("run --quiet --out " + dir + " --set simulation.end_time=0.002 --set operation.primary_torque=1e5");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
  const std::string summary = test::slurp(dir + "/" + rf::summary);
  EXPECT_NE(summary.find("\"status\": \"runaway\""), std::string::npos) << summary;
  expect_clean_summary(summary);
  expect_finite_csvs(dir);
  fs::remove_all(dir);
}

// The header is printed before the first step: on_start sees the assembled state, step 0.
TEST(Run, StartIsAnnouncedBeforeTheFirstStep) {
  Model m = scenes::reference_model({{"simulation.end_time", "0.0002"}});
  Data d = make_data(m);
  assemble_belt(m, d);
  RunConfig cfg;
  long long step_at_start = -1;
  RunPlan plan;
  cfg.on_start = [&](const RunPlan& p) {
    step_at_start = d.step;
    plan = p;
  };
  run_simulation(m, d, cfg);
  EXPECT_EQ(step_at_start, 0);
  EXPECT_EQ(plan.total_steps, std::lround(0.0002 / m.opt.dt));
  EXPECT_GT(plan.eta_seconds, 0.0);
  const auto r = test::run_pushbelt("run --quiet --out " + fresh("header") + " --set simulation.end_time=0.0002");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("pushbelt run: ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("ETA"), std::string::npos) << r.out;
}

// A warm-started run says in summary.json what it started from: the reduced model's forces and
// what the assembly's own contacts carried of them, and a cold run has no such entry.
TEST(Run, AWarmStartWritesItsStateIntoTheSummary) {
  const std::string warm = fresh("warm"), cold = fresh("cold");
  const auto r = test::run_pushbelt("run --quiet --out " + warm + " --set simulation.end_time=0.0002 --set simulation.warm_start=reduced");
  ASSERT_EQ(r.status, 0) << r.err;
  const YAML::Node w = YAML::LoadFile(warm + "/" + rf::summary)["warm_start"];
  ASSERT_TRUE(w) << test::slurp(warm + "/" + rf::summary);
  EXPECT_EQ(w["model"].as<std::string>(), "pushbelt");
  EXPECT_EQ(w["regime"].as<std::string>(), "low_positive");  // MED, Tp 80 N m > T0
  EXPECT_NEAR(w["Tp"].as<double>(), 80.0, 1e-9);
  EXPECT_NEAR(w["Fs"].as<double>(), 20000.0, 1e-6);
  EXPECT_NEAR(w["assembled_Fs"].as<double>(), 20000.0, 20.0);
  EXPECT_NEAR(w["assembled_Fp"].as<double>(), w["psi"].as<double>() * 20000.0, 20.0 * w["psi"].as<double>());
  EXPECT_NEAR(w["assembled_band_tension"].as<double>(), w["band_tension_mean"].as<double>(), 1e-3 * w["band_tension_mean"].as<double>());
  EXPECT_GT(w["sink_primary"].as<double>(), 0.0);
  EXPECT_GT(w["compression_lower_strand"].as<double>(), 0.0);
  EXPECT_EQ(w["compression_upper_strand"].as<double>(), 0.0);
  const auto c = test::run_pushbelt("run --quiet --out " + cold + " --set simulation.end_time=0.0002");
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_FALSE(YAML::LoadFile(cold + "/" + rf::summary)["warm_start"]);
  fs::remove_all(warm);
  fs::remove_all(cold);
}

// The binary with a file-size limit of `bytes` (a full disk without root tricks): exit status and
// stderr.
test::ProcessResult run_with_file_limit(const std::vector<std::string>& args, rlim_t bytes) {
  const std::string err = "/tmp/pushbelt_run_test_limited.err";
  const pid_t pid = fork();
  if (pid == 0) {
    rlimit lim {};
    getrlimit(RLIMIT_FSIZE, &lim);
    lim.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &lim);
    const int fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);  // written before the limit bites
    dup2(fd, STDERR_FILENO);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    std::vector<std::string> a = {PUSHBELT_BINARY};
    a.insert(a.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& x : a) argv.push_back(x.data());
    argv.push_back(nullptr);
    execv(PUSHBELT_BINARY, argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  test::ProcessResult r;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = test::slurp(err);
  fs::remove(err);
  return r;
}

// A full disk, simulated by a file-size limit (tests run as root, where a read-only folder does
// not stop writes): the run fails naming the file it could not write, exits non-zero (not 1, the
// code of a bug), and leaves no summary.json; timeseries.csv holds only whole rows.
TEST(Run, AFullDiskFailsTheRunNamingTheFile) {
  const std::string dir = fresh("full_disk");
  const std::vector<std::string> args = {"run", "--quiet", "--out", dir, "--set", "simulation.end_time=0.0003"};
  // 48 kB per file (the limit is on each file's size): scenario.yaml (about 12 kB) and the rows
  // fit, blocks.csv (about 78 kB) does not.
  const auto end = run_with_file_limit(args, 48000);
  EXPECT_EQ(end.status, exit_write_failed) << end.err;
  EXPECT_NE(end.err.find(rf::blocks), std::string::npos) << end.err;
  EXPECT_FALSE(fs::exists(dir + "/" + rf::summary));
  const CsvColumns ts = CsvColumns::read(dir + "/" + rf::timeseries, CsvShortRow::is_error);
  EXPECT_EQ(ts.rows(), 3u);
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_NE(e.path().filename().string()[0], '.') << "temporary file left";
  // 13.5 kB per file: scenario.yaml (about 11.7 kB) fits, the time series of 40 rows (about
  // 15.5 kB) does not: an append fails.
  fs::remove_all(dir);
  const auto rows = run_with_file_limit({"run", "--quiet", "--out", dir, "--set", "simulation.end_time=0.004"}, 13500);
  EXPECT_EQ(rows.status, exit_write_failed) << rows.err;
  EXPECT_NE(rows.err.find(rf::timeseries), std::string::npos) << rows.err;
  EXPECT_FALSE(fs::exists(dir + "/" + rf::summary));
  EXPECT_NO_THROW(CsvColumns::read(dir + "/" + rf::timeseries, CsvShortRow::is_error));
  // 4 kB: not even scenario.yaml: refused before the run starts, as an unusable folder (exit 2).
  fs::remove_all(dir);
  const auto start = run_with_file_limit(args, 4000);
  EXPECT_EQ(start.status, 2) << start.err;
  EXPECT_NE(start.err.find(rf::scenario), std::string::npos) << start.err;
  fs::remove_all(dir);
}

// An output folder that cannot be a folder: /dev/full, a file, a path below a file.
TEST(Run, AnOutputFolderThatCannotBeWrittenIsRefusedUpFront) {
  test::TempFile file("x");
  for (const std::string& out : {std::string("/dev/full"), file.path(), file.path() + "/run"}) {
    const auto r = test::run_pushbelt("run --quiet --out " + out + " --set simulation.end_time=0.0002");
    EXPECT_EQ(r.status, 2) << out << "\n" << r.err;
    EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  }
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

}  // namespace
}  // namespace pushbelt
