#include "contact/point_contact_batch.hpp"

#include <experimental/simd>

namespace pushbelt {
namespace {

namespace stdx = std::experimental;
// The lane helpers are always inlined: GCC kept `select` out of line, a call per use that cost
// the batch a quarter of its time.
#define PB_LANES_INLINE [[gnu::always_inline]] inline
using Lanes = stdx::native_simd<double>;
using Mask = Lanes::mask_type;
constexpr int W = int(Lanes::size());
static_assert(ContactBatch::N % W == 0, "a batch is a whole number of SIMD widths");

PB_LANES_INLINE Lanes load(const double* p) { return Lanes(p, stdx::element_aligned); }
PB_LANES_INLINE void store(const Lanes& v, double* p) { v.copy_to(p, stdx::element_aligned); }
PB_LANES_INLINE Lanes select(const Mask& m, const Lanes& yes, const Lanes& no) {
  Lanes r = no;
  stdx::where(m, r) = yes;
  return r;
}

struct V3 {
  Lanes x, y, z;
};
PB_LANES_INLINE V3 load3(const double* x, const double* y, const double* z) { return {load(x), load(y), load(z)}; }
PB_LANES_INLINE void store3(const V3& v, double* x, double* y, double* z) {
  store(v.x, x);
  store(v.y, y);
  store(v.z, z);
}
PB_LANES_INLINE Lanes dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
PB_LANES_INLINE V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
PB_LANES_INLINE V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
PB_LANES_INLINE V3 operator*(const Lanes& s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
PB_LANES_INLINE V3 select(const Mask& m, const V3& yes, const V3& no) { return {select(m, yes.x, no.x), select(m, yes.y, no.y), select(m, yes.z, no.z)}; }

bool is_stribeck(const FrictionLaw& law) {
  return law.model == FrictionModel::stribeck || law.model == FrictionModel::continuous_stribeck;
}

// The sticking limit's floor for every lane: the limit itself for the coulomb and static laws,
// (mu + c0 |v|) FN for the Stribeck laws, whose curve never falls below mu. Lanes without load
// get 0, as sliding_limit gives them.
Lanes limit_floor(const FrictionLaw& law, const Lanes& speed, const Lanes& fn) {
  Lanes g(law.mu);
  if (law.model == FrictionModel::coulomb_static) g = Lanes(law.mu_static);
  Lanes floor = law.model == FrictionModel::coulomb || law.model == FrictionModel::coulomb_static ? g * fn
                                                                                                    : (g + law.viscous_slope * speed) * fn;
  stdx::where(!(fn > 0), floor) = 0.0;
  return floor;
}

// The exact sticking limit (sliding_limit, the scalar law's own function) on the lanes of `which`:
// the Stribeck curve's exponential is taken lane by lane, only where it is needed.
void exact_limit(const FrictionLaw& law, const Lanes& speed, const Lanes& fn, const Mask& which, Lanes& limit) {
  if (!is_stribeck(law) || stdx::none_of(which)) return;
  for (int i = 0; i < W; ++i) {
    if (which[i]) limit[i] = sliding_limit(law, speed[i], fn[i], true);
  }
}

// W contacts from index `at` of the batch: point_contact's steps, each lane as the scalar law
// takes it, its branches as masks.
void lanes_step(const PointContactLaw& c, double dt, ContactBatch& b, int at) {
  const V3 n = load3(b.nx + at, b.ny + at, b.nz + at);
  const V3 v = load3(b.vx + at, b.vy + at, b.vz + at);
  const Lanes penetration = load(b.penetration + at);
  const V3 damper_before = load3(b.damper_x + at, b.damper_y + at, b.damper_z + at);
  const V3 friction_before = load3(b.friction_before_x + at, b.friction_before_y + at, b.friction_before_z + at);
  V3 xi = load3(b.xi_x + at, b.xi_y + at, b.xi_z + at);
  const V3 zero{Lanes(0.0), Lanes(0.0), Lanes(0.0)};

  const double kt = c.tangential_stiffness;
  const Lanes tangential_before = 0.5 * kt * dot(xi, xi);
  const Mask contact = penetration > 0;

  // The normal law (contact/normal_contact.hpp), on every lane; open lanes are set apart below.
  const Lanes vn = dot(v, n);
  const Lanes elastic_normal = c.stiffness * penetration;
  Lanes fn = elastic_normal + c.damping * -vn;
  stdx::where(fn < 0, fn) = 0.0;
  stdx::where(!contact, fn) = 0.0;
  const Lanes normal_energy = 0.5 * elastic_normal * penetration;
  const V3 slip = v - vn * n;
  xi = xi - dot(xi, n) * n;

  // The spring-slider (contact/spring_slider.hpp) on the loaded lanes.
  const Mask loaded = contact && fn > 0 && Mask(c.friction);
  const Lanes speed = stdx::sqrt(dot(slip, slip));
  Lanes limit = limit_floor(c.law, speed, fn);
  if (c.stick_creep_velocity > 0) exact_limit(c.law, speed, fn, loaded, limit);
  Lanes rate(c.stick_relaxation_time > 0 ? 1.0 / c.stick_relaxation_time : 0.0);
  if (c.stick_creep_velocity > 0) stdx::where(limit > 0, rate) = rate + kt * c.stick_creep_velocity / select(limit > 0, limit, Lanes(1.0));
  const V3 xi_moved = xi + dt * slip;
  const Mask creeps = rate > 0;
  const Lanes relax = select(creeps, 1.0 + dt * rate, Lanes(1.0));
  const V3 xi_trial{select(creeps, xi_moved.x / relax, xi_moved.x), select(creeps, xi_moved.y / relax, xi_moved.y),
                    select(creeps, xi_moved.z / relax, xi_moved.z)};
  const V3 trial = Lanes(-kt) * xi_trial - Lanes(c.tangential_damping) * slip;
  const Lanes trial_norm = stdx::sqrt(dot(trial, trial));
  // The floor settles most stuck lanes; the others take the exact limit.
  if (c.stick_creep_velocity == 0) exact_limit(c.law, speed, fn, loaded && trial_norm > limit, limit);
  const Mask slides = loaded && !(trial_norm <= limit);
  Lanes slide_limit = limit;
  if (c.law.model == FrictionModel::coulomb_static) slide_limit = select(fn > 0, c.law.mu * fn, Lanes(0.0));
  const Lanes scale = slide_limit / select(slides, trial_norm, Lanes(1.0));
  const V3 slid = scale * trial;
  const V3 friction = select(slides, slid, select(loaded, trial, zero));
  const V3 held{-slid.x / kt, -slid.y / kt, -slid.z / kt};  // what the sliding force stretches the spring to
  xi = select(slides, held, select(loaded, xi_trial, zero));
  const Lanes tangential_energy = 0.5 * kt * dot(xi, xi);

  // The books (contact/step_dissipation.hpp), closed and open.
  const Lanes friction_power_closed = -0.5 * dot(friction_before + friction, slip) - (tangential_energy - tangential_before) / dt;
  const Lanes damper = fn - c.stiffness * penetration;
  const Lanes power_closed = -0.5 * (dot(damper_before, v) + damper * vn) + friction_power_closed;
  const Lanes friction_power_open = -0.5 * dot(friction_before, v) + tangential_before / dt;
  const Lanes power_open = -0.5 * dot(damper_before, v) + friction_power_open;

  store3(select(contact, xi, zero), b.xi_x + at, b.xi_y + at, b.xi_z + at);
  store3(select(contact, fn * n + friction, zero), b.force_x + at, b.force_y + at, b.force_z + at);
  store3(select(contact, friction, zero), b.friction_x + at, b.friction_y + at, b.friction_z + at);
  store(fn, b.normal_force + at);
  store(select(contact, speed, Lanes(0.0)), b.slip_speed + at);
  store(select(contact, power_closed, power_open), b.power + at);
  store(select(contact, friction_power_closed, friction_power_open), b.friction_power + at);
  store(select(contact, normal_energy + tangential_energy, Lanes(0.0)), b.elastic + at);
  for (int i = 0; i < W; ++i) b.sliding[at + i] = slides[i];
}

}  // namespace

bool batchable(const PointContactLaw& c) {
  const FrictionModel m = c.law.model;
  const bool set_valued_law = m == FrictionModel::coulomb || m == FrictionModel::coulomb_static || is_stribeck(c.law);
  return c.spring_slider && set_valued_law && !(c.stick_creep_length > 0) && c.tangential_stiffness > 0;
}

void point_contact_batch(const PointContactLaw& c, double dt, ContactBatch& b) {
  for (int at = 0; at < ContactBatch::N; at += W) lanes_step(c, dt, b, at);
}

}  // namespace pushbelt
