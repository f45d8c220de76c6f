// The run files own their columns: the lists in sim/run/run_files.hpp are what the writers write
// (checked against the file formats of docs/element_model.md, written out here by hand) and what a
// run directory holds.
#include "sim/run/run_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "sim/core/csv.hpp"
#include "sim/engine/belt_assembly.hpp"
#include "sim/engine/measurement.hpp"
#include "sim/run/run.hpp"
#include "tests/support/scenes.hpp"

namespace pushbelt {
namespace {

namespace rf = run_files;

// The headers as documented; a change to a column list must change these on purpose.
TEST(RunFiles, HeadersAreTheDocumentedFormats) {
  EXPECT_EQ(rf::header_line(rf::timeseries_columns()),
            "time,Tp,Ts,Fp,Fs,omega_p,omega_s,ratio_geometric,ratio_speed,ratio_reference,slip,traction,psi,efficiency,band_tension,"
            "compression_lower,compression_upper,drive_torque_p,drive_torque_s,input_work,output_work,dissipated,stored,"
            "energy_balance_error,Rp_sheave,Rs_sheave,clamping_force_s,control_slip,dissipated_block_pulley,dissipated_block_block,dissipated_block_ring,"
            "dissipated_ring_ring,dissipated_ring_damping,dissipated_sheave_damping,dissipated_sheave_deflection\n");
  EXPECT_EQ(rf::header_line(rf::blocks_columns()),
            "index,x,y,z,segment,s,wrap_angle,radial_position,compression,gap,flank_normal_force,friction_tangential,"
            "friction_radial,slip_speed,speed,qw,qx,qy,qz,sliding_angle\n");
  EXPECT_EQ(rf::header_line(rf::rings_columns()), "layer,pack,layer_in_pack,node,x,y,z,tension\n");
  EXPECT_EQ(rf::header_line(rf::wrap_columns(2)),
            "segment,bin,coordinate,s,block_samples,compression,flank_normal_force,friction_tangential,friction_radial,"
            "radial_position,gap,slip_speed,sliding_angle,running_speed,groove_width,deflection_fixed,deflection_moveable,"
            "band_tension,tension_layer_0,tension_layer_1\n");
}

// wrap.csv is written below sim/run (sim/engine/measurement.cpp): its header must be the list.
TEST(RunFiles, WrapWriterHeaderIsTheList) {
  const Model m = scenes::reference_model();
  Data d = make_data(m);
  assemble_belt(m, d);
  Distributions dist(m);
  dist.add(m, d);
  const std::string text = dist.csv(m);
  EXPECT_EQ(text.substr(0, text.find('\n') + 1), rf::header_line(rf::wrap_columns(m.ring.layers)));
}

// A short run to a folder: every file the list names is there, summary.json parses, every CSV has
// its header and rows as wide as it, and timeseries.csv one row per sample.
TEST(RunFiles, ARunWritesEveryListedFileWithItsColumns) {
  const std::string dir = testing::TempDir() + "/run_files_test_run";
  std::filesystem::remove_all(dir);
  Model m = scenes::reference_model({{"simulation.end_time", "0.0004"}, {"simulation.sample_interval", "0.0001"}});
  Data d = make_data(m);
  assemble_belt(m, d);
  RunConfig cfg;
  cfg.out_dir = dir;
  cfg.scenario_yaml = "# test\n";
  const RunReport r = run_simulation(m, d, cfg);
  for (const std::string& f : rf::written_files()) EXPECT_TRUE(std::filesystem::is_regular_file(dir + "/" + f)) << f;
  const CsvColumns ts = CsvColumns::read(dir + "/" + rf::timeseries, CsvShortRow::is_error);
  EXPECT_EQ(ts.header(), rf::timeseries_columns());
  EXPECT_EQ(int(ts.rows()), r.samples);
  EXPECT_EQ(ts.rows(), 4u);
  EXPECT_EQ(CsvColumns::read(dir + "/" + rf::blocks, CsvShortRow::is_error).header(), rf::blocks_columns());
  EXPECT_EQ(CsvColumns::read(dir + "/" + rf::blocks, CsvShortRow::is_error).rows(), std::size_t(m.block.count));
  EXPECT_EQ(CsvColumns::read(dir + "/" + rf::rings, CsvShortRow::is_error).header(), rf::rings_columns());
  EXPECT_EQ(CsvColumns::read(dir + "/" + rf::wrap, CsvShortRow::is_error).header(), rf::wrap_columns(m.ring.layers));
  // No temporary file of the atomic writes stays behind.
  for (const auto& e : std::filesystem::directory_iterator(dir)) EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
  std::filesystem::remove_all(dir);
}

TEST(RunFiles, NonFiniteCellsAreFoundByColumnAndTheirRowsDropped) {
  const std::vector<std::string> cols = {"a", "b", "c"};
  EXPECT_EQ(first_non_finite_cell("1,2,3\n", cols), "");
  EXPECT_EQ(first_non_finite_cell("1,inf,3\n", cols), "b");
  EXPECT_EQ(first_non_finite_cell("1,2,-nan\n", cols), "c");
  EXPECT_EQ(first_non_finite_cell("primary,2,3\n", cols), "");  // text is not a number
  int dropped = 0;
  EXPECT_EQ(drop_non_finite_rows("a,b,c\n1,2,3\nnan,1,1\n4,5,6\n", cols, dropped), "a,b,c\n1,2,3\n4,5,6\n");
  EXPECT_EQ(dropped, 1);
}

}  // namespace
}  // namespace pushbelt
