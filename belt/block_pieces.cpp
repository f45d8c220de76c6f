#include "belt/block_pieces.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <utility>

#include <Eigen/Cholesky>

#include "belt/block_mesh_file.hpp"

namespace pushbelt {
namespace {

// Samples of a curved rocking edge's profile over the taper's pitches: between them the contact
// runs on the chord, inside a 5 mm arc over the reference taper (7.1 deg) by r dtheta^2 / 8 = 10 nm.
constexpr int edge_profile_samples = 32;
// Facets of a crowned saddle from the flank to the neck: at a 100 mm crown a facet's chord over the
// reference's 10.2 mm saddle stays c^2 / 8R = 32 nm inside its arc (16 facets would leave 0.5 um, and bias
// the radius read back by 0.2 %).
constexpr int saddle_crown_facets = 64;

constexpr const char* pieces_allowed =
    "closed, outward-oriented convex pieces in metres in the block frame, named flank_pz*, flank_mz*, head* and any others "
    "(pushbelt mesh --part block-pieces writes the reference block so)";

double lerp(double a, double b, double s) { return a + (b - a) * s; }

// The front face with its rocking edge at height s: flat above it, tapering below it to the
// bottom thickness at the bottom; rounded, an arc of radius r tangent to both. The arc's centre is
// r behind the flat face, level with its upper tangent point s + r tan(phi / 2); the lower one is
// r sin(phi) further down (phi the taper's angle from the vertical).
struct FrontProfile {
  double s = 0, r = 0, slope = 0, phi = 0, y_upper = 0, y_lower = 0;
  FrontProfile(const BlockGeometry& g, double edge, double radius)
      : s(edge), r(radius), slope((g.thickness - g.bottom_thickness) / (edge - g.bottom_y())), phi(std::atan(slope)),
        y_upper(edge + radius * std::tan(0.5 * phi)), y_lower(y_upper - radius * std::sin(phi)) {}
  double x(double y) const {
    if (y >= y_upper) return 0.0;
    if (y >= y_lower) return -r + std::sqrt(std::max(0.0, r * r - (y - y_upper) * (y - y_upper)));
    return -slope * (s - y);
  }
  // Where the outline changes: the ridge, or the ends of the arc's facets (their corners on the arc).
  std::vector<double> heights(int facets) const {
    if (!(r > 0)) return {s};
    std::vector<double> h;
    for (int j = facets; j >= 0; --j) h.push_back(y_upper - r * std::sin(phi * j / facets));
    return h;
  }
};

// How far a crowned flank recedes along its normal at height y: an arc of radius r whose top
// touches the flat flank at yc.
double crown_recess(double r, double yc, double y) {
  if (!(r > 0)) return 0.0;
  const double d = y - yc;
  return r - std::sqrt(r * r - d * d);
}

// A crowned saddle across the belt (z, y), on the +z side: the arc y = ys - sag(z - z_pack) from
// where it meets the flank's outer edge to the neck, its top a facet corner under the pack centre;
// the flank piece ends at y_cut, the lower of the arc's two ends, and `outline` is the crowned
// piece's section: the cut's corners (where the arc's end stands above it) and the arc.
struct SaddleCrown {
  double y_cut = 0;
  std::vector<Eigen::Vector2d> outline;
  template <class Outer>
  SaddleCrown(const BlockGeometry& g, const Outer& z_outer) {
    const double r = g.saddle_crown_radius, ys = g.saddle_height, zp = g.pack_center_z(), neck = 0.5 * g.neck_width;
    y_cut = ys;
    if (!(r > 0)) return;
    const auto arc = [&](double z) { return ys - crown_recess(r, zp, z); };
    // The outer end: where the arc crosses the flank's edge (a slope of tan b against the arc's
    // w / 2r: a few fixed-point steps reach the nanometre).
    double z_end = z_outer(ys);
    for (int i = 0; i < 20; ++i) z_end = z_outer(arc(z_end));
    y_cut = std::min(arc(neck), arc(z_end));
    if (arc(neck) - y_cut > 1e-9) outline.emplace_back(neck, y_cut);
    if (arc(z_end) - y_cut > 1e-9) outline.emplace_back(z_outer(y_cut), y_cut);
    const auto on_arc = [&](double z) { outline.emplace_back(z, arc(z)); };
    const int half = saddle_crown_facets / 2;
    for (int j = 0; j < half; ++j) on_arc(lerp(z_end, zp, double(j) / half));
    for (int j = 0; j <= half; ++j) on_arc(lerp(zp, neck, double(j) / half));
  }
  bool crowned() const { return !outline.empty(); }
};

// A piece as a stack of sections across the heights (each a quadrilateral, corners in the same
// order), outward whichever way the corners turn.
NamedMesh lofted_piece(const std::string& name, const std::vector<std::vector<Eigen::Vector3d>>& sections) {
  TriangleMesh m = lofted_sections(sections);
  if (mesh_mass_properties(m, 1.0).volume < 0) {
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
  }
  return {name, std::move(m)};
}

// The section of a piece at height y: across the thickness from the back face to the front face,
// across the belt from z0 to z1.
std::vector<Eigen::Vector3d> section(double x_back, double x_front, double y, double z0, double z1) {
  return {{x_back, y, z0}, {x_front, y, z0}, {x_front, y, z1}, {x_back, y, z1}};
}

// Heights at which a piece's outline changes: its ends and the rocking edge's between them.
std::vector<double> outline_heights(double y0, double y1, const std::vector<double>& edge) {
  std::vector<double> h = {y0};
  for (double y : edge) {
    if (y > y0 && y < y1) h.push_back(y);
  }
  h.push_back(y1);
  return h;
}

[[noreturn]] void refuse(const std::string& source, const std::string& problem) {
  throw BlockMeshError("'" + source + "' " + problem, pieces_allowed);
}

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// The farthest exit, along the ray, from the pieces `which` (nothing if the ray misses them all).
std::optional<double> farthest_exit(const BlockPieces& b, const std::vector<int>& which, const Eigen::Vector3d& origin,
                                    const Eigen::Vector3d& direction) {
  std::optional<double> best;
  for (int i : which) {
    const std::optional<double> t = ray_exit(b.pieces[i], origin, direction);
    if (t && (!best || *t > *best)) best = t;
  }
  return best;
}

// The support point of the pieces `which` along `direction`.
Eigen::Vector3d support_of(const BlockPieces& b, const std::vector<int>& which, const Eigen::Vector3d& direction) {
  Eigen::Vector3d best = support_point(b.pieces[which.front()], direction);
  for (int i : which) {
    const Eigen::Vector3d s = support_point(b.pieces[i], direction);
    if (s.dot(direction) > best.dot(direction)) best = s;
  }
  return best;
}

std::string mm(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g mm", metres * 1e3);
  return text;
}

std::string um(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g um", metres * 1e6);
  return text;
}

// The crown of one saddle across the belt (side +1: the +z pack's): its top's height at 17 lateral
// positions over the middle 90 % of the saddle's nominal width, where rays up through the side's
// flank pieces leave them at mid-thickness, read as a circle. A top within 10 nm of level is flat
// (0). Refused: a top that is not a circle to 1 um, a hollow one, a crown whose top line is more
// than 10 um beside the pack centre, and one tighter than the saddle is wide (as the key).
double saddle_crown_of(const BlockPieces& b, const BlockGeometry& g, int side, double pack_z, double below) {
  const std::vector<int>& which = side > 0 ? b.flank_plus : b.flank_minus;
  const double z0 = 0.5 * g.neck_width, z1 = g.flank_half_width(g.saddle_height), margin = 0.05 * (z1 - z0);
  const char* name = side > 0 ? "+z" : "-z";
  constexpr int samples = 17;
  std::vector<Eigen::Vector2d> top;  // (lateral from the pack centre, height), on the +z side's sense
  for (int i = 0; i < samples; ++i) {
    const double z = lerp(z0 + margin, z1 - margin, double(i) / (samples - 1));
    const std::optional<double> up = farthest_exit(b, which, Eigen::Vector3d(-0.5 * g.thickness, below, side * z), Eigen::Vector3d::UnitY());
    if (!up) throw BlockMeshError(std::string("the ") + name + " saddle has no flank piece under it at z = " + mm(side * z), pieces_allowed);
    top.emplace_back(z - pack_z, below + *up);
  }
  double lo = top[0].y(), hi = top[0].y();
  for (const Eigen::Vector2d& q : top) lo = std::min(lo, q.y()), hi = std::max(hi, q.y());
  if (hi - lo < 1e-8) return 0.0;
  // A straight top that is not level: tilted, with no crown to centre.
  Eigen::Matrix2d line_n = Eigen::Matrix2d::Zero();
  Eigen::Vector2d line_r = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& q : top) {
    const Eigen::Vector2d a(1.0, q.x());
    line_n += a * a.transpose();
    line_r += a * q.y();
  }
  const Eigen::Vector2d line = line_n.ldlt().solve(line_r);
  double line_dev = 0;
  for (const Eigen::Vector2d& q : top) line_dev = std::max(line_dev, std::fabs(line(0) + line(1) * q.x() - q.y()));
  if (line_dev < 1e-8) {
    throw BlockMeshError(std::string("the ") + name + " saddle's top is straight but tilted across the belt (" + um(hi - lo) +
                             " from end to end): a saddle must be level or crowned about the pack centre",
                         pieces_allowed);
  }
  // The circle z^2 + y^2 + D z + E y + F = 0 by linear least squares (Kasa), about the top's middle.
  const Eigen::Vector2d o(0.0, hi);
  Eigen::Matrix3d n = Eigen::Matrix3d::Zero();
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (const Eigen::Vector2d& q : top) {
    const Eigen::Vector2d d = q - o;
    const Eigen::Vector3d a(d.x(), d.y(), 1.0);
    n += a * a.transpose();
    r -= a * d.squaredNorm();
  }
  const Eigen::Vector3d c = n.ldlt().solve(r);
  const Eigen::Vector2d centre = o - 0.5 * c.head<2>();
  const double radius = std::sqrt(std::max(0.0, 0.25 * c.head<2>().squaredNorm() - c(2)));
  double dev = 0;
  for (const Eigen::Vector2d& q : top) dev = std::max(dev, std::fabs((q - centre).norm() - radius));
  const std::string which_saddle = std::string("the ") + name + " saddle's top ";
  if (!(dev <= 1e-6)) {
    throw BlockMeshError(which_saddle + "is neither level nor a circular crown across the belt: it departs from its best circle by " + um(dev) +
                             " (allowed 1 um)",
                         pieces_allowed);
  }
  if (!(centre.y() < hi)) throw BlockMeshError(which_saddle + "is hollow across the belt (a crown must be convex)", pieces_allowed);
  if (!(std::fabs(centre.x()) <= 1e-5)) {
    throw BlockMeshError(which_saddle + "is crowned about a line " + um(std::fabs(centre.x())) +
                             " beside the pack centre (allowed 10 um: the crown's top line lies under the pack centre, as belt.block.saddle_crown_radius_mm)",
                         pieces_allowed);
  }
  if (!(radius >= g.saddle_width())) {
    throw BlockMeshError(which_saddle + "is crowned to " + mm(radius) + ", tighter than the saddle is wide (" + mm(g.saddle_width()) + ")",
                         pieces_allowed);
  }
  return radius;
}

// The back face is read as the plane through the pieces' rearmost point: the next block's rocking
// edge and head press on it at the heights and lateral positions of this block's own front points,
// so there it must lie in that plane, to 1 um.
void check_back_face(const BlockPieces& b, const std::vector<int>& all, const BlockContactFeatures& f) {
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d& q = f.front[k];
    // From mid-thickness (1 um under the head's top edge) back through the block.
    const Eigen::Vector3d origin(0.5 * (f.back_x + q.x()), k < 2 ? q.y() : q.y() - 1e-6, q.z());
    const std::optional<double> back = farthest_exit(b, all, origin, -Eigen::Vector3d::UnitX());
    const double x = back ? origin.x() - *back : std::numeric_limits<double>::infinity();
    if (!(x - f.back_x <= 1e-6)) {
      throw BlockMeshError("the back face is not flat where the next block's " + std::string(k < 2 ? "rocking edge" : "head") +
                               " touches it: at y = " + mm(q.y()) + ", z = " + mm(q.z()) +
                               (back ? " it stands " + um(x - f.back_x) + " in front of" : " no piece reaches") + " the back face's plane x = " +
                               mm(f.back_x) + " (the element level takes the back face as the plane through its rearmost point; allowed 1 um)",
                           pieces_allowed);
    }
  }
}

}  // namespace

