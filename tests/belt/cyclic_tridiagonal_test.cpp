// The cyclic tridiagonal solver against a dense LU solve of the same matrix, for sizes from the
// smallest (3, where the corners sit next to the tridiagonal entries) to a ring of 361 nodes.
#include "belt/cyclic_tridiagonal.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

namespace pushbelt {
namespace {

struct System {
  std::vector<double> lower, diag, upper, rhs;
};

// A random diagonally dominant cyclic system (as the implicit ring update gives: off-diagonals of
// either sign, the diagonal larger than their sum).
System random_system(int n, std::mt19937& rng, double margin) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  System s;
  for (int i = 0; i < n; ++i) {
    s.lower.push_back(u(rng));
    s.upper.push_back(u(rng));
    const double sum = std::abs(s.lower.back()) + std::abs(s.upper.back());
    s.diag.push_back((u(rng) < 0 ? -1.0 : 1.0) * (sum + margin * (1.0 + std::abs(u(rng)))));
    s.rhs.push_back(10.0 * u(rng));
  }
  return s;
}

Eigen::VectorXd dense_solve(const System& s) {
  const int n = int(s.diag.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    A(i, (i + n - 1) % n) += s.lower[i];
    A(i, i) += s.diag[i];
    A(i, (i + 1) % n) += s.upper[i];
    b(i) = s.rhs[i];
  }
  return A.fullPivLu().solve(b);
}

TEST(CyclicTridiagonal, MatchesDenseSolve) {
  std::mt19937 rng(14);
  for (int n : {3, 4, 5, 8, 17, 90, 361}) {
    for (double margin : {1e-3, 0.1, 10.0}) {
      const System s = random_system(n, rng, margin);
      std::vector<double> x(n), scratch(3 * n);
      solve_cyclic_tridiagonal(n, s.lower.data(), s.diag.data(), s.upper.data(), s.rhs.data(), x.data(), scratch.data());
      const Eigen::VectorXd ref = dense_solve(s);
      for (int i = 0; i < n; ++i) EXPECT_NEAR(x[i], ref(i), 1e-9 * (1.0 + ref.cwiseAbs().maxCoeff())) << "n " << n << " row " << i;
    }
  }
}

// The ring's matrix: constant diagonal 1/k + 2 beta, off-diagonals -beta cos; a uniform right
// side on a uniform ring gives a uniform answer s / (1/k + 2 beta (1 - cos)).
TEST(CyclicTridiagonal, UniformRingHasUniformSolution) {
  const int n = 361;
  const double beta = 0.3, k = 2.0, cosine = 0.999;
  std::vector<double> lower(n, -beta * cosine), diag(n, 1.0 / k + 2.0 * beta), upper(n, -beta * cosine), rhs(n, 1.5), x(n),
      scratch(3 * n);
  solve_cyclic_tridiagonal(n, lower.data(), diag.data(), upper.data(), rhs.data(), x.data(), scratch.data());
  for (int i = 0; i < n; ++i) EXPECT_NEAR(x[i], 1.5 / (1.0 / k + 2.0 * beta * (1.0 - cosine)), 1e-10);
}

// rhs and x may share storage.
TEST(CyclicTridiagonal, SolvesInPlace) {
  std::mt19937 rng(3);
  const int n = 33;
  System s = random_system(n, rng, 0.5);
  const Eigen::VectorXd ref = dense_solve(s);
  std::vector<double> scratch(3 * n);
  solve_cyclic_tridiagonal(n, s.lower.data(), s.diag.data(), s.upper.data(), s.rhs.data(), s.rhs.data(), scratch.data());
  for (int i = 0; i < n; ++i) EXPECT_NEAR(s.rhs[i], ref(i), 1e-10);
}

// Systems side by side: each gets the dense answer, and the same bits as solving it alone,
// whatever the number of systems beside it (1 to 13, so that vector lanes and the remainder
// loop both carry systems) and its place among them.
TEST(CyclicTridiagonal, InterleavedSystemsGiveEachItsOwnSolveBitForBit) {
  std::mt19937 rng(19);
  const int n = 41;
  std::vector<System> systems;
  for (int q = 0; q < 13; ++q) systems.push_back(random_system(n, rng, 0.05 + 0.5 * q));
  std::vector<std::vector<double>> alone(13, std::vector<double>(n));
  std::vector<double> scratch(3 * n * 13);
  for (int q = 0; q < 13; ++q) {
    const System& s = systems[q];
    solve_cyclic_tridiagonal(n, s.lower.data(), s.diag.data(), s.upper.data(), s.rhs.data(), alone[q].data(), scratch.data());
    const Eigen::VectorXd ref = dense_solve(s);
    for (int i = 0; i < n; ++i) ASSERT_NEAR(alone[q][i], ref(i), 1e-9 * (1.0 + ref.cwiseAbs().maxCoeff()));
  }
  for (int count = 1; count <= 13; ++count) {
    for (int offset : {0, 13 - count}) {
      std::vector<double> lower(n * count), diag(n * count), upper(n * count), rhs(n * count), x(n * count);
      for (int i = 0; i < n; ++i) {
        for (int q = 0; q < count; ++q) {
          const System& s = systems[offset + q];
          lower[i * count + q] = s.lower[i];
          diag[i * count + q] = s.diag[i];
          upper[i * count + q] = s.upper[i];
          rhs[i * count + q] = s.rhs[i];
        }
      }
      solve_cyclic_tridiagonal_interleaved(n, count, lower.data(), diag.data(), upper.data(), rhs.data(), x.data(), scratch.data());
      for (int q = 0; q < count; ++q) {
        for (int i = 0; i < n; ++i) {
          ASSERT_EQ(x[i * count + q], alone[offset + q][i]) << count << " systems, system " << offset + q << " row " << i;
        }
      }
    }
  }
}

}  // namespace
}  // namespace pushbelt
