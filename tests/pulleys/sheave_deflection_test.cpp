// The deflection field of a sheave face against independent answers: no load, no deflection; a
// point load relaxes to the plate's static answer (the coefficients tested against plate theory in
// sheave_compliance_test) plus the tilt M / k of a rigid sheave; loads and deflections are
// reciprocal between any two points; the clearance is taken up before the spring carries; the
// relaxation stores what the static answer stores and never creates energy; and the deformed
// face's gap, normal and velocity are those of the surface the field describes.
#include "pulleys/sheave_deflection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace pushbelt {
namespace {

constexpr double pi = std::numbers::pi;

SheaveCompliance reference_compliance(int order = 3) {
  SheavePlate p;
  p.hub_radius = 0.025;
  p.outer_radius = 0.08;
  p.hub_thickness = 0.015;
  p.rim_thickness = 0.008;
  p.youngs_modulus = 2.1e11;
  p.poisson_ratio = 0.3;
  p.density = 7850;
  return plate_compliance(p, 12, order);
}

// Applies the same loads every step until the field has settled.
template <class Loads>
void settle(const SheaveDeflectionModel& m, SheaveFaceState& s, Loads loads, int steps = 400) {
  for (int k = 0; k < steps; ++k) {
    std::fill(s.load.begin(), s.load.end(), 0.0);
    loads(s);
    update_face(m, s, 1e-6);
  }
}

TEST(SheaveDeflection, NoLoadNoDeflection) {
  SheaveDeflectionModel m = make_sheave_deflection(reference_compliance(), 3, 1e6, 2e-4, SheaveResponse::quasi_static, 0);
  m.relaxation = 0.1;
  SheaveFaceState s = make_face_state(m);
  settle(m, s, [](SheaveFaceState&) {});
  for (double v : s.field.table) EXPECT_EQ(v, 0.0);
  EXPECT_EQ(s.stored, 0.0);
  EXPECT_EQ(field_sample(s.field, 0.06, std::cos(1.0), std::sin(1.0)).w, 0.0);
}

TEST(SheaveDeflection, PointLoadSettlesToThePlateAnswerPlusTheTilt) {
  const SheaveCompliance c = reference_compliance();
  const double k = 2e6;
  SheaveDeflectionModel m = make_sheave_deflection(c, 3, k, 0.0, SheaveResponse::quasi_static, 0);
  m.relaxation = 0.1;
  SheaveFaceState s = make_face_state(m);
  const int j = 6, i = 10;  // load and response at nodes
  const double P = 5000, t_load = 0.4, t_read = 1.7;
  settle(m, s, [&](SheaveFaceState& st) { add_point_load(st, c.radius[j], std::cos(t_load), std::sin(t_load), P); });
  // w = P sum_n G_n cos(n dt) + the tilt: moment P r_j about the load's diameter, turning r_i.
  double expected = 0;
  for (int n = 0; n <= 3; ++n) expected += P * c.value[n](i, j) * std::cos(n * (t_read - t_load));
  expected += P * c.radius[j] / k * c.radius[i] * std::cos(t_read - t_load);
  const FieldSample w = field_sample(s.field, c.radius[i], std::cos(t_read), std::sin(t_read));
  EXPECT_NEAR(w.w, expected, 1e-9 * std::fabs(expected));
  // Settled: no rate; the slope at the node is the plate's slope coefficient plus the tilt's.
  EXPECT_NEAR(w.w_t, 0.0, 1e-9);
  double slope = 0;
  for (int n = 0; n <= 3; ++n) slope += P * c.slope[n](i, j) * std::cos(n * (t_read - t_load));
  slope += P * c.radius[j] / k * std::cos(t_read - t_load);
  EXPECT_NEAR(w.w_r, slope, 1e-9 * std::fabs(slope));
  // Stored energy of a settled linear face: half the load times the deflection under it.
  const double under = field_sample(s.field, c.radius[j], std::cos(t_load), std::sin(t_load)).w;
  EXPECT_NEAR(s.stored, 0.5 * P * under, 1e-9 * P * under);
}

TEST(SheaveDeflection, LoadsAndDeflectionsAreReciprocalBetweenAnyTwoPoints) {
  const SheaveCompliance c = reference_compliance();
  SheaveDeflectionModel m = make_sheave_deflection(c, 3, 1.5e6, 0.0, SheaveResponse::quasi_static, 0);
  m.relaxation = 1.0;  // one step is the static answer
  // Points at nodes: the map is the symmetric G (Maxwell-Betti).
  const double ra = c.radius[4], ta = 0.3, rb = c.radius[9], tb = 2.2;
  SheaveFaceState a = make_face_state(m), b = make_face_state(m);
  add_point_load(a, ra, std::cos(ta), std::sin(ta), 1000);
  update_face(m, a, 1e-6);
  add_point_load(b, rb, std::cos(tb), std::sin(tb), 1000);
  update_face(m, b, 1e-6);
  const double ab = field_sample(a.field, rb, std::cos(tb), std::sin(tb)).w, ba = field_sample(b.field, ra, std::cos(ta), std::sin(ta)).w;
  EXPECT_GT(std::fabs(ab), 1e-9);
  EXPECT_NEAR(ab, ba, 1e-12 * std::fabs(ab));
}

TEST(SheaveDeflection, ClearanceIsTakenUpBeforeTheTiltSpringCarries) {
  const double k = 1e6, clearance = 3e-4;
  SheaveDeflectionModel m = make_sheave_deflection(reference_compliance(), 3, k, clearance, SheaveResponse::quasi_static, 0);
  // Far beyond the clearance: tilt = M / k + clearance, along the moment.
  const std::array<double, 2> big = tilt_for_moment(m, {3000.0, -4000.0});
  EXPECT_NEAR(big[0], 3000.0 / k + clearance * 0.6, 2e-2 * clearance);
  EXPECT_NEAR(big[1], -4000.0 / k - clearance * 0.8, 2e-2 * clearance);
  // A small moment already turns the sheave far more than the spring alone would.
  const double small = tilt_for_moment(m, {10.0, 0.0})[0];
  EXPECT_GT(small, 3.0 * 10.0 / k);
  EXPECT_LT(small, clearance);
  // The stored energy is the work of the moment along the tilt it makes: d E / d M = M d tilt / d M.
  const double M = 200, h = 1e-3;
  const double dE = (tilt_energy(m, {M + h, 0}) - tilt_energy(m, {M - h, 0})) / (2 * h);
  const double dtilt = (tilt_for_moment(m, {M + h, 0})[0] - tilt_for_moment(m, {M - h, 0})[0]) / (2 * h);
  EXPECT_NEAR(dE, M * dtilt, 1e-6 * M * dtilt);
  // Without a tilt spring the sheave does not tilt.
  SheaveDeflectionModel rigid = make_sheave_deflection(reference_compliance(), 3, 0.0, clearance, SheaveResponse::quasi_static, 0);
  EXPECT_EQ(tilt_for_moment(rigid, {1e4, 1e4})[0], 0.0);
}

TEST(SheaveDeflection, RelaxationNeverCreatesEnergy) {
  const SheaveCompliance c = reference_compliance();
  for (SheaveResponse response : {SheaveResponse::quasi_static, SheaveResponse::modal}) {
    SheaveDeflectionModel m = make_sheave_deflection(c, 3, 1e6, 2e-4, response, 0.05);
    m.relaxation = 0.3;
    SheaveFaceState s = make_face_state(m);
    double dissipated = 0;
    // A load that moves round and changes size.
    for (int k = 0; k < 3000; ++k) {
      std::fill(s.load.begin(), s.load.end(), 0.0);
      const double t = 0.01 * k;
      add_point_load(s, 0.05 + 0.01 * std::sin(3 * t), std::cos(t), std::sin(t), 4000 + 3000 * std::sin(7 * t));
      const double before = s.stored;
      const double work = update_face(m, s, 2e-5);
      dissipated += work - (s.stored - before);
      ASSERT_GT(dissipated, -1e-12 * std::max(1.0, std::fabs(work))) << "step " << k;
    }
    EXPECT_GT(dissipated, 0.0);
  }
}

TEST(SheaveDeflection, ModalFaceSettlesToTheStaticAnswer) {
  const SheaveCompliance c = reference_compliance();
  SheaveDeflectionModel m = make_sheave_deflection(c, 3, 0.0, 0.0, SheaveResponse::modal, 0.3);
  m.relaxation = 0.2;
  SheaveFaceState s = make_face_state(m);
  const int j = 8;
  settle(m, s, [&](SheaveFaceState& st) { add_point_load(st, c.radius[j], 1.0, 0.0, 2000); }, 20000);
  double expected = 0;
  for (int n = 0; n <= 3; ++n) expected += 2000 * c.value[n](j, j);
  EXPECT_NEAR(field_sample(s.field, c.radius[j], 1.0, 0.0).w, expected, 1e-6 * expected);
}

// A modal face whose held loads were relaxed on the whole compliance (the warm start's way) is put
// at rest in the static answer at once: the plate's answer, no modal rate, and the energy the
// static answer stores (what the quasi-static face holding the same loads stores); a step under the
// same loads then keeps it there.
TEST(SheaveDeflection, SettledModesStartAModalFaceAtRestInTheStaticAnswer) {
  const SheaveCompliance c = reference_compliance();
  SheaveDeflectionModel modal = make_sheave_deflection(c, 3, 0.0, 0.0, SheaveResponse::modal, 0.3);
  SheaveDeflectionModel whole = make_sheave_deflection(c, 3, 0.0, 0.0, SheaveResponse::quasi_static, 0.0);
  modal.relaxation = whole.relaxation = 1.0;
  const int j = 8;
  auto loads = [&](SheaveFaceState& st) {
    std::fill(st.load.begin(), st.load.end(), 0.0);
    add_point_load(st, c.radius[j], 1.0, 0.0, 2000);
    add_point_load(st, c.radius[4], std::cos(2.0), std::sin(2.0), 1500);
  };
  SheaveFaceState reference = make_face_state(whole);
  loads(reference);
  update_face(whole, reference, 1e-6);
  SheaveFaceState s = reference;  // relaxed on the whole compliance, as the warm start leaves it
  loads(s);
  settle_modes(modal, s, 1e-6);
  double expected = 0;
  for (int n = 0; n <= 3; ++n) expected += 2000 * c.value[n](j, j) + 1500 * c.value[n](j, 4) * std::cos(n * 2.0);
  for (const double r : {c.radius[j], c.radius[4], 0.05}) {
    for (const double t : {0.0, 1.0, 2.0}) {
      const double w0 = field_sample(reference.field, r, std::cos(t), std::sin(t)).w;
      EXPECT_NEAR(field_sample(s.field, r, std::cos(t), std::sin(t)).w, w0, 1e-9 * std::fabs(expected)) << r << " " << t;
    }
  }
  EXPECT_NEAR(field_sample(s.field, c.radius[j], 1.0, 0.0).w, expected, 1e-6 * std::fabs(expected));
  EXPECT_NEAR(s.stored, reference.stored, 1e-9 * reference.stored);
  for (double v : s.modal_v) EXPECT_NEAR(v, 0.0, 1e-12);
  const std::vector<double> q = s.modal_q;
  loads(s);
  update_face(modal, s, 1e-6);
  for (std::size_t h = 0; h < q.size(); ++h) EXPECT_NEAR(s.modal_q[h], q[h], 1e-12 * (std::fabs(q[h]) + 1e-30)) << h;
  // A quasi-static face has no modes to settle: left as it is.
  SheaveFaceState untouched = reference;
  settle_modes(whole, untouched, 1e-6);
  EXPECT_EQ(untouched.field.table, reference.field.table);
}

// A field with some deflection in every term, for the geometry tests.
SheaveField sample_field() {
  const SheaveCompliance c = reference_compliance();
  SheaveDeflectionModel m = make_sheave_deflection(c, 3, 1e6, 0.0, SheaveResponse::quasi_static, 0);
  m.relaxation = 1.0;
  SheaveFaceState s = make_face_state(m);
  add_point_load(s, 0.055, std::cos(0.5), std::sin(0.5), 8000);
  add_point_load(s, 0.047, std::cos(2.0), std::sin(2.0), 6000);
  update_face(m, s, 1e-6);
  return s.field;
}

TEST(SheaveDeflection, DeformedFaceGapNormalAndVelocityAreThoseOfItsSurface) {
  const SheaveField field = sample_field();
  for (int side : {+1, -1}) {
    SheaveFace f;
    f.axis = Eigen::Vector3d(0.155, 0.0, 0.0);
    f.side = side;
    const double beta = 11 * pi / 180;
    f.tan_beta = std::tan(beta);
    f.sin_beta = std::sin(beta);
    f.cos_beta = std::cos(beta);
    f.c = 0.004 * side;
    f.omega = 120;
    f.c_rate = 0.002;
    f.outer_radius = 0.08;
    f.field = &field;
    // phi = s (c - z) + r tan(b) + w(r, theta): zero on the face, growing into the groove.
    auto phi = [&](const Eigen::Vector3d& p) {
      const double dx = p.x() - f.axis.x(), dy = p.y() - f.axis.y(), r = std::hypot(dx, dy);
      return side * (f.c - p.z()) + r * f.tan_beta + field_sample(field, r, dx / r, dy / r).w;
    };
    // A point 10 um into the groove from the face.
    const double r = 0.052, t = 0.8;
    const FieldSample w = field_sample(field, r, std::cos(t), std::sin(t));
    const double z = f.c + side * (r * f.tan_beta + w.w - 1e-5);
    const Eigen::Vector3d p = f.axis + Eigen::Vector3d(r * std::cos(t), r * std::sin(t), z);
    const SheaveContact sc = sheave_contact(f, p);
    Eigen::Vector3d grad;
    const double h = 1e-7;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e(k) = h;
      grad(k) = (phi(p + e) - phi(p - e)) / (2 * h);
    }
    EXPECT_LT((sc.normal - grad.normalized()).norm(), 1e-7) << "side " << side;
    EXPECT_NEAR(sc.gap, phi(p) / grad.norm(), 1e-12);
    EXPECT_NEAR(sc.gap, 1e-5 / grad.norm(), 1e-12);
    // The face point below p along the normal lies on the surface (to first order in the gap).
    EXPECT_NEAR(phi(p - sc.gap * sc.normal), 0.0, 1e-9);
    // A material point moves along the face: only the axial motion of the sheave and the
    // deflection rate cross it.
    EXPECT_NEAR(sc.velocity.dot(grad.normalized()), (-side * f.c_rate - w.w_t) / grad.norm(), 1e-9 * std::fabs(w.w_t));
    // And the field really tilts the face: the normal differs from the cone's.
    const SheaveFace cone = [&] {
      SheaveFace g = f;
      g.field = nullptr;
      return g;
    }();
    EXPECT_GT((sheave_contact(cone, p).normal - sc.normal).norm(), 1e-5);
  }
}