std::vector<NamedMesh> reference_block_pieces(const BlockGeometry& g, const BlockPieceShape& shape) {
  const double yb = g.bottom_y(), ys = g.saddle_height, yh = g.head_bottom_y(), yt = g.top_y();
  const double s = shape.rocking_edge_shift;
  if (!(s > yb && s < ys)) {
    throw std::invalid_argument("the rocking edge at " + mm(s) + " must lie between the bottom (" + mm(yb) + ") and the saddle (" + mm(ys) + ")");
  }
  const double t = g.thickness, neck = 0.5 * g.neck_width;
  const double yc = std::isnan(shape.flank_crown_height) ? 0.5 * (yb + ys) : shape.flank_crown_height;
  const double rc = shape.flank_crown_radius;
  if (rc > 0 && !(yc >= yb && yc <= ys)) throw std::invalid_argument("the crown's top at " + mm(yc) + " must lie on the flank");
  // The arc must reach both ends of the flank: beyond its end the flank would turn back (no
  // longer convex).
  if (rc > 0 && !(rc >= std::max(yc - yb, ys - yc))) {
    throw std::invalid_argument("a crown of radius " + mm(rc) + " does not reach the flank's ends (" + mm(std::max(yc - yb, ys - yc)) +
                                " from its top)");
  }
  const double cos_b = std::cos(g.flank_angle);
  const FrontProfile front(g, s, shape.rocking_edge_radius);
  if (!(shape.rocking_edge_radius >= 0) || !(front.y_lower > yb) || !(front.y_upper < ys)) {
    throw std::invalid_argument("a rocking edge of radius " + mm(shape.rocking_edge_radius) + " does not fit between the bottom and the saddle (its arc spans " +
                                mm(front.y_lower) + " to " + mm(front.y_upper) + ")");
  }
  const std::vector<double> edge = front.heights(shape.edge_facets);
  // The flank's outer edge across the belt at height y, receded by the crown (along its normal,
  // so by recess / cos b across the belt).
  const auto z_outer = [&](double y) { return g.flank_half_width(y) - crown_recess(rc, yc, y) / cos_b; };
  if (g.saddle_crown_radius > 0 && !(g.saddle_crown_radius >= g.saddle_width())) {
    throw std::invalid_argument("a saddle crown of radius " + mm(g.saddle_crown_radius) + " is tighter than the saddle is wide (" + mm(g.saddle_width()) + ")");
  }
  const SaddleCrown saddle(g, z_outer);
  if (saddle.crowned() && !(saddle.y_cut > front.y_upper)) {
    throw std::invalid_argument("a saddle crown of radius " + mm(g.saddle_crown_radius) + " cuts the saddle's ends down to " + mm(saddle.y_cut) +
                                ", below the rocking edge's top at " + mm(front.y_upper));
  }

  // Flanks: at every height the outline across the thickness, from the neck to the flank, up to
  // the crowned saddle's lower end.
  std::vector<double> heights = outline_heights(yb, saddle.y_cut, edge);
  if (rc > 0) {
    for (int k = 1; k < shape.crown_facets; ++k) heights.push_back(lerp(yb, ys, double(k) / shape.crown_facets));
    heights.push_back(yc);
    std::sort(heights.begin(), heights.end());
    // Heights closer than a nanometre are one (the crown's top on a facet's end, to rounding).
    heights.erase(std::unique(heights.begin(), heights.end(), [](double a, double b) { return b - a < 1e-9; }), heights.end());
    heights.erase(std::remove_if(heights.begin(), heights.end(), [&](double y) { return y > saddle.y_cut; }), heights.end());
  }
  std::vector<NamedMesh> out;
  for (int side : {+1, -1}) {
    std::vector<std::vector<Eigen::Vector3d>> sections;
    for (double y : heights) {
      const double z_out = z_outer(y);
      if (!(z_out > neck)) throw std::invalid_argument("the crown cuts the flank back to the neck at height " + mm(y));
      sections.push_back(section(-t, front.x(y), y, side * neck, side * z_out));
    }
    out.push_back(lofted_piece(side > 0 ? "flank_pz" : "flank_mz", sections));
  }
  // The neck: the column between the flanks, from the bottom up to the head.
  std::vector<std::vector<Eigen::Vector3d>> neck_sections;
  for (double y : outline_heights(yb, yh, edge)) neck_sections.push_back(section(-t, front.x(y), y, -neck, neck));
  out.push_back(lofted_piece("neck", neck_sections));
  // The head over both packs.
  const double head = 0.5 * g.head_width;
  out.push_back(lofted_piece("head", {section(-t, 0.0, yh, -head, head), section(-t, 0.0, yt, -head, head)}));
  // The crowned saddles: a prism through the thickness over the crown's outline (the front face
  // is flat above the rocking edge).
  if (saddle.crowned()) {
    for (int side : {+1, -1}) {
      std::vector<Eigen::Vector3d> back, fore;
      for (const Eigen::Vector2d& q : saddle.outline) {
        back.emplace_back(-t, q.y(), side * q.x());
        fore.emplace_back(0.0, q.y(), side * q.x());
      }
      out.push_back(lofted_piece(side > 0 ? "flank_pz_saddle" : "flank_mz_saddle", {back, fore}));
    }
  }
  return out;
}

