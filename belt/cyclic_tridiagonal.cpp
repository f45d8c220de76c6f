#include "belt/cyclic_tridiagonal.hpp"

namespace pushbelt {

// A = T + u v^T with u = (g, 0, ..., 0, a)^T and v = (1, 0, ..., 0, b / g)^T, where b = lower[0]
// and a = upper[n-1] are the corners and g = -diag[0]; T is tridiagonal with diag[0] - g and
// diag[n-1] - a b / g in its corners. Both T y = rhs and T z = u go through one elimination, and
// x = y - (v.y) / (1 + v.z) z.
void solve_cyclic_tridiagonal(int n, const double* lower, const double* diag, const double* upper, const double* rhs, double* x,
                              double* scratch) {
  double* c = scratch;       // the eliminated upper diagonal of T
  double* y = scratch + n;   // T^-1 rhs
  double* z = scratch + 2 * n;  // T^-1 u
  const double b = lower[0], a = upper[n - 1];
  const double g = -diag[0];
  // Forward sweep.
  double pivot = diag[0] - g;
  c[0] = upper[0] / pivot;
  y[0] = rhs[0] / pivot;
  z[0] = g / pivot;
  for (int i = 1; i < n; ++i) {
    const double d = i == n - 1 ? diag[i] - a * b / g : diag[i];
    pivot = d - lower[i] * c[i - 1];
    c[i] = upper[i] / pivot;
    const double u = i == n - 1 ? a : 0.0;
    y[i] = (rhs[i] - lower[i] * y[i - 1]) / pivot;
    z[i] = (u - lower[i] * z[i - 1]) / pivot;
  }
  // Back substitution (c[n-1] is not used: T has no corner).
  for (int i = n - 2; i >= 0; --i) {
    y[i] -= c[i] * y[i + 1];
    z[i] -= c[i] * z[i + 1];
  }
  const double vy = y[0] + b / g * y[n - 1];
  const double vz = z[0] + b / g * z[n - 1];
  const double f = vy / (1.0 + vz);
  for (int i = 0; i < n; ++i) x[i] = y[i] - f * z[i];
}

}  // namespace pushbelt
