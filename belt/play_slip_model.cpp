#include "belt/play_slip_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pushbelt {

double traction_coefficient(const VariatorForces& f, double beta) {
  return f.Tp * std::cos(beta) / (2.0 * std::min(f.Fp, f.Fs) * f.primary.radius);
}

// The strands are straight, of length a cos(phi) each, at their strand tensions.
double belt_lengthening(const VariatorForces& f, const BeltPath& path, double a, double AE) {
  const double strands = (f.tension_a + f.tension_b) * a * std::cos(path.phi);
  const double arcs = arc_integral(f.primary, f.primary.tension) * f.primary.radius +
                      arc_integral(f.secondary, f.secondary.tension) * f.secondary.radius;
  return (strands + arcs) / AE;
}

std::optional<PlaySlipPoint> play_slip(const PlaySlipParams& p, const BeltPath& path, double a, double beta,
                                       const VariatorForces& f, std::string* why) {
  if (!(p.ring_stiffness > 0) || !(p.block_thickness > 0) || !(p.initial_play >= 0)) {
    throw std::invalid_argument("play-slip model: ring stiffness and block thickness must be > 0, play >= 0");
  }
  PlaySlipPoint out;
  out.belt_lengthening = belt_lengthening(f, path, a, p.ring_stiffness);
  out.total_play = p.initial_play + out.belt_lengthening;
  // The play sits before the pulley whose incoming strand carries no compression; with no
  // compression anywhere (continuous belt, or no torque) before the driving pulley.
  if (f.compression_b == 0 && f.compression_a > 0) {
    out.gap_on_primary = true;
  } else if (f.compression_a == 0 && f.compression_b > 0) {
    out.gap_on_primary = false;
  } else {
    out.gap_on_primary = f.Tp >= 0;
  }
  const ArcProfile& arc = out.gap_on_primary ? f.primary : f.secondary;
  out.gap_arc = arc.inactive_arc;
  const double length = out.gap_arc * arc.radius;
  if (length < p.block_thickness) {
    if (why) *why = "macro-slip: the inactive arc of the " + std::string(out.gap_on_primary ? "primary" : "secondary") +
                    " holds less than one block";
    return std::nullopt;
  }
  out.slip = out.gap_on_primary ? out.total_play / length : -out.total_play / (length - out.total_play);
  out.traction = traction_coefficient(f, beta);
  return out;
}

}  // namespace pushbelt