// The bound a contact uses to skip the field holds everywhere on the face, is not loose by more
// than the slope term, and a point just clear of the deformed face is clear with or without the
// skip.
TEST(SheaveDeflection, LargestDeflectionBoundsTheFieldEverywhere) {
  const SheaveField field = sample_field();
  ASSERT_TRUE(std::isfinite(field.largest_deflection));
  double largest = 0;
  for (double r = field.radius.front(); r <= field.radius.back(); r += 2e-4) {
    for (double t = 0; t < 2 * pi; t += 0.01) largest = std::max(largest, std::fabs(field_sample(field, r, std::cos(t), std::sin(t)).w));
  }
  EXPECT_GT(largest, 1e-7);
  EXPECT_GE(field.largest_deflection, largest);
  EXPECT_LT(field.largest_deflection, 10 * largest);
  // Without a bound (a field built by hand) nothing is skipped.
  EXPECT_TRUE(std::isinf(SheaveField{}.largest_deflection));

  SheaveFace f;
  f.axis = Eigen::Vector3d(0.155, 0.0, 0.0);
  f.side = +1;
  const double beta = 11 * pi / 180;
  f.tan_beta = std::tan(beta);
  f.sin_beta = std::sin(beta);
  f.cos_beta = std::cos(beta);
  f.outer_radius = 0.08;
  f.field = &field;
  SheaveField unbounded = field;
  unbounded.largest_deflection = std::numeric_limits<double>::infinity();
  SheaveFace g = f;
  g.field = &unbounded;
  for (double above : {0.5, 1.0, 1.5, 3.0}) {  // cone gaps in units of the bound
    const double r = 0.05, t = 0.5;
    const double z = f.c + r * f.tan_beta - above * field.largest_deflection;
    const Eigen::Vector3d p = f.axis + Eigen::Vector3d(r * std::cos(t), r * std::sin(t), z);
    const SheaveContact skipped = sheave_contact(f, p), full = sheave_contact(g, p);
    EXPECT_EQ(skipped.gap > 0, full.gap > 0) << above;
    if (above > 1.0) {
      EXPECT_GT(full.gap, 0.0) << above;
    }
  }
}

}  // namespace
}  // namespace pushbelt
