// The output folder of a run: a run never mixes its files with another run's, never writes through
// a symlink, and a run of the same scenario (a rerun, a resumed validation) needs no --force.
#include "sim/run/run_directory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/core/input_error.hpp"
#include "sim/run/run_files.hpp"
#include "tests/support/background.hpp"
#include "tests/support/process.hpp"

namespace pushbelt {
namespace {

namespace fs = std::filesystem;
namespace rf = run_files;

fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("run_directory_" + name);
  fs::remove_all(d);
  return d;
}

void put(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// A finished run of scenario A in the folder.
fs::path run_of(const std::string& name, const std::string& scenario) {
  const fs::path d = fresh(name);
  fs::create_directories(d);
  put(d / rf::scenario, scenario);
  for (const char* f : {rf::timeseries, rf::blocks, rf::rings, rf::wrap, rf::summary}) put(d / f, "old\n");
  return d;
}

TEST(RunDirectory, ANewOrEmptyFolderIsUsed) {
  const fs::path d = fresh("new");
  prepare_run_directory(d.string(), "A\n", false);
  EXPECT_EQ(test::slurp((d / rf::scenario).string()), "A\n");
  fs::remove_all(d);
}

// The same scenario again: no --force, and the old files go, summary.json among them, so a run
// killed later leaves no summary of the earlier run.
TEST(RunDirectory, ARerunOfTheSameScenarioReplacesTheOldFiles) {
  const fs::path d = run_of("same", "A\n");
  put(d / rf::log, "validate's log\n");
  prepare_run_directory(d.string(), "A\n", false);
  for (const char* f : {rf::timeseries, rf::blocks, rf::rings, rf::wrap, rf::summary}) EXPECT_FALSE(fs::exists(d / f)) << f;
  EXPECT_EQ(test::slurp((d / rf::log).string()), "validate's log\n");  // not the run's to remove
  fs::remove_all(d);
}

TEST(RunDirectory, AnotherScenariosRunIsRefusedUnlessForced) {
  const fs::path d = run_of("other", "A\n");
  try {
    prepare_run_directory(d.string(), "B\n", false);
    FAIL() << "another scenario's run was overwritten";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--out");
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::slurp((d / rf::summary).string()), "old\n");  // nothing touched
  put(d / "notes.txt", "mine\n");
  prepare_run_directory(d.string(), "B\n", true);
  EXPECT_FALSE(fs::exists(d / rf::summary));
  EXPECT_EQ(test::slurp((d / rf::scenario).string()), "B\n");
  EXPECT_EQ(test::slurp((d / "notes.txt").string()), "mine\n");  // not a run file: left alone
  fs::remove_all(d);
}

TEST(RunDirectory, AFolderOfOtherFilesIsRefused) {
  const fs::path d = fresh("foreign");
  fs::create_directories(d);
  put(d / "thesis.tex", "x");
  EXPECT_THROW(prepare_run_directory(d.string(), "A\n", false), InputError);
  fs::remove_all(d);
}

// A symlinked summary.json (or scenario.yaml) is removed as a link; its target stays untouched.
TEST(RunDirectory, SymlinksAreNeverFollowed) {
  const fs::path d = run_of("symlink", "A\n");
  const fs::path victim = fresh("symlink_victim");
  put(victim, "precious\n");
  fs::remove(d / rf::summary);
  fs::create_symlink(victim, d / rf::summary);
  prepare_run_directory(d.string(), "A\n", false);
  EXPECT_FALSE(fs::exists(fs::symlink_status(d / rf::summary)));
  EXPECT_EQ(test::slurp(victim.string()), "precious\n");
  // A scenario.yaml that is a link to the same text is not taken for a run of the scenario.
  fs::remove(d / rf::scenario);
  put(victim, "A\n");
  fs::create_symlink(victim, d / rf::scenario);
  put(d / rf::timeseries, "x");
  EXPECT_THROW(prepare_run_directory(d.string(), "A\n", false), InputError);
  prepare_run_directory(d.string(), "A\n", true);
  EXPECT_FALSE(fs::is_symlink(d / rf::scenario));
  EXPECT_EQ(test::slurp(victim.string()), "A\n");
  fs::remove_all(d);
  fs::remove(victim);
}

// Where a run file belongs a directory stands, or the folder is a device: refused before the run.
TEST(RunDirectory, AFolderThatCannotTakeTheFilesIsRefused) {
  const fs::path d = fresh("blocked");
  fs::create_directories(d / rf::summary);
  EXPECT_THROW(prepare_run_directory(d.string(), "A\n", true), InputError);
  EXPECT_THROW(prepare_run_directory("/dev/full", "A\n", true), InputError);
  EXPECT_THROW(prepare_run_directory("/dev/full/run", "A\n", true), InputError);
  fs::remove_all(d);
}

// The binary: a run killed (SIGKILL, no chance to clean up) while rerunning a finished run of the
// same scenario leaves no summary.json, so nothing presents the old run as the new one.
TEST(RunDirectory, AKilledRerunLeavesNoOldSummary) {
  const std::string dir = fresh("killed").string();
  const std::string set = "--set simulation.end_time=1";
  // A finished run of the scenario, its summary marked.
  const auto yaml = test::run_pushbelt("scenario " + set);
  ASSERT_EQ(yaml.status, 0) << yaml.err;
  fs::create_directories(dir);
  put(fs::path(dir) / rf::scenario, yaml.out);
  put(fs::path(dir) / rf::summary, "{\"status\": \"steady\", \"old\": true}\n");
  test::Background again({"run", "--quiet", "--out", dir, "--set", "simulation.end_time=1"}, dir + ".log");
  ASSERT_TRUE(test::wait_for_rows(dir + "/" + rf::timeseries, 1, 60)) << test::slurp(dir + ".log");
  again.signal(SIGKILL);
  EXPECT_EQ(again.wait(30), 128 + SIGKILL);
  EXPECT_FALSE(fs::exists(dir + "/" + rf::summary)) << test::slurp(dir + "/" + rf::summary);
  // Another scenario into the folder needs --force; with it the run goes.
  const auto other = test::run_pushbelt("run --quiet --out " + dir + " --set simulation.end_time=0.0002");
  EXPECT_EQ(other.status, 2) << other.err;
  EXPECT_NE(other.err.find("--force"), std::string::npos) << other.err;
  const auto forced = test::run_pushbelt("run --quiet --force --out " + dir + " --set simulation.end_time=0.0002");
  EXPECT_EQ(forced.status, 0) << forced.err;
  const auto rerun = test::run_pushbelt("run --quiet --out " + dir + " --set simulation.end_time=0.0002");
  EXPECT_EQ(rerun.status, 0) << rerun.err;  // the same scenario again: no --force needed
  fs::remove_all(dir);
  fs::remove(dir + ".log");
}

}  // namespace
}  // namespace pushbelt
