// The sheave face as a contact surface: the cone z = c + side r tan(beta) of the sheave plus its
// deflection field, u = side w(r, theta), with w the axial deflection away from the belt
// (pulleys/sheave_deflection.hpp computes it from the contact loads). The field adds to the cone's
// axial position and tilts its normal, so contact code asks only for the gap, normal and surface
// velocity at a point and never sees the cone or the field itself. Without a field (rigid
// sheaves) the face is the plain cone.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace pushbelt {

// Deflection w(r, theta) of one face, stationary in space (the loads are: the wrap does not turn
// with the sheave), theta measured about the pulley axis from +x. Fourier terms in theta
// (1, cos t, sin t, cos 2t, sin 2t, ...) times radial functions given at nodes by their values and
// radial slopes, cubic Hermite in between (so the surface and its normal agree), and the rate of
// change of the values (linear in between).
struct SheaveField {
  int nodes = 0, terms = 0;
  std::vector<double> radius;  // node radii, increasing [m]
  bool even = false;           // evenly spaced nodes (index by division)
  double inv_spacing = 0;
  // Per node i, three blocks of `terms` numbers: w, dw/dr, dw/dt (deflection rate).
  std::vector<double> table;
  // A bound on |w| over the face (infinite: unknown). A point whose cone gap exceeds it cannot
  // touch the deformed face, so its contact skips the field (most flank points of the blocks near
  // a pulley are such: about half of them on the reference belt).
  double largest_deflection = std::numeric_limits<double>::infinity();

  const double* node(int i) const { return &table[std::size_t(i) * 3 * terms]; }
  double* node(int i) { return &table[std::size_t(i) * 3 * terms]; }
};

// The radial interval of r (clamped to the first and last) and where r sits in it.
inline int field_interval(const SheaveField& f, double r, double& xi) {
  int i;
  if (f.even) {
    i = int(std::floor((r - f.radius[0]) * f.inv_spacing));
  } else {
    i = int(std::upper_bound(f.radius.begin(), f.radius.end(), r) - f.radius.begin()) - 1;
  }
  i = std::clamp(i, 0, f.nodes - 2);
  xi = (r - f.radius[i]) / (f.radius[i + 1] - f.radius[i]);
  return i;
}

// The Fourier terms at angle theta (cos, sin given) and their theta derivatives, by the angle
// addition recurrence (no trigonometric calls).
inline void fourier_terms(int terms, double c1, double s1, double* T, double* dT) {
  T[0] = 1.0;
  dT[0] = 0.0;
  double c = 1.0, s = 0.0;
  for (int h = 1, n = 1; h + 1 < terms; h += 2, ++n) {
    const double cn = c * c1 - s * s1, sn = s * c1 + c * s1;
    c = cn;
    s = sn;
    T[h] = c;
    T[h + 1] = s;
    dT[h] = -n * s;
    dT[h + 1] = n * c;
  }
}

struct FieldSample {
  double w = 0;        // deflection away from the belt [m]
  double w_r = 0;      // dw/dr [-]
  double w_theta = 0;  // dw/dtheta [m/rad]
  double w_t = 0;      // dw/dt at a point fixed in space [m/s]
};

inline FieldSample field_sample(const SheaveField& f, double r, double cos_t, double sin_t) {
  constexpr int max_terms = 33;
  double T[max_terms], dT[max_terms];
  const int H = f.terms;
  fourier_terms(H, cos_t, sin_t, T, dT);
  double xi;
  const int i = field_interval(f, r, xi);
  // Per end of the interval: value, slope and their theta derivatives, and the rate.
  double v[2], s[2], vt[2], st[2], rate[2];
  for (int k = 0; k < 2; ++k) {
    const double* p = f.node(i + k);
    double a = 0, b = 0, c = 0, e = 0, d = 0;
    for (int h = 0; h < H; ++h) {
      a += T[h] * p[h];
      b += T[h] * p[H + h];
      c += dT[h] * p[h];
      e += dT[h] * p[H + h];
      d += T[h] * p[2 * H + h];
    }
    v[k] = a;
    s[k] = b;
    vt[k] = c;
    st[k] = e;
    rate[k] = d;
  }
  const double L = f.radius[i + 1] - f.radius[i];
  const double x2 = xi * xi, x3 = x2 * xi;
  const double h00 = 1 - 3 * x2 + 2 * x3, h10 = L * (xi - 2 * x2 + x3), h01 = 3 * x2 - 2 * x3, h11 = L * (x3 - x2);
  FieldSample out;
  out.w = h00 * v[0] + h10 * s[0] + h01 * v[1] + h11 * s[1];
  out.w_theta = h00 * vt[0] + h10 * st[0] + h01 * vt[1] + h11 * st[1];
  out.w_r = (6 * x2 - 6 * xi) / L * (v[0] - v[1]) + (1 - 4 * xi + 3 * x2) * s[0] + (3 * x2 - 2 * xi) * s[1];
  out.w_t = (1 - xi) * rate[0] + xi * rate[1];
  return out;
}

