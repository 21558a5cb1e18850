#pragma once
// For the integrators' unit tests: equations written out by hand instead of assembled from a
// model, so that a scheme can be checked against closed forms.
//
//   M a + C v + K d + k3 ∘ d³ = f        (k3 ∘ d³: a cubic spring on each DOF)
//
// dense and small, behind the strand::Equations interface an integrator sees. The energy–
// momentum members are not offered (they throw).
#include <Eigen/Dense>
#include <complex>
#include <stdexcept>
#include <string_view>

#include "core/api/equations.hpp"

namespace strand::test {

class SmallEquations final : public Equations {
 public:
  Eigen::MatrixXd M, C, K;
  Vector f, k3;

  explicit SmallEquations(int n)
      : M(Eigen::MatrixXd::Zero(n, n)), C(M), K(M), f(Vector::Zero(n)), k3(Vector::Zero(n)) {}

  int size() const override { return static_cast<int>(M.rows()); }
  void evaluate(double /*t*/, const Vector& d, const Vector& v, Vector& force, const MatrixCoefficients* c,
                const Vector* a) override {
    const Vector cubic = k3.cwiseProduct(d.cwiseProduct(d).cwiseProduct(d));
    force = f - K * d - C * v - cubic;
    if (!hold_) magnitude_ = (f.cwiseAbs() + (K * d).cwiseAbs() + (C * v).cwiseAbs() + cubic.cwiseAbs()).norm();
    if (a) force -= M * *a;
    if (c) {
      const Eigen::MatrixXd stiffness = K + Eigen::MatrixXd(k3.cwiseProduct(3.0 * d.cwiseProduct(d)).asDiagonal());
      J_ = c->mass * M + c->damping * C + c->stiffness * stiffness;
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
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(M);
    if (!lu.isInvertible()) return false;
    x = lu.solve(b);
    return true;
  }
  double force_magnitude() const override { return magnitude_; }
  double force_roundoff() const override { return 0.0; }  // the plateau test never fires
  void hold_force_roundoff(bool hold) override { hold_ = hold; }
  double reference_extent() const override { return 1.0; }
  std::string_view refusal() const override { return {}; }  // no element refuses a state here
  void evaluate_algorithmic(double, double, const Vector&, const Vector&, Vector&, const MatrixCoefficients*) override {
    throw std::logic_error("SmallEquations: no energy-momentum stepping");
  }
  void algorithmic_increment(const Vector&, const Vector&, Vector&) const override {
    throw std::logic_error("SmallEquations: no energy-momentum stepping");
  }
  void require_conserving_elements(std::string_view) const override {
    throw std::logic_error("SmallEquations: no energy-momentum stepping");
  }
  double kinetic_energy(double, const Vector& v) override { return 0.5 * v.dot(M * v); }
  double strain_energy(double, const Vector& d) override { return 0.5 * d.dot(K * d); }

 private:
  Eigen::MatrixXd J_;
  Eigen::FullPivLU<Eigen::MatrixXd> lu_;
  double magnitude_ = 0.0;
  bool hold_ = false;
};

/// One mass on a spring: m a + k d + k3 d³ = f.
inline SmallEquations oscillator(double m, double k, double k3 = 0.0, double f = 0.0) {
  SmallEquations eq(1);
  eq.M(0, 0) = m;
  eq.K(0, 0) = k;
  eq.k3[0] = k3;
  eq.f[0] = f;
  return eq;
}

/// A one-DOF state at t = 0.
inline State state_at(double d, double v) { return {0.0, Vector::Constant(1, d), Vector::Constant(1, v), Vector::Zero(1)}; }

/// The trapezoidal rule on m a + k d = 0 (ω² = k/m): with z = v + iωd each step is
/// z ← z (1 + iωΔt/2)/(1 − iωΔt/2), a rotation that keeps |z| (the energy) exactly.
inline std::complex<double> trapezoidal_z(std::complex<double> z0, double omega_dt, int steps) {
  const std::complex<double> half(0.0, 0.5 * omega_dt);
  return z0 * std::pow((1.0 + half) / (1.0 - half), steps);
}

}  // namespace strand::test
