// GCC 12 reports false maybe-uninitialized warnings inside Eigen's AVX-512 matrix kernels.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "pulleys/sheave_deflection.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pushbelt {
namespace {

constexpr int max_nodes = 80;

// The Fourier order of term h (1, cos t, sin t, cos 2t, ...).
inline int order_of(int h) { return (h + 1) / 2; }

// The clearance is taken up over a moment of this fraction of k * clearance.
constexpr double clearance_smoothing = 0.2;

double clearance_moment(const SheaveDeflectionModel& m) { return clearance_smoothing * m.tilt_stiffness * m.tilt_clearance; }

// Largest eigenvalue of G K for symmetric positive semi-definite G and K: that of K^1/2 G K^1/2.
double largest_product_eigenvalue(const Eigen::MatrixXd& G, const Eigen::MatrixXd& K) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ek(K);
  const Eigen::VectorXd root = ek.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  const Eigen::MatrixXd Kh = ek.eigenvectors() * root.asDiagonal() * ek.eigenvectors().transpose();
  const Eigen::MatrixXd S = Kh * G * Kh;
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (S + S.transpose()), Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
}

}  // namespace

SheaveDeflectionModel make_sheave_deflection(const SheaveCompliance& compliance, int fourier_order, double tilt_stiffness,
                                             double tilt_clearance, SheaveResponse response, double damping_ratio) {
  if (compliance.orders() < fourier_order + 1) throw std::invalid_argument("sheave deflection: compliance lacks Fourier orders");
  if (compliance.nodes() < 2 || compliance.nodes() > max_nodes) throw std::invalid_argument("sheave deflection: 2 to 80 radial nodes");
  if (tilt_stiffness > 0 && fourier_order < 1) throw std::invalid_argument("sheave deflection: a tilt needs Fourier order 1");
  SheaveDeflectionModel m;
  m.compliance = compliance;
  m.fourier_order = fourier_order;
  m.tilt_stiffness = tilt_stiffness;
  m.tilt_clearance = tilt_stiffness > 0 ? tilt_clearance : 0.0;
  m.response = response;
  m.damping_ratio = damping_ratio;
  if (response == SheaveResponse::modal) {
    if (!compliance.has_modes()) throw std::invalid_argument("sheave deflection: modal response needs the plate's modes");
    for (int n = 0; n <= fourier_order; ++n) {
      const Eigen::VectorXd phi_w = compliance.mode_value[n].col(0), phi_s = compliance.mode_slope[n].col(0);
      const double w2 = compliance.omega_sq[n](0);
      m.mode_value.push_back(phi_w);
      m.mode_slope.push_back(phi_s);
      m.mode_omega_sq.push_back(w2);
      // G = sum over modes of phi phi^T / omega^2: what the fundamental does not carry.
      m.residual_value.push_back(compliance.value[n] - phi_w * phi_w.transpose() / w2);
      m.residual_slope.push_back(compliance.slope[n] - phi_s * phi_w.transpose() / w2);
    }
  }
  return m;
}

std::array<double, 2> tilt_for_moment(const SheaveDeflectionModel& m, const std::array<double, 2>& M) {
  if (!(m.tilt_stiffness > 0)) return {0.0, 0.0};
  double f = 1.0 / m.tilt_stiffness;
  if (m.tilt_clearance > 0) {
    const double M0 = clearance_moment(m);
    f += m.tilt_clearance / std::sqrt(M[0] * M[0] + M[1] * M[1] + M0 * M0);
  }
  return {f * M[0], f * M[1]};
}

// E = M theta(M) - int theta dM: |M|^2 / (2k) + c (|M|^2 / s - s + M0), s = sqrt(|M|^2 + M0^2).
double tilt_energy(const SheaveDeflectionModel& m, const std::array<double, 2>& M) {
  if (!(m.tilt_stiffness > 0)) return 0.0;
  const double M2 = M[0] * M[0] + M[1] * M[1];
  double e = 0.5 * M2 / m.tilt_stiffness;
  if (m.tilt_clearance > 0) {
    const double M0 = clearance_moment(m);
    const double s = std::sqrt(M2 + M0 * M0);
    e += m.tilt_clearance * (M2 / s - s + M0);
  }
  return e;
}

