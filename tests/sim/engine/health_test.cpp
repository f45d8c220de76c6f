// The health check names what went wrong: the body, the quantity and the keys to look at; a
// healthy belt passes.
#include "sim/engine/health.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/engine/belt_assembly.hpp"
#include "tests/support/scenes.hpp"

namespace pushbelt {
namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(Health, NamesTheBodyAndQuantityThatIsNotFinite) {
  const Model m = scenes::reference_model();
  Data healthy = make_data(m);
  assemble_belt(m, healthy);
  EXPECT_EQ(check_health(m, healthy), "");
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();

  Data d = healthy;
  d.blocks.vel[7].x() = nan;
  EXPECT_TRUE(has(check_health(m, d), "block 7: position or velocity")) << check_health(m, d);

  d = healthy;
  d.rings.pos[std::size_t(2) * m.ring.nodes + 5].y() = inf;
  EXPECT_TRUE(has(check_health(m, d), "ring layer 2 node 5")) << check_health(m, d);

  d = healthy;
  d.pulley[secondary].drive_torque = inf;
  const std::string pulley = check_health(m, d);
  EXPECT_TRUE(has(pulley, "secondary pulley")) << pulley;
  EXPECT_TRUE(has(pulley, "variator.secondary.shaft_inertia")) << pulley;

  d = healthy;
  d.energy.input_work = nan;
  EXPECT_TRUE(has(check_health(m, d), "work")) << check_health(m, d);
}

// A penetration deeper than a tenth of a block thickness is no contact a penalty can mean.
TEST(Health, NamesAPenetrationBeyondWhatTheContactMeans) {
  const Model m = scenes::reference_model();
  Data d = make_data(m);
  assemble_belt(m, d);
  ASSERT_FALSE(d.flank.empty());
  d.flank[3].penetration = 0.2 * m.block.geom.thickness;
  const std::string why = check_health(m, d);
  EXPECT_TRUE(has(why, "flank penetration")) << why;
  EXPECT_TRUE(has(why, "block " + std::to_string(3 / int(m.block.flank_points.size())))) << why;
}

}  // namespace
}  // namespace pushbelt
