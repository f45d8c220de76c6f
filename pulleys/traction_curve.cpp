#include "pulleys/traction_curve.hpp"

#include <cmath>
#include <stdexcept>

namespace pushbelt {

TractionCurve::TractionCurve(std::vector<double> knees, std::vector<double> slopes)
    : knees_(std::move(knees)), slopes_(std::move(slopes)) {
  if (knees_.empty()) throw std::invalid_argument("traction curve: needs at least one knee (the end of micro-slip)");
  if (slopes_.size() != knees_.size() + 1) throw std::invalid_argument("traction curve: one slope more than knees");
  if (!(slopes_.front() > 0)) throw std::invalid_argument("traction curve: the micro-slip slope must be > 0");
  for (std::size_t i = 0; i < knees_.size(); ++i) {
    if (!(knees_[i] > (i == 0 ? 0.0 : knees_[i - 1]))) throw std::invalid_argument("traction curve: knees must be > 0 and ascending");
  }
  // The peak: the first knee after which the curve no longer rises (or the last knee when a later
  // piece falls; an ever-rising curve has no finite peak and keeps the last knee's value).
  peak_slip_ = 0;
  peak_mu_ = 0;
  for (std::size_t i = 0; i < knees_.size(); ++i) {
    const double m = mu(knees_[i]);
    if (m > peak_mu_) {
      peak_mu_ = m;
      peak_slip_ = knees_[i];
    }
    if (slopes_[i + 1] <= 0) break;
  }
}

TractionPiece TractionCurve::piece(double nu) const {
  const double a = std::fabs(nu);
  double offset = 0, start = 0;
  std::size_t i = 0;
  for (; i < knees_.size() && a >= knees_[i]; ++i) {
    offset += slopes_[i] * (knees_[i] - start);
    start = knees_[i];
  }
  // Piece i: mu = offset + slope (a - start) = slope a + (offset - slope start), odd in nu.
  const double s = slopes_[i], m0 = offset - slopes_[i] * start;
  return nu >= 0 ? TractionPiece{s, m0} : TractionPiece{s, -m0};
}

double TractionCurve::mu(double nu) const {
  const TractionPiece p = piece(nu);
  return p.slope * nu + p.offset;
}

std::optional<double> TractionCurve::micro_slip_for(double target) const {
  if (target < 0 || target > peak_mu_) return std::nullopt;
  double start = 0, m = 0;
  for (std::size_t i = 0; i < knees_.size(); ++i) {
    const double m_end = m + slopes_[i] * (knees_[i] - start);
    if (target <= m_end && slopes_[i] > 0) return start + (target - m) / slopes_[i];
    start = knees_[i];
    m = m_end;
  }
  return std::nullopt;
}

}  // namespace pushbelt