ContactCoupling contact_coupling(const SheaveDeflectionModel& m, double k_axial, double pitch,
                                 const std::vector<double>& radial_offsets, double r_min, double r_max) {
  const SheaveCompliance& c = m.compliance;
  const int N = c.nodes();
  SheaveField probe;
  probe.nodes = N;
  probe.radius = c.radius;
  ContactCoupling out;
  const int samples = 16;
  for (int k = 0; k < samples; ++k) {
    const double R = r_min + (r_max - r_min) * k / (samples - 1);
    // Contact stiffness on the nodal values per unit of the theta integral, for all points round.
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(N, N);
    for (double y : radial_offsets) {
      double xi;
      const int i = field_interval(probe, R + y, xi);
      const double w[2] = {1 - xi, xi};
      for (int a = 0; a < 2; ++a) {
        for (int b = 0; b < 2; ++b) K(i + a, i + b) += k_axial * (R / pitch) * w[a] * w[b];
      }
    }
    for (int n = 0; n <= m.fourier_order; ++n) {
      const double cn = n == 0 ? 2.0 * std::numbers::pi : std::numbers::pi;
      Eigen::MatrixXd G = c.value[n];
      if (n == 1 && m.tilt_stiffness > 0) {
        // The tilt adds r_i r_j times its stiffest-to-softest (tangent) compliance.
        double f = 1.0 / m.tilt_stiffness;
        if (m.tilt_clearance > 0) f += m.tilt_clearance / clearance_moment(m);
        const Eigen::Map<const Eigen::VectorXd> r(c.radius.data(), N);
        G += f * r * r.transpose();
      }
      out.compliance_ratio = std::max(out.compliance_ratio, largest_product_eigenvalue(G, cn * K));
      if (m.response == SheaveResponse::modal) {
        const Eigen::VectorXd& phi = m.mode_value[n];
        out.modal_omega_sq = std::max(out.modal_omega_sq, m.mode_omega_sq[n] + cn * phi.dot(K * phi));
      }
    }
  }
  return out;
}

SheaveFaceState make_face_state(const SheaveDeflectionModel& m) {
  SheaveFaceState s;
  SheaveField& f = s.field;
  f.nodes = m.nodes();
  f.terms = m.terms();
  f.radius = m.compliance.radius;
  const double spacing = (f.radius.back() - f.radius.front()) / (f.nodes - 1);
  f.even = true;
  for (int i = 0; i < f.nodes; ++i) f.even = f.even && std::fabs(f.radius[i] - (f.radius[0] + i * spacing)) < 1e-9 * f.radius.back();
  f.inv_spacing = 1.0 / spacing;
  f.table.assign(std::size_t(f.nodes) * 3 * f.terms, 0.0);
  s.load.assign(std::size_t(f.nodes) * f.terms, 0.0);
  s.held.assign(s.load.size(), 0.0);
  s.modal_q.assign(f.terms, 0.0);
  s.modal_v.assign(f.terms, 0.0);
  return s;
}

