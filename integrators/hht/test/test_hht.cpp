// Unit tests of the hht integrator on equations written out by hand
// (integrators/common/test/small_equations.hpp): α = 0 is the trapezoidal rule, and a step
// solves HHT's equation on a nonlinear spring.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "core/api/error.hpp"
#include "integrators/common/test/small_equations.hpp"
#include "integrators/hht/hht.hpp"

namespace strand::hht {
namespace {

using test::oscillator;
using test::state_at;

TEST(Hht, DefaultCoefficientsFollowAlpha) {
  const HhtSettings s = HhtSettings::from_alpha(-0.1);
  EXPECT_DOUBLE_EQ(s.alpha, -0.1);
  EXPECT_DOUBLE_EQ(s.beta, 1.1 * 1.1 / 4.0);  // (1 − α)²/4
  EXPECT_DOUBLE_EQ(s.gamma, 0.6);             // 1/2 − α
}

TEST(Hht, AlphaZeroIsTheTrapezoidalRule) {
  const double m = 2.0, k = 50.0, omega = 5.0, dt = 0.1;
  test::SmallEquations eq = oscillator(m, k);
  HhtSettings settings = HhtSettings::from_alpha(0.0);
  settings.newton.tolerance = 1e-12;
  HhtIntegrator integrator(settings);
  State state = state_at(1.0, 0.5);
  ASSERT_TRUE(integrator.start(eq, state).converged);
  const std::complex<double> z0(0.5, omega);
  for (int n = 1; n <= 200; ++n) {
    ASSERT_TRUE(integrator.step(eq, state, dt).converged);
    const std::complex<double> z = test::trapezoidal_z(z0, omega * dt, n);
    EXPECT_NEAR(state.v[0], z.real(), 1e-12 * std::abs(z0)) << "step " << n;
    EXPECT_NEAR(state.d[0], z.imag() / omega, 1e-12 * std::abs(z0) / omega) << "step " << n;
  }
}

TEST(Hht, SolvesItsEquationOnANonlinearSpring) {
  // M a1 + (1 + α)(P − F)_1 − α (P − F)_0 = 0 with the Newmark updates of d1 and v1, P = k d + k3 d³.
  const double m = 1.0, k = 4.0, k3 = 30.0, f = 1.0, dt = 0.2, alpha = -0.2;
  test::SmallEquations eq = oscillator(m, k, k3, f);
  HhtSettings settings = HhtSettings::from_alpha(alpha);
  settings.newton.tolerance = 1e-14;
  HhtIntegrator integrator(settings);
  State state = state_at(0.8, -1.0);
  ASSERT_TRUE(integrator.start(eq, state).converged);
  const double d0 = state.d[0], v0 = state.v[0], a0 = state.a[0];
  ASSERT_TRUE(integrator.step(eq, state, dt).converged);
  const double a1 = state.a[0], beta = settings.beta, gamma = settings.gamma;
  const double d1 = d0 + dt * v0 + dt * dt * ((0.5 - beta) * a0 + beta * a1);
  EXPECT_NEAR(state.d[0], d1, 1e-14);  // the iterations' round-off
  EXPECT_NEAR(state.v[0], v0 + dt * ((1.0 - gamma) * a0 + gamma * a1), 1e-14);
  const auto p_minus_f = [&](double d) { return k * d + k3 * d * d * d - f; };
  EXPECT_NEAR(m * a1 + (1.0 + alpha) * p_minus_f(d1) - alpha * p_minus_f(d0), 0.0, 1e-12);
  // And not the end-of-step equilibrium, which HHT does not enforce (α ≠ 0).
  EXPECT_GT(std::abs(m * a1 + p_minus_f(d1)), 1e-3);
}

TEST(Hht, SavedStateOfAnotherModelIsRefused) {
  test::SmallEquations eq = oscillator(1.0, 4.0);
  HhtIntegrator integrator(HhtSettings::from_alpha(-0.05));
  State state = state_at(0.8, -1.0);
  ASSERT_TRUE(integrator.start(eq, state).converged);
  ASSERT_TRUE(integrator.step(eq, state, 0.1).converged);
  const std::vector<double> saved = integrator.save_state();
  EXPECT_NO_THROW(integrator.restore_state(saved));
  EXPECT_THROW(integrator.restore_state(std::vector<double>(saved.size() + 1, 0.0)), Error);
}

}  // namespace
}  // namespace strand::hht
