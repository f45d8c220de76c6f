// The golden regression: a short reference run's final state, summarised and hashed, against the
// value stored below. Any change to the physics (a contact law, a stage, the integrator, the
// assembly, a default of the reference scenario) changes it; such a change updates the value on
// purpose, in the same commit, saying why (README, "Changing the physics").
//
// Why rounded, not the raw bits. The raw bits of a run are reproducible on one machine for any
// thread count (the determinism tests), but not across machines: the build uses -march=native,
// so Eigen's packet code may fuse multiply-adds (FMA intrinsics, which -ffp-contract=off does not
// stop) where the CPU has them, and glibc's libm picks per-CPU variants of sin, cos, exp, log,
// pow, atan (the FMA/AVX2 ifuncs of glibc 2.36), which are not correctly rounded and differ in
// the last bit now and then. Measured here: the run below with the FMA and AVX2 variants of libm
// switched off (GLIBC_TUNABLES=glibc.cpu.hwcaps=-FMA,-AVX2) ends with other raw bits (the hash of
// its whole state changes: PUSHBELT_GOLDEN_RAW=1 prints it) but with the same golden hash.
//
// So the test hashes aggregates of the state (per array: the sum, the sum of magnitudes and the
// root mean square of every component; the shafts, the energy books), each rounded to
// `golden_digits` significant digits of its magnitude (a sum of signed values to those of its sum
// of magnitudes, so cancellation cannot blow a last-bit difference up). The run is short (100
// steps) because the contacts amplify differences: one ulp on every block's x grows to 5e-8
// relative in the face contacts' history in 100 steps (1e-3 in 400); one ulp on the primary speed
// to 5e-11. The second test measures that again and bounds the expected number of aggregates a
// last-bit difference pushes across a rounding boundary (0.03 and 8e-5 of 143 here); a 1 %
// change of a friction coefficient changes the hash.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sim/engine/checkpoint.hpp"
#include "sim/engine/state_archive.hpp"
#include "sim/engine/step.hpp"
#include "tests/support/dem_fixture.hpp"

