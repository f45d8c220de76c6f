// Variator geometry of the rigid belt path (thesis section 2.1.1 and appendix B.2-B.3).
//
// Sign convention (checked by recomputing L with eq 2.1): Rp - Rs = a sin(phi), eq 2.2, so phi > 0
// when the primary runs on the larger radius (overdrive, rg > 1). The primary wrap is pi + 2 phi,
// the secondary wrap pi - 2 phi. Appendix B.18 of the thesis is written for -phi; the residual used
// here is re-derived for this convention. All lengths in metres, angles in radians.
#pragma once

namespace pushbelt {

// What the rigid belt path depends on: the centre distance, the belt pitch length, the sheave
// half-angle and the running-radius limits of each pulley set.
struct VariatorDims {
  double center_distance = 0;       // a [m]
  double belt_length = 0;           // L, pitch length [m]
  double wedge_angle = 0;           // beta, sheave half-angle [rad]
  double primary_min_radius = 0;    // Rmp [m]
  double primary_max_radius = 0;    // [m]
  double secondary_min_radius = 0;  // Rms [m]
  double secondary_max_radius = 0;  // [m]
  double aligned_ratio = 1;         // geometric ratio at which the belt runs without misalignment
};

// The circular-arc belt path at one geometric ratio.
struct BeltPath {
  double ratio = 0;           // rg = Rp / Rs (eq 2.5)
  double Rp = 0;              // primary running radius [m]
  double Rs = 0;              // secondary running radius [m]
  double phi = 0;             // strand angle, Rp - Rs = a sin(phi) [rad]
  double wrap_primary = 0;    // pi + 2 phi [rad]
  double wrap_secondary = 0;  // pi - 2 phi [rad]
};

// Axial sheave travel (eqs 2.3, 2.4) and what it does to the belt plane.
struct SheavePositions {
  double xp = 0;  // primary moveable sheave travel from its minimum-radius position [m]
  double xs = 0;  // secondary moveable sheave travel from its minimum-radius position [m]
  // Axial offset of the belt mid-plane on the primary relative to the secondary [m], positive along
  // +z, zero at the aligned ratio. The moveable sheaves sit on opposite sides (thesis fig 2.1): the
  // primary one closes towards +z, the secondary one towards -z, and the belt plane of each pulley
  // moves by half its sheave's travel.
  double misalignment = 0;
};

struct RatioRange {
  double min = 0;
  double max = 0;
};

// Belt pitch length of a path, eq 2.1: L = Rp (pi + 2 phi) + Rs (pi - 2 phi) + 2 a cos(phi).
double belt_length_of(double center_distance, double Rp, double Rs, double phi);

// Newton iteration for phi at a given geometric ratio (appendix B.2, re-derived for phi of eq 2.2).
// Converges to |dphi| < 1e-15 rad; throws std::domain_error for rg <= 0 or a belt that has no path.
BeltPath belt_path_for_ratio(const VariatorDims& dims, double rg);

// Quadratic approximation (appendix B.3): sin(phi) ~ phi, cos(phi) ~ 1 - phi^2 / 2, phi = (Rp - Rs)/a.
// Its length error grows with phi^4; meant for quick estimates and as a check of the exact solver.
BeltPath belt_path_quadratic(const VariatorDims& dims, double rg);

// The path when one running radius is known (used by the inverse relations below).
BeltPath belt_path_for_primary_radius(const VariatorDims& dims, double Rp);
BeltPath belt_path_for_secondary_radius(const VariatorDims& dims, double Rs);

// Sheave travel (eqs 2.3, 2.4) and belt misalignment of a path.
SheavePositions sheave_positions(const VariatorDims& dims, const BeltPath& path);

// Inverse relations: the path from a moveable sheave's travel x (eq 2.3 or 2.4 solved for R).
BeltPath belt_path_for_primary_position(const VariatorDims& dims, double xp);
BeltPath belt_path_for_secondary_position(const VariatorDims& dims, double xs);

// Reachable geometric ratios: both running radii inside their [min, max] limits.
RatioRange ratio_limits(const VariatorDims& dims);

// Shortest and longest belt that has a path within the radius limits (eq 2.1 at the
// two extreme radius pairs). A belt outside this range cannot be assembled.
struct LengthRange {
  double min = 0;
  double max = 0;
};
LengthRange feasible_belt_lengths(const VariatorDims& dims);

// d(Rp)/d(rg) and d(Rs)/d(rg) at constant belt length (appendix B.1, eqs B.1-B.2).
struct RadiusDerivatives {
  double dRp = 0;
  double dRs = 0;
};
RadiusDerivatives radius_derivatives(const VariatorDims& dims, double rg);

}  // namespace pushbelt