// A sheave face at one instant, in world coordinates.
struct SheaveFace {
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();  // axis position (x, y), direction +z
  double c = 0;              // axial offset of the cone: z = c + side r tan(beta)
  int side = +1;             // +1: the face bounds the groove on its +z side
  double tan_beta = 0, sin_beta = 0, cos_beta = 0;
  double omega = 0;          // shaft speed about +z [rad/s]
  double c_rate = 0;         // axial speed of the face (moveable sheave) [m/s]
  double outer_radius = 0;   // beyond it the face ends
  const SheaveField* field = nullptr;  // deflection; none: the rigid cone
};

struct SheaveContact {
  double gap = 0;                                      // distance from the face into the groove [m]; < 0 penetrates
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();    // unit, from the face into the groove (force on the block)
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // velocity of the face material at the point [m/s]
  double radius = 0;                                   // distance of the point from the axis [m]
  bool on_face = false;                                // radius within the face
};

// Gap, normal and face velocity for a point p. The face is the zero set of
//   phi = s (c - z) + r tan(b) + w(r, theta),
// positive in the groove, so the gap is phi / |grad phi| and the normal grad phi / |grad phi| with
//   grad phi = (tan b + w_r) e_r + (w_theta / r) e_theta - s e_z.
// For the rigid cone this is g = (s (c - z) + r tan b) cos b and n = sin(b) e_r - s cos(b) e_z (the
// sheaves push the block radially outward). A material point of the face turns with the shaft
// through the stationary field, so it moves axially at c_rate + s (omega w_theta + w_t); that
// velocity is tangent to the face, as it must be.
inline SheaveContact sheave_contact(const SheaveFace& f, const Eigen::Vector3d& p) {
  SheaveContact c;
  const double dx = p.x() - f.axis.x(), dy = p.y() - f.axis.y();
  const double r = std::sqrt(dx * dx + dy * dy);
  c.radius = r;
  c.on_face = r > 0 && r <= f.outer_radius;
  if (!(r > 0)) return c;
  const double ex = dx / r, ey = dy / r;
  if (f.field == nullptr) {
    c.gap = (f.side * (f.c - p.z()) + r * f.tan_beta) * f.cos_beta;
    c.normal = Eigen::Vector3d(f.sin_beta * ex, f.sin_beta * ey, -f.side * f.cos_beta);
    c.velocity = Eigen::Vector3d(-f.omega * dy, f.omega * dx, f.c_rate);
    return c;
  }
  // phi of the cone alone; with the field phi >= phi_cone - |w|max, so beyond that bound the
  // point is clear: the cone's normal and velocity, and a gap less the bound (still positive).
  const double phi_cone = f.side * (f.c - p.z()) + r * f.tan_beta;
  if (phi_cone > f.field->largest_deflection) {
    c.gap = (phi_cone - f.field->largest_deflection) * f.cos_beta;
    c.normal = Eigen::Vector3d(f.sin_beta * ex, f.sin_beta * ey, -f.side * f.cos_beta);
    c.velocity = Eigen::Vector3d(-f.omega * dy, f.omega * dx, f.c_rate);
    return c;
  }
  const FieldSample w = field_sample(*f.field, r, ex, ey);
  const double gr = f.tan_beta + w.w_r, gt = w.w_theta / r;
  const double inv = 1.0 / std::sqrt(gr * gr + gt * gt + 1.0);
  c.gap = (phi_cone + w.w) * inv;
  c.normal = Eigen::Vector3d((gr * ex - gt * ey) * inv, (gr * ey + gt * ex) * inv, -f.side * inv);
  c.velocity = Eigen::Vector3d(-f.omega * dy, f.omega * dx, f.c_rate + f.side * (f.omega * w.w_theta + w.w_t));
  return c;
}

}  // namespace pushbelt
