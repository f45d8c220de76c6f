// The one CSV module: tables written without non-finite numbers, read back by column with errors
// that name the file, the line and the column, and no reader that can be made to grow without
// bound by a device, a FIFO or a huge file.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "sim/core/csv.hpp"
#include "sim/core/input_error.hpp"

namespace pushbelt {
namespace {

std::string what_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CsvTable, WritesTenDigitsAndRefusesNonFiniteNumbers) {
  CsvTable t({"name", "value"});
  t.add({std::string("pi"), 3.14159265358979});
  EXPECT_EQ(t.text(), "name,value\npi,3.141592654\n");
  EXPECT_THROW(t.add({std::string("x"), std::numeric_limits<double>::quiet_NaN()}), std::runtime_error);
  EXPECT_THROW(t.add({std::string("x"), std::numeric_limits<double>::infinity()}), std::runtime_error);
  EXPECT_THROW(t.add({1.0}), std::logic_error);
  EXPECT_EQ(t.rows(), 1u);
}

TEST(CsvColumns, ReadsColumnsByNameSkippingCommentsAndBlanks) {
  const CsvColumns c = CsvColumns::parse("# a comment\n\na, b\r\n1, x\r\n\n2.5e-3,y\n", "t.csv");
  ASSERT_EQ(c.rows(), 2u);
  EXPECT_EQ(c.header(), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(c.numbers("a"), (std::vector<double>{1.0, 2.5e-3}));
  EXPECT_EQ(c.text("b"), (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(c.line_of(1), 6);
}

TEST(CsvColumns, ErrorsNameTheFileTheLineAndTheColumn) {
  const CsvColumns c = CsvColumns::parse("a,b\n1,2\n3,oops\n", "table.csv");
  const std::string bad_number = what_of([&] { c.numbers("b"); });
  EXPECT_NE(bad_number.find("table.csv:3"), std::string::npos) << bad_number;
  EXPECT_NE(bad_number.find("'b'"), std::string::npos) << bad_number;
  EXPECT_NE(what_of([&] { c.text("missing"); }).find("no column 'missing'"), std::string::npos);
  EXPECT_NE(what_of([] { CsvColumns::parse("", "empty.csv"); }).find("empty.csv: no header row"), std::string::npos);
  // inf parses as a number but is not a finite one.
  const CsvColumns inf = CsvColumns::parse("a\ninf\n", "inf.csv");
  EXPECT_TRUE(std::isinf(inf.numbers("a")[0]));
  EXPECT_THROW(inf.finite_numbers("a"), InputError);
}

TEST(CsvColumns, AShortRowEndsARunFileButIsAnErrorInATable) {
  const std::string text = "a,b\n1,2\n3\n";  // a run killed while writing its last row
  EXPECT_EQ(CsvColumns::parse(text, "run.csv").rows(), 1u);
  const std::string why = what_of([&] { CsvColumns::parse(text, "table.csv", CsvShortRow::is_error); });
  EXPECT_NE(why.find("table.csv:3"), std::string::npos) << why;
}

TEST(ReadTextFile, RefusesDevicesDirectoriesFifosAndHugeFiles) {
  EXPECT_NE(what_of([] { read_text_file("/dev/zero"); }).find("not a regular file"), std::string::npos);
  EXPECT_NE(what_of([] { read_text_file("/dev/urandom", 1 << 20, "variator.primary.sheave.table"); })
                .find("variator.primary.sheave.table"),
            std::string::npos);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("pushbelt_csv_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  EXPECT_NE(what_of([&] { read_text_file(dir.string()); }).find("a directory"), std::string::npos);
  const std::string fifo = (dir / "fifo").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(what_of([&] { read_text_file(fifo); }).find("a FIFO"), std::string::npos);  // and does not block
  const std::string big = (dir / "big.csv").string();
  std::ofstream(big) << std::string(2000, 'x');
  EXPECT_NE(what_of([&] { read_text_file(big, 1000); }).find("larger than the limit"), std::string::npos);
  EXPECT_EQ(read_text_file(big, 2000).size(), 2000u);
  EXPECT_NE(what_of([&] { read_text_file((dir / "none").string()); }).find("missing"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pushbelt
