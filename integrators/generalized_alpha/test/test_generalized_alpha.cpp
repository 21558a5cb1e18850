// Unit tests of the generalized_alpha integrator on equations written out by hand
// (integrators/common/test/small_equations.hpp): the coefficients from ρ∞, ρ∞ = 1 is the
// trapezoidal rule, the end-of-step form's equilibrium, and the checkpoint of its auxiliary
// acceleration.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "core/api/error.hpp"
#include "integrators/common/test/small_equations.hpp"
#include "integrators/generalized_alpha/generalized_alpha.hpp"

namespace strand::generalized_alpha {
namespace {

using test::oscillator;
using test::state_at;

GeneralizedAlphaSettings with_rho_inf(double rho_inf, ForcesAt forces_at) {
  GeneralizedAlphaSettings s;
  s.rho_inf = rho_inf;
  s.c = AlphaCoefficients::from_rho_inf(rho_inf);
  s.forces_at = forces_at;
  s.newton.tolerance = 1e-13;
  return s;
}

TEST(GeneralizedAlpha, CoefficientsFromRhoInf) {
  // ρ∞ = 0.8: α_m = 0.6/1.8, α_f = 0.8/1.8, γ = 1/2 − α_m + α_f, β = (1 − α_m + α_f)²/4.
  const AlphaCoefficients c = AlphaCoefficients::from_rho_inf(0.8);
  EXPECT_NEAR(c.alpha_m, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(c.alpha_f, 4.0 / 9.0, 1e-15);
  EXPECT_NEAR(c.gamma, 11.0 / 18.0, 1e-15);
  EXPECT_NEAR(c.beta, 25.0 / 81.0, 1e-15);
}

TEST(GeneralizedAlpha, RhoInfOneIsTheTrapezoidalRuleInBothForms) {
  const double m = 2.0, k = 50.0, omega = 5.0, dt = 0.1;
  for (const ForcesAt form : {ForcesAt::interpolated_state, ForcesAt::end_of_step}) {
    test::SmallEquations eq = oscillator(m, k);
    GeneralizedAlphaIntegrator integrator(with_rho_inf(1.0, form));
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
}

TEST(GeneralizedAlpha, EndOfStepAccelerationSatisfiesTheEquationOfMotion) {
  const double m = 1.0, k = 4.0, k3 = 30.0, f = 1.0;
  test::SmallEquations eq = oscillator(m, k, k3, f);
  GeneralizedAlphaIntegrator integrator(with_rho_inf(0.6, ForcesAt::end_of_step));
  State state = state_at(0.8, -1.0);
  ASSERT_TRUE(integrator.start(eq, state).converged);
  for (int n = 0; n < 10; ++n) {
    ASSERT_TRUE(integrator.step(eq, state, 0.1).converged);
    const double d = state.d[0];
    EXPECT_NEAR(m * state.a[0] + k * d + k3 * d * d * d, f, 1e-10) << "step " << n;  // M ẍ = F − P at t_{n+1}
  }
}

TEST(GeneralizedAlpha, CheckpointOfTheAuxiliaryAccelerationContinuesBitForBit) {
  // The end-of-step form keeps the method's acceleration a apart from state.a = ẍ: a
  // restored run without it would take other steps.
  test::SmallEquations eq = oscillator(1.0, 4.0, 30.0, 1.0);
  const GeneralizedAlphaSettings settings = with_rho_inf(0.6, ForcesAt::end_of_step);
  GeneralizedAlphaIntegrator original(settings);
  State state = state_at(0.8, -1.0);
  ASSERT_TRUE(original.start(eq, state).converged);
  for (int n = 0; n < 5; ++n) ASSERT_TRUE(original.step(eq, state, 0.1).converged);

  GeneralizedAlphaIntegrator restored(settings);
  State copy = state;
  ASSERT_TRUE(restored.start(eq, copy).converged);
  copy = state;
  restored.restore_state(original.save_state());
  for (int n = 0; n < 5; ++n) {
    ASSERT_TRUE(original.step(eq, state, 0.1).converged);
    ASSERT_TRUE(restored.step(eq, copy, 0.1).converged);
    EXPECT_EQ(copy.d, state.d) << "step " << n;
    EXPECT_EQ(copy.v, state.v) << "step " << n;
  }
  EXPECT_THROW(restored.restore_state(std::vector<double>{1.0}), Error);
}

}  // namespace
}  // namespace strand::generalized_alpha
