// What the continuous belt model (thesis 2.16-2.36) and the pushbelt model (2.37-2.46) share: the
// force state along each pulley's wrap, the integration of the sheave forces over it (eq 2.29 with
// the radius restored), the torques, Psi = Fp/Fs (2.32), and the sweep of Psi over the torque
// ratio tau (2.36). The two models differ only in how they compute the profile along the wrap.
//
// Both models see the belt on a pulley as a net pulling force P(theta) = S - Q (band tension minus
// block compression; Q = 0 for the continuous belt). Per flank and per radian of wrap the sheave
// carries a normal force n and a friction force with a tangential part t (forward on the belt) and
// a part m along the sheave face (outward on the belt). Radial and tangential balance of a belt
// element give
//     2 n sin(beta) + 2 m cos(beta) = P,      dP/dtheta = -2 t,
// and the axial force on one sheave (the clamping force, 2.29 with R dtheta) is
//     F = integral (n cos(beta) - m sin(beta)) dtheta.
// theta runs from the belt's entry on the pulley (0) to its exit (the wrap angle), in the running
// direction. Strands: B runs from the secondary into the primary, A from the primary to the
// secondary; the primary torque is Tp = Rp (P_B - P_A), positive when the primary drives, and
// Ts = Rs (P_B - P_A) = Tp / rg.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace pushbelt {

// The force state along one pulley's wrap, on uniform grids of smooth segments. The kinks and jumps
// of the distribution (start of the active arc, a band-friction kink) lie between segments, so the
// quadrature stays fourth order; consecutive segments repeat the node where they meet.
struct ArcProfile {
  struct Segment {
    std::size_t first = 0, last = 0;  // node indices, inclusive
  };
  double radius = 0;  // running radius R [m]
  double wrap = 0;    // wrapped angle [rad]
  std::vector<double> theta;                // [rad], 0 at entry
  std::vector<double> tension;              // S: belt or band tension [N]
  std::vector<double> compression;          // Q: block compression [N] (0 for a continuous belt)
  std::vector<double> normal;               // n: normal force per flank per radian [N/rad]
  std::vector<double> friction_tangential;  // t: per flank per radian, forward on the belt [N/rad]
  std::vector<double> friction_meridian;    // m: per flank per radian, outward along the face [N/rad]
  std::vector<Segment> segments;
  double inactive_arc = 0;  // arc at entry without sliding of belt (blocks) on the sheave [rad]

  std::size_t size() const { return theta.size(); }
  // Appends a node to the open segment (opening one if needed); end_segment() closes it.
  void push(double th, double S, double Q, double n, double t, double m);
  void end_segment() { open = false; }
  // Multiplies every force by k (the models are homogeneous in the force level for Coulomb friction).
  void scale_forces(double k);

  bool open = false;
};

// Integral of f(theta) over the wrap, f given at the profile's nodes: Simpson's rule on each
// segment (trapezoid on a segment of one interval, Simpson plus one trapezoid for an odd count).
double arc_integral(const ArcProfile& p, const std::vector<double>& f);

// Axial force on one sheave [N]: integral of (n cos(beta) - m sin(beta)) dtheta.
double clamping_force(const ArcProfile& p, double wedge_angle);

// Torque of the sheave friction on the belt about the shaft [N m], R * integral 2 t dtheta.
// Equals R (P_entry - P_exit) by the tangential balance; a check of any profile.
double friction_torque(const ArcProfile& p);

// Normal force per unit belt length on one flank, q_N = n / R [N/m], at every node.
std::vector<double> normal_force_per_length(const ArcProfile& p);

// The variator force state at one operating point.
struct VariatorForces {
  double ratio = 0;      // rg
  double Tp = 0;         // primary torque [N m]
  double Ts = 0;         // secondary torque [N m], Tp / rg
  double Fp = 0;         // primary clamping force [N]
  double Fs = 0;         // secondary clamping force [N]
  double psi = 0;        // Fp / Fs
  double tension_b = 0;  // band/belt tension in strand B (into the primary) [N]
  double tension_a = 0;  // in strand A (out of the primary) [N]
  double compression_b = 0;
  double compression_a = 0;
  double T0 = 0;          // torque carried by band tension alone, Rp (S_B - S_A) [N m]
  std::string regime;     // pushbelt regime of fig 2.14, empty for the continuous belt
  ArcProfile primary;
  ArcProfile secondary;
};

// Fills Fp, Fs, psi, Tp, Ts of `f` from its profiles and strand values.
void finish_forces(VariatorForces& f, double wedge_angle);

// A reduced belt model as the Psi sweep sees it.
struct PsiSolver {
  // The force state at primary torque Tp and secondary clamping force Fs, or nullopt when the
  // model cannot transmit Tp at that clamping force.
  std::function<std::optional<VariatorForces>(double Tp, double Fs)> solve;
  // The torque that tau = +1 (direction +1) or tau = -1 (direction -1) stands for at clamping
  // force Fs [N m, > 0]: the torque capacity Tmax of eq 2.35 in that direction.
  std::function<double(double Fs, int direction)> reference_torque;
};

struct PsiPoint {
  double tau = 0;
  VariatorForces forces;
};

// A requested tau beyond what the model transmits at the clamping force, and the largest |tau|
// in that direction that it does transmit (by bisection, to 1e-6).
struct UnreachableTorque {
  double tau = 0;
  double limit = 0;
};

// Psi over tau at secondary clamping force Fs. Tp = tau * reference_torque(Fs, sign(tau)).
// Returns the points, or the first unreachable tau with the reachable limit in its direction.
struct PsiCurve {
  std::vector<PsiPoint> points;
  std::optional<UnreachableTorque> unreachable;
};
PsiCurve psi_curve(const PsiSolver& solver, double Fs, const std::vector<double>& taus);

// Evenly spaced values from a to b, n >= 2 of them.
std::vector<double> linspace(double a, double b, int n);

}  // namespace pushbelt
