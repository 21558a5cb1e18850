#include "integrators/hht/hht.hpp"

#include <utility>

#include "integrators/common/saved_vectors.hpp"

namespace strand::hht {

HhtSettings HhtSettings::from_alpha(double alpha) {
  HhtSettings s;
  s.alpha = alpha;
  s.beta = 0.25 * (1.0 - alpha) * (1.0 - alpha);
  s.gamma = 0.5 - alpha;
  return s;
}

StepReport HhtIntegrator::start(Equations& equations, State& state) {
  const int n = equations.size();
  for (Vector* w : {&d_, &v_, &a_, &f_, &r_, &da_, &f_n_}) w->setZero(n);
  for (Converged* c : {&last_, &before_last_}) {
    c->valid = false;
    for (Vector* w : {&c->d, &c->v, &c->force}) w->setZero(n);
  }
  StepReport report = initial_acceleration(equations, state, last_.force);  // M a0 = F(t0, d0, v0) − P(d0, v0)
  if (!report.converged) return report;
  last_.t = state.t;
  last_.d = state.d;
  last_.v = state.v;
  last_.valid = true;
  return report;
}

const Vector& HhtIntegrator::force_of(Equations& equations, const State& state) {
  if (last_.matches(state)) return last_.force;
  if (before_last_.matches(state)) return before_last_.force;
  equations.evaluate(state.t, state.d, state.v, f_n_);  // a state this integrator did not produce
  return f_n_;
}

double HhtIntegrator::residual(Equations& equations, double t, const MatrixCoefficients* coefficients, const Vector& force_n) {
  equations.evaluate(t, d_, v_, f_, coefficients);
  r_ = (1.0 + s_.alpha) * f_ - s_.alpha * force_n;
  equations.subtract_mass_times(a_, r_);
  return r_.norm();
}

StepReport HhtIntegrator::step(Equations& equations, State& state, double dt) {
  const Vector& force_n = force_of(equations, state);
  const double t1 = state.t + dt;
  const double bdt2 = s_.beta * dt * dt;
  const double gdt = s_.gamma * dt;
  // ∂R/∂a_{n+1} = −[M + (1 + α)(γΔt (∂P/∂v − ∂F/∂v) + βΔt² (∂P/∂d − ∂F/∂d))]
  const MatrixCoefficients coefficients{1.0, (1.0 + s_.alpha) * gdt, (1.0 + s_.alpha) * bdt2};

  // Newmark predictors with a_{n+1} = 0 (as newmark).
  d_ = state.d + dt * state.v + (0.5 * dt * dt * (1.0 - 2.0 * s_.beta)) * state.a;
  v_ = state.v + (dt * (1.0 - s_.gamma)) * state.a;
  a_.setZero();

  StepReport report = alpha_family::solve_newton(
      equations, s_.newton, r_, da_, [&](bool tangent) { return residual(equations, t1, tangent ? &coefficients : nullptr, force_n); },
      [&](double length) {  // a += λΔa, d += λβΔt²Δa, v += λγΔtΔa
        d_ += (length * bdt2) * da_;
        v_ += (length * gdt) * da_;
        a_ += length * da_;
      });
  if (!report.converged) return report;  // state and the kept forces unchanged: a retry sees the same equations
  // Keep the state stepped from as before_last_ and the new one as last_ (force_n refers into
  // one of them or f_n_, and is not used after this).
  if (&force_n == &before_last_.force) std::swap(last_, before_last_);  // redone from the state before
  std::swap(last_, before_last_);
  if (!before_last_.matches(state)) {  // stepped from a state from elsewhere
    before_last_.valid = true;
    before_last_.t = state.t;
    before_last_.d = state.d;
    before_last_.v = state.v;
    before_last_.force = f_n_;
  }
  state.t = t1;
  state.d = d_;
  state.v = v_;
  state.a = a_;
  last_.valid = true;
  last_.t = t1;
  last_.d = d_;
  last_.v = v_;
  last_.force = f_;  // (F − P) at the accepted iterate: the last residual() was evaluated there
  return report;
}

std::vector<double> HhtIntegrator::save_state() const {
  SavedVectors out;
  for (const Converged* c : {&last_, &before_last_}) {
    out.scalar(c->valid ? 1.0 : 0.0).scalar(c->t);
    for (const Vector* w : {&c->d, &c->v, &c->force}) out.vector(*w);
  }
  return out.values;
}

void HhtIntegrator::restore_state(std::span<const double> state) {
  SavedVectorsReader in("hht", state, 2 * (2 + 3 * static_cast<std::size_t>(d_.size())));
  for (Converged* c : {&last_, &before_last_}) {
    c->valid = in.scalar() != 0.0;
    c->t = in.scalar();
    for (Vector* w : {&c->d, &c->v, &c->force}) in.vector(*w, d_.size());
  }
}

}  // namespace strand::hht
