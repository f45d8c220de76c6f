#include "belt/ring_axial_implicit.hpp"

#include "belt/cyclic_tridiagonal.hpp"

namespace pushbelt {

void solve_implicit_axial(int n, const ImplicitAxial& a, const Eigen::Vector3d* dir, const Eigen::Vector3d* vel,
                          const Eigen::Vector3d* force, double* tau, double* scratch) {
  double* lower = scratch;
  double* diag = scratch + n;
  double* upper = scratch + 2 * n;
  double* rhs = scratch + 3 * n;
  double* work = scratch + 4 * n;
  const double beta = a.kick;
  const double d = 1.0 / a.impedance + 2.0 * beta;
  for (int i = 0; i < n; ++i) {
    const int next = i + 1 == n ? 0 : i + 1;
    const double cos_next = dir[i].dot(dir[next]);  // couples segment i and segment i+1
    upper[i] = -beta * cos_next;
    lower[next] = -beta * cos_next;
    diag[i] = d;
    rhs[i] = dir[i].dot((vel[next] + beta * force[next]) - (vel[i] + beta * force[i]));
  }
  solve_cyclic_tridiagonal(n, lower, diag, upper, rhs, tau, work);
}

}  // namespace pushbelt
