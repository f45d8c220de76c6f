// Implicit axial elasticity and damping of one closed ring layer. The explicit axial springs of a
// layer set the time step (omega = 2 sqrt(EA / (l0 m)) for the alternating mode, 0.9 us at 90
// nodes of the reference ring); taken implicitly they do not. The update is linearised along the
// segment directions of the step's start: segment i (node i to node i+1, unit direction e_i)
// carries
//   T_i = EA (l_i - l0) / l0  +  tau_i,   tau_i = k s_i,   k = theta EA h / l0 + c,
// where s_i = e_i . (v+_{i+1} - v+_i) is its elongation rate at the end of the step: the elastic
// force evaluated at x + theta h v+ and the damper at v+ (theta = 1 backward Euler, 1/2 the
// midpoint of the step). With the nodes' new velocities
//   v+_j = v_j + (h / m) (F_j + tau_j e_j - tau_{j-1} e_{j-1}),
// F_j every other force on node j (the elastic tensions at the start included), the increments
// solve the cyclic tridiagonal system
//   (1/k + 2 h/m) tau_i - (h/m) (e_{i-1}.e_i) tau_{i-1} - (h/m) (e_i.e_{i+1}) tau_{i+1} = s*_i,
// s*_i = e_i . (v*_{i+1} - v*_i), v* = v + (h/m) F: one O(n) solve per layer, diagonally dominant
// (|e.e| <= 1), exact for the linearisation (the increments act only along the e_i). What the
// increments dissipate, tau_i s_i = tau_i^2 / k per segment (the damper's c s^2 and the scheme's
// theta EA h / l0 s^2), is the power the energy books take as ring damping.
#pragma once

#include <Eigen/Core>

namespace pushbelt {

struct ImplicitAxial {
  double impedance = 0;  // k = theta EA h / l0 + c [N s/m]
  double kick = 0;       // h / m [s/kg]
};

// Scratch doubles solve_implicit_axial needs for a layer of n nodes (solve_implicit_axial_layers:
// this times the layers).
inline int implicit_axial_scratch(int n) { return 8 * n; }

// The tension increments tau[0..n) of a layer of n >= 3 nodes: dir[i] the unit direction of
// segment i, vel[j] the velocity of node j at the step's start, force[j] every force on it but
// the increments. The same input gives the same bits on any thread.
void solve_implicit_axial(int n, const ImplicitAxial& a, const Eigen::Vector3d* dir, const Eigen::Vector3d* vel,
                          const Eigen::Vector3d* force, double* tau, double* scratch);

// The same for `count` layers of n nodes each, stored one after the other (layer q's segment i at
// [q * n + i] of dir, vel, force and tau), each with its own a[q]: their systems are solved side
// by side (solve_cyclic_tridiagonal_interleaved), each to the same bits as alone.
void solve_implicit_axial_layers(int n, int count, const ImplicitAxial* a, const Eigen::Vector3d* dir, const Eigen::Vector3d* vel,
                                 const Eigen::Vector3d* force, double* tau, double* scratch);

}  // namespace pushbelt
