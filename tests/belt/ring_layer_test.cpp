// A ring layer alone, made of the simulator's own parts (segment_force, point_contact with the
// spring-slider): pulled over a rigid cylinder while sliding, the tension ratio of its ends is the
// capstan (Euler-Eytelwein) value exp(mu alpha).
#include "belt/ring_layer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "contact/point_contact.hpp"

namespace pushbelt {
namespace {

using Vec3 = Eigen::Vector3d;

// Chain over the top half of a cylinder (axis z at the origin), tails hanging down. Node 0 (the
// end on +x) is driven down at speed v; the last node is pulled down by a constant force. Once
// the layer slides steadily, the driven end's tension is T_free exp(mu pi).
double capstan_ratio(double mu, FrictionModel model) {
  constexpr double pi = std::numbers::pi;
  const double R = 0.05, t = 0.185e-3, EA = 2e11 * 0.185e-3 * 9.2e-3, rho_line = 8000 * 0.185e-3 * 9.2e-3;
  const int arc_nodes = 90, tail_nodes = 10;
  const double r_mid = R + 0.5 * t;
  const double spacing = pi * r_mid / arc_nodes;
  std::vector<Vec3> x, v;
  for (int i = tail_nodes; i > 0; --i) x.emplace_back(r_mid, -i * spacing, 0.0);
  for (int i = 0; i <= arc_nodes; ++i) {
    const double a = pi * i / arc_nodes;
    x.emplace_back(r_mid * std::cos(a), r_mid * std::sin(a), 0.0);
  }
  for (int i = 1; i <= tail_nodes; ++i) x.emplace_back(-r_mid, -i * spacing, 0.0);
  const int n = int(x.size());
  v.assign(n, Vec3::Zero());
  const double mass = rho_line * spacing;
  const double T_free = 100.0, speed = 0.05;
  const double k_axial = EA / spacing;
  const double rest = spacing * (1.0 - T_free / EA);  // the free end's strain
  PointContactLaw c;
  c.stiffness = 1e8;
  c.damping = 2 * 0.3 * std::sqrt(c.stiffness * mass);
  c.tangential_stiffness = 5e7;
  c.tangential_damping = 2 * 0.3 * std::sqrt(c.tangential_stiffness * mass);
  c.law.model = model;
  c.law.mu = mu;
  c.law.mu_static = mu;
  c.law.stribeck_velocity = 0.1;
  c.spring_slider = true;
  const double damping = 2 * 0.3 * std::sqrt(k_axial * mass);
  const double dt = 0.3 * 2.0 / std::sqrt(4 * k_axial / mass);
  std::vector<Vec3> xi(n, Vec3::Zero()), f(n);
  double tension_sum = 0, free_sum = 0;
  int samples = 0;
  const int steps = int(0.06 / dt);
  for (int k = 0; k < steps; ++k) {
    for (auto& fi : f) fi.setZero();
    std::vector<double> tension(n - 1);
    for (int i = 0; i + 1 < n; ++i) {
      const SegmentForce s = segment_force(EA, rest, damping, x[i], x[i + 1], v[i], v[i + 1]);
      f[i] += s.tension * s.direction;
      f[i + 1] -= s.tension * s.direction;
      tension[i] = s.tension;
    }
    for (int i = 0; i < n; ++i) {
      const double r = std::hypot(x[i].x(), x[i].y());
      const double penetration = R + 0.5 * t - r;
      const Vec3 normal(x[i].x() / r, x[i].y() / r, 0.0);
      f[i] += point_contact(c, normal, penetration, v[i], dt, xi[i]).force;
    }
    f[n - 1] += Vec3(0.0, -T_free, 0.0);
    for (int i = 1; i < n; ++i) {
      v[i] += dt * f[i] / mass;
      x[i] += dt * v[i];
    }
    v[0] = Vec3(0.0, -speed, 0.0);  // driven end
    x[0] += dt * v[0];
    if (k > steps / 2) {
      tension_sum += tension[0];
      free_sum += tension[n - 2];
      ++samples;
    }
  }
  return (tension_sum / samples) / (free_sum / samples);
}

TEST(RingLayer, CapstanRatioAtTheSlidingLimitIsExpMuAlpha) {
  for (double mu : {0.05, 0.1, 0.2}) {
    const double expected = std::exp(mu * std::numbers::pi);
    EXPECT_NEAR(capstan_ratio(mu, FrictionModel::coulomb) / expected, 1.0, 0.02) << "mu " << mu;
  }
}

TEST(RingLayer, NoFrictionNoTensionChange) {
  EXPECT_NEAR(capstan_ratio(1e-9, FrictionModel::coulomb), 1.0, 0.01);
}

TEST(RingLayer, SegmentForceIsHookeWithDamping) {
  const SegmentForce s = segment_force(1000.0, 0.01, 2.0, Vec3::Zero(), Vec3(0.011, 0, 0), Vec3::Zero(), Vec3(0.5, 0, 0));
  EXPECT_NEAR(s.tension, 1000.0 * 0.1 + 2.0 * 0.5, 1e-12);
  EXPECT_NEAR(s.elastic, 0.5 * 1000.0 / 0.01 * 1e-6, 1e-15);
  EXPECT_NEAR(s.power, 2.0 * 0.25, 1e-15);
  EXPECT_TRUE(s.direction.isApprox(Vec3::UnitX()));
}

}  // namespace
}  // namespace pushbelt
