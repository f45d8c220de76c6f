// Continuous belt model (thesis 2.2.1, eqs 2.16-2.36): a belt with axial stiffness AE and no
// bending stiffness on rigid pulleys, any friction law of fig 2.4, a constant slip angle gamma.
//
// Re-derived balance of a belt element R dtheta (two flanks, q_N per flank and unit length,
// friction w = mu(v) q_N per flank and unit length, signed like the sliding speed v, in the sheave
// face at angle gamma to the running direction):
//   radial      S = 2R (q_N sin(beta) - |w| sin(gamma) cos(beta))                      (2.20)
//   tangential  dS/dtheta = 2R w cos(gamma)                                            (2.21)
//   so          dS/dtheta = mu S cos(gamma) / (sin(beta) - |mu| sin(gamma) cos(beta))   (2.24)
// with a signed mu; for gamma = 0 it is dS/dtheta = mu(v) S / sin(beta) (2.25 reads
// -mu S / sin(beta): the driving pulley's sign). gamma > 0 is the thesis's sign in 2.18 on both
// pulleys: the radial part of the friction on the belt points to the shaft (a belt spiralling
// outward over both sheaves). Only with this fixed direction does the thesis's continuous fit
// (mu 0.1, gamma 0.8) land where its pushbelt fit does, as its conclusion (2.2.4) says; a radial
// part turning with the friction (the pushbelt model's reading of gamma) would move Psi far off.
// Sheave force (2.29 with the radius restored): F = integral R (q_N cos(beta) + |w| sin(gamma)
// sin(beta)) dtheta.
//
// v is the sliding speed of the belt over the sheave, positive when the belt runs faster. The belt
// enters a pulley with the strain of its strand; afterwards v = v_e + v_b (eps - eps_entry) with
// eps = S/AE and v_b = wp Rp (2.26-2.28). For the set-valued laws (coulomb, static, stribeck) v_e = 0
// and the belt sticks (the inactive arc, S constant) until, in the active arc at the exit, it
// slides and the tension changes to the next strand's. For the single-valued laws (viscous,
// viscoplastic, continuous-stribeck) the belt slides everywhere and the entry sliding speed v_e is
// what makes the tension reach the next strand's: a shooting problem. The laws act per contact:
// one flank of one belt length `contact_length` (a block) carries FN = q_N * contact_length.
#pragma once

#include <optional>

#include "belt/belt_force_integration.hpp"
#include "contact/friction.hpp"
#include "pulleys/variator_geometry.hpp"

namespace pushbelt {

struct ContinuousBeltParams {
  VariatorDims dims;
  FrictionLaw law;             // belt-sheave law; law.mu is the model's fitted coefficient
  double slip_angle = 0;       // gamma [rad]
  double axial_stiffness = 0;  // AE [N]
  double contact_length = 0;   // belt length per friction contact [m]
  double primary_speed = 0;    // wp [rad/s]; the belt speed is wp Rp
  int steps = 200;             // RK4 steps over a whole wrap (fewer over shorter arcs)
};

class ContinuousBeltModel {
 public:
  // Throws std::invalid_argument for parameters the model cannot use (self-locking friction,
  // non-positive stiffness, a ratio without a belt path).
  ContinuousBeltModel(const ContinuousBeltParams& params, double ratio);

  const BeltPath& path() const { return path_; }

  // The force state at primary torque Tp and secondary clamping force Fs; nullopt when the belt
  // cannot transmit Tp at Fs.
  std::optional<VariatorForces> solve(double Tp, double Fs) const;

  // Largest torque this model transmits at clamping force Fs in direction +1 (primary drives) or -1.
  double torque_capacity(double Fs, int direction) const;

  // The torque that tau = +-1 stands for (eq 2.35): the capacity at Fs of the same model with
  // Coulomb friction of coefficient law.mu and the same gamma. For Coulomb friction it is the
  // model's own capacity; the other laws are compared at the same tau as the thesis does.
  double reference_torque(double Fs, int direction) const;

  PsiSolver psi_solver() const;

  // One pulley's wrap with entry tension S_in and exit tension S_out; nullopt if not reachable.
  std::optional<ArcProfile> solve_arc(bool primary, double S_in, double S_out) const;

  // Largest |S_out - S_in| one pulley reaches from entry tension S_in in direction sigma
  // (+1: tension rises, the driven pulley; -1: falls, the driving pulley).
  double arc_capacity(bool primary, double S_in, int sigma) const;

 private:
  struct Arc {
    double radius, wrap;
  };
  struct Contact {
    double qn;  // normal force per flank per unit length [N/m]
    double w;   // friction force per flank per unit length, signed like v [N/m]
  };

  Arc arc(bool primary) const { return primary ? Arc{path_.Rp, path_.wrap_primary} : Arc{path_.Rs, path_.wrap_secondary}; }
  Contact contact(double radius, double S, double v) const;
  double sliding_speed(double delta_S, double v_entry, int sigma) const;
  // Integrates the tension change dS = S - S_in from theta_start (sliding from there on) to the
  // exit; returns dS at the exit and, when `out` is given, records the profile from the entry.
  double integrate(const Arc& a, double S_in, int sigma, double theta_start, double v_entry, ArcProfile* out) const;
  double reach_with_entry_speed(const Arc& a, double S_in, int sigma, double log_v) const;
  // Log of the entry sliding speed that gives a tension change `target` (single-valued laws), on
  // the micro-slip side of the traction peak; nullopt when the peak reach is below the target.
  std::optional<double> entry_speed_for(const Arc& a, double S_in, int sigma, double target) const;
  double single_valued_capacity(const Arc& a, double S_in, int sigma) const;
  std::optional<VariatorForces> assemble(double S_b, double S_a) const;
  // Largest tension difference both pulleys carry with slack tension S_low, torque direction dir.
  double tension_difference_capacity(double S_low, int direction) const;

  ContinuousBeltParams p_;
  BeltPath path_;
  bool set_valued_;
  double belt_speed_;
};

}  // namespace pushbelt
