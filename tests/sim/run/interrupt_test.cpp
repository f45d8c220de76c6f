// Ctrl-C and kill: a run that gets SIGINT or SIGTERM finishes its step, keeps its complete rows,
// writes summary.json with status interrupted, and exits 130 or 143 (128 + the signal).
#include "sim/run/interrupt.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "sim/core/csv.hpp"
#include "sim/run/run_files.hpp"
#include "tests/support/background.hpp"
#include "tests/support/process.hpp"

namespace pushbelt {
namespace {

namespace fs = std::filesystem;
namespace rf = run_files;

void interrupt_a_run(int signal, int expected_exit) {
  const std::string dir = "/tmp/pushbelt_interrupt_test_" + std::to_string(signal);
  fs::remove_all(dir);
  test::Background run({"run", "--quiet", "--out", dir, "--set", "simulation.end_time=1"}, dir + ".log");
  ASSERT_TRUE(test::wait_for_rows(dir + "/" + rf::timeseries, 2, 60)) << test::slurp(dir + ".log");
  run.signal(signal);
  EXPECT_EQ(run.wait(60), expected_exit) << test::slurp(dir + ".log");
  const std::string summary = test::slurp(dir + "/" + rf::summary);
  EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"interrupted_by_signal\": " + std::to_string(signal)), std::string::npos) << summary;
  // Whole rows only, at least the two seen before the signal, and far fewer than a full run's.
  const CsvColumns ts = CsvColumns::read(dir + "/" + rf::timeseries, CsvShortRow::is_error);
  EXPECT_GE(ts.rows(), 2u);
  EXPECT_LT(ts.rows(), 1000u);
  for (const char* f : {rf::blocks, rf::rings, rf::wrap}) EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  // And the state to go on from (run --resume), named in the diagnosis.
  EXPECT_TRUE(fs::is_regular_file(dir + "/" + rf::checkpoint));
  EXPECT_NE(summary.find("--resume"), std::string::npos) << summary;
  fs::remove_all(dir);
  fs::remove(dir + ".log");
}

TEST(Interrupt, SigintEndsTheRunWithItsFilesAndExit130) { interrupt_a_run(SIGINT, 130); }
TEST(Interrupt, SigtermEndsTheRunWithItsFilesAndExit143) { interrupt_a_run(SIGTERM, 143); }

// The flag itself: 0 until a signal, then its number; the first signal is kept.
TEST(Interrupt, TheFlagKeepsTheFirstSignal) {
  const InterruptFlag flag;
  EXPECT_EQ(*flag.flag(), 0);
  raise(SIGTERM);
  raise(SIGINT);
  EXPECT_EQ(*flag.flag(), SIGTERM);
  EXPECT_EQ(interrupted_exit_status(SIGINT), 130);
}

}  // namespace
}  // namespace pushbelt
