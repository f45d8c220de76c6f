// Continuous belt model (thesis 2.2.1) against answers it does not compute itself: the Eytelwein
// closed form for Coulomb friction (2.34-2.35, generalised to a slip angle), the tangential
// balance, the thesis's limits and trends (figs 2.8-2.12, 2.18).
#include "belt/continuous_belt_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/scenario/scenario.hpp"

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

class ContinuousRatios : public ::testing::TestWithParam<double> {};

TEST_P(ContinuousRatios, CoulombEqualsEytelweinOverTheWholeTorqueRange) {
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

TEST_P(ContinuousRatios, CoulombPsiDoesNotDependOnTheClampingLevel) {
  // Fig 2.18: the tension scales with the clamping force, Psi(tau) stays.
  const ContinuousBeltModel m(coulomb_params(0.1, 0.8), GetParam());
  const std::vector<double> taus = {-0.8, -0.3, 0.2, 0.7};
  const PsiCurve at15 = psi_curve(m.psi_solver(), 15000, taus), at25 = psi_curve(m.psi_solver(), 25000, taus);
  for (std::size_t i = 0; i < taus.size(); ++i) EXPECT_NEAR(at15.points[i].forces.psi, at25.points[i].forces.psi, 1e-9);
  EXPECT_NEAR(m.reference_torque(25000, 1) / m.reference_torque(15000, 1), 25.0 / 15.0, 1e-9);
}

TEST_P(ContinuousRatios, SheaveFrictionCarriesTheTorqueForEveryLaw) {
  // Tangential balance: R * integral 2 t dtheta over each wrap equals R (S_in - S_out), the torque.
  for (FrictionModel law : {FrictionModel::coulomb, FrictionModel::viscoplastic, FrictionModel::continuous_stribeck, FrictionModel::viscous}) {
    ContinuousBeltParams p = coulomb_params(0.1, 0.0);
    p.law.model = law;
    p.law.regularization_velocity = 1e-4;
    const ContinuousBeltModel m(p, GetParam());
    const std::optional<VariatorForces> f = m.solve(40.0, Fs_ref);
    ASSERT_TRUE(f.has_value()) << friction_model_name(law);
    // Quadrature of the friction against the Runge-Kutta tension change: fourth order for smooth
    // laws, second order across the visco-plastic law's kink.
    const double tol = law == FrictionModel::coulomb ? 1e-9 : (law == FrictionModel::viscoplastic ? 1e-3 : 2e-4);
    EXPECT_NEAR(friction_torque(f->primary), 40.0, tol * 40.0) << friction_model_name(law);
    EXPECT_NEAR(friction_torque(f->secondary), -40.0 / GetParam(), tol * 40.0 / GetParam()) << friction_model_name(law);
    EXPECT_NEAR(f->Ts, f->Tp / GetParam(), 1e-9);
    EXPECT_NEAR(f->Fs, Fs_ref, 1e-6 * Fs_ref);
  }
}

INSTANTIATE_TEST_SUITE_P(LowMedOd, ContinuousRatios, ::testing::Values(0.45, 1.0, 2.25));

TEST(ContinuousBelt, AtMediumTheDrivingPulleyNeedsTheLargerForce) {
  // rg = 1, equal wraps: the inactive arc of the driving pulley carries the tight tension.
  const ContinuousBeltModel m(coulomb_params(0.1, 0.8), 1.0);
  const PsiCurve c = psi_curve(m.psi_solver(), Fs_ref, linspace(-0.95, 0.95, 39));
  for (const PsiPoint& p : c.points) {
    if (std::fabs(p.tau) < 1e-12) {
      EXPECT_NEAR(p.forces.psi, 1.0, 1e-9);
    } else if (p.tau > 0) {
      EXPECT_GT(p.forces.psi, 1.0) << p.tau;
    } else {
      EXPECT_LT(p.forces.psi, 1.0) << p.tau;
    }
  }
}

TEST(ContinuousBelt, WithoutTorquePsiIsTheWrapRatio) {
  // No active arc: both sheaves carry S0 cot(beta)/2 per radian of wrap.
  for (double rg : {0.45, 2.25}) {
    const ContinuousBeltModel m(coulomb_params(0.1, 0.8), rg);
    const std::optional<VariatorForces> f = m.solve(0.0, Fs_ref);
    ASSERT_TRUE(f.has_value());
    EXPECT_NEAR(f->psi, m.path().wrap_primary / m.path().wrap_secondary, 1e-12);
  }
}

TEST(ContinuousBelt, LargerFrictionWidensThePsiRange) {
  // Fig 2.9a: the highest Psi gets higher and the lowest lower as mu grows.
  for (double rg : {0.45, 1.0, 2.25}) {
    double prev_max = 0, prev_min = 1e9;
    for (double mu : {0.08, 0.09, 0.10, 0.11}) {
      const ContinuousBeltModel m(coulomb_params(mu, 0.0), rg);
      const PsiCurve c = psi_curve(m.psi_solver(), Fs_ref, linspace(-0.95, 0.95, 11));
      double hi = 0, lo = 1e9;
      for (const PsiPoint& p : c.points) {
        hi = std::max(hi, p.forces.psi);
        lo = std::min(lo, p.forces.psi);
      }
      EXPECT_GT(hi, prev_max) << "rg " << rg << " mu " << mu;
      EXPECT_LT(lo, prev_min) << "rg " << rg << " mu " << mu;
      prev_max = hi;
      prev_min = lo;
    }
  }
}

// Psi at a few torque ratios for one law (Tp normalised by the Coulomb capacity, as in fig 2.8a).
std::vector<double> psi_for(FrictionModel law, double rg, const std::vector<double>& taus) {
  ContinuousBeltParams p = coulomb_params(0.1, 0.0);
  p.law.model = law;
  p.law.regularization_velocity = 1e-5;  // regularisation well below the strain-driven sliding speeds
  const ContinuousBeltModel m(p, rg);
  const PsiCurve c = psi_curve(m.psi_solver(), Fs_ref, taus);
  EXPECT_FALSE(c.unreachable.has_value()) << friction_model_name(law);
  std::vector<double> out;
  for (const PsiPoint& pt : c.points) out.push_back(pt.forces.psi);
  return out;
}

TEST(ContinuousBelt, OnlyTheViscousLawChangesPsiMarkedly) {
  // Fig 2.8a: Coulomb, visco-plastic and continuous Stribeck agree; viscous friction does not.
  const std::vector<double> taus = {-0.4, 0.3, 0.6};
  const std::vector<double> coulomb = psi_for(FrictionModel::coulomb, 2.25, taus);
  const std::vector<double> viscous = psi_for(FrictionModel::viscous, 2.25, taus);
  double viscous_gap = 0;
  for (FrictionModel law : {FrictionModel::coulomb_static, FrictionModel::viscoplastic, FrictionModel::continuous_stribeck}) {
    const std::vector<double> other = psi_for(law, 2.25, taus);
    for (std::size_t i = 0; i < taus.size(); ++i) EXPECT_NEAR(other[i], coulomb[i], 0.03 * coulomb[i]) << friction_model_name(law) << " tau " << taus[i];
  }
  for (std::size_t i = 0; i < taus.size(); ++i) viscous_gap = std::max(viscous_gap, std::fabs(viscous[i] - coulomb[i]) / coulomb[i]);
  EXPECT_GT(viscous_gap, 0.15);
}

TEST(ContinuousBelt, StiffnessMattersOnlyForSpeedDependentFriction) {
  // Section 2.2.1, parameter AE: Coulomb friction does not see the sliding speed.
  auto psi_at = [](FrictionModel law, double AE) {
    ContinuousBeltParams p = coulomb_params(0.1, 0.0);
    p.law.model = law;
    p.axial_stiffness = AE;
    return *ContinuousBeltModel(p, 1.0).solve(80.0, Fs_ref);
  };
  EXPECT_NEAR(psi_at(FrictionModel::coulomb, 2e6).psi, psi_at(FrictionModel::coulomb, 2e7).psi, 1e-10);
  const VariatorForces soft = psi_at(FrictionModel::continuous_stribeck, 2e6), stiff = psi_at(FrictionModel::continuous_stribeck, 2e7);
  EXPECT_GT(std::fabs(soft.psi - stiff.psi), 1e-3);
  // A stiffer belt slides slower for the same tension change, so it must slide over more of the
  // wrap to reach the same change: the arc that carries 99 % of it grows.
  auto sliding_arc = [](const ArcProfile& a) {
    const double total = std::fabs(a.tension.back() - a.tension.front());
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (std::fabs(a.tension[i] - a.tension.front()) > 0.01 * total) return a.wrap - a.theta[i];
    }
    return 0.0;
  };
  EXPECT_GT(sliding_arc(stiff.secondary), sliding_arc(soft.secondary));
}

TEST(ContinuousBelt, ViscousFrictionCannotHoldATightStrandAtLowClamping) {
  // The viscous law sees no normal force: the tight tension fills the driving wrap, so a reverse
  // torque needs more clamping than Fs gives. The model says so instead of returning a state.
  ContinuousBeltParams p = coulomb_params(0.1, 0.0);
  p.law.model = FrictionModel::viscous;
  const ContinuousBeltModel m(p, 1.0);
  const double ref = m.reference_torque(Fs_ref, -1);
  EXPECT_FALSE(m.solve(-0.9 * ref, Fs_ref).has_value());
  EXPECT_TRUE(m.solve(-0.3 * ref, Fs_ref).has_value());
  // Held at the tight tension over most of the wrap, the driving secondary alone needs about
  // S_tight cot(beta) pi / 2 > Fs.
  const double S_tight = 0.9 * ref / m.path().Rp;
  EXPECT_GT(S_tight * std::cos(p.dims.wedge_angle) / std::sin(p.dims.wedge_angle) * m.path().wrap_secondary / 2.0, Fs_ref);
}

}  // namespace
}  // namespace pushbelt
