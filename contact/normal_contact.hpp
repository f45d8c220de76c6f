// Penalty normal contact: a spring on the penetration with a damper on its rate, where the
// damped force is cut at zero so a separating contact never pulls (Hunt-Crossley's objection to
// the plain Kelvin-Voigt contact). Pure functions, shared by every contact pair of the DEM.
#pragma once

namespace pushbelt {

struct NormalContactResult {
  double force = 0;        // >= 0, pushes the bodies apart [N]
  double elastic_energy = 0;  // 1/2 k delta^2 for delta > 0 [J]
  double dissipation = 0;  // power taken out of the relative motion by the damper [W], >= 0
};

// penetration delta (> 0 in contact), its rate d(delta)/dt.
// force = max(0, k delta + c d(delta)/dt) for delta > 0, else 0. The dissipated power is the work
// rate of the non-elastic part, (force - k delta) d(delta)/dt, which is >= 0 in both branches.
inline NormalContactResult normal_contact(double stiffness, double damping, double penetration, double rate) {
  NormalContactResult r;
  if (!(penetration > 0)) return r;
  const double elastic = stiffness * penetration;
  double f = elastic + damping * rate;
  if (f < 0) f = 0;
  r.force = f;
  r.elastic_energy = 0.5 * elastic * penetration;
  r.dissipation = (f - elastic) * rate;
  return r;
}

}  // namespace pushbelt
