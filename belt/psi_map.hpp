// Psi(tau, rg) tabulated from a reduced belt model, for the variator-level models (shift laws,
// slip dynamics, safety clamping) that need Psi and the torque capacity at every instant. The
// table spans the reachable ratios (log-spaced, as LOW and OD mirror each other in ln rg) and tau
// in [-tau_edge, tau_edge]; lookups interpolate bilinearly in (ln rg, tau) and clamp at the edges.
// The table is made at one clamping force; for Coulomb friction Psi(tau) and Tmax/Fs do not depend
// on it (thesis fig 2.18), for the speed-dependent laws it is the state at that force.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <vector>

#include "belt/belt_force_integration.hpp"
#include "pulleys/shift_models.hpp"
#include "pulleys/variator_geometry.hpp"

namespace pushbelt {

class PsiMap {
 public:
  PsiMap(std::vector<double> ratios, std::vector<double> taus, std::vector<double> psi, std::vector<double> capacity_pos,
         std::vector<double> capacity_neg);

  double psi(double tau, double rg) const;
  // Tmax / Fs [m] in direction +1 or -1.
  double capacity_per_force(double rg, int direction) const;
  ClampingBalance balance() const;

  const std::vector<double>& ratios() const { return ratios_; }
  const std::vector<double>& taus() const { return taus_; }

 private:
  // Index of the cell and the weight of its upper end along ln(rg).
  std::pair<std::size_t, double> ratio_cell(double rg) const;
  std::vector<double> ratios_, taus_, psi_, cap_pos_, cap_neg_;
};

// A belt model at ratio rg, as a PsiSolver that keeps its model alive.
using PsiSolverFactory = std::function<PsiSolver(double rg)>;

template <class Model>
PsiSolver owning_psi_solver(std::shared_ptr<const Model> m) {
  return {[m](double Tp, double Fs) { return m->solve(Tp, Fs); },
          [m](double Fs, int dir) { return m->psi_solver().reference_torque(Fs, dir); }};
}

// Tabulates n_ratios x n_taus points at clamping force Fs_ref. Throws std::runtime_error when the
// model cannot reach a table point (a speed-dependent law short of the reference torque).
PsiMap build_psi_map(const PsiSolverFactory& factory, RatioRange range, int n_ratios, int n_taus, double Fs_ref,
                     double tau_edge = 0.99);

}  // namespace pushbelt
