// Unit tests of the static solver on equations written out by hand
// (integrators/common/test/small_equations.hpp): a linear spring chain in one update, a
// nonlinear spring's equilibrium with Newton's quadratic convergence, and failure as a status.
#include <gtest/gtest.h>

#include <cmath>

#include "integrators/common/test/small_equations.hpp"
#include "integrators/static/static_solver.hpp"

namespace strand::static_solver {
namespace {

TEST(StaticSolver, LinearSpringChainInOneUpdate) {
  // wall –k– 1 –k– 2 ← F: d = (F/k, 2F/k). No mass: a static solve needs none.
  const double k = 100.0, F = 3.0;
  test::SmallEquations eq(2);
  eq.K << 2 * k, -k, -k, k;
  eq.f << 0.0, F;
  StaticIntegrator solver({});
  State state{0.0, Vector::Zero(2), Vector::Ones(2), Vector::Ones(2)};
  ASSERT_TRUE(solver.start(eq, state).converged);
  EXPECT_EQ(state.v, Vector::Zero(2));  // a static state is at rest
  EXPECT_EQ(state.a, Vector::Zero(2));
  const StepReport report = solver.step(eq, state, 1.0);
  ASSERT_TRUE(report.converged) << report.message;
  EXPECT_EQ(report.iterations, 1);
  EXPECT_NEAR(state.d[0], F / k, 1e-15);
  EXPECT_NEAR(state.d[1], 2 * F / k, 1e-15);
  EXPECT_EQ(state.t, 1.0);
}

TEST(StaticSolver, NonlinearSpringEquilibriumConvergesQuadratically) {
  // k d + k3 d³ = F with k = 1, k3 = 2, F = 3: d = 1 exactly (1 + 2 = 3).
  test::SmallEquations eq = test::oscillator(0.0, 1.0, 2.0, 3.0);
  StaticSettings settings;
  settings.tolerance = 1e-15;
  StaticIntegrator solver(settings);
  State state = test::state_at(0.0, 0.0);
  ASSERT_TRUE(solver.start(eq, state).converged);
  const StepReport report = solver.step(eq, state, 1.0);
  ASSERT_TRUE(report.converged) << report.message;
  EXPECT_NEAR(state.d[0], 1.0, 1e-15);
  // Once ||R|| < 0.5, each residual is below ||R_prev||² (Newton on 2d³ + d − 3, C ≈ 3/4
  // near the root), down to round-off.
  const std::vector<double>& r = report.residual_norms;
  int quadratic_steps = 0;
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    if (!(r[i] < 0.5 && r[i + 1] > 1e-14)) continue;
    EXPECT_LE(r[i + 1], r[i] * r[i]) << "iteration " << i;
    ++quadratic_steps;
  }
  EXPECT_GE(quadratic_steps, 2);
}

TEST(StaticSolver, NonConvergenceIsAStatusAndLeavesTheStateUnchanged) {
  test::SmallEquations eq = test::oscillator(0.0, 1.0, 2.0, 3.0);
  StaticSettings settings;
  settings.max_iterations = 2;
  StaticIntegrator solver(settings);
  State state = test::state_at(0.0, 0.0);
  ASSERT_TRUE(solver.start(eq, state).converged);
  const StepReport report = solver.step(eq, state, 1.0);
  EXPECT_FALSE(report.converged);
  EXPECT_NE(report.message.find("did not converge in 2 iterations"), std::string::npos) << report.message;
  EXPECT_EQ(state.t, 0.0);
  EXPECT_EQ(state.d[0], 0.0);
}

}  // namespace
}  // namespace strand::static_solver
