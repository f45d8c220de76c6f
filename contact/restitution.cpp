#include "contact/restitution.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pushbelt {

double restitution_of_damping_ratio(double zeta) {
  if (!(zeta >= 0) || !std::isfinite(zeta)) throw std::invalid_argument("damping ratio must be finite and >= 0");
  // At zeta = 1 both exponents are 0/0 with the limit 2; their slope there is of order one, so
  // the limit stands in within 1e-9 of it (the branches themselves keep 12 digits that close).
  if (std::fabs(zeta - 1.0) < 1e-9) return std::exp(-2.0);
  if (zeta < 1.0) return std::exp(-zeta * (std::numbers::pi - 2.0 * std::asin(zeta)) / std::sqrt(1.0 - zeta * zeta));
  return std::exp(-2.0 * zeta * std::acosh(zeta) / std::sqrt(zeta * zeta - 1.0));
}

// e(zeta) falls monotonically from 1, so bisection on a bracket that doubles until it holds e is
// safe for every e in (0, 1]; 200 halvings reach the double resolution of any bracket.
double damping_ratio_for_restitution(double e) {
  if (!(e > 0 && e <= 1)) throw std::invalid_argument("restitution must lie in (0, 1]");
  if (e == 1.0) return 0.0;
  double lo = 0.0, hi = 1.0;
  while (restitution_of_damping_ratio(hi) > e) {
    lo = hi;
    hi *= 2.0;
  }
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (restitution_of_damping_ratio(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace pushbelt
