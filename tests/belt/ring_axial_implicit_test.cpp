// The implicit axial update of a closed ring layer on a periodic straight chain (a closed loop
// cut open and laid along x: node n is node 0 one loop length further). Along a straight chain the
// update is linear, so every standing wave u_j = q cos(2 pi k j / n) evolves by the 2 x 2 map of
// the scheme on the oscillator of the discrete chain, omega_k = 2 sqrt(K/m) sin(pi k / n):
//   v+ = v - h omega^2 (q + theta h v+),  q+ = q + h v+.
// The tests check the chain's frequency against omega_k, its amplitude step by step against that
// map, its stability far beyond the explicit limit, its energy books, and a stretched loop
// relaxing to the static tension EA (L - L0) / L0.
#include "belt/ring_axial_implicit.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace pushbelt {
namespace {

using Vec3 = Eigen::Vector3d;
constexpr double pi = std::numbers::pi;

// One layer of the reference ring (0.185 x 9.2 mm steel) with n nodes on a loop of length L.
struct Chain {
  int n;
  double L, L0;  // loop length and unstretched length
  double EA = 2e11 * 0.185e-3 * 9.2e-3;
  double mass;
  double damping = 0;  // c of each segment
  double theta = 1.0;
  std::vector<double> x, v;  // positions along the loop, velocities
  std::vector<double> tension;
  double dissipated = 0;  // the books: h sum tau^2 / k

  Chain(int nodes, double length, double free_length) : n(nodes), L(length), L0(free_length), x(nodes), v(nodes, 0.0), tension(nodes) {
    mass = 8000 * 0.185e-3 * 9.2e-3 * free_length / nodes;
    for (int j = 0; j < n; ++j) x[j] = j * L / n;
  }
  double rest() const { return L0 / n; }
  double K() const { return EA / rest(); }
  double explicit_limit() const { return 2.0 / (2.0 * std::sqrt(K() / mass)); }
  double length(int i) const { return (i + 1 == n ? x[0] + L : x[i + 1]) - x[i]; }

  void step(double h) {
    std::vector<Vec3> dir(n, Vec3::UnitX()), vel(n), force(n);
    std::vector<double> el(n), tau(n), scratch(implicit_axial_scratch(n));
    for (int i = 0; i < n; ++i) el[i] = EA * (length(i) - rest()) / rest();
    for (int j = 0; j < n; ++j) {
      vel[j] = Vec3(v[j], 0, 0);
      force[j] = Vec3(el[j] - el[(j + n - 1) % n], 0, 0);
    }
    const ImplicitAxial a{theta * EA * h / rest() + damping, h / mass};
    solve_implicit_axial(n, a, dir.data(), vel.data(), force.data(), tau.data(), scratch.data());
    for (int j = 0; j < n; ++j) {
      const double f = force[j].x() + tau[j] - tau[(j + n - 1) % n];
      v[j] += h / mass * f;
    }
    for (int j = 0; j < n; ++j) x[j] += h * v[j];
    for (int i = 0; i < n; ++i) {
      tension[i] = el[i] + tau[i];
      dissipated += h * tau[i] * tau[i] / a.impedance;
    }
  }
  double energy() const {
    double e = 0;
    for (int j = 0; j < n; ++j) e += 0.5 * mass * v[j] * v[j];
    for (int i = 0; i < n; ++i) e += 0.5 * K() * std::pow(length(i) - rest(), 2);
    return e;
  }
  // Amplitude of the standing wave k: displacement from the even spacing projected on cos.
  double mode(int k) const {
    double q = 0;
    for (int j = 0; j < n; ++j) q += (x[j] - j * L / n) * std::cos(2 * pi * k * j / n);
    return 2.0 * q / n;
  }
  double mode_rate(int k) const {
    double q = 0;
    for (int j = 0; j < n; ++j) q += v[j] * std::cos(2 * pi * k * j / n);
    return 2.0 * q / n;
  }
  void excite(int k, double amplitude) {
    for (int j = 0; j < n; ++j) x[j] += amplitude * std::cos(2 * pi * k * j / n);
  }
  double omega(int k) const { return 2.0 * std::sqrt(K() / mass) * std::sin(pi * k / n); }
};

// Well below the explicit limit the standing wave oscillates at the discrete chain's omega_k.
TEST(RingAxialImplicit, StandingWaveHasTheChainFrequency) {
  for (double theta : {0.5, 1.0}) {
    for (int k : {1, 3, 7}) {
      Chain c(40, 0.65, 0.65);
      c.theta = theta;
      c.excite(k, 1e-6);
      const double h = 0.02 * c.explicit_limit();
      // Upward zero crossings of the mode over some ten periods.
      double previous = c.mode(k), first = -1, last = -1;
      int crossings = 0;
      const int steps = int(10.5 * 2 * pi / c.omega(k) / h);
      for (int s = 1; s <= steps; ++s) {
        c.step(h);
        const double q = c.mode(k);
        if (previous < 0 && q >= 0) {
          const double t = (s - 1 + previous / (previous - q)) * h;
          if (first < 0) first = t;
          last = t;
          ++crossings;
        }
        previous = q;
      }
      ASSERT_GE(crossings, 9);
      const double measured = 2 * pi * (crossings - 1) / (last - first);
      EXPECT_NEAR(measured / c.omega(k), 1.0, 2e-3) << "theta " << theta << " k " << k;
    }
  }
}

// Step by step, the amplitude follows the scheme's 2 x 2 map on omega_k (with damping c the
// map has v+ = v - h omega^2 (q + theta h v+) - h (4 c / m) sin^2(pi k / n) v+), at small and at
// very large steps; the spectral radius of that map is below 1 for any step.
TEST(RingAxialImplicit, ModeFollowsTheSchemesMapAtAnyStep) {
  for (double theta : {0.5, 1.0}) {
    for (double factor : {0.1, 3.0, 50.0}) {
      Chain c(36, 0.65, 0.65);
      c.theta = theta;
      c.damping = 0.5;
      const int k = 5;
      c.excite(k, 1e-6);
      const double h = factor * c.explicit_limit();
      const double w2 = c.omega(k) * c.omega(k);
      const double g = 4.0 * c.damping / c.mass * std::pow(std::sin(pi * k / c.n), 2);
      const double a = 1.0 + theta * h * h * w2 + h * g;
      Eigen::Matrix2d M;
      M << 1.0 - h * h * w2 / a, h / a, -h * w2 / a, 1.0 / a;
      const double radius = M.eigenvalues().cwiseAbs().maxCoeff();
      EXPECT_LT(radius, 1.0);
      Eigen::Vector2d z(c.mode(k), c.mode_rate(k));
      for (int s = 0; s < 400; ++s) {
        c.step(h);
        z = M * z;
        ASSERT_NEAR(c.mode(k), z(0), 1e-6 * 1e-6 + 1e-9 * std::abs(z(0))) << "theta " << theta << " dt/limit " << factor << " step " << s;
      }
      // The other modes stay unexcited.
      EXPECT_LT(std::abs(c.mode(k + 1)), 1e-15);
    }
  }
}

// Every node displaced and set moving at random (normal, the given standard deviations): a rough
// start that excites all of the chain's modes.
void kick_at_random(Chain& c, unsigned seed, double dx, double dv) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> u(0.0, 1.0);
  for (int j = 0; j < c.n; ++j) {
    c.x[j] += dx * u(rng);
    c.v[j] = dv * u(rng);
  }
}

