// What a contact takes out of the motion over one step of the DEM's integrator, for the energy
// books and every contact's work counters.
//
// Symplectic Euler kicks with the forces F_n of the state at step n, then drifts with the kicked
// velocities v_{n+1}, so the velocities v_n that step n's contacts see are the ones that moved the
// bodies from step n-1 to n. The kinetic energy changes exactly by F_n (v_n + v_{n+1}) / 2 dt per
// step; summed over the run and shifted by one step, that is the work of the force trapezoid
// (F_{n-1} + F_n) / 2 on v_n. Booking each damper's and each spring-slider's step that way (the
// latter less its spring's energy change) books what the integrated motion loses to them, up to
// one step's boundary term (dt F v / 2) and the frame changes of a step. Booking F_n . v_n instead (the rate at the start of the step) over-books every
// vibration: a lightly damped contact's c v^2 is 2 / (1 + cos(omega dt)) times its true loss. With
// the damping ratio of 0.28 a block's face modes have, that is 1.26 times at omega dt = 0.8 and 3.0
// times at the 1.3 the fastest contact modes reach at the step's safety factor of 0.8
// (tests/contact/step_dissipation_test.cpp). A sticking spring-slider books k |v|^2 dt / 2 a step
// of loss that it does not have.
#pragma once

#include <Eigen/Core>

namespace pushbelt {

// The power a contact force dissipates over the step that ends at the current state [W]:
//   -(force_before + force) / 2 . v_rel - (elastic - elastic_before) / dt
// force_before, elastic_before: the force on the first body and the elastic energy that goes with
// it at the step before (zero for a contact that was open); force, elastic: the same now (zero
// for one that has just opened); v_rel: the first body's velocity relative to the second at the
// contact now. For a damper alone both energies are zero; for a spring-slider they are its
// spring's. Positive on average; a single step of a vibrating contact may come out negative.
inline double step_dissipation(const Eigen::Vector3d& force_before, double elastic_before, const Eigen::Vector3d& force,
                               double elastic, const Eigen::Vector3d& v_rel, double dt) {
  return -0.5 * (force_before + force).dot(v_rel) - (elastic - elastic_before) / dt;
}

// The damper's part of a penalty contact's normal force [N]: the force less its spring's
// k delta, negative where the cut at zero (contact/normal_contact.hpp) takes back the spring's
// push; zero for an open contact. The normal spring's own energy is not a loss: its step's share
// of the books is the stored energy's, and what the step's geometry makes of it stays in the
// energy balance's residual, where the integrator's error belongs.
inline double normal_damper_force(double stiffness, double normal_force, double penetration) {
  return normal_force > 0 || penetration > 0 ? normal_force - stiffness * (penetration > 0 ? penetration : 0.0) : 0.0;
}

// A ring segment's axial damper (tension c rate along the segment, pulling its ends together
// while it lengthens) over the step, from its elongation rate before and now [W].
inline double segment_damper_dissipation(double damping, double rate_before, double rate) {
  return 0.5 * damping * (rate_before + rate) * rate;
}

}  // namespace pushbelt
