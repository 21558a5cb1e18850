// The backward Euler integrator on equations written out by hand (no strand model): the
// closed-form amplification on an oscillator, the scheme's own equations solved on a
// nonlinear spring with Newton's quadratic convergence, and failures reported as a status
// with the state unchanged.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

#include "backward_euler.hpp"
#include "sdk/gtest.hpp"

namespace {

using strand::Vector;

/// M a + K d + C v + k3 d³ (entrywise) = f, dense and small: what strand::Equations offers an
/// integrator, for a model the test writes down itself.
class SmallEquations final : public strand::Equations {
 public:
  Eigen::MatrixXd M, C, K;
  Vector f, k3;  // constant force; cubic stiffness per DOF

  explicit SmallEquations(int n)
      : M(Eigen::MatrixXd::Zero(n, n)), C(M), K(M), f(Vector::Zero(n)), k3(Vector::Zero(n)) {}

  int size() const override { return static_cast<int>(M.rows()); }
  void evaluate(double /*t*/, const Vector& d, const Vector& v, Vector& force,
                const strand::MatrixCoefficients* c, const Vector* a) override {
    const Vector cubic = k3.cwiseProduct(d.cwiseProduct(d).cwiseProduct(d));
    force = f - K * d - C * v - cubic;
    magnitude_ = (f.cwiseAbs() + (K * d).cwiseAbs() + (C * v).cwiseAbs() + cubic.cwiseAbs()).norm();
    if (a) force -= M * *a;
    if (c) {
      const Eigen::MatrixXd tangent = K + Eigen::MatrixXd(k3.cwiseProduct(3.0 * d.cwiseProduct(d)).asDiagonal());
      J_ = c->mass * M + c->damping * C + c->stiffness * tangent;
    }
  }
  void subtract_mass_times(const Vector& a, Vector& r) const override { r -= M * a; }
  bool factorize() override {
    lu_.compute(J_);
    return lu_.isInvertible();
  }
  void solve(const Vector& b, Vector& x) override { x = lu_.solve(b); }
  bool factorize_and_solve(const Vector& b, Vector& x) override {
    if (!factorize()) return false;
    solve(b, x);
    return true;
  }
  bool solve_mass(const Vector& b, Vector& x) override {
    Eigen::FullPivLU<Eigen::MatrixXd> lu(M);
    if (!lu.isInvertible()) return false;
    x = lu.solve(b);
    return true;
  }
  double force_magnitude() const override { return magnitude_; }
  double force_roundoff() const override { return 0.0; }
  void hold_force_roundoff(bool) override {}
  double reference_extent() const override { return 1.0; }
  std::string_view refusal() const override { return {}; }  // no element refuses a state here
  // Energy–momentum stepping: not offered (backward Euler never asks).
  void evaluate_algorithmic(double, double, const Vector&, const Vector&, Vector&,
                            const strand::MatrixCoefficients*) override {
    throw std::logic_error("not used");
  }
  void algorithmic_increment(const Vector&, const Vector&, Vector&) const override { throw std::logic_error("not used"); }
  void require_conserving_elements(std::string_view) const override { throw std::logic_error("not used"); }
  double kinetic_energy(double, const Vector& v) override { return 0.5 * v.dot(M * v); }
  double strain_energy(double, const Vector& d) override { return 0.5 * d.dot(K * d); }

