#include "belt/cyclic_tridiagonal.hpp"

namespace pushbelt {

// A = T + u v^T with u = (g, 0, ..., 0, a)^T and v = (1, 0, ..., 0, b / g)^T, where b = lower[0]
// and a = upper[n-1] are the corners and g = -diag[0]; T is tridiagonal with diag[0] - g and
// diag[n-1] - a b / g in its corners. Both T y = rhs and T z = u go through one elimination, and
// x = y - (v.y) / (1 + v.z) z. Each row takes one reciprocal of its pivot for its three quotients.
// The single solve is the interleaved one with one system, so both give the same bits.
void solve_cyclic_tridiagonal_interleaved(int n, int count, const double* lower, const double* diag, const double* upper,
                                          const double* rhs, double* x, double* scratch) {
  const int s = count;
  double* c = scratch;              // the eliminated upper diagonal of T
  double* y = scratch + n * s;      // T^-1 rhs
  double* z = scratch + 2 * n * s;  // T^-1 u
  const int last = (n - 1) * s;
  // Forward sweep: row 0, the rows without a corner, the last row with its corner.
  for (int q = 0; q < s; ++q) {
    const double g = -diag[q];
    const double inv = 1.0 / (diag[q] - g);
    c[q] = upper[q] * inv;
    y[q] = rhs[q] * inv;
    z[q] = g * inv;
  }
  for (int i = 1; i < n - 1; ++i) {
    const int at = i * s, before = at - s;
    for (int q = 0; q < s; ++q) {
      const double inv = 1.0 / (diag[at + q] - lower[at + q] * c[before + q]);
      c[at + q] = upper[at + q] * inv;
      y[at + q] = (rhs[at + q] - lower[at + q] * y[before + q]) * inv;
      z[at + q] = -(lower[at + q] * z[before + q]) * inv;
    }
  }
  for (int q = 0; q < s; ++q) {
    const double b = lower[q], a = upper[last + q], g = -diag[q];
    const double d = diag[last + q] - a * b / g;
    const double inv = 1.0 / (d - lower[last + q] * c[last - s + q]);
    y[last + q] = (rhs[last + q] - lower[last + q] * y[last - s + q]) * inv;
    z[last + q] = (a - lower[last + q] * z[last - s + q]) * inv;
  }
  // Back substitution (c of the last row is not used: T has no corner).
  for (int i = n - 2; i >= 0; --i) {
    const int at = i * s, after = at + s;
    for (int q = 0; q < s; ++q) {
      y[at + q] -= c[at + q] * y[after + q];
      z[at + q] -= c[at + q] * z[after + q];
    }
  }
  // The corners back by Sherman-Morrison; each system's factor f goes where its first row of c
  // was, which the back substitution has used up.
  for (int q = 0; q < s; ++q) {
    const double b = lower[q], g = -diag[q];
    const double vy = y[q] + b / g * y[last + q];
    const double vz = z[q] + b / g * z[last + q];
    c[q] = vy / (1.0 + vz);
  }
  for (int i = 0; i < n; ++i) {
    const int at = i * s;
    for (int q = 0; q < s; ++q) x[at + q] = y[at + q] - c[q] * z[at + q];
  }
}

void solve_cyclic_tridiagonal(int n, const double* lower, const double* diag, const double* upper, const double* rhs, double* x,
                              double* scratch) {
  solve_cyclic_tridiagonal_interleaved(n, 1, lower, diag, upper, rhs, x, scratch);
}

}  // namespace pushbelt
