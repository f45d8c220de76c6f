// A crowned flank on the element level (belt.block.contact: mesh): with the flanks an arc over
// their height, the sheaves press each block's flank about the crown's top, where a flat flank
// spreads its pressure over the whole height. Measured over every block in the grooves of the
// loaded reference belt, with the same eight contact levels per flank for both blocks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "belt/block_pieces.hpp"
#include "contact/mesh_io.hpp"
#include "tests/support/dem_fixture.hpp"

namespace pushbelt {
namespace {

struct FlankPressure {
  double centre = 0;  // height of the flanks' centre of pressure (geometry y) [m]
  double spread = 0;  // standard deviation of the force over the height [m]
  double total = 0;   // sum of the normal forces [N]
};

FlankPressure flank_pressure(const Model& m, const Data& d) {
  const std::size_t np = m.block.flank_points.size();
  double f = 0, fy = 0, fyy = 0;
  for (int b = 0; b < m.block.count; ++b) {
    for (std::size_t j = 0; j < np; ++j) {
      const double n = d.flank[std::size_t(b) * np + j].normal_force;
      const double y = (m.block.R_gb * m.block.flank_points[j] + m.block.com_geom).y();
      f += n;
      fy += n * y;
      fyy += n * y * y;
    }
  }
  const double c = fy / f;
  return {c, std::sqrt(std::max(0.0, fyy / f - c * c)), f};
}

TEST(CrownedFlank, PressesTheFlankAboutTheCrownsTop) {
  const std::string mid_mesh = std::string(PUSHBELT_SOURCE_DIR) + "/assets/meshes/block_p811_crowned_flank.obj";
  const Model flat = test::reference_model({{"belt.block.contact", "mesh"}, {"belt.block.rocking_edge_radius", "0"}, {"contact.flank_points", "8"}});
  const BlockGeometry& g = flat.block.geom;
  // The asset's crown tops the flank's middle; a second one, written here, its upper quarter.
  const double y0 = g.bottom_y(), y1 = g.saddle_height;
  BlockPieceShape high;
  high.flank_crown_radius = 0.5;
  high.flank_crown_height = y0 + 0.75 * (y1 - y0);
  const std::string high_mesh = testing::TempDir() + "/pushbelt_crown_high.obj";
  write_named_obj(reference_block_pieces(g, high), high_mesh);
  const FlankPressure a = flank_pressure(flat, scenes::loaded_belt(flat, 3000));
  struct Crown {
    std::string mesh;
    double top;
  };
  for (const Crown& c : {Crown{mid_mesh, 0.5 * (y0 + y1)}, Crown{high_mesh, high.flank_crown_height}}) {
    const Model crowned = test::reference_model({{"belt.block.contact", "mesh"}, {"belt.block.rocking_edge_radius", "0"}, {"belt.block.mesh", c.mesh}, {"contact.flank_points", "8"}});
    const FlankPressure b = flank_pressure(crowned, scenes::loaded_belt(crowned, 3000));
    std::printf("flank pressure: flat centre %.3f mm spread %.3f mm (%.0f N); crowned at %.3f mm: centre %.3f mm spread %.3f mm (%.0f N)\n",
                a.centre * 1e3, a.spread * 1e3, a.total, c.top * 1e3, b.centre * 1e3, b.spread * 1e3, b.total);
    ASSERT_GT(a.total, 0);
    ASSERT_GT(b.total, 0);
    // The same clamping carried either way (the blocks' radial balance), to the friction's share.
    EXPECT_NEAR(b.total, a.total, 0.1 * a.total);
    // Moved towards the crown's top, at least half the way, and gathered about it.
    EXPECT_LT(std::fabs(b.centre - c.top), 0.5 * std::fabs(a.centre - c.top) + 0.05e-3);
    EXPECT_LT(b.spread, 0.6 * a.spread);
  }
  std::remove(high_mesh.c_str());
}

}  // namespace
}  // namespace pushbelt
