// Coefficient of restitution of the penalty contact of contact/normal_contact.hpp: a linear
// spring k with a dashpot c whose force is cut at zero, so the bodies part when k delta + c
// d(delta)/dt reaches zero (before delta does). For a collision of effective mass m the outcome
// depends only on the damping ratio zeta = c / (2 sqrt(k m)); solving the linear oscillator up to
// that instant gives the exact closed forms
//   zeta < 1:  e = exp(-zeta (pi - 2 asin zeta) / sqrt(1 - zeta^2))
//   zeta = 1:  e = exp(-2)
//   zeta > 1:  e = exp(-2 zeta acosh(zeta) / sqrt(zeta^2 - 1))
// (the separation angle is pi - 2 asin zeta, resp. 2 acosh zeta, and the factor in front of the
// exponential is exactly one in both branches). For small zeta, e -> exp(-pi zeta), the familiar
// Kelvin-Voigt value; e falls monotonically to 0 as zeta grows (e ~ 1 / (4 zeta^2)).
// A scenario gives the restitution, which a researcher can measure or estimate; the model needs
// the damping ratio, hence the inverse.
#pragma once

namespace pushbelt {

// e(zeta) for zeta >= 0.
double restitution_of_damping_ratio(double zeta);

// The zeta >= 0 with restitution_of_damping_ratio(zeta) == e, for e in (0, 1]; e = 1 gives 0.
double damping_ratio_for_restitution(double e);

}  // namespace pushbelt
