// The HDF5 layer of results.h5: tables that grow and are cut back read as written, shapes and
// units come back, and a file the disk cannot take is an error naming it, never a silent loss.
#include "sim/core/hdf5_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <numeric>

#include "sim/core/output_file.hpp"

namespace pushbelt {
namespace {

namespace fs = std::filesystem;

std::string fresh(const std::string& name) {
  const std::string path = (fs::temp_directory_path() / ("pushbelt_hdf5_" + name + "_" + std::to_string(::getpid()) + ".h5")).string();
  fs::remove(path);
  return path;
}

TEST(Hdf5File, ATableGrowsByRowsAndIsCutBack) {
  const std::string path = fresh("table");
  {
    H5File f = H5File::create(path);
    H5Table t = f.create_table("/group/inner/values", {2, 3}, H5Type::f64, "m", 4);
    std::vector<double> rows(5 * 6);
    std::iota(rows.begin(), rows.end(), 0.0);
    t.append(rows.data(), 2);
    t.append(rows.data() + 12, 3);
    EXPECT_EQ(t.rows(), 5);
    t.truncate(4);
    EXPECT_EQ(t.rows(), 4);
    H5Table n = f.create_table("/group/count", {}, H5Type::i32, "1", 8);
    n.append(std::vector<int>{7, 8, 9});
    f.close();
  }
  const H5File f = H5File::open(path, false);
  EXPECT_EQ(f.shape("/group/inner/values"), (std::vector<long long>{4, 2, 3}));
  const std::vector<double> back = f.read_doubles("/group/inner/values");
  ASSERT_EQ(back.size(), 24u);
  for (std::size_t i = 0; i < back.size(); ++i) EXPECT_EQ(back[i], double(i));
  EXPECT_EQ(f.read_ints("/group/count"), (std::vector<int>{7, 8, 9}));
  EXPECT_TRUE(f.exists("/group/inner"));
  EXPECT_FALSE(f.exists("/group/missing/deeper"));
  fs::remove(path);
}

TEST(Hdf5File, AReopenedTableGoesOnAfterItsRows) {
  const std::string path = fresh("reopen");
  {
    H5File f = H5File::create(path);
    H5Table t = f.create_table("/x", {}, H5Type::f64, "s", 16);
    t.append(std::vector<double>{1, 2, 3, 4});
    f.close();
  }
  {
    H5File f = H5File::open(path);
    H5Table t = f.open_table("/x");
    EXPECT_EQ(t.rows(), 4);
    t.truncate(2);
    t.append(std::vector<double>{5});
    f.close();
  }
  EXPECT_EQ(H5File::open(path, false).read_doubles("/x"), (std::vector<double>{1, 2, 5}));
  fs::remove(path);
}

TEST(Hdf5File, SinglePrecisionTablesRoundToFloat) {
  const std::string path = fresh("f32");
  {
    H5File f = H5File::create(path);
    H5Table t = f.create_table("/y", {}, H5Type::f32, "N", 16);
    t.append(std::vector<double>{1.0 / 3.0});
    f.close();
  }
  EXPECT_EQ(H5File::open(path, false).read_doubles("/y")[0], double(float(1.0 / 3.0)));
  fs::remove(path);
}

TEST(Hdf5File, AFileInAMissingFolderIsAnErrorNamingIt) {
  const std::string path = "/nonexistent_pushbelt_folder/results.h5";
  try {
    H5File::create(path);
    FAIL() << "no error";
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(Hdf5File, AFileTheDiskCannotTakeIsAnErrorNotALoss) {
  // A file size limit stands in for a full disk: the system refuses the bytes beyond it.
  const std::string path = fresh("full");
  std::signal(SIGXFSZ, SIG_IGN);
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  rlimit small = old;
  small.rlim_cur = 256 * 1024;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  bool refused = false;
  std::string message;
  try {
    H5File f = H5File::create(path);
    H5Table t = f.create_table("/big", {1000}, H5Type::f64, "1", 1);
    // Noise does not compress: 8 MB of it cannot fit in 256 kB.
    std::vector<double> row(1000);
    unsigned state = 12345;
    for (int r = 0; r < 1000; ++r) {
      for (double& x : row) x = double(state = state * 1664525u + 1013904223u);
      t.append(row.data(), 1);
    }
    f.close();
  } catch (const WriteError& e) {
    refused = true;
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  EXPECT_TRUE(refused) << "8 MB went into a file limited to 256 kB without an error";
  EXPECT_NE(message.find(path), std::string::npos) << message;
  fs::remove(path);
}

}  // namespace
}  // namespace pushbelt
