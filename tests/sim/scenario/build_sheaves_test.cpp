// The influence table file of a deformable sheave, read through sim/core's CSV module: a good
// table gives the numbers row by row with their lines; a bad one is refused naming the file, the
// line and the column, and the scenario key that named the file.
#include "sim/scenario/build_model.hpp"

#include <gtest/gtest.h>

#include "sim/core/input_error.hpp"
#include "tests/support/process.hpp"

namespace pushbelt {
namespace {

const std::string key = "variator.primary.sheave.table";

TEST(SheaveTableFile, RowsComeWithTheirNumbersAndLines) {
  const test::TempFile f("# FE export\nload_radius, radius ,angle_deg,deflection\r\n0.05,0.05,0,1e-9\n\n# comment\n0.05,0.07,180,2.5e-9\n",
                         ".csv");
  const SheaveTable t = read_sheave_table(f.path(), key);
  ASSERT_EQ(t.line.size(), 2u);
  EXPECT_EQ(t.line[0], 3);
  EXPECT_EQ(t.line[1], 6);
  EXPECT_EQ(t.radius[1], 0.07);
  EXPECT_EQ(t.angle_deg[1], 180.0);
  EXPECT_EQ(t.deflection[1], 2.5e-9);
  EXPECT_EQ(t.load_radius[0], 0.05);
}

// The message of the InputError reading `text` throws (empty: none thrown).
std::string refusal(const std::string& text) {
  const test::TempFile f(text, ".csv");
  try {
    read_sheave_table(f.path(), key);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(f.path()), std::string::npos) << e.what();
    return e.what();
  }
  return {};
}

TEST(SheaveTableFile, BadFilesAreRefusedNamingFileLineAndColumn) {
  EXPECT_NE(refusal("").find("no header"), std::string::npos);
  const std::string no_angle = refusal("load_radius,radius,deflection\n0.05,0.05,1e-9\n");
  EXPECT_NE(no_angle.find("no column 'angle_deg'"), std::string::npos) << no_angle;
  EXPECT_NE(no_angle.find(key), std::string::npos) << no_angle;
  const std::string bad_cell = refusal("load_radius,radius,angle_deg,deflection\n0.05,0.05,0,1e-9\n0.05,0.05,90,abc\n");
  EXPECT_NE(bad_cell.find(":3:"), std::string::npos) << bad_cell;  // the line
  EXPECT_NE(bad_cell.find("'deflection'"), std::string::npos) << bad_cell;  // the column
  const std::string inf_cell = refusal("load_radius,radius,angle_deg,deflection\n0.05,inf,0,1e-9\n");
  EXPECT_NE(inf_cell.find(":2:"), std::string::npos) << inf_cell;
  EXPECT_NE(inf_cell.find("'radius'"), std::string::npos) << inf_cell;
  const std::string short_row = refusal("load_radius,radius,angle_deg,deflection\n0.05,0.05,0\n");
  EXPECT_NE(short_row.find(":2:"), std::string::npos) << short_row;
  EXPECT_NE(short_row.find("3 cells"), std::string::npos) << short_row;
  EXPECT_NE(refusal("load_radius,radius,angle_deg,deflection,radius\n0.05,0.05,0,1e-9,1\n").find("twice"), std::string::npos);
  // A missing file names the key too.
  try {
    read_sheave_table("/tmp/pushbelt_no_such_table.csv", key);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

// A grid fault pulleys/ finds is named with the table's file, key and line.
TEST(SheaveTableFile, AGridFaultNamesTheFileKeyAndLine) {
  const test::TempFile f("load_radius,radius,angle_deg,deflection\n0.05,0.05,0,1e-9\n0.05,0.5,0,1e-9\n", ".csv");
  try {
    build_model(load_scenario(std::nullopt, {{"variator.primary.sheave.model", "table"}, {key, f.path()}}));
    ADD_FAILURE();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(f.path() + ":3"), std::string::npos) << what;
    EXPECT_NE(what.find(key), std::string::npos) << what;
    EXPECT_NE(what.find("outside the sheave"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace pushbelt
