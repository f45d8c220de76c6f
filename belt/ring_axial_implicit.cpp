#include "belt/ring_axial_implicit.hpp"

#include <cstddef>

#include "belt/cyclic_tridiagonal.hpp"

namespace pushbelt {

// Each layer's rows go into the interleaved arrays at [i * count + q]; the solution comes back
// into the layer's own tau.
void solve_implicit_axial_layers(int n, int count, const ImplicitAxial* a, const Eigen::Vector3d* dir, const Eigen::Vector3d* vel,
                                 const Eigen::Vector3d* force, double* tau, double* scratch) {
  const std::size_t size = std::size_t(n) * count;
  double* lower = scratch;
  double* diag = scratch + size;
  double* upper = scratch + 2 * size;
  double* rhs = scratch + 3 * size;
  double* x = scratch + 4 * size;
  double* work = scratch + 5 * size;
  for (int q = 0; q < count; ++q) {
    const std::size_t base = std::size_t(q) * n;
    const Eigen::Vector3d* e = dir + base;
    const Eigen::Vector3d* v = vel + base;
    const Eigen::Vector3d* f = force + base;
    const double beta = a[q].kick;
    const double d = 1.0 / a[q].impedance + 2.0 * beta;
    for (int i = 0; i < n; ++i) {
      const int next = i + 1 == n ? 0 : i + 1;
      const double cos_next = e[i].dot(e[next]);  // couples segment i and segment i+1
      upper[std::size_t(i) * count + q] = -beta * cos_next;
      lower[std::size_t(next) * count + q] = -beta * cos_next;
      diag[std::size_t(i) * count + q] = d;
      rhs[std::size_t(i) * count + q] = e[i].dot((v[next] + beta * f[next]) - (v[i] + beta * f[i]));
    }
  }
  solve_cyclic_tridiagonal_interleaved(n, count, lower, diag, upper, rhs, x, work);
  for (int q = 0; q < count; ++q) {
    double* t = tau + std::size_t(q) * n;
    for (int i = 0; i < n; ++i) t[i] = x[std::size_t(i) * count + q];
  }
}

void solve_implicit_axial(int n, const ImplicitAxial& a, const Eigen::Vector3d* dir, const Eigen::Vector3d* vel,
                          const Eigen::Vector3d* force, double* tau, double* scratch) {
  solve_implicit_axial_layers(n, 1, &a, dir, vel, force, tau, scratch);
}

}  // namespace pushbelt
