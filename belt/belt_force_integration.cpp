#include "belt/belt_force_integration.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pushbelt {

void ArcProfile::push(double th, double S, double Q, double n, double t, double m) {
  if (!open) {
    segments.push_back({size(), size()});
    open = true;
  }
  theta.push_back(th);
  tension.push_back(S);
  compression.push_back(Q);
  normal.push_back(n);
  friction_tangential.push_back(t);
  friction_meridian.push_back(m);
  segments.back().last = size() - 1;
}

void ArcProfile::scale_forces(double k) {
  for (auto* v : {&tension, &compression, &normal, &friction_tangential, &friction_meridian}) {
    for (double& x : *v) x *= k;
  }
}

// Segments are uniform grids (the models build them so); Simpson needs an even number of
// intervals, an odd count gets one trapezoid at the end.
double arc_integral(const ArcProfile& p, const std::vector<double>& f) {
  if (f.size() != p.size()) throw std::invalid_argument("arc_integral: one value per node expected");
  double total = 0;
  for (const ArcProfile::Segment& seg : p.segments) {
    const std::size_t i0 = seg.first, i1 = seg.last;
    std::size_t intervals = i1 - i0;
    if (intervals == 0) continue;
    const double h = (p.theta[i1] - p.theta[i0]) / double(intervals);
    std::size_t simpson_end = i1;
    if (intervals % 2 == 1) {
      total += 0.5 * h * (f[i1 - 1] + f[i1]);
      simpson_end = i1 - 1;
      --intervals;
    }
    if (intervals == 0) continue;
    double sum = f[i0] + f[simpson_end];
    for (std::size_t i = i0 + 1; i < simpson_end; ++i) sum += ((i - i0) % 2 == 1 ? 4.0 : 2.0) * f[i];
    total += h / 3.0 * sum;
  }
  return total;
}

double clamping_force(const ArcProfile& p, double beta) {
  std::vector<double> axial(p.size());
  const double c = std::cos(beta), s = std::sin(beta);
  for (std::size_t i = 0; i < p.size(); ++i) axial[i] = p.normal[i] * c - p.friction_meridian[i] * s;
  return arc_integral(p, axial);
}

double friction_torque(const ArcProfile& p) {
  std::vector<double> both(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) both[i] = 2.0 * p.friction_tangential[i];
  return p.radius * arc_integral(p, both);
}

std::vector<double> normal_force_per_length(const ArcProfile& p) {
  std::vector<double> q(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) q[i] = p.normal[i] / p.radius;
  return q;
}

void finish_forces(VariatorForces& f, double beta) {
  const double pull = (f.tension_b - f.compression_b) - (f.tension_a - f.compression_a);
  f.Tp = f.primary.radius * pull;
  f.Ts = f.secondary.radius * pull;
  f.T0 = f.primary.radius * (f.tension_b - f.tension_a);
  f.Fp = clamping_force(f.primary, beta);
  f.Fs = clamping_force(f.secondary, beta);
  f.psi = f.Fp / f.Fs;
}

namespace {

bool reachable(const PsiSolver& solver, double Fs, double tau) {
  const double ref = solver.reference_torque(Fs, tau >= 0 ? 1 : -1);
  return solver.solve(tau * ref, Fs).has_value();
}

// The largest |tau| in the direction of `tau_bad` that the model still transmits, by bisection
// between tau = 0 (always reachable: no torque) and the failed value.
double reachable_limit(const PsiSolver& solver, double Fs, double tau_bad) {
  double ok = 0, bad = tau_bad;
  for (int i = 0; i < 20; ++i) {
    const double mid = 0.5 * (ok + bad);
    (reachable(solver, Fs, mid) ? ok : bad) = mid;
  }
  return ok;
}

}  // namespace

PsiCurve psi_curve(const PsiSolver& solver, double Fs, const std::vector<double>& taus) {
  PsiCurve curve;
  const double ref_pos = solver.reference_torque(Fs, 1);
  const double ref_neg = solver.reference_torque(Fs, -1);
  for (double tau : taus) {
    const double Tp = tau * (tau >= 0 ? ref_pos : ref_neg);
    std::optional<VariatorForces> f = solver.solve(Tp, Fs);
    if (!f) {
      curve.unreachable = UnreachableTorque{tau, reachable_limit(solver, Fs, tau)};
      return curve;
    }
    curve.points.push_back({tau, std::move(*f)});
  }
  return curve;
}

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> out;
  if (n < 2) throw std::invalid_argument("linspace: at least two points");
  for (int i = 0; i < n; ++i) out.push_back(i == n - 1 ? b : a + (b - a) * double(i) / double(n - 1));
  return out;
}

}  // namespace pushbelt
