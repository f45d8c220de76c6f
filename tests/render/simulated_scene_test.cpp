// Pictures of the simulated belt: the scene carries every block at the pose the simulator gives
// it, with the simulator's field values, and a run directory renders as it was saved.
#include "render/simulated_scene.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "render/fields.hpp"
#include "sim/engine/measurement.hpp"
#include "tests/support/dem_fixture.hpp"
#include "tests/support/process.hpp"

namespace pushbelt {
namespace {

TEST(SimulatedScene, BlocksSitWhereTheSimulatorHasThemWithItsValues) {
  const std::vector<Override> sets{{"belt.rings.layers", "3"}, {"belt.rings.nodes_per_layer", "60"}};
  const Model m = test::reference_model(sets);
  Data d = make_data(m);
  assemble_belt(m, d);
  // Move and turn one block away from the path: the scene must follow the state, not the path.
  d.blocks.pos[17] += Vec3(0.0, 0.0, 0.004);
  d.blocks.q[17] = (d.blocks.q[17] * Quat(Eigen::AngleAxisd(0.3, Vec3::UnitX()))).normalized();
  d.block_rot[17] = d.blocks.q[17].toRotationMatrix();
  d.face[5 * 4].normal_force = 123.0;  // compression of block 5 on block 6
  const Scene scene = build_simulated_scene(load_scenario(std::nullopt, sets), m, d, Field::block_compression, CameraPreset::side);
  ASSERT_EQ(int(scene.blocks.size()), m.block.count);
  ASSERT_EQ(int(scene.rings.size()), m.ring.layer_count());
  const auto records = block_records(m, d);
  for (int b : {0, 5, 17, 200}) {
    EXPECT_LT((scene.blocks[b].position - records[b].rocking_edge).norm(), 1e-12) << b;
    // Its rotation puts the block frame's origin back on the centre of mass.
    EXPECT_LT((scene.blocks[b].position + scene.blocks[b].rotation * m.block.com_geom - d.blocks.pos[b]).norm(), 1e-12) << b;
  }
  EXPECT_DOUBLE_EQ(scene.blocks[5].value, 123.0);
  EXPECT_DOUBLE_EQ(scene.blocks[6].value, 0.0);
  EXPECT_EQ(scene.rings[0].nodes.size(), std::size_t(m.ring.nodes));
}

TEST(SimulatedScene, RunDirectoryRendersAndBrokenOnesAreRefused) {
  const std::string dir = "/tmp/pushbelt_render_rundir_test";
  std::filesystem::remove_all(dir);
  const auto run = test::run_pushbelt("run --quiet --out " + dir +
                                      " --set simulation.end_time=3e-4 --set belt.rings.layers=3 --set belt.rings.nodes_per_layer=60");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto render = test::run_pushbelt("render " + dir + " --out " + dir + "/end.png --field compression --width 320 --height 200");
  EXPECT_EQ(render.status, 0) << render.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/end.png"));
  std::filesystem::remove(dir + "/blocks.csv");
  const auto broken = test::run_pushbelt("render " + dir + " --out " + dir + "/x.png");
  EXPECT_EQ(broken.status, 2);
  EXPECT_NE(broken.err.find("blocks.csv"), std::string::npos) << broken.err;
}

TEST(SimulatedScene, FrameOptionsAreChecked) {
  EXPECT_EQ(test::run_pushbelt("run --out /tmp/pushbelt_frames_x --render-every -2").status, 2);
  EXPECT_EQ(test::run_pushbelt("run --out /tmp/pushbelt_frames_x --video /tmp/x.mp4").status, 2);
  EXPECT_EQ(test::run_pushbelt("run --out /tmp/pushbelt_frames_x --render-every 5 --render-field nonsense --set simulation.end_time=1e-5").status, 2);
}

}  // namespace
}  // namespace pushbelt
