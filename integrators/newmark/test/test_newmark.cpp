// Unit tests of the newmark integrator on equations written out by hand
// (integrators/common/test/small_equations.hpp): the trapezoidal rule's closed-form
// amplification on an oscillator, the scheme's equations on a nonlinear spring, failure as a
// status, and the two-step predictor's checkpoint.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "core/api/error.hpp"
#include "integrators/common/test/small_equations.hpp"
#include "integrators/newmark/newmark.hpp"

namespace strand::newmark {
namespace {

using test::oscillator;
using test::state_at;

TEST(Newmark, TrapezoidalRuleOnAnOscillatorIsTheClosedFormRotation) {
  // β = 1/4, γ = 1/2 on m a + k d = 0: z = v + iωd turns by 2 atan(ωΔt/2) a step and keeps |z|.
  const double m = 2.0, k = 50.0, omega = 5.0, dt = 0.1;
  test::SmallEquations eq = oscillator(m, k);
  NewmarkSettings settings;
  settings.newton.tolerance = 1e-12;
  NewmarkIntegrator integrator(settings);
  State state = state_at(1.0, 0.5);
  ASSERT_TRUE(integrator.start(eq, state).converged);
  const std::complex<double> z0(0.5, omega);
  for (int n = 1; n <= 200; ++n) {
    const StepReport report = integrator.step(eq, state, dt);
    ASSERT_TRUE(report.converged) << report.message;
    const std::complex<double> z = test::trapezoidal_z(z0, omega * dt, n);
    EXPECT_NEAR(state.v[0], z.real(), 1e-12 * std::abs(z0)) << "step " << n;
    EXPECT_NEAR(state.d[0], z.imag() / omega, 1e-12 * std::abs(z0) / omega) << "step " << n;
    EXPECT_NEAR(std::abs(std::complex<double>(state.v[0], omega * state.d[0])), std::abs(z0), 1e-12 * std::abs(z0));
  }
}

TEST(Newmark, SolvesItsEquationsOnANonlinearSpring) {
  // m a1 + k d1 + k3 d1³ = f with d1 = d0 + Δt v0 + Δt²[(1/2 − β) a0 + β a1] and
  // v1 = v0 + Δt[(1 − γ) a0 + γ a1], for β, γ away from the trapezoidal rule.
  const double m = 1.0, k = 4.0, k3 = 30.0, f = 1.0, dt = 0.2, beta = 0.3025, gamma = 0.6;
  test::SmallEquations eq = oscillator(m, k, k3, f);
  NewmarkSettings settings;
  settings.beta = beta;
  settings.gamma = gamma;
  settings.newton.tolerance = 1e-14;
  NewmarkIntegrator integrator(settings);
  State state = state_at(0.8, -1.0);
  ASSERT_TRUE(integrator.start(eq, state).converged);
  EXPECT_NEAR(state.a[0], f - k * 0.8 - k3 * 0.512, 1e-14);  // M a0 = F − P at t = 0
  const double d0 = state.d[0], v0 = state.v[0], a0 = state.a[0];
  const StepReport report = integrator.step(eq, state, dt);
  ASSERT_TRUE(report.converged) << report.message;
  const double a1 = state.a[0];
  const double d1 = d0 + dt * v0 + dt * dt * ((0.5 - beta) * a0 + beta * a1);
  EXPECT_NEAR(state.d[0], d1, 1e-14);  // the iterations' round-off
  EXPECT_NEAR(state.v[0], v0 + dt * ((1.0 - gamma) * a0 + gamma * a1), 1e-14);
  // Newton stops once ||R|| is below 1e-13 of the forces' size (the round-off floor).
  const double size = std::abs(m * a1) + std::abs(k * d1) + std::abs(k3 * d1 * d1 * d1) + std::abs(f);
  EXPECT_NEAR(m * a1 + k * d1 + k3 * d1 * d1 * d1, f, 1e-12 * size);
  EXPECT_GE(report.iterations, 3);  // nonlinear: more than one update
}

TEST(Newmark, NonConvergenceIsAStatusAndLeavesTheStateUnchanged) {
  test::SmallEquations eq = oscillator(1.0, 4.0, 30.0, 1.0);
  NewmarkSettings settings;
  settings.newton.tolerance = 1e-14;
  settings.newton.max_iterations = 1;
  NewmarkIntegrator integrator(settings);
  State state = state_at(0.8, -1.0);
  ASSERT_TRUE(integrator.start(eq, state).converged);
  const State before = state;
  const StepReport report = integrator.step(eq, state, 0.4);
  EXPECT_FALSE(report.converged);
  EXPECT_NE(report.message.find("did not converge in 1 iterations"), std::string::npos) << report.message;
  EXPECT_EQ(state.t, before.t);
  EXPECT_EQ(state.d, before.d);
  EXPECT_EQ(state.v, before.v);
  EXPECT_EQ(state.a, before.a);
}

TEST(Newmark, TwoStepPredictorsCheckpointContinuesBitForBit) {
  // The two-step predictor starts Newton from a_{n−1}: a restored run that lost it would
  // start elsewhere and differ in the last bits.
  NewmarkSettings settings;
  settings.predictor = Predictor::two_step;
  test::SmallEquations eq = oscillator(1.0, 4.0, 30.0, 1.0);
  NewmarkIntegrator original(settings);
  State state = state_at(0.8, -1.0);
  ASSERT_TRUE(original.start(eq, state).converged);
  for (int n = 0; n < 5; ++n) ASSERT_TRUE(original.step(eq, state, 0.05).converged);

  NewmarkIntegrator restored(settings);
  State copy = state;
  ASSERT_TRUE(restored.start(eq, copy).converged);  // recomputes a from M a = F − P, as a restart does
  copy = state;
  restored.restore_state(original.save_state());
  for (int n = 0; n < 5; ++n) {
    ASSERT_TRUE(original.step(eq, state, 0.05).converged);
    ASSERT_TRUE(restored.step(eq, copy, 0.05).converged);
    EXPECT_EQ(copy.d, state.d) << "step " << n;
    EXPECT_EQ(copy.v, state.v) << "step " << n;
    EXPECT_EQ(copy.a, state.a) << "step " << n;
  }
  EXPECT_THROW(restored.restore_state(std::vector<double>(5, 0.0)), Error);
}

}  // namespace
}  // namespace strand::newmark
