// GCC 12 reports false maybe-uninitialized warnings inside Eigen's AVX-512 matrix kernels.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "pulleys/sheave_compliance.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

namespace pushbelt {
namespace {

constexpr double pi = std::numbers::pi;

// The theta integral of cos^2(n theta) (and of sin^2 for n >= 1) over a turn.
double turn_integral(int order) { return order == 0 ? 2.0 * pi : pi; }

// Five-point Gauss-Legendre rule on [0, 1]: exact for the polynomial parts of the element
// integrands, close for the 1/r and h(r)^3 factors over an element a few mm long.
constexpr std::array<double, 5> gauss_x = {0.04691007703066800, 0.23076534494715845, 0.5, 0.76923465505284155,
                                           0.95308992296933200};
constexpr std::array<double, 5> gauss_w = {0.11846344252809454, 0.23931433524968324, 0.28444444444444444,
                                           0.23931433524968324, 0.11846344252809454};

// Cubic Hermite shape functions on an element of length L at xi, and their r-derivatives.
struct Hermite {
  Eigen::Vector4d N, dN, d2N;
};
Hermite hermite(double xi, double L) {
  const double x2 = xi * xi, x3 = x2 * xi;
  Hermite h;
  h.N << 1 - 3 * x2 + 2 * x3, L * (xi - 2 * x2 + x3), 3 * x2 - 2 * x3, L * (-x2 + x3);
  h.dN << (-6 * xi + 6 * x2) / L, 1 - 4 * xi + 3 * x2, (6 * xi - 6 * x2) / L, -2 * xi + 3 * x2;
  h.d2N << (-6 + 12 * xi) / (L * L), (-4 + 6 * xi) / L, (6 - 12 * xi) / (L * L), (-2 + 6 * xi) / L;
  return h;
}

std::vector<double> even_nodes(double a, double b, int n) {
  std::vector<double> r(n);
  for (int i = 0; i < n; ++i) r[i] = a + (b - a) * i / (n - 1);
  r.back() = b;
  return r;
}

}  // namespace

double SheavePlate::thickness(double r) const {
  const double f = std::clamp((r - hub_radius) / (outer_radius - hub_radius), 0.0, 1.0);
  return hub_thickness + f * (rim_thickness - hub_thickness);
}

double SheavePlate::rigidity(double r) const {
  const double h = thickness(r);
  return youngs_modulus * h * h * h / (12.0 * (1.0 - poisson_ratio * poisson_ratio));
}

// Kirchhoff plate energy for w = W(r) cos(n theta), with curvatures
//   chi_r = W'',  chi_t = W'/r - n^2 W / r^2,  chi_rt = n (W'/r - W/r^2)  (amplitudes),
//   U = c_n / 2 int D [chi_r^2 + chi_t^2 + 2 nu chi_r chi_t + 2 (1 - nu) chi_rt^2] r dr,
// and kinetic energy T = c_n / 2 int rho h W_dot^2 r dr (rotary inertia neglected).
PlateHarmonicMatrices plate_harmonic_matrices(const SheavePlate& plate, const std::vector<double>& nodes, int order,
                                              bool clamp_hub) {
  const int n_nodes = int(nodes.size());
  const int removed = clamp_hub ? 2 : 0;
  const int dofs = 2 * n_nodes - removed;
  const double cn = turn_integral(order), nu = plate.poisson_ratio, n2 = double(order) * order;
  PlateHarmonicMatrices out;
  out.stiffness = Eigen::MatrixXd::Zero(dofs, dofs);
  out.mass = Eigen::MatrixXd::Zero(dofs, dofs);
  Eigen::Matrix3d Dm;
  Dm << 1, nu, 0, nu, 1, 0, 0, 0, 2 * (1 - nu);
  for (int e = 0; e + 1 < n_nodes; ++e) {
    const double L = nodes[e + 1] - nodes[e];
    Eigen::Matrix4d ke = Eigen::Matrix4d::Zero(), me = Eigen::Matrix4d::Zero();
    for (int g = 0; g < 5; ++g) {
      const double r = nodes[e] + gauss_x[g] * L;
      const Hermite h = hermite(gauss_x[g], L);
      Eigen::Matrix<double, 3, 4> B;
      B.row(0) = h.d2N.transpose();
      B.row(1) = (h.dN / r - n2 * h.N / (r * r)).transpose();
      B.row(2) = (order * (h.dN / r - h.N / (r * r))).transpose();
      const double w = gauss_w[g] * L * r * cn;
      ke += w * plate.rigidity(r) * B.transpose() * Dm * B;
      me += w * plate.density * plate.thickness(r) * h.N * h.N.transpose();
    }
    // Element dofs (W_e, S_e, W_e+1, S_e+1) in the global numbering; a clamped hub's are dropped.
    const int global[4] = {2 * e - removed, 2 * e + 1 - removed, 2 * e + 2 - removed, 2 * e + 3 - removed};
    for (int a = 0; a < 4; ++a) {
      if (global[a] < 0) continue;
      for (int b = 0; b < 4; ++b) {
        if (global[b] < 0) continue;
        out.stiffness(global[a], global[b]) += ke(a, b);
        out.mass(global[a], global[b]) += me(a, b);
      }
    }
  }
  return out;
}

SheaveCompliance plate_compliance(const SheavePlate& plate, int nodes, int fourier_order) {
  SheaveCompliance c;
  c.radius = even_nodes(plate.hub_radius, plate.outer_radius, nodes);
  const int dofs = 2 * (nodes - 1);
  for (int n = 0; n <= fourier_order; ++n) {
    const PlateHarmonicMatrices pm = plate_harmonic_matrices(plate, c.radius, n);
    // Loads act on the W dofs only (point forces); G = K^-1 restricted to them.
    const Eigen::MatrixXd inverse = pm.stiffness.ldlt().solve(Eigen::MatrixXd::Identity(dofs, dofs));
    Eigen::MatrixXd value = Eigen::MatrixXd::Zero(nodes, nodes), slope = Eigen::MatrixXd::Zero(nodes, nodes);
    for (int i = 1; i < nodes; ++i) {
      for (int j = 1; j < nodes; ++j) {
        value(i, j) = inverse(2 * i - 2, 2 * j - 2);
        slope(i, j) = inverse(2 * i - 1, 2 * j - 2);
      }
    }
    // Exactly reciprocal: K is symmetric, the solve leaves round-off only.
    value = 0.5 * (value + value.transpose()).eval();
    c.value.push_back(value);
    c.slope.push_back(slope);

    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(pm.stiffness, pm.mass);
    const Eigen::MatrixXd& v = eig.eigenvectors();  // mass-normalised: v^T M v = I
    Eigen::MatrixXd mv = Eigen::MatrixXd::Zero(nodes, dofs), ms = Eigen::MatrixXd::Zero(nodes, dofs);
    for (int i = 1; i < nodes; ++i) {
      mv.row(i) = v.row(2 * i - 2);
      ms.row(i) = v.row(2 * i - 1);
    }
    c.omega_sq.push_back(eig.eigenvalues());
    c.mode_value.push_back(mv);
    c.mode_slope.push_back(ms);
  }
  // I about a diameter: int rho h r^2 cos^2(theta) r dr dtheta = pi int rho h r^3 dr.
  for (int e = 0; e + 1 < nodes; ++e) {
    const double L = c.radius[e + 1] - c.radius[e];
    for (int g = 0; g < 5; ++g) {
      const double r = c.radius[e] + gauss_x[g] * L;
      c.diametral_inertia += pi * gauss_w[g] * L * plate.density * plate.thickness(r) * r * r * r;
    }
  }
  return c;
}

namespace {

// The distinct values of a sorted list, merging those closer than a relative 1e-9.
std::vector<double> distinct(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v) {
    if (out.empty() || std::fabs(x - out.back()) > 1e-9 * std::max(1.0, std::fabs(x))) out.push_back(x);
  }
  return out;
}

int index_of(const std::vector<double>& grid, double x) {
  const auto it = std::lower_bound(grid.begin(), grid.end(), x - 1e-9 * std::max(1.0, std::fabs(x)));
  return int(it - grid.begin());
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// Central differences on an uneven grid, one-sided at the ends.
Eigen::MatrixXd radial_derivative(const Eigen::MatrixXd& g, const std::vector<double>& r) {
  const int n = int(r.size());
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const int lo = std::max(0, i - 1), hi = std::min(n - 1, i + 1);
    d.row(i) = (g.row(hi) - g.row(lo)) / (r[hi] - r[lo]);
  }
  return d;
}

}  // namespace

