// The sheave's plate compliance against independent answers: the Kirchhoff plate energy in polar
// Fourier form against the Cartesian energy density of the same deflection, the axisymmetric
// deflection of an annular plate (clamped hub, free rim, ring load at the rim) against its closed
// form (Timoshenko: w = A + B ln r + C r^2 + E r^2 ln r), reciprocity of the influence
// coefficients, convergence, and influence tables read from CSV with their refusals.
// GCC 12 reports false maybe-uninitialized warnings inside Eigen's AVX-512 matrix kernels.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "pulleys/sheave_compliance.hpp"

#include <gtest/gtest.h>

#include <array>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

namespace pushbelt {
namespace {

constexpr double pi = std::numbers::pi;

SheavePlate uniform_plate(double h = 0.012) {
  SheavePlate p;
  p.hub_radius = 0.025;
  p.outer_radius = 0.08;
  p.hub_thickness = h;
  p.rim_thickness = h;
  p.youngs_modulus = 2.1e11;
  p.poisson_ratio = 0.3;
  p.density = 7850;
  return p;
}

// The Cartesian Kirchhoff energy density D/2 [(wxx + wyy)^2 - 2 (1 - nu)(wxx wyy - wxy^2)],
// with the second derivatives by central differences, integrated over the annulus.
double cartesian_energy(const SheavePlate& p, const std::function<double(double, double)>& w) {
  const double D = p.rigidity(p.hub_radius), nu = p.poisson_ratio, h = 1e-4;
  const int nr = 120, nt = 240;
  double e = 0;
  for (int i = 0; i < nr; ++i) {
    const double r = p.hub_radius + (i + 0.5) * (p.outer_radius - p.hub_radius) / nr;
    for (int k = 0; k < nt; ++k) {
      const double t = (k + 0.5) * 2 * pi / nt, x = r * std::cos(t), y = r * std::sin(t);
      const double wxx = (w(x + h, y) - 2 * w(x, y) + w(x - h, y)) / (h * h);
      const double wyy = (w(x, y + h) - 2 * w(x, y) + w(x, y - h)) / (h * h);
      const double wxy = (w(x + h, y + h) - w(x + h, y - h) - w(x - h, y + h) + w(x - h, y - h)) / (4 * h * h);
      const double dens = 0.5 * D * ((wxx + wyy) * (wxx + wyy) - 2 * (1 - nu) * (wxx * wyy - wxy * wxy));
      e += dens * r * (p.outer_radius - p.hub_radius) / nr * 2 * pi / nt;
    }
  }
  return e;
}

TEST(SheaveCompliance, PolarFourierEnergyIsTheCartesianPlateEnergy) {
  // W(r) = r^k is exact on the Hermite cubics for k <= 3, so the element energy is exact but for
  // quadrature; the Cartesian density checks the curvatures, including the twist.
  const SheavePlate p = uniform_plate();
  std::vector<double> nodes;
  for (int i = 0; i <= 8; ++i) nodes.push_back(p.hub_radius + i * (p.outer_radius - p.hub_radius) / 8);
  for (int n : {0, 1, 2, 3}) {
    for (int k : {2, 3}) {
      const PlateHarmonicMatrices pm = plate_harmonic_matrices(p, nodes, n, false);
      Eigen::VectorXd q(2 * nodes.size());
      for (std::size_t i = 0; i < nodes.size(); ++i) {
        q(2 * i) = std::pow(nodes[i], k);
        q(2 * i + 1) = k * std::pow(nodes[i], k - 1);
      }
      const double fe = 0.5 * q.dot(pm.stiffness * q);
      const double exact = cartesian_energy(p, [&](double x, double y) {
        return std::pow(std::hypot(x, y), k) * std::cos(n * std::atan2(y, x));
      });
      EXPECT_NEAR(fe, exact, 2e-4 * exact) << "n " << n << " k " << k;
    }
  }
  // A rigid tilt w = r cos(theta) stores nothing.
  const PlateHarmonicMatrices pm = plate_harmonic_matrices(p, nodes, 1, false);
  Eigen::VectorXd q(2 * nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    q(2 * i) = nodes[i];
    q(2 * i + 1) = 1.0;
  }
  EXPECT_NEAR(q.dot(pm.stiffness * q), 0.0, 1e-9 * pm.stiffness.norm() * q.squaredNorm());
}

// Closed form of the annular plate of constant D, clamped at a, free at b, with a total ring load
// P at b: D (lap w)' = -P / (2 pi r) gives E = -P / (8 pi D); w(a) = w'(a) = 0 and the free-edge
// moment w'' + nu w' / r = 0 at b give A, B, C.
double closed_form_dishing(const SheavePlate& p, double P, double r) {
  const double a = p.hub_radius, b = p.outer_radius, nu = p.poisson_ratio, D = p.rigidity(a);
  const double E = -P / (8 * pi * D);
  auto w_terms = [](double x) { return Eigen::Vector4d(1, std::log(x), x * x, x * x * std::log(x)); };
  auto dw_terms = [](double x) { return Eigen::Vector4d(0, 1 / x, 2 * x, 2 * x * std::log(x) + x); };
  auto d2w_terms = [](double x) { return Eigen::Vector4d(0, -1 / (x * x), 2, 2 * std::log(x) + 3); };
  Eigen::Matrix3d M;
  Eigen::Vector3d rhs;
  const Eigen::Vector4d wa = w_terms(a), dwa = dw_terms(a), mb = d2w_terms(b) + nu / b * dw_terms(b);
  M << wa(0), wa(1), wa(2), dwa(0), dwa(1), dwa(2), mb(0), mb(1), mb(2);
  rhs << -E * wa(3), -E * dwa(3), -E * mb(3);
  const Eigen::Vector3d abc = M.lu().solve(rhs);
  return w_terms(r).dot(Eigen::Vector4d(abc(0), abc(1), abc(2), E));
}

TEST(SheaveCompliance, RingLoadAtTheRimDishesThePlateAsTheClosedForm) {
  const SheavePlate p = uniform_plate();
  const SheaveCompliance c = plate_compliance(p, 17, 0);
  const double P = 20000;
  const int rim = c.nodes() - 1;
  for (int i = 0; i < c.nodes(); ++i) {
    const double exact = closed_form_dishing(p, P, c.radius[i]);
    // A ring load sums the point loads on the n = 0 term: the nodal load is P.
    EXPECT_NEAR(c.value[0](i, rim) * P, exact, 2e-3 * closed_form_dishing(p, P, p.outer_radius)) << "node " << i;
  }
  EXPECT_GT(c.value[0](rim, rim), 0.0);  // away from the load's side... the way it pushes
  EXPECT_EQ(c.value[0](0, rim), 0.0);    // clamped hub
  // Slope at the rim against the closed form's by differences.
  const double h = 1e-6, b = p.outer_radius;
  const double exact_slope = (closed_form_dishing(p, P, b) - closed_form_dishing(p, P, b - h)) / h;
  EXPECT_NEAR(c.slope[0](rim, rim) * P, exact_slope, 5e-3 * std::fabs(exact_slope));
}

TEST(SheaveCompliance, InfluenceCoefficientsAreReciprocalAndConverge) {
  SheavePlate p = uniform_plate();
  p.hub_thickness = 0.02;
  p.rim_thickness = 0.008;  // a tapered sheave
  const SheaveCompliance coarse = plate_compliance(p, 9, 4), fine = plate_compliance(p, 33, 4);
  EXPECT_LT(reciprocity_error(coarse), 1e-12);
  for (int n = 0; n <= 4; ++n) {
    // The rim under a rim load, and the middle node under a rim load: the coarse mesh within 1 %.
    const double rim_f = fine.value[n](32, 32), rim_c = coarse.value[n](8, 8);
    EXPECT_NEAR(rim_c, rim_f, 0.01 * rim_f) << "n " << n;
    EXPECT_NEAR(coarse.value[n](4, 8), fine.value[n](16, 32), 0.01 * rim_f) << "n " << n;
    // Higher orders are stiffer: the deflection pattern must bend the plate round the hub.
    if (n >= 2) {
      EXPECT_LT(fine.value[n](32, 32), fine.value[n - 1](32, 32));
    }
  }
  // The modes: positive frequencies, the fundamental of each order below the next.
  for (int n = 0; n <= 4; ++n) {
    EXPECT_GT(fine.omega_sq[n](0), 0.0);
    EXPECT_LT(fine.omega_sq[n](0), fine.omega_sq[n](1));
  }
  EXPECT_GT(fine.diametral_inertia, 0.0);
}

// Writes an influence table sampled from a compliance: w(r_i, theta) for a unit load at r_j.
// The rows of the table of a compliance, as a user's FE program would write them (line numbers
// as if one header line came first); skip_row leaves one row out.
SheaveTable table_of(const SheaveCompliance& c, int angles, bool half, int skip_row = -1) {
  SheaveTable t;
  int row = 0;
  const int na = half ? angles / 2 + 1 : angles;
  for (int j = 1; j < c.nodes(); ++j) {
    for (int i = 1; i < c.nodes(); ++i) {
      for (int k = 0; k < na; ++k) {
        const double th = 2 * pi * k / angles;
        double w = 0;
        for (int n = 0; n < c.orders(); ++n) w += c.value[n](i, j) * std::cos(n * th);
        if (row++ == skip_row) continue;
        t.load_radius.push_back(c.radius[j]);
        t.radius.push_back(c.radius[i]);
        t.angle_deg.push_back(360.0 * k / angles);
        t.deflection.push_back(w);
        t.line.push_back(row + 1);
      }
    }
  }
  return t;
}

// A table of the given rows {load_radius, radius, angle_deg, deflection}, lines 2, 3, ...
SheaveTable rows_of(const std::vector<std::array<double, 4>>& rows) {
  SheaveTable t;
  for (const auto& r : rows) {
    t.load_radius.push_back(r[0]);
    t.radius.push_back(r[1]);
    t.angle_deg.push_back(r[2]);
    t.deflection.push_back(r[3]);
    t.line.push_back(int(t.line.size()) + 2);
  }
  return t;
}

TEST(SheaveCompliance, TableReproducesTheCoefficientsItWasWrittenFrom) {
  const SheavePlate p = uniform_plate();
  const SheaveCompliance c = plate_compliance(p, 9, 3);
  for (bool half : {false, true}) {
    // The table starts off the hub (node 0 has no response): the hub node is added back.
    const SheaveCompliance t = table_compliance(table_of(c, 16, half), 3, p.hub_radius, p.outer_radius);
    ASSERT_EQ(t.nodes(), c.nodes());
    for (int n = 0; n <= 3; ++n) {
      EXPECT_LT((t.value[n] - c.value[n]).cwiseAbs().maxCoeff(), 1e-9 * c.value[0].cwiseAbs().maxCoeff()) << "n " << n;
    }
    EXPECT_NEAR(t.radius[0], p.hub_radius, 1e-15);
  }
}

void expect_table_error(const SheaveTable& t, const std::string& expected_part, int order = 2, int expected_line = -1) {
  try {
    table_compliance(t, order, 0.025, 0.08);
    ADD_FAILURE() << "accepted a table with " << t.line.size() << " rows";
  } catch (const SheaveTableError& e) {
    EXPECT_NE(std::string(e.what()).find(expected_part), std::string::npos) << e.what();
    if (expected_line >= 0) {
      EXPECT_EQ(e.line(), expected_line) << e.what();
    }
  }
}

// The grid's faults (the file's own, such as a missing column or a cell that is no number, are
// the CSV reader's: tests/sim/scenario/build_sheaves_test.cpp).
TEST(SheaveCompliance, BrokenTablesAreRefusedWithTheReason) {
  expect_table_error(rows_of({}), "no rows");
  expect_table_error(rows_of({{0.05, 0.05, 0, 1e-9}, {0.05, 0.2, 0, 1e-9}}), "outside the sheave", 2, 3);
  // Load radii not the response radii.
  expect_table_error(rows_of({{0.05, 0.06, 0, 1e-9}, {0.05, 0.06, 180, 1e-9}}), "square grid");
  // An incomplete grid: a row left out.
  const SheaveCompliance c = plate_compliance(uniform_plate(), 5, 2);
  expect_table_error(table_of(c, 8, false, 3), "expected");
  // Too few angles for the order asked.
  expect_table_error(table_of(c, 4, false), "resolve");
  // Not reciprocal.
  expect_table_error(rows_of({{0.05, 0.05, 0, 1e-9},
                              {0.05, 0.05, 180, 1e-9},
                              {0.05, 0.07, 0, 1e-9},
                              {0.05, 0.07, 180, 1e-9},
                              {0.07, 0.05, 0, 5e-9},
                              {0.07, 0.05, 180, 5e-9},
                              {0.07, 0.07, 0, 9e-9},
                              {0.07, 0.07, 180, 9e-9}}),
                     "not reciprocal", 0);
}

}  // namespace
}  // namespace pushbelt
