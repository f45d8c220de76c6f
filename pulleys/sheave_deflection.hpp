// The deflection field of a sheave face driven by the contact loads of the blocks: the face's
// plate compliance (pulleys/sheave_compliance.hpp: dishing and Fourier modes in theta with their
// radial shapes) plus a rigid tilt of the sheave on its shaft (shaft bending and bearing
// clearance as a tilt spring that first takes up a clearance). The loads of one step set the
// field the contacts of the next step see (pulleys/sheave_surface.hpp). docs/sheaves.md has the
// derivations.
//
// Quasi-static response: the field is the static answer to the loads, reached by relaxation. A
// face is far softer than the block contacts on it (about 1e8 against 1e11 N/m for a wrap), so
// the static answer to one step's loads, used as is in the next, would overshoot by that ratio
// and diverge; moving each step a fraction 1 / (1 + lambda) of the way, with lambda the largest
// compliance-times-contact-stiffness eigenvalue of a full groove, is stable and converges within
// a few dozen steps, far faster than a block crosses the wrap. Modal response: the fundamental
// plate mode of each Fourier order carries its inertia and damping, the rest and the tilt respond
// quasi-statically.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "pulleys/sheave_compliance.hpp"
#include "pulleys/sheave_surface.hpp"

namespace pushbelt {

// Scenario parameters of a pulley's sheaves (variator.<pulley>.sheave.*), SI.
struct SheaveParams {
  std::string model = "none";       // none (rigid) | plate | table
  double youngs_modulus = 0, poisson_ratio = 0, density = 0;
  double hub_radius = 0, hub_thickness = 0, rim_thickness = 0;  // plate model [m]
  double fixed_tilt_stiffness = 0, moveable_tilt_stiffness = 0;  // [N m/rad], 0: no tilt
  double fixed_tilt_clearance = 0, moveable_tilt_clearance = 0;  // free tilt angle [rad]
  int fourier_order = 0;            // highest n of cos(n theta), sin(n theta)
  int radial_nodes = 0;             // plate model
  std::string table;                // influence table file (table model)
  std::string response = "quasi-static";  // quasi-static | modal
  double modal_damping_ratio = 0;   // of the fundamental plate modes [-]
};

enum class SheaveResponse { quasi_static, modal };

// One face's response to its loads (immutable during a run).
struct SheaveDeflectionModel {
  SheaveCompliance compliance;
  int fourier_order = 0;
  double tilt_stiffness = 0;   // [N m/rad]; 0: the sheave does not tilt
  double tilt_clearance = 0;   // [rad]
  SheaveResponse response = SheaveResponse::quasi_static;
  double damping_ratio = 0;
  double relaxation = 1;       // fraction of the way to the static answer per step
  // The fraction a quasi-static relaxation of the whole compliance is stable with: the same as
  // `relaxation` for a quasi-static face; for a modal one, whose relaxation covers the residual
  // only, what a static answer (the warm start's) is reached with.
  double static_relaxation = 1;
  // Modal response: per order n the fundamental mode (mass-normalised values and slopes at the
  // nodes, omega^2) and the residual flexibility of the others.
  std::vector<Eigen::VectorXd> mode_value, mode_slope;
  std::vector<double> mode_omega_sq;
  std::vector<Eigen::MatrixXd> residual_value, residual_slope;

  int terms() const { return 2 * fourier_order + 1; }
  int nodes() const { return compliance.nodes(); }
};

SheaveDeflectionModel make_sheave_deflection(const SheaveCompliance& compliance, int fourier_order, double tilt_stiffness,
                                             double tilt_clearance, SheaveResponse response, double damping_ratio);

// The tilt (about the two diameters, as the coefficients of r cos(theta) and r sin(theta)) under
// the moment m of the axial loads: the clearance is taken up smoothly (over a moment of a fifth of
// the spring's moment at the clearance angle), then the spring carries the rest.
std::array<double, 2> tilt_for_moment(const SheaveDeflectionModel& m, const std::array<double, 2>& moment);
// Energy stored by that tilt [J].
double tilt_energy(const SheaveDeflectionModel& m, const std::array<double, 2>& moment);

// How hard the block contacts of a full groove hold the face against its compliance: the largest
// eigenvalue of (compliance x contact stiffness), over running radii from r_min to r_max, for
// contact points all round at the radial offsets given, each of axial stiffness k_axial, as many
// per radian as radius / pitch.
struct ContactCoupling {
  double compliance_ratio = 0;     // lambda of the quasi-static relaxation
  double modal_omega_sq = 0;       // highest omega^2 of a fundamental mode on the contacts
};
ContactCoupling contact_coupling(const SheaveDeflectionModel& m, double k_axial, double pitch,
                                 const std::vector<double>& radial_offsets, double r_min, double r_max);

// The state of one face: the field the contacts read and what produces it.
struct SheaveFaceState {
  SheaveField field;
  std::vector<double> load;        // this step's nodal loads, term h node i at h * nodes + i [N]
  std::vector<double> held;        // the relaxed loads the quasi-static part answers
  std::vector<double> modal_q, modal_v;  // per term: fundamental-mode amplitude and rate
  std::array<double, 2> held_moment{};   // relaxed tilt moment [N m]
  std::array<double, 2> tilt{};          // [rad]
  double stored = 0;               // elastic and modal kinetic energy [J]
  double last_work = 0, last_stored_change = 0;  // of the last update, for the energy balance [J]
};

SheaveFaceState make_face_state(const SheaveDeflectionModel& m);

// Adds an axial point load P (pushing the face away from the belt) at (r, theta) to the nodal
// loads: the Fourier terms at theta times the hat weights of the two nodes around r (linear
// interpolation of the load, so a load at a node is that node's load).
inline void add_point_load(SheaveFaceState& s, double r, double cos_t, double sin_t, double P) {
  constexpr int max_terms = 33;
  double T[max_terms], dT[max_terms];
  const SheaveField& f = s.field;
  fourier_terms(f.terms, cos_t, sin_t, T, dT);
  double xi;
  const int i = field_interval(f, r, xi);
  double* load = s.load.data();
  for (int h = 0; h < f.terms; ++h) {
    load[h * f.nodes + i] += P * T[h] * (1 - xi);
    load[h * f.nodes + i + 1] += P * T[h] * xi;
  }
}

// Moves the field on by one step of dt under the loads in s.load (then cleared by the caller).
// Returns the work those loads did on the face in the step [J].
double update_face(const SheaveDeflectionModel& m, SheaveFaceState& s, double dt);

// A modal face at rest in the static answer to its held loads: each fundamental mode at its
// static amplitude phi . P / omega^2 with no rate, the field (then the full compliance's answer,
// residual plus modes) and the stored energy brought up to date by one step under s.load. For a
// state relaxed on the whole compliance (the warm start's), from which the modal response starts
// without a transient. A quasi-static face is left as it is.
void settle_modes(const SheaveDeflectionModel& m, SheaveFaceState& s, double dt);

}  // namespace pushbelt
