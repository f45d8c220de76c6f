// Efficiency model of thesis 4 and the safety clamping of 5.2 against their definitions: eta from
// the power balance (4.1-4.4) round-trips with the torque loss of 4.6, the pump power is linear in
// pressure and speed, and the safety clamping forces carry exactly the torque margin asked for.
#include "pulleys/efficiency_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace pushbelt {
namespace {

TEST(Efficiency, EtaIsOutputOverInputPower) {
  // (4.1)-(4.3): Ts = Tp/rg - Tloss, ws = (1 - nu) rg wp.
  for (double rg : {0.45, 1.0, 2.25}) {
    const double Tp = 120, Tloss = 1.7, nu = 0.012, wp = 225;
    const double Ts = Tp / rg - Tloss, ws = (1 - nu) * rg * wp;
    EXPECT_NEAR(variator_efficiency(rg, Tp, Tloss, nu), Ts * ws / (Tp * wp), 1e-15);
    const EfficiencyPoint e = efficiency_point(rg, Tp, nu, wp, Tloss, 500.0);
    EXPECT_NEAR(e.Ts, Ts, 1e-12);
    EXPECT_NEAR(e.eta_system, Ts * ws / (Tp * wp + 500.0), 1e-15);
    EXPECT_LT(e.eta, 1.0 - nu);  // never above the slip line (fig 4.6)
  }
}

TEST(Efficiency, TorqueLossRoundTripsWithEta) {
  // 4.6 inverts 4.4 for every ratio, torque and slip.
  for (double rg : {0.43, 1.0, 2.25}) {
    for (double nu : {0.0, 0.01, 0.05}) {
      const double Tloss = torque_loss_from_efficiency(rg, 80.0, variator_efficiency(rg, 80.0, 2.3, nu), nu);
      EXPECT_NEAR(Tloss, 2.3, 1e-12);
    }
  }
  EXPECT_NEAR(torque_loss({1.0, 5e-5, 0.002}, 20000, 100), 1.0 + 1.0 + 0.2, 1e-15);
}

TEST(Efficiency, PumpPowerIsFlowTimesPressurePlusFriction) {
  const PumpParams p{2.5e-6, 0.5, 1.0};
  EXPECT_NEAR(pump_power(p, 100, 2e6), 100 * (2.5e-6 * 2e6 + 0.5), 1e-9);
  EXPECT_NEAR(pump_power(p, 200, 2e6), 2 * pump_power(p, 100, 2e6), 1e-9);
  EXPECT_DOUBLE_EQ(line_pressure(30000, 20000, 0.02598, 0.0124), 20000 / 0.0124);
}

TEST(Efficiency, SafetyClampingCarriesTheRequiredTorque) {
  // 5.1-5.5: min(Fp, Fs) = F_min, Fp/Fs = Psi, and eq 3.1 at F_min gives T_min at mu_max.
  const double beta = 11.0 * std::numbers::pi / 180.0, Rp = 0.054, mu_max = 0.09;
  for (SafetyStrategy s : {SafetyStrategy::factor, SafetyStrategy::torque}) {
    const double T_min = required_torque_capacity(s, 1.3, 40.0, -100.0);
    EXPECT_DOUBLE_EQ(T_min, s == SafetyStrategy::factor ? 130.0 : 140.0);
    const double F_min = minimum_clamping_force(T_min, Rp, beta, mu_max);
    EXPECT_NEAR(2.0 * mu_max * F_min * Rp / std::cos(beta), T_min, 1e-12);
    for (double psi : {0.7, 1.0, 1.6}) {
      const ClampingForces F = safety_clamping_forces(F_min, psi);
      EXPECT_NEAR(std::min(F.Fp, F.Fs), F_min, 1e-9);
      EXPECT_NEAR(F.Fp / F.Fs, psi, 1e-12);
    }
  }
  EXPECT_DOUBLE_EQ(required_torque_capacity(SafetyStrategy::factor, 2.0, 30.0, 10.0), 20.0);
  EXPECT_DOUBLE_EQ(required_torque_capacity(SafetyStrategy::torque, 2.0, 30.0, 10.0), 40.0);
}

}  // namespace
}  // namespace pushbelt
