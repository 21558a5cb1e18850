#include "integrators/generalized_alpha/generalized_alpha.hpp"

#include <utility>

#include "integrators/common/saved_vectors.hpp"

namespace strand::generalized_alpha {

AlphaCoefficients AlphaCoefficients::from_rho_inf(double rho_inf) {
  AlphaCoefficients c;
  c.alpha_m = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
  c.alpha_f = rho_inf / (rho_inf + 1.0);
  c.gamma = 0.5 - c.alpha_m + c.alpha_f;
  const double s = 1.0 - c.alpha_m + c.alpha_f;
  c.beta = 0.25 * s * s;
  return c;
}

void GeneralizedAlphaIntegrator::Converged::size(int n) {
  valid = false;
  for (Vector* w : {&d, &v, &x_ddot, &aux}) w->setZero(n);
}

StepReport GeneralizedAlphaIntegrator::start(Equations& equations, State& state) {
  const int n = equations.size();
  for (Vector* w : {&d_, &v_, &a_, &f_, &r_, &da_, &d_mid_, &v_mid_, &a_mid_, &x_ddot_}) w->setZero(n);
  last_.size(n);
  before_last_.size(n);
  StepReport report = initial_acceleration(equations, state, f_);  // M a0 = F(t0, d0, v0) − P(d0, v0)
  if (!report.converged) return report;
  last_.t = state.t;
  last_.d = state.d;
  last_.v = state.v;
  last_.x_ddot = state.a;
  last_.aux = state.a;  // a_0 = ẍ_0
  last_.valid = true;
  return report;
}

StepReport GeneralizedAlphaIntegrator::step(Equations& equations, State& state, double dt) {
  return s_.forces_at == ForcesAt::interpolated_state ? step_interpolated_state(equations, state, dt)
                                                      : step_end_of_step(equations, state, dt);
}

StepReport GeneralizedAlphaIntegrator::step_interpolated_state(Equations& equations, State& state, double dt) {
  const AlphaCoefficients& c = s_.c;
  const double t_mid = state.t + (1.0 - c.alpha_f) * dt;  // t_{n+1−α_f}
  const double bdt2 = c.beta * dt * dt;
  const double gdt = c.gamma * dt;
  // −∂R/∂a_{n+1} = (1 − α_m) M + (1 − α_f)[γΔt (∂P/∂v − ∂F/∂v) + βΔt² (∂P/∂d − ∂F/∂d)]
  const MatrixCoefficients coefficients{1.0 - c.alpha_m, (1.0 - c.alpha_f) * gdt, (1.0 - c.alpha_f) * bdt2};

  // Newmark predictors with a_{n+1} = 0 (as newmark).
  d_ = state.d + dt * state.v + (0.5 * dt * dt * (1.0 - 2.0 * c.beta)) * state.a;
  v_ = state.v + (dt * (1.0 - c.gamma)) * state.a;
  a_.setZero();

  // R = (F − P)(t_{n+1−α_f}, d_{n+1−α_f}, v_{n+1−α_f}) − M a_{n+1−α_m}
  const auto residual = [&](bool tangent) {
    d_mid_ = (1.0 - c.alpha_f) * d_ + c.alpha_f * state.d;
    v_mid_ = (1.0 - c.alpha_f) * v_ + c.alpha_f * state.v;
    a_mid_ = (1.0 - c.alpha_m) * a_ + c.alpha_m * state.a;
    equations.evaluate(t_mid, d_mid_, v_mid_, f_, tangent ? &coefficients : nullptr);
    r_ = f_;
    equations.subtract_mass_times(a_mid_, r_);
    return r_.norm();
  };
  const auto move = [&](double length) {  // a += λΔa, d += λβΔt²Δa, v += λγΔtΔa
    d_ += (length * bdt2) * da_;
    v_ += (length * gdt) * da_;
    a_ += length * da_;
  };
  StepReport report = alpha_family::solve_newton(equations, s_.newton, r_, da_, residual, move);
  if (!report.converged) return report;  // state unchanged
  state.t += dt;
  state.d = d_;
  state.v = v_;
  state.a = a_;
  return report;
}

const Vector& GeneralizedAlphaIntegrator::auxiliary_of(const State& state) const {
  if (last_.matches(state)) return last_.aux;
  if (before_last_.matches(state)) return before_last_.aux;
  return state.a;
}

StepReport GeneralizedAlphaIntegrator::step_end_of_step(Equations& equations, State& state, double dt) {
  const AlphaCoefficients& c = s_.c;
  const Vector& aux_n = auxiliary_of(state);
  const double t1 = state.t + dt;
  const double bdt2 = c.beta * dt * dt;
  const double gdt = c.gamma * dt;
  const double aux_per_accel = (1.0 - c.alpha_f) / (1.0 - c.alpha_m);  // ∂a_{n+1}/∂ẍ_{n+1}
  // −∂R/∂ẍ_{n+1} = M + γ′Δt (∂P/∂v − ∂F/∂v) + β′Δt² (∂P/∂d − ∂F/∂d), primes: × (1−α_f)/(1−α_m)
  const MatrixCoefficients coefficients{1.0, aux_per_accel * gdt, aux_per_accel * bdt2};

  // Predictor ẍ_{n+1} = 0; then a_{n+1} = [(1 − α_f) ẍ_{n+1} + α_f ẍ_n − α_m a_n]/(1 − α_m).
  x_ddot_.setZero();
  a_ = (c.alpha_f * state.a - c.alpha_m * aux_n) / (1.0 - c.alpha_m);
  d_ = state.d + dt * state.v + (dt * dt * (0.5 - c.beta)) * aux_n + bdt2 * a_;
  v_ = state.v + (dt * (1.0 - c.gamma)) * aux_n + gdt * a_;

  // R = (F − P)(t_{n+1}, d_{n+1}, v_{n+1}) − M ẍ_{n+1}
  const auto residual = [&](bool tangent) {
    equations.evaluate(t1, d_, v_, f_, tangent ? &coefficients : nullptr);
    r_ = f_;
    equations.subtract_mass_times(x_ddot_, r_);
    return r_.norm();
  };
  const auto move = [&](double length) {  // ẍ += λΔ, a += λcΔ, d += λβΔt²cΔ, v += λγΔtcΔ
    x_ddot_ += length * da_;
    a_ += (length * aux_per_accel) * da_;
    d_ += (length * aux_per_accel * bdt2) * da_;
    v_ += (length * aux_per_accel * gdt) * da_;
  };
  StepReport report = alpha_family::solve_newton(equations, s_.newton, r_, da_, residual, move);
  if (!report.converged) return report;  // state and the kept a_n unchanged: a retry sees the same equations
  // Keep the state stepped from (it may be the last one: aux_n refers into last_) and the new one.
  if (&aux_n == &before_last_.aux) std::swap(last_, before_last_);  // redone from the state before
  std::swap(last_, before_last_);
  if (!before_last_.matches(state)) {  // stepped from a state from elsewhere: keep it with a_n = ẍ_n
    before_last_.valid = true;
    before_last_.t = state.t;
    before_last_.d = state.d;
    before_last_.v = state.v;
    before_last_.x_ddot = state.a;
    before_last_.aux = state.a;
  }
  state.t = t1;
  state.d = d_;
  state.v = v_;
  state.a = x_ddot_;
  last_.valid = true;
  last_.t = t1;
  last_.d = d_;
  last_.v = v_;
  last_.x_ddot = x_ddot_;
  last_.aux = a_;
  return report;
}

std::vector<double> GeneralizedAlphaIntegrator::save_state() const {
  SavedVectors out;
  for (const Converged* c : {&last_, &before_last_}) {
    out.scalar(c->valid ? 1.0 : 0.0).scalar(c->t);
    for (const Vector* w : {&c->d, &c->v, &c->x_ddot, &c->aux}) out.vector(*w);
  }
  return out.values;
}

void GeneralizedAlphaIntegrator::restore_state(std::span<const double> state) {
  SavedVectorsReader in("generalized_alpha", state, 2 * (2 + 4 * static_cast<std::size_t>(d_.size())));
  for (Converged* c : {&last_, &before_last_}) {
    c->valid = in.scalar() != 0.0;
    c->t = in.scalar();
    for (Vector* w : {&c->d, &c->v, &c->x_ddot, &c->aux}) in.vector(*w, d_.size());
  }
}

}  // namespace strand::generalized_alpha