BlockPieces make_block_pieces(const std::vector<NamedMesh>& parts, const std::string& source) {
  // Roles first: a mesh without named pieces (one surface of the whole block) is told so, not
  // that its one piece is not convex.
  BlockPieces b;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (starts_with(parts[i].name, "flank_pz")) b.flank_plus.push_back(int(i));
    if (starts_with(parts[i].name, "flank_mz")) b.flank_minus.push_back(int(i));
    if (starts_with(parts[i].name, "head")) b.head.push_back(int(i));
  }
  const char* unnamed = " (the block must come as named convex pieces; it is not split automatically)";
  if (b.flank_plus.empty()) refuse(source, std::string("has no flank piece on the +z side (a part named flank_pz...)") + unnamed);
  if (b.flank_minus.empty()) refuse(source, std::string("has no flank piece on the -z side (a part named flank_mz...)") + unnamed);
  if (b.head.empty()) refuse(source, std::string("has no head piece (a part named head...)") + unnamed);
  for (const NamedMesh& part : parts) {
    try {
      b.pieces.push_back(make_convex_piece(part.name, part.mesh));
    } catch (const ConvexPieceError& e) {
      refuse(source, std::string("has a ") + e.what());
    }
  }
  return b;
}

std::array<double, 2> groove_fit(const BlockPieces& b, const BlockGeometry& g, double radius, double wedge_angle) {
  const double tb = std::tan(wedge_angle);
  const double z_apex = g.flank_half_width(0.0) - radius * tb;  // the +z face through the flank at the rocking edge
  std::array<double, 2> fit{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  for (int k = 0; k < 2; ++k) {
    const int side = k == 0 ? +1 : -1;
    const ConeSolid sheave{side * z_apex, tb, side};
    for (int i : k == 0 ? b.flank_plus : b.flank_minus) {
      fit[k] = std::min(fit[k], signed_distance(b.pieces[i], Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, radius, 0), sheave));
    }
  }
  return fit;
}

