// How a sheave face gives way under axial load: influence coefficients per Fourier order in theta,
// from annular-plate theory (Kirchhoff plate of the sheave's thickness profile, clamped at its hub,
// free at its rim) or from a table exported from the user's FE model. docs/sheaves.md derives the
// formulas and documents the table format.
//
// The face deflection w(r, theta) (axial, positive away from the belt) under a point load P
// (axial, pushing the face away from the belt) at (rho, theta0) is, for a sheave that is the same
// all round (axisymmetric),
//   w(r, theta) = P sum_n G_n(r, rho) cos(n (theta - theta0)),   n = 0 .. fourier_order.
// G_n is kept at the radial nodes r_i with its radial slope: loads go to the nodes with hat
// weights, deflections between nodes are cubic Hermite in the nodal values and slopes; at the
// nodes the map from loads to deflections is G_n itself, symmetric (reciprocal).
#pragma once

#include <Eigen/Core>

#include <stdexcept>
#include <string>
#include <vector>

namespace pushbelt {

// A sheave seen as an annular plate: clamped to the hub, free at the rim, the thickness linear
// from hub to rim (the cone face on a disc that thins outward).
struct SheavePlate {
  double hub_radius = 0;     // inner edge, clamped [m]
  double outer_radius = 0;   // free edge [m]
  double hub_thickness = 0;  // plate thickness at the hub [m]
  double rim_thickness = 0;  // at the rim [m]
  double youngs_modulus = 0;  // [Pa]
  double poisson_ratio = 0;   // [-]
  double density = 0;         // [kg/m^3]

  double thickness(double r) const;
  // Flexural rigidity D = E h^3 / (12 (1 - nu^2)) at radius r [N m].
  double rigidity(double r) const;
};

// Influence coefficients of one sheave face, per Fourier order n.
struct SheaveCompliance {
  std::vector<double> radius;          // radial nodes r_0 < r_1 < ..., r_0 at the clamped hub [m]
  std::vector<Eigen::MatrixXd> value;  // per n: G_n(r_i, r_j) [m/N]
  std::vector<Eigen::MatrixXd> slope;  // per n: d G_n / dr at r_i for a load at r_j [1/N]
  // Free vibration of the plate per order n (plate model only, for the modal-inertia option):
  // natural frequencies squared and mass-normalised mode shapes at the nodes (values, slopes).
  std::vector<Eigen::VectorXd> omega_sq;
  std::vector<Eigen::MatrixXd> mode_value, mode_slope;
  double diametral_inertia = 0;        // of the plate about a diameter, for the tilt mode [kg m^2]

  int orders() const { return int(value.size()); }  // fourier_order + 1
  int nodes() const { return int(radius.size()); }
  bool has_modes() const { return !omega_sq.empty(); }
};

// The plate's stiffness and mass for deflections W(r) cos(n theta), on Hermite cubic elements
// between the nodes (degrees of freedom W and dW/dr per node: W_0, S_0, W_1, ...; with clamp_hub
// the hub's two are removed). Energy U = q^T K q / 2 with the theta integral (2 pi for n = 0, pi
// otherwise) inside.
struct PlateHarmonicMatrices {
  Eigen::MatrixXd stiffness, mass;
};
PlateHarmonicMatrices plate_harmonic_matrices(const SheavePlate& plate, const std::vector<double>& nodes, int order,
                                              bool clamp_hub = true);

// Influence coefficients of the plate on `nodes` radial nodes spread evenly from hub to rim.
SheaveCompliance plate_compliance(const SheavePlate& plate, int nodes, int fourier_order);

// A table that cannot be used: the line it is on (0: the whole file) and what is wrong.
class SheaveTableError : public std::runtime_error {
 public:
  SheaveTableError(int line, const std::string& problem) : std::runtime_error(problem), line_(line) {}
  int line() const { return line_; }

 private:
  int line_;
};

// The rows of an influence table of point-load responses (docs/sheaves.md), read from its CSV file
// by the scenario layer (sim/scenario/build_sheaves.cpp, through sim/core's CSV module):
//   load_radius,radius,angle_deg,deflection
// one row per response point, the deflection in m per N of axial load at (load_radius, 0).
struct SheaveTable {
  std::vector<double> load_radius, radius, angle_deg, deflection;
  std::vector<int> line;  // the file line of each row (for messages)
};

// Influence coefficients from a table: the load radii the same set as the response radii, the
// angles an even grid. A node at the hub (no deflection) is added when the table starts further
// out. Throws SheaveTableError naming the row's line (0: the whole table).
SheaveCompliance table_compliance(const SheaveTable& rows, int fourier_order, double hub_radius, double outer_radius);

// Largest relative asymmetry |G_n(i, j) - G_n(j, i)| / max |G_n| over all orders (0: reciprocal).
double reciprocity_error(const SheaveCompliance& c);

}  // namespace pushbelt
