// Pitch stiffness of a block on the arc (issue 14, part 2): a block in the middle of the
// secondary wrap, between two fixed neighbours that compress it and over a fixed inner ring layer
// pressed onto its saddles, returns to its equilibrium pitch after a kick, at the frequency its
// contact stiffnesses give.
//
// The analytic answer is the planar (running x, radial y, pitch theta about the axial axis) small
// vibration of the rigid block about its centre of mass G, K phi = w^2 M phi with M = diag(m, m,
// I_zz). K is the Hessian of the contact potential sum(k pen^2 / 2), so for every spring
// K += k J J^T with J the gradient of its penetration, plus the preload terms N d2(pen):
// - flank point r (per point k = level stiffness / rows): normal (0, sin b) pushing outward,
//   J = [0, sin b, r_x sin b]; stick springs along x, J = [1, 0, -r_y], and along the flank,
//   J = [0, cos b, r_x cos b]; preload N r_y sin b on theta-theta;
// - saddle point r (k = saddle stiffness / points): J = [0, 1, r_x], stick along x [1, 0, -r_y];
//   preload N (y_ring - y_G) on theta-theta and -N on x-theta (the normal turns with the block);
// - front face: the block's cylinder (centre C, radius rho) on the fixed back plane ahead, normal n
//   (the neighbour's running axis): J = [n, (C - G) x n], preload -Q (C - G).n on theta-theta;
// - back face: the behind block's cylinder (centre C_h) on this block's back plane (normal x),
//   J = [-1, 0, (C_h - G)_y], preload -Q (C_h - G)_x on theta-theta and -Q on y-theta.
// Rolling gives the two faces together about 2 Q rho of pitch stiffness; a sharp edge (rho = 0)
// gives none beyond the springs. The faces' stick springs are set to 1 N/m here, so the flank rows,
// the saddle points and the rolling carry the pitch (with the neighbours fixed, face stick would
// otherwise dominate it).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "belt/block_geometry.hpp"
#include "sim/engine/stages.hpp"
#include "tests/support/dem_fixture.hpp"

