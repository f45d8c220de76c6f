// Clamping control (thesis 5.2, ch. 7): the first-order slip plant against the numerical
// linearisation of the full slip dynamics, the placed poles against the eigenvalues of the closed
// loop of plant, actuator and PI, the safety clamping against eq 5.3, the anti-windup, the exact
// actuator lag, and the PI holding a setpoint on the unstable macro-slip branch of the nonlinear
// reduced model.
#include "pulleys/slip_control.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <complex>

#include "pulleys/slip_dynamics.hpp"
#include "sim/scenario/scenario.hpp"

namespace pushbelt {
namespace {

SlipDynamicsParams params() {
  SlipDynamicsParams p;
  p.dims = load_scenario(std::nullopt).variator_dims();
  p.primary_inertia = 0.25;
  p.secondary_inertia = 0.35;
  p.traction = TractionCurve({0.01, 0.025}, {5.0, 1.6, -0.5});
  p.balance = {[](double tau, double rg) { return rg * (1.0 + 0.3 * tau); }, [](double, int) { return 0.008; }};
  return p;
}

SlipPlant plant_at(const SlipDynamicsParams& p, const StationaryPoint& s) {
  const double wp = s.x0[0], nu = s.x0[1], rg = s.x0[2];
  const double Rs = belt_path_for_ratio(p.dims, rg).Rs;
  const double m = slip_mobility(Rs, rg, nu, wp, 1.0 / p.primary_inertia, 1.0 / p.secondary_inertia, std::cos(p.dims.wedge_angle));
  return slip_plant(m, s.F0, s.mu0, s.M_nu, std::min(s.psi0, 1.0));
}

// The closed loop of x = [dnu, actuator force, integral]: dnu' = a dnu + b F, F' = wa (Kp dnu + I - F), I' = Ki dnu.
Eigen::Vector3cd closed_loop_poles(const SlipPlant& pl, const PiGains& g, double wa) {
  Eigen::Matrix3d M;
  M << pl.a, pl.b, 0.0, wa * g.kp, -wa, wa, g.ki, 0.0, 0.0;
  return Eigen::EigenSolver<Eigen::Matrix3d>(M, false).eigenvalues();
}

TEST(SlipControl, PlantIsTheLinearisedSlipDynamics) {
  const SlipDynamicsParams p = params();
  // Psi > 1 at rg 1.8 (the secondary force is the smaller), Psi < 1 at rg 0.6 (the primary's).
  for (double rg : {1.8, 0.6}) {
    for (double nu : {0.005, 0.018, 0.04}) {
      const StationaryPoint s = stationary_point_at_slip(p, nu, 150.0, rg, 20000.0);
      const Linearisation lin = linearise(p, s);
      const SlipPlant pl = plant_at(p, s);
      EXPECT_NEAR(pl.a, lin.A(1, 1), 1e-5 * std::fabs(lin.A(1, 1))) << rg << " " << nu;
      // A secondary force change moves the primary's with it (Fp = Psi Fs, the held ratio).
      const double b = lin.B(1, 0) * s.psi0 + lin.B(1, 1);
      EXPECT_NEAR(pl.b, b, 1e-5 * std::fabs(b)) << rg << " " << nu;
    }
  }
}

TEST(SlipControl, GainsPlaceTheClosedLoopPoles) {
  const double wa = 2 * M_PI * 20, wc = 2 * M_PI * 4, zeta = 0.8;
  // A slow stable plant, an unstable (macro-slip) one: every pole where the design puts it.
  for (double a : {-20.0, 15.0, 40.0}) {
    const SlipPlant pl{a, -2e-3};
    const PiGains g = place_slip_poles(pl, wc, zeta, wa);
    ASSERT_GT(g.kp, 0.0);
    EXPECT_DOUBLE_EQ(g.damping, zeta);
    const Eigen::Vector3cd poles = closed_loop_poles(pl, g, wa);
    const std::complex<double> want(-zeta * wc, wc * std::sqrt(1 - zeta * zeta));
    int pair = 0, real = 0;
    for (const auto& z : poles) {
      if (std::abs(z - want) < 1e-6 * wc || std::abs(z - std::conj(want)) < 1e-6 * wc) ++pair;
      if (std::abs(z + g.real_pole) < 1e-6 * wa) ++real;
    }
    EXPECT_EQ(pair, 2) << a;
    EXPECT_EQ(real, 1) << a;
    EXPECT_NEAR(g.real_pole, wa - a - 2 * zeta * wc, 1e-9 * wa);
  }
}

TEST(SlipControl, TooSlowAnActuatorGivesUpDampingNotTheRealPole) {
  const double wa = 2 * M_PI * 20, wc = 2 * M_PI * 4;
  const SlipPlant pl{0.6 * wa, -2e-3};  // unstable faster than the actuator can follow with zeta 0.8
  const PiGains g = place_slip_poles(pl, wc, 0.8, wa);
  EXPECT_DOUBLE_EQ(g.real_pole, 0.25 * wa);
  EXPECT_LT(g.damping, 0.8);
  // The poles' sum is fixed at a - wa; the pair takes what the real pole leaves.
  const Eigen::Vector3cd poles = closed_loop_poles(pl, g, wa);
  EXPECT_NEAR(poles.sum().real(), pl.a - wa, 1e-6 * wa);
  for (const auto& z : poles) EXPECT_LT(z.real(), 0.0);
}

TEST(SlipControl, DeepMicroSlipNeedsNoProportionalPart) {
  // A plant much faster than the loop (the element level's light secondary shaft): the pair would
  // need Kp < 0; the integral alone puts the slowest pole at -wc and the others below it.
  const double wa = 2 * M_PI * 20, wc = 2 * M_PI * 4;
  const SlipPlant pl{-1000.0, -4e-3};
  const PiGains g = place_slip_poles(pl, wc, 0.8, wa);
  EXPECT_EQ(g.kp, 0.0);
  EXPECT_GT(g.ki, 0.0);
  int at_wc = 0;
  for (const auto& z : closed_loop_poles(pl, g, wa)) {
    if (std::abs(z + wc) < 1e-6 * wc) {
      ++at_wc;
    } else {
      EXPECT_LT(z.real(), -1.5 * wc) << z;
    }
  }
  EXPECT_EQ(at_wc, 1);
  EXPECT_THROW(place_slip_poles({1.0, +1e-3}, wc, 0.8, wa), std::invalid_argument);
}

// The step response by partial fractions: nu/r = g wa (Kp s + Ki) / P(s) with the cubic P of the
// loop, so y(t) = 1 + sum_i g wa (Kp p_i + Ki) exp(p_i t) / (p_i P'(p_i)).
StepResponse analytic_step_response(const SlipPlant& pl, const PiGains& g, double wa) {
  const double G = -pl.b, c2 = wa - pl.a, c1 = wa * (G * g.kp - pl.a);
  const Eigen::Vector3cd p = closed_loop_poles(pl, g, wa);
  const auto y = [&](double t) {
    std::complex<double> v = 1.0;
    for (int i = 0; i < 3; ++i) {
      const std::complex<double> dP = 3.0 * p[i] * p[i] + 2.0 * c2 * p[i] + c1;
      v += G * wa * (g.kp * p[i] + g.ki) * std::exp(p[i] * t) / (p[i] * dP);
    }
    return v.real();
  };
  StepResponse r;
  double t10 = -1, t90 = -1, peak = 0;
  for (double t = 0; t < 2.0; t += 1e-6) {
    const double v = y(t);
    if (t10 < 0 && v >= 0.1) t10 = t;
    if (t90 < 0 && v >= 0.9) t90 = t;
    peak = std::max(peak, v);
    if (std::fabs(v - 1.0) > 0.02) r.settling_time = t;
  }
  r.rise_time = t90 - t10;
  r.overshoot = std::max(0.0, peak - 1.0);
  return r;
}

TEST(SlipControl, StepResponseIsTheLoopsPartialFractions) {
  const double wa = 2 * M_PI * 20, wc = 2 * M_PI * 4;
  // The placed pair (a PI zero in the loop) and the integral-only loop of a fast plant.
  for (const SlipPlant pl : {SlipPlant{15.0, -2e-3}, SlipPlant{-20.0, -2e-3}, SlipPlant{-1000.0, -4e-3}}) {
    const PiGains g = place_slip_poles(pl, wc, 0.8, wa);
    const StepResponse got = setpoint_step_response(pl, g, wa);
    const StepResponse want = analytic_step_response(pl, g, wa);
    EXPECT_NEAR(got.rise_time, want.rise_time, 2e-3 * want.rise_time + 2e-6) << pl.a;
    EXPECT_NEAR(got.overshoot, want.overshoot, 2e-3) << pl.a;
    EXPECT_NEAR(got.settling_time, want.settling_time, 5e-3 * want.settling_time + 2e-6) << pl.a;
  }
  // The integral-only loop is dominated by its pole at -wc: nearly first order, rise ln(9) / wc.
  const PiGains g = place_slip_poles({-1000.0, -4e-3}, wc, 0.8, wa);
  EXPECT_NEAR(setpoint_step_response({-1000.0, -4e-3}, g, wa).rise_time, std::log(9.0) / wc, 0.15 * std::log(9.0) / wc);
}

TEST(SlipControl, SafetyClampingIsEquation5_3OnTheSmallerForce) {
  const double cos_beta = std::cos(11.0 * M_PI / 180), Rp = 0.06, mu = 0.09;
  // F_min = 1.3 x 80 cos(beta) / (2 x 0.09 x 0.06) = 9,456 N; the sign of the torque does not matter.
  const double F_min = 1.3 * 80 * cos_beta / (2 * mu * Rp);
  EXPECT_NEAR(safety_factor_secondary_force(1.3, 80, Rp, cos_beta, mu, 1.4), F_min, 1e-9 * F_min);
  EXPECT_NEAR(safety_factor_secondary_force(1.3, -80, Rp, cos_beta, mu, 1.4), F_min, 1e-9 * F_min);
  // Psi 0.7: the primary carries the smaller force, Fp = Psi Fs = F_min.
  EXPECT_NEAR(0.7 * safety_factor_secondary_force(1.3, 80, Rp, cos_beta, mu, 0.7), F_min, 1e-9 * F_min);
}

TEST(SlipControl, AntiWindupLeavesTheLimitAsSoonAsTheErrorTurns) {
  const PiGains g{1e5, 4e6, 0, 0};
  PiState held{10000}, naive{10000};
  const double dt = 1e-3, F_max = 20000;
  // 200 ms of a large positive error: the command saturates.
  for (int i = 0; i < 200; ++i) {
    EXPECT_LE(pi_command(g, 0.05, dt, 1000, F_max, held), F_max);
    naive.integral += g.ki * 0.05 * dt;
  }
  EXPECT_LE(held.integral, F_max);
  EXPECT_GT(naive.integral, F_max + 5000);
  // The error turns: the held PI leaves the limit at once, a wound-up one would stay there.
  const double after = pi_command(g, -0.01, dt, 1000, F_max, held);
  EXPECT_LT(after, F_max);
  EXPECT_GE(naive.integral + g.kp * -0.01, F_max);
  // At zero error the command is the integral.
  PiState s{12345};
  EXPECT_DOUBLE_EQ(pi_command(g, 0.0, dt, 1000, F_max, s), 12345);
}

TEST(SlipControl, ActuatorLagIsExactForAnyStep) {
  const double wa = 2 * M_PI * 20;
  double fine = 5000, coarse = 5000;
  for (int i = 0; i < 1000; ++i) fine = actuator_response(fine, 15000, wa, 1e-5);
  coarse = actuator_response(coarse, 15000, wa, 1e-2);
  const double exact = 15000 - 10000 * std::exp(-wa * 1e-2);
  EXPECT_NEAR(fine, exact, 1e-9 * exact);
  EXPECT_NEAR(coarse, exact, 1e-9 * exact);
}

// The reduced model (eqs 3.8-3.21, frozen ratio) run in closed loop with the sampled PI and the
// actuator, at a setpoint on the falling macro-slip branch where the open loop runs away.
TEST(SlipControl, PiHoldsAnUnstableMacroSlipSetpoint) {
  SlipDynamicsParams p = params();
  p.primary_inertia = 1e6;  // a speed-held primary, as on the element level
  const double rg = 1.0, wp = 200.0, Te = 120.0, setpoint = 0.035;
  const StationaryPoint s0 = stationary_point_at_slip(p, setpoint, wp, rg, 20000.0);
  ASSERT_LT(s0.M_nu, 0.0);
  ASSERT_GT(linearise(p, s0).A(1, 1), 0.0);  // open loop unstable
  const double wa = 2 * M_PI * 20, wc = 2 * M_PI * 4, Ts = 1e-3;
  // Start 0.5 % above the setpoint at the force that would hold the setpoint for 110 N m.
  SlipState x(wp, setpoint + 0.005, rg);
  const double F_start = s0.u0[1] * 110.0 / s0.w0[0];
  double F = F_start;
  PiState pi{F_start};
  double command = F_start;
  const double dt = 1e-5;
  const double Td = Te / rg;  // torque load: Td = Tp / rg at the loss-free stationary point
  double peak = 0;
  for (int k = 0; k < 100000; ++k) {  // 1 s
    if (k % std::lround(Ts / dt) == 0) {
      const StationaryPoint here = stationary_point_at_slip(p, setpoint, wp, rg, std::max(F, 1000.0));
      const PiGains g = place_slip_poles(plant_at(p, here), wc, 0.8, wa);
      command = pi_command(g, x[1] - setpoint, Ts, 1000.0, 60000.0, pi);
    }
    F = actuator_response(F, command, wa, dt);
    const double psi = clamping_ratio_at(p, x[1], rg, F * 1.2, F);
    const SlipState dx = slip_dynamics_rate(p, x, {psi * F, F}, {Te, Td});
    x += dt * dx;
    x[0] = wp;  // held primary speed
    if (k > 50000) peak = std::max(peak, std::fabs(x[1] - setpoint));
  }
  EXPECT_LT(peak, 2e-4);  // within 0.02 % of slip over the last half second
  // and at the force the traction curve needs for Te at the setpoint
  const StationaryPoint want = stationary_point_at_slip(p, setpoint, wp, rg, F);
  EXPECT_NEAR(want.w0[0], Te, 0.01 * Te);
}

}  // namespace
}  // namespace pushbelt
