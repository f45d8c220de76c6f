#include "belt/block_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace pushbelt {
namespace {

// One axis-aligned piece of the block: between heights y0 and y1, across z in
// [-half_width(y), half_width(y)] and along x in [x_back, x_front(y)], all linear in y.
struct Slab {
  double y0, y1;
  double half_width0, half_width1;  // at y0 and y1
  double x_back;
  double x_front0, x_front1;        // at y0 and y1
};

double lerp(double a, double b, double s) { return a + (b - a) * s; }

std::vector<Slab> pieces(const BlockGeometry& g) {
  const double yb = g.bottom_y();
  const double ys = g.saddle_height;
  const double yh = g.head_bottom_y();
  const double yt = g.top_y();
  const double back = -g.thickness;
  return {
      // Lower body below the rocking edge: tapered front face.
      {yb, 0.0, g.flank_half_width(yb), g.flank_half_width(0.0), back, g.front_x(yb), 0.0},
      // Upper body, rocking edge to saddles.
      {0.0, ys, g.flank_half_width(0.0), g.flank_half_width(ys), back, 0.0, 0.0},
      // Neck between the ring slots.
      {ys, yh, 0.5 * g.neck_width, 0.5 * g.neck_width, back, 0.0, 0.0},
      // Head.
      {yh, yt, 0.5 * g.head_width, 0.5 * g.head_width, back, 0.0, 0.0},
  };
}

}  // namespace

double BlockGeometry::flank_half_width(double y) const { return 0.5 * width + y * std::tan(flank_angle); }

double BlockGeometry::front_x(double y) const {
  if (y >= 0.0) return 0.0;
  const double depth = -bottom_y();
  return -(thickness - bottom_thickness) * (-y) / depth;
}

std::string block_geometry_problem(const BlockGeometry& g) {
  auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  if (!positive(g.thickness)) return "thickness must be > 0";
  if (!positive(g.bottom_thickness) || g.bottom_thickness > g.thickness) return "bottom_thickness must be > 0 and <= thickness";
  if (!positive(g.width)) return "width must be > 0";
  if (!(g.flank_angle > 0 && g.flank_angle < std::numbers::pi / 4)) return "flank_angle_deg must lie in (0, 45)";
  if (!positive(g.saddle_height)) return "saddle_height must be > 0";
  if (!(g.flank_height > g.saddle_height)) return "flank_height must exceed saddle_height (the rocking edge lies on the flank)";
  if (!(g.flank_half_width(g.bottom_y()) > 0.5 * g.neck_width)) return "flank_height too large for the width and flank angle";
  if (!positive(g.neck_width) || g.neck_width >= g.width) return "neck_width must be > 0 and < width";
  if (!positive(g.slot_height)) return "slot_height must be > 0";
  if (!positive(g.head_width) || g.head_width <= g.neck_width) return "head_width must exceed neck_width";
  if (!positive(g.head_height)) return "head_height must be > 0";
  if (!positive(g.nose_diameter) || g.nose_diameter >= g.head_height) return "nose_diameter must be > 0 and < head_height";
  if (!positive(g.nose_length) || g.nose_length >= g.thickness) return "nose_length must be > 0 and < thickness";
  if (!(g.nose_clearance >= 0) || g.nose_clearance >= 0.5 * g.nose_diameter) return "nose_clearance must be >= 0 and < nose_diameter / 2";
  if (!positive(g.density)) return "density must be > 0";
  return {};
}

