// The restitution of the penalty contact: the closed form against its known limits and against a
// collision integrated through normal_contact itself with a step far below the contact period.
#include "contact/restitution.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "contact/normal_contact.hpp"

namespace pushbelt {
namespace {

// A mass m hits a wall at v0 through normal_contact(k, c), integrated at dt = period / 20000
// until it has left the wall. Returns -v_out / v0.
double simulated_restitution(double zeta) {
  const double m = 0.003, k = 2.5e8, v0 = 0.8;
  const double c = 2.0 * zeta * std::sqrt(k * m);
  const double dt = 2.0 * std::numbers::pi * std::sqrt(m / k) / 20000.0;
  double x = 0.0, v = v0;  // x: penetration, v: its rate
  for (int i = 0; i < 10'000'000; ++i) {
    // Midpoint (RK2) step of m x'' = -F(x, x'): second order, so 20000 steps per period leave
    // the restitution good to far better than the 1e-4 the test asks.
    const double a1 = -normal_contact(k, c, x, v).force / m;
    const double xm = x + 0.5 * dt * v, vm = v + 0.5 * dt * a1;
    const double a2 = -normal_contact(k, c, xm, vm).force / m;
    x += dt * vm;
    v += dt * a2;
    if (x <= 0.0 && v < 0.0) return -v / v0;
  }
  return std::nan("");
}

TEST(Restitution, KnownLimits) {
  EXPECT_DOUBLE_EQ(restitution_of_damping_ratio(0.0), 1.0);
  EXPECT_NEAR(restitution_of_damping_ratio(1.0), std::exp(-2.0), 1e-15);
  // Light damping: the Kelvin-Voigt value exp(-pi zeta) to first order in zeta.
  const double z = 1e-4;
  EXPECT_NEAR(restitution_of_damping_ratio(z), std::exp(-std::numbers::pi * z), 1e-7);
  // Heavy damping: e ~ 1 / (4 zeta^2) (exp(-2 ln(2 zeta)) for acosh(zeta) ~ ln(2 zeta)).
  EXPECT_NEAR(restitution_of_damping_ratio(1e4) * 4e8, 1.0, 1e-3);
}

TEST(Restitution, ContinuousAndFallingThroughCriticalDamping) {
  EXPECT_NEAR(restitution_of_damping_ratio(1.0 - 1e-7), std::exp(-2.0), 1e-6);
  EXPECT_NEAR(restitution_of_damping_ratio(1.0 + 1e-7), std::exp(-2.0), 1e-6);
  double last = 1.0;
  for (double zeta = 0.01; zeta < 5.0; zeta += 0.01) {
    const double e = restitution_of_damping_ratio(zeta);
    EXPECT_LT(e, last) << zeta;
    last = e;
  }
}

TEST(Restitution, MatchesACollisionThroughTheContactLaw) {
  for (double zeta : {0.05, 0.2, 0.5, 0.9, 1.0, 1.3, 2.0}) {
    EXPECT_NEAR(simulated_restitution(zeta), restitution_of_damping_ratio(zeta), 1e-4) << "zeta " << zeta;
  }
}

TEST(Restitution, InverseRecoversTheDampingRatio) {
  EXPECT_EQ(damping_ratio_for_restitution(1.0), 0.0);
  for (double zeta : {0.01, 0.2, 0.7, 1.0, 1.7, 6.0}) {
    const double e = restitution_of_damping_ratio(zeta);
    EXPECT_NEAR(damping_ratio_for_restitution(e), zeta, 1e-9 * (1.0 + zeta)) << zeta;
  }
  EXPECT_THROW(damping_ratio_for_restitution(0.0), std::invalid_argument);
  EXPECT_THROW(damping_ratio_for_restitution(1.5), std::invalid_argument);
  EXPECT_THROW(restitution_of_damping_ratio(-0.1), std::invalid_argument);
}

}  // namespace
}  // namespace pushbelt
