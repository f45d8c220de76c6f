#include "pulleys/variator_geometry.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace pushbelt {
namespace {

constexpr double pi = std::numbers::pi;
constexpr int max_newton_iterations = 60;
constexpr double phi_tolerance = 1e-15;

BeltPath make_path(double center_distance, double Rp, double Rs, double phi) {
  BeltPath p;
  p.Rp = Rp;
  p.Rs = Rs;
  p.phi = phi;
  p.ratio = Rp / Rs;
  p.wrap_primary = pi + 2.0 * phi;
  p.wrap_secondary = pi - 2.0 * phi;
  return p;
}

// Newton iteration on phi for a residual whose derivative never vanishes on (-pi/2, pi/2). The
// step is clamped so a poor start cannot jump out of that interval.
template <class Residual>
double solve_phi(Residual residual, const char* what) {
  double phi = 0.0;
  for (int i = 0; i < max_newton_iterations; ++i) {
    auto [f, df] = residual(phi);
    if (!std::isfinite(f) || !std::isfinite(df) || df == 0.0) break;
    double step = f / df;
    if (step > 0.5) step = 0.5;
    if (step < -0.5) step = -0.5;
    phi -= step;
    if (std::fabs(phi) >= pi / 2) break;
    if (std::fabs(step) < phi_tolerance) return phi;
  }
  throw std::domain_error(std::string("belt path: no strand angle found for ") + what);
}

void check_dims(const VariatorDims& d) {
  if (!(d.center_distance > 0) || !(d.belt_length > 0) || !(d.wedge_angle > 0)) {
    throw std::domain_error("belt path: centre distance, belt length and wedge angle must be > 0");
  }
}

}  // namespace

double belt_length_of(double a, double Rp, double Rs, double phi) {
  return Rp * (pi + 2.0 * phi) + Rs * (pi - 2.0 * phi) + 2.0 * a * std::cos(phi);
}

// With Rp = rg Rs and rho = (1 - rg)/(1 + rg), eq 2.1 divided by 2a(1 + rg)/(rg - 1) gives
//   f(phi) = (pi/2 - rho phi) sin(phi) - rho cos(phi) + rho L/(2a) = 0,
//   f'(phi) = (pi/2 - rho phi) cos(phi),
// which is B.18/B.20 of the thesis with phi -> -phi (its opposite sign convention).
BeltPath belt_path_for_ratio(const VariatorDims& d, double rg) {
  check_dims(d);
  if (!(rg > 0) || !std::isfinite(rg)) throw std::domain_error("belt path: ratio must be > 0");
  const double a = d.center_distance;
  const double L = d.belt_length;
  const double rho = (1.0 - rg) / (1.0 + rg);
  double phi = 0.0;
  if (rho != 0.0) {
    phi = solve_phi(
        [&](double x) {
          const double lever = pi / 2 - rho * x;
          return std::pair{lever * std::sin(x) - rho * std::cos(x) + rho * L / (2.0 * a),
                           lever * std::cos(x)};
        },
        "this ratio");
  }
  // Rs from eq 2.1 directly: well conditioned at rg = 1, where a sin(phi)/(rg - 1) is 0/0.
  const double Rs = (L - 2.0 * a * std::cos(phi)) / (rg * (pi + 2.0 * phi) + pi - 2.0 * phi);
  if (!(Rs > 0)) throw std::domain_error("belt path: belt too short for the centre distance");
  return make_path(a, rg * Rs, Rs, phi);
}

// Eq 2.1 with sin(phi) ~ phi, cos(phi) ~ 1 - phi^2/2 and phi = (Rp - Rs)/a (B.22-B.24):
//   L = pi (Rp + Rs) + (Rp - Rs)^2 / a + 2a, and with Rp = rg Rs a quadratic in Rs.
BeltPath belt_path_quadratic(const VariatorDims& d, double rg) {
  check_dims(d);
  if (!(rg > 0) || !std::isfinite(rg)) throw std::domain_error("belt path: ratio must be > 0");
  const double a = d.center_distance;
  const double qa = (rg - 1.0) * (rg - 1.0) / a;
  const double qb = pi * (1.0 + rg);
  const double qc = -(d.belt_length - 2.0 * a);
  if (!(qc < 0)) throw std::domain_error("belt path: belt too short for the centre distance");
  // Stable root of qa Rs^2 + qb Rs + qc = 0 (qa may be zero at rg = 1).
  const double Rs = 2.0 * -qc / (qb + std::sqrt(qb * qb - 4.0 * qa * qc));
  const double Rp = rg * Rs;
  return make_path(a, Rp, Rs, (Rp - Rs) / a);
}

// Rs = Rp - a sin(phi) in eq 2.1: g(phi) = 2 pi Rp - a (pi - 2 phi) sin(phi) + 2a cos(phi) - L,
// g'(phi) = -a (pi - 2 phi) cos(phi) < 0 on (-pi/2, pi/2): one root.
BeltPath belt_path_for_primary_radius(const VariatorDims& d, double Rp) {
  check_dims(d);
  if (!(Rp > 0)) throw std::domain_error("belt path: primary radius must be > 0");
  const double a = d.center_distance;
  const double L = d.belt_length;
  const double phi = solve_phi(
      [&](double x) {
        return std::pair{2.0 * pi * Rp - a * (pi - 2.0 * x) * std::sin(x) + 2.0 * a * std::cos(x) - L,
                         -a * (pi - 2.0 * x) * std::cos(x)};
      },
      "this primary radius");
  const double Rs = Rp - a * std::sin(phi);
  if (!(Rs > 0)) throw std::domain_error("belt path: primary radius leaves no secondary radius");
  return make_path(a, Rp, Rs, phi);
}