// Far beyond the explicit limit a rough start (every node kicked at random) stays bounded: the
// energy never grows, and the books' dissipation is what the energy lost.
TEST(RingAxialImplicit, StableFarBeyondTheExplicitLimitAndBooksBalance) {
  for (double theta : {0.5, 1.0}) {
    Chain c(90, 0.65, 0.65);
    c.theta = theta;
    c.damping = 0.2;
    kick_at_random(c, 7, 1e-6, 0.01);
    const double h = 30.0 * c.explicit_limit();
    const double e0 = c.energy();
    double e_prev = e0;
    for (int s = 0; s < 2000; ++s) {
      c.step(h);
      const double e = c.energy();
      EXPECT_LE(e, e0 * (1.0 + 1e-12)) << "step " << s;
      e_prev = e;
    }
    EXPECT_LT(e_prev, 0.5 * e0);
  }
  // Below the limit the energy lost matches the books within the scheme's O(h omega) shadow.
  Chain c(40, 0.65, 0.65);
  c.damping = 2.0;
  c.excite(3, 1e-6);
  const double h = 0.02 * c.explicit_limit();
  const double e0 = c.energy();
  for (int s = 0; s < 20000; ++s) c.step(h);
  EXPECT_LT(c.energy(), 0.8 * e0);
  EXPECT_NEAR((e0 - c.energy()) / e0, c.dissipated / e0, 0.02);
}

// A loop 1e-3 longer than its free length, started with uneven spacing and random velocities,
// settles to the uniform static tension EA (L - L0) / L0 with a step 20 times the explicit one.
TEST(RingAxialImplicit, StretchedLoopRelaxesToStaticTension) {
  Chain c(60, 0.65 * (1.0 + 1e-3), 0.65);
  c.damping = 1.0;
  kick_at_random(c, 11, 2e-6, 0.02);
  double momentum = 0;
  for (double vj : c.v) momentum += vj;
  for (double& vj : c.v) vj -= momentum / c.n;  // no drift of the whole loop
  const double h = 20.0 * c.explicit_limit();
  for (int s = 0; s < 20000; ++s) c.step(h);
  const double T = c.EA * (c.L - c.L0) / c.L0;
  for (int i = 0; i < c.n; ++i) EXPECT_NEAR(c.tension[i], T, 1e-6 * T) << "segment " << i;
  for (int j = 0; j < c.n; ++j) EXPECT_LT(std::abs(c.v[j]), 1e-9);
}

}  // namespace
}  // namespace pushbelt