double update_face(const SheaveDeflectionModel& m, SheaveFaceState& s, double dt) {
  SheaveField& f = s.field;
  const int N = f.nodes, H = f.terms;
  const double* r = f.radius.data();
  const bool modal = m.response == SheaveResponse::modal;

  // The tilt moment of the axial loads: the first-order nodal loads weighted by radius (the hat
  // weights reproduce r exactly).
  std::array<double, 2> moment{0.0, 0.0};
  if (H >= 3) {
    for (int i = 0; i < N; ++i) {
      moment[0] += r[i] * s.load[std::size_t(N) + i];
      moment[1] += r[i] * s.load[2 * std::size_t(N) + i];
    }
  }
  const double a = m.relaxation;
  for (std::size_t k = 0; k < s.load.size(); ++k) s.held[k] += a * (s.load[k] - s.held[k]);
  for (int k = 0; k < 2; ++k) s.held_moment[k] += a * (moment[k] - s.held_moment[k]);
  s.tilt = tilt_for_moment(m, s.held_moment);

  double work = 0, stored = tilt_energy(m, s.held_moment);
  for (int h = 0; h < H; ++h) {
    const int n = order_of(h);
    const Eigen::MatrixXd& G = modal ? m.residual_value[n] : m.compliance.value[n];
    const Eigen::MatrixXd& Gs = modal ? m.residual_slope[n] : m.compliance.slope[n];
    const double* held = &s.held[std::size_t(h) * N];
    const double* load = &s.load[std::size_t(h) * N];
    double w[max_nodes] = {}, slope[max_nodes] = {};
    // Column by column (Eigen stores columns contiguously); loaded nodes only.
    for (int j = 0; j < N; ++j) {
      if (held[j] == 0.0) continue;
      const double* gc = G.data() + std::size_t(j) * N;
      const double* sc = Gs.data() + std::size_t(j) * N;
      for (int i = 0; i < N; ++i) {
        w[i] += gc[i] * held[j];
        slope[i] += sc[i] * held[j];
      }
    }
    for (int i = 0; i < N; ++i) stored += 0.5 * held[i] * w[i];
    if (modal) {
      // Implicit in the mode's own stiffness and damping (any omega dt is stable), explicit in the
      // contact loads.
      const double w2 = m.mode_omega_sq[n], wn = std::sqrt(w2);
      const Eigen::VectorXd& phi = m.mode_value[n];
      double Q = 0;
      for (int i = 0; i < N; ++i) Q += phi(i) * load[i];
      double& q = s.modal_q[h];
      double& v = s.modal_v[h];
      v = (v + dt * (Q - w2 * q)) / (1.0 + 2.0 * m.damping_ratio * wn * dt + w2 * dt * dt);
      q += dt * v;
      for (int i = 0; i < N; ++i) {
        w[i] += phi(i) * q;
        slope[i] += m.mode_slope[n](i) * q;
      }
      stored += 0.5 * (v * v + w2 * q * q);
    }
    if (h == 1 || h == 2) {
      for (int i = 0; i < N; ++i) {
        w[i] += s.tilt[h - 1] * r[i];
        slope[i] += s.tilt[h - 1];
      }
    }
    for (int i = 0; i < N; ++i) {
      double* p = f.node(i);
      work += load[i] * (w[i] - p[h]);
      p[2 * H + h] = (w[i] - p[h]) / dt;
      p[h] = w[i];
      p[H + h] = slope[i];
    }
  }
  s.stored = stored;
  // |w| between nodes i and i+1 is at most max(|w_i|, |w_i+1|) + L/4 max(|w_r|) (the Hermite
  // basis: h00 + h01 = 1, |h10| + |h11| <= L/4), and every Fourier term is at most its coefficient.
  double value = 0, slope = 0, longest = 0;
  for (int i = 0; i < N; ++i) {
    const double* p = f.node(i);
    double v = 0, sl = 0;
    for (int h = 0; h < H; ++h) {
      v += std::fabs(p[h]);
      sl += std::fabs(p[H + h]);
    }
    value = std::max(value, v);
    slope = std::max(slope, sl);
    if (i + 1 < N) longest = std::max(longest, r[i + 1] - r[i]);
  }
  f.largest_deflection = value + 0.25 * longest * slope;
  return work;
}

void settle_modes(const SheaveDeflectionModel& m, SheaveFaceState& s, double dt) {
  if (m.response != SheaveResponse::modal) return;
  const int N = s.field.nodes, H = s.field.terms;
  for (int h = 0; h < H; ++h) {
    const int n = order_of(h);
    const Eigen::VectorXd& phi = m.mode_value[n];
    double Q = 0;
    for (int i = 0; i < N; ++i) Q += phi(i) * s.held[std::size_t(h) * N + i];
    s.modal_q[h] = m.mode_omega_sq[n] > 0 ? Q / m.mode_omega_sq[n] : 0.0;
    s.modal_v[h] = 0.0;
  }
  update_face(m, s, dt);
}

}  // namespace pushbelt