// Per unit height a slab is a rectangle x in [x0, x1], z in [-h, h]; its area and moments are
// polynomials of degree <= 4 in y (each of x0, x1, h is linear), so 3-point Gauss-Legendre
// quadrature over the height is exact.
MassProperties block_mass_properties(const BlockGeometry& g) {
  static constexpr double node[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
  static constexpr double weight[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  double volume = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // integral of r r^T dV
  for (const Slab& p : pieces(g)) {
    const double half = 0.5 * (p.y1 - p.y0);
    for (int k = 0; k < 3; ++k) {
      const double s = 0.5 * (1.0 + node[k]);
      const double y = lerp(p.y0, p.y1, s);
      const double h = lerp(p.half_width0, p.half_width1, s);
      const double x0 = p.x_back;
      const double x1 = lerp(p.x_front0, p.x_front1, s);
      const double w = weight[k] * half;
      const double area = (x1 - x0) * 2.0 * h;
      const double int_x = 2.0 * h * (x1 * x1 - x0 * x0) / 2.0;
      const double int_xx = 2.0 * h * (x1 * x1 * x1 - x0 * x0 * x0) / 3.0;
      const double int_zz = (x1 - x0) * 2.0 * h * h * h / 3.0;
      volume += w * area;
      first += w * Eigen::Vector3d(int_x, area * y, 0.0);
      second(0, 0) += w * int_xx;
      second(1, 1) += w * area * y * y;
      second(2, 2) += w * int_zz;
      second(0, 1) += w * int_x * y;
    }
  }
  second(1, 0) = second(0, 1);
  MassProperties m;
  m.volume = volume;
  m.mass = g.density * volume;
  m.center_of_mass = first / volume;
  const Eigen::Matrix3d c = g.density * (second - volume * m.center_of_mass * m.center_of_mass.transpose());
  m.inertia = c.trace() * Eigen::Matrix3d::Identity() - c;
  return m;
}

// Each piece is a loft from its back face (x = x_back) to its front face; both faces are
// trapezoids listed counter-clockwise seen from +x, so the loft is outward-oriented.
TriangleMesh block_mesh(const BlockGeometry& g) {
  TriangleMesh mesh;
  for (const Slab& p : pieces(g)) {
    auto face = [&](double x0, double x1) {
      return std::vector<Eigen::Vector3d>{{x0, p.y0, p.half_width0}, {x0, p.y0, -p.half_width0},
                                          {x1, p.y1, -p.half_width1}, {x1, p.y1, p.half_width1}};
    };
    // Back loop at x_back, front loop on the (possibly tapered) front face.
    std::vector<Eigen::Vector3d> back = face(p.x_back, p.x_back);
    std::vector<Eigen::Vector3d> front = face(p.x_front0, p.x_front1);
    mesh.append(lofted_polygons(back, front));
  }
  return mesh;
}

FlankPoints flank_sample_points(const BlockGeometry& g, int n_radial, int n_across) {
  FlankPoints f;
  const double sb = std::sin(g.flank_angle), cb = std::cos(g.flank_angle);
  f.normal_plus_z = Eigen::Vector3d(0.0, -sb, cb);
  f.normal_minus_z = Eigen::Vector3d(0.0, -sb, -cb);
  // Levels inset from the flank's ends, points inset from the faces, so every sample point lies
  // on the flank surface with material behind it.
  const double y_lo = g.bottom_y(), y_hi = g.saddle_height;
  for (int side = 0; side < 2; ++side) {
    const double zs = side == 0 ? 1.0 : -1.0;
    for (int i = 0; i < n_radial; ++i) {
      const double y = n_radial == 1 ? 0.5 * (y_lo + y_hi) : lerp(y_lo, y_hi, (i + 0.5) / n_radial);
      const double x0 = -g.thickness, x1 = g.front_x(y);
      for (int j = 0; j < n_across; ++j) {
        const double x = lerp(x0, x1, (j + 0.5) / n_across);
        f.points.emplace_back(x, y, zs * g.flank_half_width(y));
      }
    }
  }
  return f;
}

std::array<Eigen::Vector3d, 4> front_face_points(const BlockGeometry& g) {
  const double zr = 0.8 * g.flank_half_width(0.0);
  const double zh = 0.8 * 0.5 * g.head_width;
  return {Eigen::Vector3d(0.0, 0.0, zr), Eigen::Vector3d(0.0, 0.0, -zr), Eigen::Vector3d(0.0, g.top_y(), zh),
          Eigen::Vector3d(0.0, g.top_y(), -zh)};
}

std::vector<Eigen::Vector3d> saddle_sample_points(const BlockGeometry& g, double pack_z, int n) {
  std::vector<Eigen::Vector3d> out;
  for (int j = 0; j < n; ++j) out.emplace_back(lerp(-g.thickness, 0.0, (j + 0.5) / n), g.saddle_height, pack_z);
  return out;
}

double taper_angle(const BlockGeometry& g) { return std::atan((g.thickness - g.bottom_thickness) / -g.bottom_y()); }

RockingEdge rocking_edge(const BlockGeometry& g, double radius, double reference_pitch) {
  return {radius, taper_angle(g), reference_pitch};
}

double rocking_edge_reference_pitch(double na, double theta_a, double nb, double theta_b) {
  // 1 - cos as 2 sin^2 of the half angle: no cancellation at the arcs' few hundredths of a radian.
  const auto versine = [](double x) { return 2.0 * std::sin(0.5 * x) * std::sin(0.5 * x); };
  const double lengthening = na * versine(theta_a) + nb * versine(theta_b);
  const double lever = na * std::sin(theta_a) + nb * std::sin(theta_b);
  return lever > 0 ? 2.0 * std::atan(lengthening / lever) : 0.0;
}

Eigen::Vector2d RockingEdge::center() const { return {-radius, radius * std::tan(0.5 * reference_pitch)}; }

// The nearest point of a convex cylinder to a plane is where its normal is opposite the plane's,
// here along the neighbour's running axis; clamping the direction, not the angle, needs no trig.
Eigen::Vector2d rocking_edge_contact(const RockingEdge& e, const Eigen::Vector2d& neighbour_running) {
  const Eigen::Vector2d& u = neighbour_running;
  if (!e.profile.empty()) {
    // Pitched up, or facing away: the flat face's end of the profile.
    const double theta = u.y() >= 0 || !(u.x() > 0) ? 0.0 : std::atan2(u.y(), u.x());
    const int n = int(e.profile.size());
    if (n == 1) return e.profile.front();
    const double s = std::clamp(-theta / e.phi * n - 0.5, 0.0, double(n - 1));
    const int i = std::min(int(s), n - 2);
    return e.profile[i] + (s - i) * (e.profile[i + 1] - e.profile[i]);
  }
  if (e.radius == 0) return Eigen::Vector2d::Zero();
  Eigen::Vector2d n;
  if (u.y() >= 0) {
    n = Eigen::Vector2d(1.0, 0.0);  // pitched up: the top of the cylinder, where the flat face begins
  } else if (!(u.x() > 0) || -u.y() > std::tan(e.phi) * u.x()) {
    n = Eigen::Vector2d(std::cos(e.phi), -std::sin(e.phi));  // beyond the taper angle: its lower end
  } else {
    n = u.normalized();
  }
  return e.center() + e.radius * n;
}

int block_count(double pitch_length, double play, double thickness) {
  return static_cast<int>(std::floor((pitch_length - play) / thickness + 1e-9));
}

}  // namespace pushbelt
