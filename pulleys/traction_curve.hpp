// The traction curve mu_eff(nu) as a piecewise-linear function of slip (thesis eq 3.40 and fig 4.5:
// "three different slopes are used to approximate the traction curve"), shared by the dynamic slip
// model, its stability analysis and the efficiency model. Each piece is mu = M_nu nu + M0 (3.40) and
// the pieces join continuously; the curve starts at mu(0) = 0 (no traction without slip, fig 3.1)
// and is odd in nu (reverse torque, reverse slip). The thesis's ratio term M_r rg is left out: the
// fitted curves of fig 4.5 are per ratio, so a scenario per ratio carries its own curve.
#pragma once

#include <optional>
#include <vector>

namespace pushbelt {

struct TractionPiece {
  double slope = 0;   // M_nu [-]
  double offset = 0;  // M0 [-]: mu = slope * nu + offset on this piece
};

class TractionCurve {
 public:
  // knees: slips where the slope changes, ascending, > 0; slopes: one more than knees. The first
  // slope must be positive (micro-slip exists). Throws std::invalid_argument otherwise.
  TractionCurve(std::vector<double> knees, std::vector<double> slopes);

  double mu(double nu) const;
  // The piece that holds nu (at a knee, the piece above it): M_nu and M0 of 3.40.
  TractionPiece piece(double nu) const;
  double slope(double nu) const { return piece(nu).slope; }

  // The largest traction over nu >= 0 and the slip where the curve first reaches it (the end of
  // micro-slip, where the slope first turns non-positive).
  double peak_mu() const { return peak_mu_; }
  double peak_slip() const { return peak_slip_; }

  // The smallest slip nu >= 0 with mu(nu) = target (on the rising, micro-slip branch); nullopt
  // for a target above the peak or below zero.
  std::optional<double> micro_slip_for(double target) const;

 private:
  std::vector<double> knees_, slopes_;
  double peak_mu_ = 0, peak_slip_ = 0;
};

}  // namespace pushbelt