 private:
  Eigen::MatrixXd J_;
  Eigen::FullPivLU<Eigen::MatrixXd> lu_;
  double magnitude_ = 0.0;
};

/// One mass on a spring: m a + k d (+ k3 d³) = f.
SmallEquations oscillator(double m, double k, double k3 = 0.0, double f = 0.0) {
  SmallEquations eq(1);
  eq.M(0, 0) = m;
  eq.K(0, 0) = k;
  eq.k3[0] = k3;
  eq.f[0] = f;
  return eq;
}

strand::State state_at(double d, double v) { return {0.0, Vector::Constant(1, d), Vector::Constant(1, v), Vector::Zero(1)}; }

TEST(BackwardEuler, OscillatorFollowsTheClosedFormAmplification) {
  // m a + k d = 0, ω = 5. With z = v + iωd the scheme is z1 = z0 + iωΔt z1, so after n steps
  // z_n = z0 / (1 − iωΔt)^n: the amplitude falls by 1/√(1 + ω²Δt²) a step.
  const double m = 2.0, k = 50.0, omega = 5.0, dt = 0.1;
  SmallEquations eq = oscillator(m, k);
  example::BackwardEuler integrator({});
  strand::State state = state_at(1.0, 0.5);
  ASSERT_TRUE(integrator.start(eq, state).converged);
  EXPECT_NEAR(state.a[0], -k / m, 1e-15);
  const std::complex<double> z0(0.5, omega * 1.0);
  for (int n = 1; n <= 60; ++n) {
    const strand::StepReport report = integrator.step(eq, state, dt);
    ASSERT_TRUE(report.converged) << report.message;
    EXPECT_EQ(report.iterations, 1);  // linear: one Newton update solves the step
    const std::complex<double> z = z0 / std::pow(std::complex<double>(1.0, -omega * dt), n);
    EXPECT_NEAR(state.t, n * dt, 1e-13);
    EXPECT_NEAR(state.v[0], z.real(), 1e-12 * std::abs(z0)) << "step " << n;
    EXPECT_NEAR(state.d[0], z.imag() / omega, 1e-12 * std::abs(z0) / omega) << "step " << n;
    EXPECT_NEAR(state.a[0], -k / m * state.d[0], 1e-12 * std::abs(z0) * omega);  // M a + K d = 0 at t_n
  }
}

TEST(BackwardEuler, SolvesTheSchemesEquationsOnANonlinearSpringQuadratically) {
  // m a + k d + k3 d³ = f with a large step: a1 must satisfy the scheme's equation
  //   m a1 + k d1 + k3 d1³ = f,  d1 = d0 + Δt v0 + Δt² a1,
  // and Newton's residuals fall quadratically.
  const double m = 1.0, k = 4.0, k3 = 30.0, f = 1.0, dt = 0.4;
  SmallEquations eq = oscillator(m, k, k3, f);
  example::BackwardEuler integrator({.tolerance = 1e-14});
  strand::State state = state_at(0.8, -1.0);
  ASSERT_TRUE(integrator.start(eq, state).converged);
  const double d0 = state.d[0], v0 = state.v[0];
  const strand::StepReport report = integrator.step(eq, state, dt);
  ASSERT_TRUE(report.converged) << report.message;
  const double a1 = state.a[0], d1 = d0 + dt * v0 + dt * dt * a1;
  EXPECT_NEAR(state.d[0], d1, 1e-14);  // the iterations' round-off
  EXPECT_NEAR(state.v[0], v0 + dt * a1, 1e-14);
  EXPECT_NEAR(m * a1 + k * d1 + k3 * d1 * d1 * d1, f, 1e-13);
  // From ||R|| = 448 (no line search: the residual is monotone in a1) down to round-off;
  // once ||R|| < 1, each residual is below 0.2 ||R_prev||² (C ≈ 0.09 here) until round-off.
  const std::vector<double>& r = report.residual_norms;
  int quadratic_steps = 0;
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    if (!(r[i] < 1.0 && r[i + 1] > 1e-13 * r.front())) continue;
    EXPECT_LE(r[i + 1], 0.2 * r[i] * r[i]) << "iteration " << i;
    ++quadratic_steps;
  }
  EXPECT_GE(quadratic_steps, 3);
  EXPECT_LE(report.iterations, 10);
}

TEST(BackwardEuler, NonConvergenceIsAStatusAndLeavesTheStateUnchanged) {
  SmallEquations eq = oscillator(1.0, 4.0, 30.0, 1.0);
  example::BackwardEuler integrator({.tolerance = 1e-14, .max_iterations = 1});
  strand::State state = state_at(0.8, -1.0);
  ASSERT_TRUE(integrator.start(eq, state).converged);
  const strand::State before = state;
  const strand::StepReport report = integrator.step(eq, state, 0.4);
  EXPECT_FALSE(report.converged);
  EXPECT_NE(report.message.find("did not converge in 1 iterations"), std::string::npos) << report.message;
  EXPECT_EQ(report.residual_norms.size(), 2u);
  EXPECT_EQ(state.t, before.t);
  EXPECT_EQ(state.d, before.d);
  EXPECT_EQ(state.v, before.v);
  EXPECT_EQ(state.a, before.a);
}

TEST(BackwardEuler, SingularNewtonMatrixIsAStatus) {
  // J = m + Δt² k = 1 + 0.25·(−4) = 0 exactly: a negative spring that cancels the inertia.
  SmallEquations eq = oscillator(1.0, -4.0);
  example::BackwardEuler integrator({});
  strand::State state = state_at(1.0, 0.0);
  ASSERT_TRUE(integrator.start(eq, state).converged);
  const strand::StepReport report = integrator.step(eq, state, 0.5);
  EXPECT_FALSE(report.converged);
  EXPECT_NE(report.message.find("singular"), std::string::npos) << report.message;
  EXPECT_EQ(state.t, 0.0);
}

TEST(BackwardEuler, WithoutMassThereIsNoInitialAcceleration) {
  SmallEquations eq = oscillator(0.0, 1.0);
  example::BackwardEuler integrator({});
  strand::State state = state_at(1.0, 0.0);
  const strand::StepReport report = integrator.start(eq, state);
  EXPECT_FALSE(report.converged);
  EXPECT_NE(report.message.find("mass matrix is singular"), std::string::npos) << report.message;
}

TEST(BackwardEuler, KeepsNoStateForCheckpoints) {
  example::BackwardEuler integrator({});
  EXPECT_TRUE(integrator.save_state().empty());
  const double extra = 1.0;
  EXPECT_THROW(integrator.restore_state({&extra, 1}), strand::Error);
}

TEST(BackwardEuler, SchemaRoundTripAndSettingsChecks) {
  EXPECT_CHECK_PASSES(strand::sdk::check_schema_round_trip(example::backward_euler_type().schema));
  const auto made = example::backward_euler_type().make(
      strand::sdk::params_from_yaml(example::backward_euler_type().schema, "{tolerance: 1.0e-8}"));
  EXPECT_NE(made, nullptr);
  EXPECT_THROW(example::BackwardEuler({.tolerance = 1.0}), std::invalid_argument);
  EXPECT_THROW(example::BackwardEuler({.max_iterations = 0}), std::invalid_argument);
}

}  // namespace
