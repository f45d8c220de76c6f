// Dynamic slip model (thesis 3.2) and its stability (5.7-5.9): stationary points are equilibria
// with the right torque and power balance, the numerical Jacobian matches the closed-form
// eigenvalue, the sign of the eigenvalue follows the traction slope, the controller bound holds.
#include "pulleys/slip_dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/scenario/scenario.hpp"

namespace pushbelt {
namespace {

SlipDynamicsParams params(double shift_gain = 0.0) {
  SlipDynamicsParams p;
  p.dims = load_scenario(std::nullopt).variator_dims();
  p.primary_inertia = 0.25;
  p.secondary_inertia = 0.35;
  p.shift_gain = shift_gain;
  p.traction = TractionCurve({0.01, 0.025}, {5.0, 1.6, -0.5});
  // Psi rising with tau and rg, like the belt models; capacity 8 mm per unit force.
  p.balance = {[](double tau, double rg) { return rg * (1.0 + 0.3 * tau); }, [](double, int) { return 0.008; }};
  return p;
}

TEST(SlipDynamics, StationaryPointIsAnEquilibrium) {
  const SlipDynamicsParams p = params(6e-3);
  for (double nu : {0.004, 0.018, 0.04}) {
    const StationaryPoint s = stationary_point_at_slip(p, nu, 150.0, 1.8, 20000.0);
    const SlipState dx = slip_dynamics_rate(p, s.x0, s.u0, s.w0);
    EXPECT_NEAR(dx.norm(), 0.0, 1e-12) << nu;
    // 3.23 corrected: Td = Ts = Tp / rg, so the output power is the input power less the slip loss.
    const double ws = (1.0 - nu) * 1.8 * 150.0;
    EXPECT_NEAR(s.w0[1] * ws, s.w0[0] * 150.0 * (1.0 - nu), 1e-9 * s.w0[0] * 150.0);
    EXPECT_NEAR(s.u0[0], clamping_ratio_at(p, nu, 1.8, s.u0[0], s.u0[1]) * s.u0[1], 1e-9 * s.u0[0]);  // 3.24
  }
}

TEST(SlipDynamics, StationaryPointFromTorqueInvertsTheTractionCurve) {
  const SlipDynamicsParams p = params();
  const StationaryPoint a = stationary_point_at_slip(p, 0.013, 120.0, 0.6, 15000.0);
  const std::optional<StationaryPoint> b = stationary_point_at_torque(p, a.w0[0], 120.0, 0.6, 15000.0);
  ASSERT_TRUE(b.has_value());
  EXPECT_NEAR(b->x0[1], 0.013, 1e-12);
  std::string why;
  EXPECT_FALSE(stationary_point_at_torque(p, 1e4, 120.0, 0.6, 15000.0, &why).has_value());
  EXPECT_NE(why.find("exceeds"), std::string::npos);
}

TEST(SlipDynamics, JacobianMatchesTheClosedFormEigenvalue) {
  // Ratio frozen (quasi-static, 5.7): A0 = [[0, a, .], [0, lambda, .], [0, 0, 0]].
  const SlipDynamicsParams p = params();
  for (double rg : {0.45, 1.0, 2.25}) {
    for (double nu : {0.005, 0.017, 0.035}) {
      const StationaryPoint s = stationary_point_at_slip(p, nu, 200.0, rg, 20000.0);
      const Eigen::Matrix3d A = linearise(p, s).A;
      const double lambda = quasi_static_slip_eigenvalue(p, s);
      EXPECT_NEAR(A(1, 1), lambda, 1e-6 * std::fabs(lambda)) << "rg " << rg << " nu " << nu;
      EXPECT_NEAR(A(0, 0), 0.0, 1e-6 * std::fabs(lambda));
      EXPECT_NEAR(A(1, 0), 0.0, 1e-6 * std::fabs(lambda));
      // The thesis's form: Jt0 = (rg/Je + 1/(Js rg))^-1, nu0 << 1.
      const double Rs = belt_path_for_ratio(p.dims, rg).Rs;
      const double Jt = 1.0 / (rg / p.primary_inertia + 1.0 / (p.secondary_inertia * rg));
      const double thesis = -2.0 * Rs * s.F0 * s.M_nu / (Jt * std::cos(p.dims.wedge_angle) * 200.0);
      EXPECT_NEAR(lambda, thesis, 1.01 * nu * std::fabs(thesis));
      bool found = false;
      for (const auto& e : eigenvalues(A)) found = found || std::abs(e - std::complex<double>(lambda, 0)) < 1e-6 * std::fabs(lambda);
      EXPECT_TRUE(found);
    }
  }
}

TEST(SlipDynamics, StableInMicroSlipUnstableInMacroSlip) {
  // 5.7: the eigenvalue has the opposite sign of the traction slope M_nu.
  const SlipDynamicsParams p = params();
  for (double nu : {0.003, 0.02, 0.03, 0.05}) {
    const StationaryPoint s = stationary_point_at_slip(p, nu, 150.0, 1.0, 20000.0);
    const double lambda = linearise(p, s).A(1, 1);
    EXPECT_EQ(lambda < 0, s.M_nu > 0) << nu;
  }
}

TEST(SlipDynamics, ProportionalControlStabilisesMacroSlipAboveTheBound) {
  // 5.8-5.9: lambda(K) is linear in K and crosses zero at K = -F0 M_nu / mu0.
  const SlipDynamicsParams p = params();
  const StationaryPoint s = stationary_point_at_slip(p, 0.04, 150.0, 1.0, 20000.0);
  ASSERT_LT(s.M_nu, 0.0);
  const double K = minimum_stabilising_gain(s);
  EXPECT_NEAR(controlled_slip_eigenvalue(p, s, K), 0.0, 1e-9);
  EXPECT_GT(controlled_slip_eigenvalue(p, s, 0.5 * K), 0.0);
  EXPECT_LT(controlled_slip_eigenvalue(p, s, 2.0 * K), 0.0);
  EXPECT_DOUBLE_EQ(controlled_slip_eigenvalue(p, s, 0.0), quasi_static_slip_eigenvalue(p, s));
  // A controller F = F0 + K dnu changes the torque slope by mu0 K: the same as the Jacobian of the
  // model with the smaller clamping force moved with the slip.
  const double h = 1e-8;
  StationaryPoint up = s, down = s;
  up.x0[1] += h;
  down.x0[1] -= h;
  up.u0 *= (s.F0 + K * h) / s.F0;
  down.u0 *= (s.F0 - K * h) / s.F0;
  const double slope = (slip_dynamics_rate(p, up.x0, up.u0, s.w0)[1] - slip_dynamics_rate(p, down.x0, down.u0, s.w0)[1]) / (2 * h);
  EXPECT_NEAR(slope, 0.0, 1e-4 * std::fabs(quasi_static_slip_eigenvalue(p, s)));
  EXPECT_EQ(minimum_stabilising_gain(stationary_point_at_slip(p, 0.005, 150.0, 1.0, 20000.0)), 0.0);
}

}  // namespace
}  // namespace pushbelt
