// Output files are whole or absent: the atomic write replaces a file (or a symlink, never writing
// through it) and leaves nothing behind when it fails; an appended file keeps only whole pieces.
#include "sim/core/output_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pushbelt {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(OutputFile, AtomicWriteReplacesTheFileAndLeavesNoTemporary) {
  const fs::path d = fresh_dir("output_file_replace");
  atomic_write_file((d / "a.txt").string(), "first\n");
  atomic_write_file((d / "a.txt").string(), "second\n");
  EXPECT_EQ(slurp(d / "a.txt"), "second\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
  fs::remove_all(d);
}

// A symlink at the target is replaced by the file; the file it pointed to is untouched.
TEST(OutputFile, AtomicWriteNeverWritesThroughASymlink) {
  const fs::path d = fresh_dir("output_file_symlink");
  std::ofstream(d / "victim.txt") << "keep me";
  fs::create_symlink(d / "victim.txt", d / "summary.json");
  atomic_write_file((d / "summary.json").string(), "{}\n");
  EXPECT_EQ(slurp(d / "victim.txt"), "keep me");
  EXPECT_FALSE(fs::is_symlink(d / "summary.json"));
  EXPECT_EQ(slurp(d / "summary.json"), "{}\n");
  fs::remove_all(d);
}

// Failures name the file: a directory in the way, a device in the way (/dev/full is never
// replaced), a folder that does not exist.
TEST(OutputFile, AtomicWriteFailuresNameTheFile) {
  const fs::path d = fresh_dir("output_file_fail");
  fs::create_directories(d / "summary.json");
  try {
    atomic_write_file((d / "summary.json").string(), "x");
    FAIL() << "wrote over a directory";
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find("summary.json"), std::string::npos) << e.what();
  }
  EXPECT_THROW(atomic_write_file("/dev/full", "x"), WriteError);
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  EXPECT_THROW(atomic_write_file("/dev/full/x.txt", "x"), WriteError);
  EXPECT_THROW(atomic_write_file((d / "missing" / "x.txt").string(), "x"), WriteError);
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);  // only the directory
  fs::remove_all(d);
}

// A full disk, simulated by a file-size limit (root ignores permissions, not limits): the piece
// that does not fit is cut off again, the file keeps its whole pieces, and the error names it.
TEST(OutputFile, AppendKeepsOnlyWholePiecesWhenTheDiskIsFull) {
  const fs::path d = fresh_dir("output_file_full");
  const std::string path = (d / "timeseries.csv").string();
  std::signal(SIGXFSZ, SIG_IGN);
  rlimit old {};
  getrlimit(RLIMIT_FSIZE, &old);
  AppendFile f;
  f.open(path);
  const std::string row(100, 'x');
  rlimit small = old;
  small.rlim_cur = 250;  // two rows and a half
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  f.append(row);
  f.append(row);
  std::string what;
  try {
    f.append(row);
  } catch (const WriteError& e) {
    what = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  EXPECT_NE(what.find("timeseries.csv"), std::string::npos) << what;
  f.close();
  EXPECT_EQ(fs::file_size(path), 200u);
  fs::remove_all(d);
}

TEST(OutputFile, AppendReplacesASymlinkInsteadOfFollowingIt) {
  const fs::path d = fresh_dir("output_file_append_symlink");
  std::ofstream(d / "victim.txt") << "keep me";
  fs::create_symlink(d / "victim.txt", d / "timeseries.csv");
  AppendFile f;
  f.open((d / "timeseries.csv").string());
  f.append("row\n");
  f.close();
  EXPECT_EQ(slurp(d / "victim.txt"), "keep me");
  EXPECT_EQ(slurp(d / "timeseries.csv"), "row\n");
  fs::remove_all(d);
}

}  // namespace
}  // namespace pushbelt