SheaveCompliance table_compliance(const SheaveTable& rows, int fourier_order, double hub_radius, double outer_radius) {
  if (rows.line.empty()) throw SheaveTableError(0, "the table has a header but no rows");
  for (std::size_t k = 0; k < rows.line.size(); ++k) {
    for (double r : {rows.load_radius[k], rows.radius[k]}) {
      if (r < hub_radius - 1e-12 || r > outer_radius + 1e-12) {
        throw SheaveTableError(rows.line[k], "radius " + num(r) + " m lies outside the sheave, from the hub " +
                                                 num(hub_radius) + " m to the rim " + num(outer_radius) + " m");
      }
    }
  }
  const std::vector<double> loads = distinct(rows.load_radius), radii = distinct(rows.radius), angles = distinct(rows.angle_deg);
  if (loads.size() != radii.size() || !std::equal(loads.begin(), loads.end(), radii.begin(), [](double a, double b) {
        return std::fabs(a - b) <= 1e-9 * std::max(1.0, a);
      })) {
    throw SheaveTableError(0, "the load radii (" + std::to_string(loads.size()) + ") must be the response radii (" +
                                  std::to_string(radii.size()) + "): one square grid");
  }
  if (radii.size() < 2) throw SheaveTableError(0, "the table needs at least two radii");
  // Angles: an even grid from 0, either a whole turn [0, 360) or the symmetric half [0, 180].
  const int na = int(angles.size());
  if (na < 2 || std::fabs(angles.front()) > 1e-9) throw SheaveTableError(0, "angle_deg must start at 0 and take at least two values");
  const bool half = std::fabs(angles.back() - 180.0) < 1e-6;
  const double spacing = half ? 180.0 / (na - 1) : 360.0 / na;
  for (int k = 0; k < na; ++k) {
    if (std::fabs(angles[k] - k * spacing) > 1e-6 * spacing) {
      throw SheaveTableError(0, "angle_deg must be an even grid over [0, 360) or [0, 180]; found " + num(angles[k]) +
                                    " where " + num(k * spacing) + " belongs");
    }
  }
  const int samples = half ? 2 * (na - 1) : na;  // over the whole turn
  if (2 * fourier_order >= samples) {
    throw SheaveTableError(0, std::to_string(na) + " angles resolve Fourier orders below " + std::to_string((samples + 1) / 2) +
                                  ", not " + std::to_string(fourier_order));
  }
  const int nr = int(radii.size());
  const std::size_t expected = std::size_t(nr) * nr * na;
  if (rows.line.size() != expected) {
    throw SheaveTableError(0, std::to_string(rows.line.size()) + " rows for " + std::to_string(nr) + " radii x " +
                                  std::to_string(nr) + " load radii x " + std::to_string(na) + " angles: expected " +
                                  std::to_string(expected));
  }
  std::vector<double> grid(expected, std::nan(""));
  for (std::size_t k = 0; k < rows.line.size(); ++k) {
    const int j = index_of(radii, rows.load_radius[k]), i = index_of(radii, rows.radius[k]), a = index_of(angles, rows.angle_deg[k]);
    double& slot = grid[(std::size_t(j) * nr + i) * na + a];
    if (!std::isnan(slot)) throw SheaveTableError(rows.line[k], "this load radius, radius and angle appear twice");
    slot = rows.deflection[k];
  }

  // Fourier coefficients by the trapezoidal rule over the turn (exact for orders below samples/2).
  const bool add_hub = radii.front() > hub_radius + 1e-9;
  const int offset = add_hub ? 1 : 0;
  SheaveCompliance c;
  if (add_hub) c.radius.push_back(hub_radius);
  c.radius.insert(c.radius.end(), radii.begin(), radii.end());
  const int n_nodes = nr + offset;
  for (int n = 0; n <= fourier_order; ++n) {
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(n_nodes, n_nodes);
    for (int j = 0; j < nr; ++j) {
      for (int i = 0; i < nr; ++i) {
        double sum = 0;
        for (int s = 0; s < samples; ++s) {
          const int a = half && s >= na ? samples - s : s;  // mirror the half turn
          const double theta = 2.0 * pi * s / samples;
          sum += grid[(std::size_t(j) * nr + i) * na + a] * std::cos(n * theta);
        }
        g(i + offset, j + offset) = sum * (2.0 * pi / samples) / turn_integral(n);
      }
    }
    c.value.push_back(g);
  }
  const double asymmetry = reciprocity_error(c);
  if (asymmetry > 0.1) {
    throw SheaveTableError(0, "the influence coefficients are not reciprocal (G(r, rho) and G(rho, r) differ by " +
                                  num(100 * asymmetry) + " % of the largest): a linear elastic sheave has symmetric ones");
  }
  for (int n = 0; n <= fourier_order; ++n) {
    c.value[n] = 0.5 * (c.value[n] + c.value[n].transpose()).eval();
    c.slope.push_back(radial_derivative(c.value[n], c.radius));
  }
  if (!(c.value[0].diagonal().minCoeff() >= 0) || !(c.value[0].diagonal().maxCoeff() > 0)) {
    throw SheaveTableError(0, "the axisymmetric deflection under a load must be away from the belt (deflection > 0 at the load)");
  }
  return c;
}

double reciprocity_error(const SheaveCompliance& c) {
  double worst = 0, scale = 0;
  for (const Eigen::MatrixXd& g : c.value) {
    for (int j = 0; j < g.cols(); ++j) {
      for (int i = 0; i < g.rows(); ++i) {
        scale = std::max(scale, std::fabs(g(i, j)));
        worst = std::max(worst, std::fabs(g(i, j) - g(j, i)));
      }
    }
  }
  return scale > 0 ? worst / scale : 0.0;
}

}  // namespace pushbelt