namespace pushbelt {
namespace {

// Significant digits the aggregates are rounded to before hashing.
constexpr int golden_digits = 6;

// One number of the summary and the magnitude it is rounded against: a sum of signed values is
// rounded relative to the sum of their magnitudes, so cancellation does not turn a last-bit
// difference into a first-digit one.
struct Aggregate {
  std::string name;
  double value;
  double scale;
};

// Sum, sum of magnitudes and root mean square of each component of an array of the state.
template <class T, class Get>
void add_array(std::vector<Aggregate>& out, const std::string& name, const std::vector<T>& v, int components, Get get) {
  for (int c = 0; c < components; ++c) {
    double sum = 0, abs = 0, sq = 0;
    for (const T& x : v) {
      const double y = get(x, c);
      sum += y;
      abs += std::fabs(y);
      sq += y * y;
    }
    const double rms = std::sqrt(sq / double(std::max<std::size_t>(1, v.size())));
    const std::string n = name + "[" + std::to_string(c) + "]";
    out.push_back({n + ".sum", sum, abs});
    out.push_back({n + ".abs", abs, abs});
    out.push_back({n + ".rms", rms, rms});
  }
}

void add_scalar(std::vector<Aggregate>& out, const std::string& name, double v) { out.push_back({name, v, std::fabs(v)}); }

std::vector<Aggregate> aggregates(const Data& d) {
  std::vector<Aggregate> a;
  auto vec = [](const Vec3& x, int c) { return x[c]; };
  add_array(a, "block.pos", d.blocks.pos, 3, vec);
  add_array(a, "block.vel", d.blocks.vel, 3, vec);
  add_array(a, "block.omega", d.blocks.omega_body, 3, vec);
  add_array(a, "block.q", d.blocks.q, 4, [](const Quat& q, int c) { return q.coeffs()[c]; });
  add_array(a, "ring.pos", d.rings.pos, 3, vec);
  add_array(a, "ring.vel", d.rings.vel, 3, vec);
  // Contact histories: the spring-slider displacement and the normal force of every point.
  auto contact = [](const ContactPoint& p, int c) { return c < 3 ? p.xi[c] : p.normal_force; };
  add_array(a, "flank", d.flank, 4, contact);
  add_array(a, "face", d.face, 4, contact);
  add_array(a, "nose", d.nose, 4, contact);
  add_array(a, "saddle", d.saddle, 4, contact);
  add_array(a, "head", d.head, 4, contact);
  add_array(a, "ring_ring", d.ring_ring, 4, contact);
  for (int p = 0; p < 2; ++p) {
    const PulleyState& s = d.pulley[p];
    const std::string n = "pulley" + std::to_string(p) + ".";
    add_scalar(a, n + "angle", s.angle);
    add_scalar(a, n + "omega", s.omega);
    add_scalar(a, n + "c", s.c);
    add_scalar(a, n + "c_rate", s.c_rate);
    add_scalar(a, n + "drive_torque", s.drive_torque);
    add_scalar(a, n + "speed_error_integral", s.speed_error_integral);
  }
  add_scalar(a, "input_work", d.energy.input_work);
  add_scalar(a, "dissipated", d.energy.total_dissipated());
  return a;
}

// The unit of the last kept digit of an aggregate: `digits` significant digits of its scale.
double unit_of(const Aggregate& x, int digits) {
  return x.scale > 0 ? std::pow(10.0, std::floor(std::log10(x.scale)) - (digits - 1)) : 0.0;
}

// Each aggregate as a whole number of its units, hashed.
std::uint64_t golden_hash(const std::vector<Aggregate>& a, int digits) {
  std::string text;
  char cell[96];
  for (const Aggregate& x : a) {
    const double unit = unit_of(x, digits);
    std::snprintf(cell, sizeof cell, "%s=%.0f*%.0e\n", x.name.c_str(), unit > 0 ? std::nearbyint(x.value / unit) : 0.0, unit);
    text += cell;
  }
  return fnv1a64(text);
}

// The reference belt at MED with 120 N m, `golden_steps` steps from the assembly, one thread.
// nudge: 0 none, 1 one ulp on the primary speed, 2 one ulp on every block's x (what a last-bit
// libm difference in the start or in the assembly's geometry would do).
constexpr int golden_steps = 100;
Data golden_run(const Model& m, int nudge) {
  omp_set_num_threads(1);
  Data d = make_data(m);
  assemble_belt(m, d);
  if (nudge == 1) d.pulley[primary].omega = std::nextafter(d.pulley[primary].omega, 1e9);
  if (nudge == 2) {
    for (Vec3& p : d.blocks.pos) p.x() = std::nextafter(p.x(), 1.0);
  }
  for (int k = 0; k < golden_steps; ++k) step(m, d);
  omp_set_num_threads(omp_get_num_procs());
  return d;
}

const Model& golden_model() {
  static const Model m = test::reference_model({{"operation.primary_torque", "120"}, {"simulation.ramp_time", "0"}});
  return m;
}

TEST(Golden, ReferenceRunMatchesTheStoredHash) {
  const Data d = golden_run(golden_model(), 0);
  if (std::getenv("PUSHBELT_GOLDEN_RAW")) {
    Data z = d;
    z.timers = StageTimers{};
    std::printf("raw state hash %016llx\n", (unsigned long long)fnv1a64(save_data(z)));
  }
  const std::vector<Aggregate> a = aggregates(d);
  // THE GOLDEN VALUE. A commit that changes the physics updates it on purpose and says so in its
  // message (README, "Changing the physics"); one that should not change the physics must not.
  constexpr std::uint64_t golden = 0xc0e2d801fda3def8ull;
  const std::uint64_t h = golden_hash(a, golden_digits);
  if (h != golden) {
    for (const Aggregate& x : a) std::printf("  %-28s %.*e\n", x.name.c_str(), golden_digits + 2, x.value);
  }
  EXPECT_EQ(h, golden) << "the reference run's state changed: hash 0x" << std::hex << h << " (the aggregates are printed above)";
}

// What the rounding has to absorb, measured: the growth of a one-ulp difference over the run, and
// the expected number of aggregates it moves across a rounding boundary (the sum of each change
// over its unit: the chance the hash flips on a machine whose libm differs in the last bit).
TEST(Golden, TheHashIgnoresLastBitDifferencesButNotPhysics) {
  const std::vector<Aggregate> a = aggregates(golden_run(golden_model(), 0));
  for (int nudge : {1, 2}) {
    const std::vector<Aggregate> b = aggregates(golden_run(golden_model(), nudge));
    double worst = 0, flips = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double diff = std::fabs(a[i].value - b[i].value), unit = unit_of(a[i], golden_digits);
      worst = std::max(worst, diff / std::max(a[i].scale, 1e-300));
      if (unit > 0) flips += diff / unit;
    }
    std::printf("  nudge %d: one ulp grew to a relative %.3g; expected boundary crossings %.3g of %zu aggregates\n", nudge, worst, flips,
                a.size());
    EXPECT_LT(flips, 0.1) << "the run is too long or the digits too many for last-bit differences";
    EXPECT_EQ(golden_hash(a, golden_digits), golden_hash(b, golden_digits)) << "nudge " << nudge;
  }
  // A physics change the size of a small tuning (1 % on the block-pulley friction coefficient) shows.
  const Model tuned = test::reference_model({{"operation.primary_torque", "120"}, {"simulation.ramp_time", "0"},
                                             {"friction.block_pulley.mu", "0.0808"}});
  EXPECT_NE(golden_hash(a, golden_digits), golden_hash(aggregates(golden_run(tuned, 0)), golden_digits));
}

}  // namespace
}  // namespace pushbelt
