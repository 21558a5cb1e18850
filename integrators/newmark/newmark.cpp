#include "integrators/newmark/newmark.hpp"

#include "integrators/common/saved_vectors.hpp"

namespace strand::newmark {

StepReport NewmarkIntegrator::start(Equations& equations, State& state) {
  const int n = equations.size();
  for (Vector* w : {&d_, &v_, &a_, &r_, &da_}) w->setZero(n);
  // a_{n−1} only for the two-step predictor (a large model keeps a vector less otherwise).
  if (s_.predictor == Predictor::two_step) a_before_.setZero(n);
  has_before_ = false;
  return initial_acceleration(equations, state, r_);  // M a0 = F(t0, d0, v0) − P(d0, v0)
}

// r = F − P − M a at the current iterate; returns ||r||.
double NewmarkIntegrator::residual(Equations& equations, double t, const MatrixCoefficients* coefficients) {
  equations.evaluate(t, d_, v_, r_, coefficients, &a_);
  return r_.norm();
}

StepReport NewmarkIntegrator::step(Equations& equations, State& state, double dt) {
  const double t1 = state.t + dt;
  const double bdt2 = s_.beta * dt * dt;
  const double gdt = s_.gamma * dt;
  const MatrixCoefficients coefficients{1.0, gdt, bdt2};  // Eq. 17: M − γΔt ∂F/∂v + βΔt² (∂P/∂d − ∂F/∂d)

  // Predictors, Eqs. 15–16 (there with a(0) = 0): d(0) = d_n + Δt v_n + Δt²[(1/2 − β) a_n + β a(0)],
  // v(0) = v_n + Δt[(1 − γ) a_n + γ a(0)].
  // One pass over the vectors (a large model's step is bound by memory traffic), the same
  // arithmetic as d_ = d + Δt v + c a, then d_ += βΔt² a(0).
  const double half_dt2 = 0.5 * dt * dt * (1.0 - 2.0 * s_.beta), dt_rest = dt * (1.0 - s_.gamma);
  const bool zero_start = s_.predictor == Predictor::zero;
  const Vector& start = s_.predictor == Predictor::two_step && has_before_ ? a_before_ : state.a;
  for (Eigen::Index i = 0; i < d_.size(); ++i) {
    const double an = state.a[i], a0 = zero_start ? 0.0 : start[i];
    a_[i] = a0;
    d_[i] = state.d[i] + dt * state.v[i] + half_dt2 * an;
    v_[i] = state.v[i] + dt_rest * an;
    if (!zero_start) {
      d_[i] += bdt2 * a0;
      v_[i] += gdt * a0;
    }
  }

  StepReport report = alpha_family::solve_newton(
      equations, s_.newton, r_, da_, [&](bool tangent) { return residual(equations, t1, tangent ? &coefficients : nullptr); },
      [&](double length) {  // Eqs. 19–21 along λΔa: a += λΔa, d += λβΔt²Δa, v += λγΔtΔa
        const double cd = length * bdt2, cv = length * gdt;
        for (Eigen::Index i = 0; i < da_.size(); ++i) {
          d_[i] += cd * da_[i];
          v_[i] += cv * da_[i];
          a_[i] += length * da_[i];
        }
      });
  if (!report.converged) return report;  // state unchanged
  // The iterates become the state by exchanging buffers (d_, v_, a_ are set afresh by the
  // next step's predictor).
  state.t = t1;
  state.d.swap(d_);
  state.v.swap(v_);
  if (s_.predictor == Predictor::two_step) a_before_.swap(state.a);  // a_{n−1} = a_n
  has_before_ = true;
  state.a.swap(a_);
  return report;
}

std::vector<double> NewmarkIntegrator::save_state() const {
  // a_{n−1} is kept for the two-step predictor only; zeros stand for it otherwise (one layout).
  const Vector before = a_before_.size() == a_.size() ? a_before_ : Vector(Vector::Zero(a_.size()));
  return SavedVectors().scalar(has_before_ ? 1.0 : 0.0).vector(before).values;
}

void NewmarkIntegrator::restore_state(std::span<const double> state) {
  SavedVectorsReader in("newmark", state, 1 + static_cast<std::size_t>(a_.size()));
  has_before_ = in.scalar() != 0.0;
  in.vector(a_before_, a_.size());
}

}  // namespace strand::newmark
