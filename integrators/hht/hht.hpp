#pragma once
// The Hilber–Hughes–Taylor α method (Hilber, Hughes & Taylor 1977) with Newton iterations on
// the accelerations, as the newmark integrator does them:
//
//   M a_{n+1} + (1 + α)(P − F)_{n+1} − α (P − F)_n = 0,          α ∈ [−1/3, 0]
//   d_{n+1} = d_n + Δt v_n + Δt² [(1/2 − β) a_n + β a_{n+1}]
//   v_{n+1} = v_n + Δt [(1 − γ) a_n + γ a_{n+1}]
//
// with β = (1 − α)²/4 and γ = 1/2 − α by default: second order, unconditionally stable on
// linear problems, with a numerical dissipation of the high frequencies that grows with |α|
// (spectral radius (1 + α)/(1 − α) as ωΔt → ∞); α = 0 is the trapezoidal rule. F is
// evaluated at t_{n+1} and at t_n, so (1 + α) F_{n+1} − α F_n is HHT's load at t_{n+1+α}.
// See README.md.
#include "core/api/integrator.hpp"
#include "integrators/common/newton_on_accelerations.hpp"

namespace strand::hht {

struct HhtSettings {
  double alpha = -0.05;
  double beta = 0.275625;  ///< (1 − α)²/4
  double gamma = 0.55;     ///< 1/2 − α
  alpha_family::NewtonSettings newton;

  /// α with HHT's β and γ.
  static HhtSettings from_alpha(double alpha);
};

class HhtIntegrator final : public Integrator {
 public:
  explicit HhtIntegrator(const HhtSettings& settings) : s_(settings) {}
  /// Sizes the work vectors, a_0 from M a_0 = (F − P)_0, and keeps (F − P)_0.
  StepReport start(Equations& equations, State& state) override;
  /// Advances from the state at t_n. (F − P)_n is the one kept from the last converged step
  /// (or start()) when the state is that step's result — or the step's before it, when a
  /// step accepted by Newton was rejected afterwards (an error control) and is redone from
  /// the state before — else it is evaluated at the state.
  StepReport step(Equations& equations, State& state, double dt) override;
  /// The last two converged states with their (F − P): [valid, t, d, v, force] each.
  std::vector<double> save_state() const override;
  void restore_state(std::span<const double> state) override;

 private:
  /// A converged state and its force vector F − P.
  struct Converged {
    bool valid = false;
    double t = 0.0;
    Vector d, v, force;
    bool matches(const State& s) const { return valid && s.t == t && s.d == d && s.v == v; }
  };
  /// (F − P)_n for the state a step starts from (kept, or evaluated into f_n_).
  const Vector& force_of(Equations& equations, const State& state);
  /// R = (1 + α)(F − P)(t, d_, v_) − α (F − P)_n − M a_ into r_, and the Newton matrix; ||R||.
  double residual(Equations& equations, double t, const MatrixCoefficients* coefficients, const Vector& force_n);

  HhtSettings s_;
  Vector d_, v_, a_, f_, r_, da_;  // iterate at n+1, (F − P) there, residual, correction
  Vector f_n_;                     // (F − P)_n evaluated for a state from elsewhere
  Converged last_, before_last_;   // the last two converged states
};

}  // namespace strand::hht
