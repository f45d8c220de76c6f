// The Psi table: exact at its nodes, linear between them, clamped at its edges, and its capacity
// per unit clamping force equal to the model's.
#include "belt/psi_map.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/scenario/reduced_scenario.hpp"
#include "sim/scenario/scenario.hpp"

namespace pushbelt {
namespace {

TEST(PsiMap, ReproducesTheModelAtItsNodesAndInterpolatesLinearly) {
  const Scenario s = load_scenario(std::nullopt);
  const PsiSolverFactory factory = [&](double rg) { return belt_solver(s, BeltModelKind::pushbelt, rg); };
  const RatioRange range{0.5, 2.0};
  const PsiMap map = build_psi_map(factory, range, 3, 5, 20000.0);
  ASSERT_EQ(map.ratios().size(), 3u);
  EXPECT_NEAR(map.ratios()[1], 1.0, 1e-12);  // geometric spacing: 0.5, 1, 2
  for (double rg : map.ratios()) {
    const PsiSolver solver = factory(rg);
    const PsiCurve c = psi_curve(solver, 20000.0, map.taus());
    for (const PsiPoint& p : c.points) EXPECT_NEAR(map.psi(p.tau, rg), p.forces.psi, 1e-12) << rg << " " << p.tau;
    EXPECT_NEAR(map.capacity_per_force(rg, 1), solver.reference_torque(20000.0, 1) / 20000.0, 1e-15);
    EXPECT_NEAR(map.capacity_per_force(rg, -1), solver.reference_torque(20000.0, -1) / 20000.0, 1e-15);
  }
  // Halfway in tau between two nodes at a node ratio: the mean; halfway in ln(rg): the mean too.
  const double t0 = map.taus()[1], t1 = map.taus()[2];
  EXPECT_NEAR(map.psi(0.5 * (t0 + t1), 1.0), 0.5 * (map.psi(t0, 1.0) + map.psi(t1, 1.0)), 1e-12);
  EXPECT_NEAR(map.psi(t0, std::sqrt(2.0)), 0.5 * (map.psi(t0, 1.0) + map.psi(t0, 2.0)), 1e-12);
  // Clamped outside the table.
  EXPECT_DOUBLE_EQ(map.psi(5.0, 9.0), map.psi(map.taus().back(), 2.0));
  const ClampingBalance b = map.balance();
  EXPECT_DOUBLE_EQ(b.psi(0.3, 1.3), map.psi(0.3, 1.3));
  EXPECT_DOUBLE_EQ(b.torque_ratio(1e9, 20000.0, 1.0), 1.0);
}

}  // namespace
}  // namespace pushbelt
