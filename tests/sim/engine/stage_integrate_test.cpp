// The integrator on free bodies: a spinning block keeps its energy and its angular momentum in
// the world (the gyroscopic term is right), a free block and a free ring node move uniformly.
#include <gtest/gtest.h>

#include "sim/engine/stages.hpp"
#include "tests/support/dem_fixture.hpp"

namespace pushbelt {
namespace {

Vec3 world_angular_momentum(const Model& m, const Data& d, int b) {
  return d.block_rot[b] * m.block.principal_inertia.cwiseProduct(d.blocks.omega_body[b]);
}

double rotational_energy(const Model& m, const Data& d, int b) {
  const Vec3& w = d.blocks.omega_body[b];
  return 0.5 * (m.block.principal_inertia.array() * w.array() * w.array()).sum();
}

TEST(Integrator, FreeBlockKeepsEnergyAndAngularMomentumOver1e5Steps) {
  const Model m = test::reference_model();
  Data d = make_data(m);
  test::park_everything(m, d);
  // Spinning about all three principal axes at once: the
  // torque-free precession that a missing or wrong gyroscopic term gets wrong.
  d.blocks.omega_body[0] = Vec3(150.0, 120.0, -200.0);
  d.blocks.vel[0] = Vec3(1.0, -2.0, 0.5);
  const Vec3 L0 = world_angular_momentum(m, d, 0);
  const double E0 = rotational_energy(m, d, 0);
  const Vec3 x0 = d.blocks.pos[0];
  const int steps = 100000;
  for (int k = 0; k < steps; ++k) {
    stage_clear(m, d);
    stage_integrate(m, d);
  }
  const Vec3 L1 = world_angular_momentum(m, d, 0);
  EXPECT_LT((L1 - L0).norm() / L0.norm(), 1e-10) << L0.transpose() << " -> " << L1.transpose();
  EXPECT_NEAR(rotational_energy(m, d, 0) / E0, 1.0, 1e-6);
  // The body really tumbled: the body-frame spin moved well away from its start.
  EXPECT_GT((d.blocks.omega_body[0] - Vec3(150.0, 120.0, -200.0)).norm(), 50.0);
  EXPECT_LT((d.blocks.pos[0] - (x0 + steps * m.opt.dt * Vec3(1.0, -2.0, 0.5))).norm(), 1e-9);
  EXPECT_NEAR(d.blocks.q[0].norm(), 1.0, 1e-12);
}

TEST(Integrator, SpinAboutAPrincipalAxisStaysPut) {
  const Model m = test::reference_model();
  Data d = make_data(m);
  test::park_everything(m, d);
  d.blocks.omega_body[3] = Vec3(0.0, 0.0, 250.0);
  for (int k = 0; k < 20000; ++k) stage_integrate(m, d);
  EXPECT_LT((d.blocks.omega_body[3] - Vec3(0.0, 0.0, 250.0)).norm(), 1e-9);
  // Turned by omega t about that axis.
  const double angle = 250.0 * 20000 * m.opt.dt;
  const Quat expected = Quat(m.block.R_gb).normalized() * Quat(Eigen::AngleAxisd(angle, Vec3::UnitZ()));
  EXPECT_NEAR(std::fabs(d.blocks.q[3].dot(expected)), 1.0, 1e-10);
}

// The ablation switch: without the gyroscopic term I dw/dt is the torque alone, so a free block
// keeps its body-frame spin exactly (where the full integrator above makes it tumble by > 50
// rad/s) and so its rotational energy; its world angular momentum then turns with the body.
TEST(Integrator, WithoutTheGyroscopicTermAFreeBlockKeepsItsBodySpin) {
  const Model m = test::reference_model({{"simulation.disable", "gyroscopic"}});
  ASSERT_FALSE(m.opt.on(Part::gyroscopic));
  Data d = make_data(m);
  test::park_everything(m, d);
  const Vec3 w0(150.0, 120.0, -200.0);
  d.blocks.omega_body[0] = w0;
  const double E0 = rotational_energy(m, d, 0);
  const Vec3 L0 = world_angular_momentum(m, d, 0);
  for (int k = 0; k < 100000; ++k) {
    stage_clear(m, d);
    stage_integrate(m, d);
  }
  EXPECT_LT((d.blocks.omega_body[0] - w0).norm(), 1e-9);
  EXPECT_NEAR(rotational_energy(m, d, 0) / E0, 1.0, 1e-12);
  EXPECT_GT((world_angular_momentum(m, d, 0) - L0).norm(), 0.1 * L0.norm());
  EXPECT_NEAR(d.blocks.q[0].norm(), 1.0, 1e-12);
}

}  // namespace
}  // namespace pushbelt