// Rp = Rs + a sin(phi): h(phi) = 2 pi Rs + a (pi + 2 phi) sin(phi) + 2a cos(phi) - L,
// h'(phi) = a (pi + 2 phi) cos(phi) > 0.
BeltPath belt_path_for_secondary_radius(const VariatorDims& d, double Rs) {
  check_dims(d);
  if (!(Rs > 0)) throw std::domain_error("belt path: secondary radius must be > 0");
  const double a = d.center_distance;
  const double L = d.belt_length;
  const double phi = solve_phi(
      [&](double x) {
        return std::pair{2.0 * pi * Rs + a * (pi + 2.0 * x) * std::sin(x) + 2.0 * a * std::cos(x) - L,
                         a * (pi + 2.0 * x) * std::cos(x)};
      },
      "this secondary radius");
  const double Rp = Rs + a * std::sin(phi);
  if (!(Rp > 0)) throw std::domain_error("belt path: secondary radius leaves no primary radius");
  return make_path(a, Rp, Rs, phi);
}

SheavePositions sheave_positions(const VariatorDims& d, const BeltPath& path) {
  const double t = std::tan(d.wedge_angle);
  SheavePositions s;
  s.xp = 2.0 * (path.Rp - d.primary_min_radius) * t;
  s.xs = 2.0 * (path.Rs - d.secondary_min_radius) * t;
  // Primary belt plane at +xp/2, secondary at -xs/2 (opposite-side moveable sheaves), so the offset
  // is (xp + xs)/2 relative to its value at the aligned ratio.
  const BeltPath ref = belt_path_for_ratio(d, d.aligned_ratio);
  const double ref_sum = 2.0 * (ref.Rp - d.primary_min_radius) * t + 2.0 * (ref.Rs - d.secondary_min_radius) * t;
  s.misalignment = 0.5 * (s.xp + s.xs - ref_sum);
  return s;
}

BeltPath belt_path_for_primary_position(const VariatorDims& d, double xp) {
  return belt_path_for_primary_radius(d, d.primary_min_radius + xp / (2.0 * std::tan(d.wedge_angle)));
}

BeltPath belt_path_for_secondary_position(const VariatorDims& d, double xs) {
  return belt_path_for_secondary_radius(d, d.secondary_min_radius + xs / (2.0 * std::tan(d.wedge_angle)));
}

// The lowest ratio has the primary as small and the secondary as large as allowed; whichever limit
// binds first sets it. The highest ratio mirrors that.
RatioRange ratio_limits(const VariatorDims& d) {
  const LengthRange lengths = feasible_belt_lengths(d);
  if (d.belt_length < lengths.min || d.belt_length > lengths.max) {
    throw std::domain_error("ratio limits: the belt has no path within the running-radius limits");
  }
  RatioRange r;
  {
    const BeltPath p = belt_path_for_primary_radius(d, d.primary_min_radius);
    r.min = p.Rs <= d.secondary_max_radius ? p.ratio
                                           : belt_path_for_secondary_radius(d, d.secondary_max_radius).ratio;
  }
  {
    const BeltPath p = belt_path_for_primary_radius(d, d.primary_max_radius);
    r.max = p.Rs >= d.secondary_min_radius ? p.ratio
                                           : belt_path_for_secondary_radius(d, d.secondary_min_radius).ratio;
  }
  return r;
}

// L grows with both radii (dL = (pi + 2 phi) dRp + (pi - 2 phi) dRs), so the extremes are the
// (min, min) and (max, max) radius pairs.
LengthRange feasible_belt_lengths(const VariatorDims& d) {
  auto length = [&](double Rp, double Rs) {
    const double s = (Rp - Rs) / d.center_distance;
    if (std::fabs(s) >= 1.0) throw std::domain_error("belt path: radius difference exceeds the centre distance");
    return belt_length_of(d.center_distance, Rp, Rs, std::asin(s));
  };
  return {length(d.primary_min_radius, d.secondary_min_radius),
          length(d.primary_max_radius, d.secondary_max_radius)};
}

// dL = 0 gives (pi + 2 phi) dRp = -(pi - 2 phi) dRs; with Rp = rg Rs:
//   dRp/drg = Rs (pi - 2 phi) / ((pi - 2 phi) + rg (pi + 2 phi)),
//   dRs/drg = -Rs (pi + 2 phi) / ((pi - 2 phi) + rg (pi + 2 phi))   (B.1, B.2; sign restored).
RadiusDerivatives radius_derivatives(const VariatorDims& d, double rg) {
  const BeltPath p = belt_path_for_ratio(d, rg);
  const double den = (pi - 2.0 * p.phi) + rg * (pi + 2.0 * p.phi);
  return {p.Rs * (pi - 2.0 * p.phi) / den, -p.Rs * (pi + 2.0 * p.phi) / den};
}

}  // namespace pushbelt
