#pragma once
// The generalized-α method (Chung & Hulbert 1993) with Newton iterations on the
// accelerations, as the newmark integrator does them. One parameter, the spectral radius
// ρ∞ ∈ [0, 1] at ωΔt → ∞, sets (Chung & Hulbert's Eq. 25 and second-order condition)
//
//   α_m = (2ρ∞ − 1)/(ρ∞ + 1),  α_f = ρ∞/(ρ∞ + 1),  γ = 1/2 − α_m + α_f,  β = (1 − α_m + α_f)²/4
//
// and the Newmark updates with the acceleration variable a of the method
//
//   d_{n+1} = d_n + Δt v_n + Δt² [(1/2 − β) a_n + β a_{n+1}]
//   v_{n+1} = v_n + Δt [(1 − γ) a_n + γ a_{n+1}].
//
// Two ways of writing the equation of motion (ForcesAt; identical on linear problems, so the
// same ρ∞, accuracy and stability there; both second order on nonlinear ones):
//
//   interpolated_state (Chung & Hulbert as published):
//     M a_{n+1−α_m} = (F − P)(t_{n+1−α_f}, d_{n+1−α_f}, v_{n+1−α_f}),   x_{n+1−α} = (1−α) x_{n+1} + α x_n
//     Newton matrix (1 − α_m) M + (1 − α_f)[γΔt (∂P/∂v − ∂F/∂v) + βΔt² (∂P/∂d − ∂F/∂d)] at the
//     interpolated state; state.a is the method's a_{n+1}.
//
//   end_of_step (Arnold & Brüls 2007; the default): equilibrium at t_{n+1} with the acceleration ẍ,
//     M ẍ_{n+1} = (F − P)(t_{n+1}, d_{n+1}, v_{n+1}),
//     (1 − α_m) a_{n+1} + α_m a_n = (1 − α_f) ẍ_{n+1} + α_f ẍ_n,
//     a being an auxiliary acceleration kept inside the integrator; Newton on ẍ_{n+1} with
//     the matrix M + γ′Δt (∂P/∂v − ∂F/∂v) + β′Δt² (∂P/∂d − ∂F/∂d), γ′ = γ(1−α_f)/(1−α_m),
//     β′ = β(1−α_f)/(1−α_m); state.a is ẍ_{n+1}, which satisfies the equation of motion.
//
// Consistent start: a_0 (and ẍ_0) from M a_0 = (F − P)(0, d_0, v_0). See README.md.
#include "core/api/integrator.hpp"
#include "integrators/common/newton_on_accelerations.hpp"

namespace strand::generalized_alpha {

/// Where the equation of motion is enforced (see the file comment).
enum class ForcesAt { interpolated_state, end_of_step };

/// The method's coefficients from ρ∞.
struct AlphaCoefficients {
  double alpha_m = 0.0, alpha_f = 0.0, gamma = 0.5, beta = 0.25;
  static AlphaCoefficients from_rho_inf(double rho_inf);
};

struct GeneralizedAlphaSettings {
  double rho_inf = 0.8;
  AlphaCoefficients c = AlphaCoefficients::from_rho_inf(0.8);
  ForcesAt forces_at = ForcesAt::end_of_step;
  alpha_family::NewtonSettings newton;
};

class GeneralizedAlphaIntegrator final : public Integrator {
 public:
  explicit GeneralizedAlphaIntegrator(const GeneralizedAlphaSettings& settings) : s_(settings) {}
  /// Sizes the work vectors; a_0 from M a_0 = (F − P)_0 (the auxiliary a_0 = ẍ_0 too).
  StepReport start(Equations& equations, State& state) override;
  StepReport step(Equations& equations, State& state, double dt) override;
  /// end_of_step's last two converged states: [valid, t, d, v, ẍ, a] each (also kept, unused,
  /// for interpolated_state).
  std::vector<double> save_state() const override;
  void restore_state(std::span<const double> state) override;

 private:
  StepReport step_interpolated_state(Equations& equations, State& state, double dt);
  StepReport step_end_of_step(Equations& equations, State& state, double dt);
  /// A converged end_of_step state and its auxiliary acceleration.
  struct Converged {
    bool valid = false;
    double t = 0.0;
    Vector d, v, x_ddot, aux;
    bool matches(const State& s) const { return valid && s.t == t && s.d == d && s.v == v && s.a == x_ddot; }
    void size(int n);
  };
  /// The auxiliary a_n for the state a step starts from: the last converged step's, or the
  /// one before it (a step accepted by Newton but rejected afterwards, e.g. by an error
  /// control, and redone from the state before), else a_n = ẍ_n (a state from elsewhere).
  const Vector& auxiliary_of(const State& state) const;

  GeneralizedAlphaSettings s_;
  Vector d_, v_, a_, f_, r_, da_;  // iterate at n+1, (F − P), residual, correction
  Vector d_mid_, v_mid_, a_mid_;   // interpolated_state: x_{n+1−α}
  Vector x_ddot_;                  // end_of_step: the acceleration ẍ_{n+1}
  // end_of_step: the last two converged states with their auxiliary accelerations.
  Converged last_, before_last_;
};

}  // namespace strand::generalized_alpha