BlockContactFeatures block_contact_features(const BlockPieces& b, const BlockGeometry& g, int levels, int rows,
                                            int saddle_points, double pack_z, double seat_radius, double wedge_angle) {
  BlockContactFeatures f;
  std::vector<int> all(b.pieces.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = int(i);

  // Flanks: the parametric sample heights and positions across the thickness, each point where a
  // ray across the belt leaves the side's flank pieces; its row's reach along x within them.
  const FlankPoints nominal = flank_sample_points(g, levels, rows);
  f.flank.normal_plus_z = nominal.normal_plus_z;
  f.flank.normal_minus_z = nominal.normal_minus_z;
  const std::size_t half = nominal.points.size() / 2;
  for (std::size_t i = 0; i < nominal.points.size(); ++i) {
    const int side = i < half ? +1 : -1;
    const Eigen::Vector3d& q = nominal.points[i];
    const std::vector<int>& which = side > 0 ? b.flank_plus : b.flank_minus;
    const std::optional<double> z = farthest_exit(b, which, Eigen::Vector3d(q.x(), q.y(), 0.0), Eigen::Vector3d(0, 0, side));
    if (!z) {
      throw BlockMeshError("the " + std::string(side > 0 ? "flank_pz" : "flank_mz") + " pieces do not reach the flank at x = " + mm(q.x()) +
                               ", y = " + mm(q.y()) + " (a contact sample point of contact.flank_points / contact.flank_rows)",
                           pieces_allowed);
    }
    const Eigen::Vector3d p(q.x(), q.y(), side * *z);
    f.flank.points.push_back(p);
    // Just inside the surface, how far the flank reaches back and forward.
    const Eigen::Vector3d inside = p - Eigen::Vector3d(0, 0, side * 1e-7);
    const double back = farthest_exit(b, which, inside, -Eigen::Vector3d::UnitX()).value_or(0.0);
    const double front = farthest_exit(b, which, inside, Eigen::Vector3d::UnitX()).value_or(0.0);
    f.flank_back.push_back(-back);
    f.flank_front.push_back(front);
  }

  // The rocking edge: the pieces' support point halfway between the flat front face's normal and
  // the taper's, at each end of the edge (a slight tilt across the belt picks the end); the
  // contact points sit at 0.8 of the edge's half-length as the parametric ones do. The head's top
  // front edge likewise.
  const double psi = 0.25 * taper_angle(g);
  for (int k = 0; k < 2; ++k) {
    const double side = k == 0 ? 1.0 : -1.0;
    const Eigen::Vector3d edge = support_of(b, all, Eigen::Vector3d(std::cos(psi), -std::sin(psi), side * 1e-6));
    f.front[k] = Eigen::Vector3d(edge.x(), edge.y(), 0.8 * edge.z());
    const Eigen::Vector3d top = support_of(b, b.head, Eigen::Vector3d(1.0, 0.1, side * 1e-6));
    f.front[2 + k] = Eigen::Vector3d(top.x(), top.y(), 0.8 * top.z());
  }
  f.back_x = support_of(b, all, -Eigen::Vector3d::UnitX()).x();
  // The edge's profile over the pitches of the mesh's own taper: a plane pitched down further than
  // the taper's normal touches the taper's foot, one pitched less the edge; the angle between is
  // found by bisection. One ridge for all the pitches between is a sharp edge.
  const auto pitched = [&](double theta) { return support_of(b, all, Eigen::Vector3d(std::cos(theta), std::sin(theta), 0.0)); };
  const double steepest = -0.25 * std::numbers::pi;
  const Eigen::Vector3d foot = pitched(steepest);
  const auto at_foot = [&](double theta) { return (pitched(theta) - foot).head<2>().norm() < 1e-9; };
  if (!at_foot(steepest + 1e-6) || at_foot(-1e-9)) {
    throw BlockMeshError("the front face has no taper below its rocking edge between 0 and 45 deg", pieces_allowed);
  }
  double steep = steepest, flat = -1e-9;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (steep + flat);
    (at_foot(mid) ? steep : flat) = mid;
  }
  const double phi = -flat;
  f.edge_profile_phi = phi;
  double roll = 0;
  for (int k = 0; k < edge_profile_samples; ++k) {
    const Eigen::Vector3d p = pitched(edge_profile_pitch(phi, k, edge_profile_samples));
    f.edge_profile.emplace_back(p.x(), p.y());
    roll = std::max(roll, (f.edge_profile.back() - f.edge_profile.front()).norm());
  }
  if (roll < 1e-9) f.edge_profile.clear();

  // Saddles: from below, where a ray up through the pack's flank pieces leaves them. Heads: from
  // above, where a ray down through the head leaves it.
  const double below = g.bottom_y() - 1e-3, above = g.top_y() + 1e-3;
  for (int k = 0; k < 2; ++k) {
    const double z = k == 0 ? pack_z : -pack_z;
    const std::vector<int>& which = k == 0 ? b.flank_plus : b.flank_minus;
    for (const Eigen::Vector3d& q : saddle_sample_points(g, z, saddle_points)) {
      const std::optional<double> up = farthest_exit(b, which, Eigen::Vector3d(q.x(), below, z), Eigen::Vector3d::UnitY());
      if (!up) throw BlockMeshError("no flank piece lies under the ring pack at x = " + mm(q.x()) + ", z = " + mm(z), pieces_allowed);
      f.saddle[k].emplace_back(q.x(), below + *up, z);
    }
    const std::optional<double> down = farthest_exit(b, b.head, Eigen::Vector3d(-0.5 * g.thickness, above, z), -Eigen::Vector3d::UnitY());
    if (!down) throw BlockMeshError("no head piece lies over the ring pack at z = " + mm(z), pieces_allowed);
    f.head[k] = Eigen::Vector3d(-0.5 * g.thickness, above - *down, z);
  }
  // The crown across the belt; the two saddles must agree, as the one key describes both.
  const double crown_plus = saddle_crown_of(b, g, +1, pack_z, below), crown_minus = saddle_crown_of(b, g, -1, pack_z, below);
  if (!same_saddle_crown(crown_plus, crown_minus)) {
    const auto crown = [](double r) { return r > 0 ? "crowned to " + mm(r) : std::string("level"); };
    throw BlockMeshError("the two saddles differ: the +z one is " + crown(crown_plus) + ", the -z one " + crown(crown_minus) + " (allowed: within 1 %)",
                         pieces_allowed);
  }
  f.saddle_crown_radius = 0.5 * (crown_plus + crown_minus);
  check_back_face(b, all, f);

  // The groove: each flank must meet its sheave where the parametric flank does.
  const std::array<double, 2> fit = groove_fit(b, g, seat_radius, wedge_angle);
  for (int k = 0; k < 2; ++k) {
    if (std::fabs(fit[k]) > groove_fit_tolerance) {
      char text[320];
      std::snprintf(text, sizeof text,
                    "falls outside the groove: its %s flank stands %.1f um %s the sheave with the rocking edge at radius %.4g mm "
                    "(allowed: within %.0f um; the belt is laid out for the block's width belt.block.width at the rocking edge)",
                    k == 0 ? "+z" : "-z", std::fabs(fit[k]) * 1e6, fit[k] < 0 ? "into" : "off", seat_radius * 1e3, groove_fit_tolerance * 1e6);
      throw BlockMeshError(text, pieces_allowed);
    }
  }

  TriangleMesh whole;
  for (const ConvexPiece& p : b.pieces) whole.append(p.mesh);
  f.mass = mesh_mass_properties(whole, g.density);
  return f;
}

BlockContactFeatures parametric_contact_features(const BlockGeometry& g, int levels, int rows, int saddle_points, double pack_z) {
  BlockContactFeatures f;
  f.flank = flank_sample_points(g, levels, rows);
  for (const Eigen::Vector3d& q : f.flank.points) {
    f.flank_back.push_back(-g.thickness - q.x());
    f.flank_front.push_back(g.front_x(q.y()) - q.x());
  }
  f.front = front_face_points(g);
  f.back_x = -g.thickness;
  f.saddle_crown_radius = g.saddle_crown_radius;
  for (int k = 0; k < 2; ++k) {
    const double z = k == 0 ? pack_z : -pack_z;
    f.saddle[k] = saddle_sample_points(g, z, saddle_points);
    f.head[k] = Eigen::Vector3d(-0.5 * g.thickness, g.head_bottom_y(), z);
  }
  f.mass = block_mass_properties(g);
  return f;
}

}  // namespace pushbelt
