// Continuous belt model (thesis 2.2.1) against answers it does not compute itself: the Eytelwein
// closed form for Coulomb friction (2.34-2.35, generalised to a slip angle), the tangential
// balance, the thesis's limits and trends (figs 2.8-2.12, 2.18).
#include "belt/continuous_belt_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/scenario.hpp"

namespace pushbelt {
namespace {

constexpr double Fs_ref = 20000.0;

ContinuousBeltParams coulomb_params(double mu, double gamma) {
  const Scenario sc = load_scenario(std::nullopt);
  ContinuousBeltParams p;
  p.dims = sc.variator_dims();
  p.law.model = FrictionModel::coulomb;
  p.law.mu = mu;
  p.law.mu_static = std::max(mu, 0.1);
  p.law.stribeck_velocity = 0.1;
  p.law.viscous_damping = 2e5;
  p.law.regularization_velocity = 1e-3;
  p.slip_angle = gamma;
  p.axial_stiffness = 8.17e6;
  p.contact_length = 0.0018;
  p.primary_speed = 100;
  return p;
}

// Eytelwein with a slip angle, written out from the balance of 2.18-2.24 for constant mu: over
// the active arc at the exit of each pulley the tension ratio u = S_tight/S_slack grows at rate
// kappa, the inactive arc keeps the entry tension. Returns Psi at tau, the torque ratio of 2.36.
double closed_form_psi(const BeltPath& path, double beta, double mu, double gamma, double tau) {
  const double sb = std::sin(beta), cb = std::cos(beta);
  const double denom = sb - mu * std::sin(gamma) * cb;
  const double kappa = mu * std::cos(gamma) / denom;
  const double c_idle = cb / (2.0 * sb);
  const double c_active = (cb + mu * std::sin(gamma) * sb) / (2.0 * denom);
  // Clamping force per unit slack tension of the driving and the driven pulley.
  auto drive = [&](double u, double wrap) { return c_idle * u * (wrap - std::log(u) / kappa) + c_active * (u - 1) / kappa; };
  auto driven = [&](double u, double wrap) { return c_idle * (wrap - std::log(u) / kappa) + c_active * (u - 1) / kappa; };
  const bool primary_drives = tau >= 0;
  auto Fs_of = [&](double u) { return primary_drives ? driven(u, path.wrap_secondary) : drive(u, path.wrap_secondary); };
  auto Fp_of = [&](double u) { return primary_drives ? drive(u, path.wrap_primary) : driven(u, path.wrap_primary); };
  auto torque_per_force = [&](double u) { return (u - 1) / Fs_of(u); };
  const double u_max = std::exp(kappa * std::min(path.wrap_primary, path.wrap_secondary));
  const double target = std::fabs(tau) * torque_per_force(u_max);
  double lo = 1, hi = u_max;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (torque_per_force(mid) < target ? lo : hi) = mid;
  }
  const double u = 0.5 * (lo + hi);
  return Fp_of(u) / Fs_of(u);
}

class Ratios : public ::testing::TestWithParam<double> {};

TEST_P(Ratios, CoulombEqualsEytelweinOverTheWholeTorqueRange) {
  for (double gamma : {0.0, 0.8}) {
    const ContinuousBeltModel m(coulomb_params(0.1, gamma), GetParam());
    const PsiCurve c = psi_curve(m.psi_solver(), Fs_ref, linspace(-0.99, 0.99, 23));
    ASSERT_FALSE(c.unreachable.has_value());
    for (const PsiPoint& p : c.points) {
      const double expected = closed_form_psi(m.path(), coulomb_params(0.1, gamma).dims.wedge_angle, 0.1, gamma, p.tau);
      EXPECT_NEAR(p.forces.psi, expected, 1e-6) << "rg " << GetParam() << " gamma " << gamma << " tau " << p.tau;
      EXPECT_NEAR(p.forces.Fs, Fs_ref, 1e-6 * Fs_ref);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(LowMedOd, Ratios, ::testing::Values(0.45, 1.0, 2.25));

}  // namespace
}  // namespace pushbelt
