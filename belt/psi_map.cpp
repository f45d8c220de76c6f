#include "belt/psi_map.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace pushbelt {

PsiMap::PsiMap(std::vector<double> ratios, std::vector<double> taus, std::vector<double> psi, std::vector<double> cap_pos,
               std::vector<double> cap_neg)
    : ratios_(std::move(ratios)), taus_(std::move(taus)), psi_(std::move(psi)), cap_pos_(std::move(cap_pos)), cap_neg_(std::move(cap_neg)) {
  if (ratios_.size() < 2 || taus_.size() < 2 || psi_.size() != ratios_.size() * taus_.size() ||
      cap_pos_.size() != ratios_.size() || cap_neg_.size() != ratios_.size()) {
    throw std::invalid_argument("Psi map: inconsistent table sizes");
  }
}

std::pair<std::size_t, double> PsiMap::ratio_cell(double rg) const {
  const double x = std::log(std::clamp(rg, ratios_.front(), ratios_.back()));
  std::size_t i = std::upper_bound(ratios_.begin(), ratios_.end(), std::exp(x)) - ratios_.begin();
  i = std::clamp<std::size_t>(i, 1, ratios_.size() - 1) - 1;
  const double a = std::log(ratios_[i]), b = std::log(ratios_[i + 1]);
  return {i, std::clamp((x - a) / (b - a), 0.0, 1.0)};
}

double PsiMap::psi(double tau, double rg) const {
  const auto [i, wr] = ratio_cell(rg);
  const double t = std::clamp(tau, taus_.front(), taus_.back());
  std::size_t j = std::upper_bound(taus_.begin(), taus_.end(), t) - taus_.begin();
  j = std::clamp<std::size_t>(j, 1, taus_.size() - 1) - 1;
  const double wt = std::clamp((t - taus_[j]) / (taus_[j + 1] - taus_[j]), 0.0, 1.0);
  const std::size_t n = taus_.size();
  auto at = [&](std::size_t r, std::size_t c) { return psi_[r * n + c]; };
  const double lo = at(i, j) + wt * (at(i, j + 1) - at(i, j));
  const double hi = at(i + 1, j) + wt * (at(i + 1, j + 1) - at(i + 1, j));
  return lo + wr * (hi - lo);
}

double PsiMap::capacity_per_force(double rg, int direction) const {
  const auto [i, w] = ratio_cell(rg);
  const std::vector<double>& c = direction >= 0 ? cap_pos_ : cap_neg_;
  return c[i] + w * (c[i + 1] - c[i]);
}

ClampingBalance PsiMap::balance() const {
  auto self = std::make_shared<const PsiMap>(*this);
  return {[self](double tau, double rg) { return self->psi(tau, rg); },
          [self](double rg, int dir) { return self->capacity_per_force(rg, dir); }};
}

PsiMap build_psi_map(const PsiSolverFactory& factory, RatioRange range, int n_ratios, int n_taus, double Fs_ref, double tau_edge) {
  std::vector<double> ratios, psi, cap_pos, cap_neg;
  const std::vector<double> taus = linspace(-tau_edge, tau_edge, n_taus);
  for (int i = 0; i < n_ratios; ++i) {
    const double rg = range.min * std::pow(range.max / range.min, double(i) / double(n_ratios - 1));
    ratios.push_back(rg);
    const PsiSolver solver = factory(rg);
    const PsiCurve curve = psi_curve(solver, Fs_ref, taus);
    if (curve.unreachable) {
      throw std::runtime_error("Psi map: the belt model does not reach tau = " + std::to_string(curve.unreachable->tau) +
                               " at rg = " + std::to_string(rg));
    }
    for (const PsiPoint& p : curve.points) psi.push_back(p.forces.psi);
    cap_pos.push_back(solver.reference_torque(Fs_ref, 1) / Fs_ref);
    cap_neg.push_back(solver.reference_torque(Fs_ref, -1) / Fs_ref);
  }
  return PsiMap(std::move(ratios), taus, std::move(psi), std::move(cap_pos), std::move(cap_neg));
}

}  // namespace pushbelt