namespace pushbelt {
namespace {

using Mat3x3 = Eigen::Matrix3d;
using V3 = Eigen::Vector3d;

struct Setup {
  Data d;
  int k = 0;                 // the block under test
  double R = 0;              // secondary running radius
  std::vector<Vec3> ring;    // the held ring nodes
  std::array<Vec3, 2> pos;   // the held neighbours (k - 1, k + 1)
  std::array<Quat, 2> q;
  std::array<PulleyState, 2> pulley;  // the sheaves held too
};

// Rotates a block rigidly about the world z axis through `axis` by `angle`.
void turn_block(Data& d, int b, const Vec3& axis, double angle) {
  const Eigen::AngleAxisd rz(angle, Vec3::UnitZ());
  d.blocks.pos[b] = axis + rz * (d.blocks.pos[b] - axis);
  d.blocks.q[b] = (Quat(rz) * d.blocks.q[b]).normalized();
  d.block_rot[b] = d.blocks.q[b].toRotationMatrix();
}

// The assembled belt with every block parked but k - 1, k, k + 1 in the middle of the secondary
// wrap, at rest; the neighbours turned towards k by the play plus `overlap`, the inner layers
// of both packs pressed `ring_press` into the saddles on the arc.
Setup place(const Model& m, double overlap, double ring_press) {
  Setup s;
  s.d = make_data(m);
  Data& d = s.d;
  assemble_belt(m, d);
  const int nb = m.block.count;
  const BeltCurve curve = pitch_curve(m);
  const double spacing = curve.length() / nb;
  const double mid = curve.segment_start(PathSegment::secondary_arc) + 0.5 * curve.segment_length(PathSegment::secondary_arc);
  s.k = int(std::lround(mid / spacing));
  s.R = m.path.Rs;
  const Vec3 axis = m.pulley[secondary].axis;
  for (int b = 0; b < nb; ++b) {
    d.blocks.vel[b].setZero();
    d.blocks.omega_body[b].setZero();
    if (std::abs(b - s.k) <= 1) continue;
    d.blocks.q[b] = Quat(m.block.R_gb).normalized();
    d.block_rot[b] = d.blocks.q[b].toRotationMatrix();
    d.blocks.pos[b] = Vec3(0.0, 1.0, 0.1 * b) + m.block.com_geom;
  }
  const double turn = (spacing - m.block.geom.thickness + overlap) / s.R;
  // The sense of travel about the pulley axis: the block behind moves forward, the one ahead back.
  const PathPoint here = curve.at(s.k * spacing);
  const double sense = (here.position - axis).cross(here.tangent).z() > 0 ? 1.0 : -1.0;
  turn_block(d, s.k - 1, axis, sense * turn);
  turn_block(d, s.k + 1, axis, -sense * turn);
  for (auto& v : d.rings.vel) v.setZero();
  for (int pack = 0; pack < 2; ++pack) {
    const std::size_t base = std::size_t(m.ring.layer_index(pack, 0)) * m.ring.nodes;
    for (int i = 0; i < m.ring.nodes; ++i) {
      Vec3& x = d.rings.pos[base + i];
      const Vec3 r(x.x() - axis.x(), x.y() - axis.y(), 0.0);
      if (std::fabs(r.norm() - (s.R + m.ring.offset[0])) < 1e-4) x -= ring_press * r.normalized();
    }
  }
  for (int p = 0; p < 2; ++p) d.pulley[p].omega = 0;
  stage_ring_segments(m, d);
  stage_ring_tangents(m, d);
  s.ring = d.rings.pos;
  s.pos = {d.blocks.pos[s.k - 1], d.blocks.pos[s.k + 1]};
  s.q = {d.blocks.q[s.k - 1], d.blocks.q[s.k + 1]};
  s.pulley = {d.pulley[0], d.pulley[1]};
  return s;
}

// One step of the block contacts, the neighbours and the ring held where they are.
void step(const Model& m, Setup& s) {
  Data& d = s.d;
  stage_clear(m, d);
  stage_block_sheave(m, d);
  stage_block_pairs(m, d);
  stage_block_pair_gather(m, d);
  stage_block_ring(m, d);
  stage_integrate(m, d);
  for (int i = 0; i < 2; ++i) {
    const int b = s.k - 1 + 2 * i;
    d.blocks.pos[b] = s.pos[i];
    d.blocks.q[b] = s.q[i];
    d.block_rot[b] = s.q[i].toRotationMatrix();
    d.blocks.vel[b].setZero();
    d.blocks.omega_body[b].setZero();
  }
  d.rings.pos = s.ring;
  for (auto& v : d.rings.vel) v.setZero();
  d.pulley[0] = s.pulley[0];
  d.pulley[1] = s.pulley[1];
}

// The same contacts without damping and with a stick that does not creep: a conservative system.
Model undamped(Model m) {
  for (ContactModel* c : {&m.block_pulley, &m.block_block, &m.block_ring, &m.block_saddle, &m.nose}) {
    c->damping = 0;
    c->tangential_damping = 0;
    c->stick_relaxation_time = 0;
  }
  return m;
}

struct Result {
  double measured = 0, expected = 0;  // pitch frequency [rad/s]
  double Q = 0;                       // face compression [N]
};

void pitch_frequency(double rho, Result& r) {
  const Model settle = test::reference_model({{"contact.flank_rows", "2"},
                                              {"contact.saddle_points", "2"},
                                              {"belt.block.rocking_edge_radius", std::to_string(rho)},
                                              {"contact.block_block.tangential_stiffness", "1"},
                                              {"contact.block_pulley.stick_relaxation_time", "3e-5"},
                                              {"contact.block_ring.stick_relaxation_time", "3e-5"}});
  Setup s = place(settle, 1.0e-6, 1.0e-6);
  Data& d = s.d;
  const int k = s.k;
  // Settle: the creeping stick relaxes the friction the placement left (groove time ~0.5 ms).
  for (int i = 0; i < int(8e-3 / settle.opt.dt); ++i) {
    step(settle, s);
    if (std::getenv("PITCH_DEBUG") && (i < 3 || i % 500 == 0)) {
      double sad = 0, fl = 0, fa = 0, fb = 0;
      for (int j = 0; j < 4; ++j) sad += d.saddle[std::size_t(k) * 4 + j].normal_force;
      for (int j = 0; j < 12; ++j) fl += d.flank[std::size_t(k) * 12 + j].normal_force;
      for (int j = 0; j < 4; ++j) fa += d.face[std::size_t(k) * 4 + j].normal_force, fb += d.face[std::size_t(k - 1) * 4 + j].normal_force;
      std::printf("step %d saddle %.1f flank %.1f front %.1f back %.1f v %.3g w %.3g\n", i, sad, fl, fa, fb, d.blocks.vel[k].norm(), d.blocks.omega_body[k].norm());
    }
  }

  const BlockModel& b = settle.block;
  const BlockGeometry& g = b.geom;
  if (std::getenv("PITCH_DEBUG")) {
    for (std::size_t j = 0; j < d.saddle.size() / settle.block.count; ++j) {
      const ContactPoint& c = d.saddle[std::size_t(k) * (d.saddle.size() / settle.block.count) + j];
      std::printf("saddle %zu N %.2f pen %.3g um\n", j, c.normal_force, c.penetration * 1e6);
    }
    for (std::size_t j = 0; j < b.flank_points.size(); ++j) std::printf("flank %zu N %.2f\n", j, d.flank[k * b.flank_points.size() + j].normal_force);
    for (int j = 0; j < 4; ++j) std::printf("face %d front %.2f back %.2f\n", j, d.face[k * 4 + j].normal_force, d.face[(k - 1) * 4 + j].normal_force);
    std::printf("omega %g %g %g vel %g\n", d.blocks.omega_body[k].x(), d.blocks.omega_body[k].y(), d.blocks.omega_body[k].z(), d.blocks.vel[k].norm());
  }
  const double sb = std::sin(g.flank_angle), cb = std::cos(g.flank_angle);
  const V3 G(b.com_geom.x(), b.com_geom.y(), 0.0);
  Mat3x3 K = Mat3x3::Zero();
  auto spring = [&](double kk, const V3& J) { K += kk * J * J.transpose(); };
  // Flanks: every point must touch for the springs above to be the whole story.
  const int rows = 2, levels = int(b.flank_points.size()) / (2 * rows);
  const FlankPoints f = flank_sample_points(g, levels, rows);
  const double kn = 5.0e7 / rows, kt = 3.0e7 / rows;  // the reference's per-level stiffnesses, split
  const std::size_t np = f.points.size();
  for (std::size_t j = 0; j < np; ++j) {
    const ContactPoint& cp = d.flank[std::size_t(k) * np + j];
    ASSERT_GT(cp.normal_force, 0.0) << "flank point " << j;
    const double rx = f.points[j].x() - G.x(), ry = f.points[j].y() - G.y();
    spring(kn, V3(0, sb, rx * sb));
    spring(kt, V3(1, 0, -ry));
    spring(kt, V3(0, cb, rx * cb));
    K(2, 2) += cp.normal_force * ry * sb;
  }
  // Saddles.
  const double pack_z = 0.5 * (0.5 * g.neck_width + g.flank_half_width(g.saddle_height));
  const double ks = 3.0e7 / 2, kts = 2.0e7 / 2;
  int clear_saddles = 0;
  for (int pack = 0; pack < 2; ++pack) {
    const auto pts = saddle_sample_points(g, pack == 0 ? pack_z : -pack_z, 2);
    for (int i = 0; i < 2; ++i) {
      const ContactPoint& cp = d.saddle[std::size_t(k * 2 + pack) * 2 + i];
      // A unilateral point clear of the ring (the settled block may lean on one) adds nothing.
      if (!(cp.normal_force > 0.0)) {
        ++clear_saddles;
        continue;
      }
      const double rx = pts[i].x() - G.x(), ry = pts[i].y() - G.y();
      spring(ks, V3(0, 1, rx));
      spring(kts, V3(1, 0, -ry));
      K(2, 2) += cp.normal_force * (g.saddle_height + 0.5 * settle.ring.thickness - G.y());
      K(0, 2) -= cp.normal_force;
      K(2, 0) -= cp.normal_force;
    }
  }
  EXPECT_LE(clear_saddles, 2);  // at most one per pack
  // Faces: both rocking-edge points of each pair touch, the head points do not.
  double Qf = 0, Qb = 0;
  for (int j = 0; j < 4; ++j) {
    if (j >= 2) {
      EXPECT_EQ(d.face[std::size_t(k) * 4 + j].normal_force, 0.0);
      continue;
    }
    ASSERT_GT(d.face[std::size_t(k) * 4 + j].normal_force, 0.0);
    ASSERT_GT(d.face[std::size_t(k - 1) * 4 + j].normal_force, 0.0);
    Qf += d.face[std::size_t(k) * 4 + j].normal_force;
    Qb += d.face[std::size_t(k - 1) * 4 + j].normal_force;
  }
  const double kf = 2.0 * 2.5e8;
  const double delta = g.thickness / s.R;  // relative pitch of the neighbours
  const RockingEdge edge = b.rocking_edge;
  const V3 C(edge.center().x(), edge.center().y(), 0.0);
  const V3 n(std::cos(delta), -std::sin(delta), 0.0);  // the running axis of the block ahead
  spring(kf, V3(n.x(), n.y(), (C - G).cross(n).z()));
  K(2, 2) -= Qf * (C - G).dot(n);
  // The block behind, turned by +delta about its own rocking edge on the circle of radius R.
  const V3 Oh(-s.R * std::sin(delta), -s.R * (1 - std::cos(delta)), 0.0);
  const V3 xh(std::cos(delta), std::sin(delta), 0.0), yh(-std::sin(delta), std::cos(delta), 0.0);
  const V3 Ch = Oh + C.x() * xh + C.y() * yh;
  spring(kf, V3(-1, 0, (Ch - G).y()));
  K(2, 2) -= Qb * (Ch - G).x();
  K(1, 2) -= Qb;
  K(2, 1) -= Qb;

  const Mat3x3 M = Eigen::Vector3d(b.mass, b.mass, b.mass_props.inertia(2, 2)).asDiagonal();
  Eigen::GeneralizedSelfAdjointEigenSolver<Mat3x3> eig(K, M);
  // The pitch mode: the largest share of kinetic energy in theta.
  int mode = 0;
  for (int i = 1; i < 3; ++i) {
    auto share = [&](int c) { const V3 v = eig.eigenvectors().col(c); return M(2, 2) * v(2) * v(2) / (v.transpose() * M * v); };
    if (share(i) > share(mode)) mode = i;
  }
  ASSERT_GT(eig.eigenvalues()(mode), 0.0);
  r.expected = std::sqrt(eig.eigenvalues()(mode));
  r.Q = 0.5 * (Qf + Qb);

  // Kick along the pitch mode (velocities only: the stick springs see the motion) and watch.
  const Model m = undamped(settle);
  const V3 phi = eig.eigenvectors().col(mode) / eig.eigenvectors().col(mode)(2);
  const double rate = 1e-4 * r.expected;  // 0.1 mrad of pitch: far inside every stick range
  const Mat3 Rg = d.block_rot[k] * b.R_gb.transpose();  // geometry axes in the world
  d.blocks.vel[k] = Rg * Vec3(rate * phi.x(), rate * phi.y(), 0.0);
  d.blocks.omega_body[k] = b.R_gb.transpose() * Vec3(0.0, 0.0, rate);
  const Vec3 e0 = d.block_rot[k] * b.running_axis, a0 = d.block_rot[k] * b.axial_axis;
  const double period = 2 * M_PI / r.expected;
  const int steps = int(25 * period / m.opt.dt);
  std::vector<double> crossings;
  double prev = 0;
  for (int i = 1; i <= steps; ++i) {
    step(m, s);
    const double pitch = std::asin(e0.cross(d.block_rot[k] * b.running_axis).dot(a0));
    if (i > 1 && (prev < 0) != (pitch < 0)) crossings.push_back((i - 1 + prev / (prev - pitch)) * m.opt.dt);
    prev = pitch;
  }
  EXPECT_GE(crossings.size(), 40u);
  if (crossings.size() >= 2) r.measured = M_PI * (crossings.size() - 1) / (crossings.back() - crossings.front());
}

// Tolerance 3 %: the analytic model leaves out the cone's curvature across the thickness (the
// flank normals turn by x / R, under 1 % of a 0.45 mm lever at 54 mm), the friction and normal
// changes of the spline-interpolated ring, and the out-of-plane coupling; the integrator's
// frequency error is (w dt)^2 / 24, about 1e-4.
TEST(BlockPitch, ConvexEdgeFlankRowsAndSaddlePointsGiveThePitchFrequency) {
  const double rho = 0.005;
  Result round, sharp;
  pitch_frequency(rho, round);
  ASSERT_FALSE(HasFatalFailure());
  EXPECT_NEAR(round.measured, round.expected, 0.03 * round.expected);
  pitch_frequency(0.0, sharp);
  ASSERT_FALSE(HasFatalFailure());
  EXPECT_NEAR(sharp.measured, sharp.expected, 0.03 * sharp.expected);
  std::printf("pitch frequency: rho %.0f mm %.0f rad/s (expected %.0f, Q %.0f N); sharp %.0f (expected %.0f, Q %.0f N)\n", rho * 1e3,
              round.measured, round.expected, round.Q, sharp.measured, sharp.expected, sharp.Q);
}

}  // namespace
}  // namespace pushbelt
