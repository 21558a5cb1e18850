#pragma once
// The backward (implicit) Euler method for M a + P(d, v) = F(t, d, v), with Newton iterations
// on the new accelerations a1:
//
//   v1 = v0 + Δt a1,   d1 = d0 + Δt v1 = d0 + Δt v0 + Δt² a1,
//   R(a1) = F(t1, d1, v1) − P(d1, v1) − M a1 = 0.
//
// Since ∂v1/∂a1 = Δt and ∂d1/∂a1 = Δt², −∂R/∂a1 = M + Δt (∂P/∂v − ∂F/∂v) + Δt² (∂P/∂d − ∂F/∂d):
// the Newton matrix with the coefficients {mass 1, damping Δt, stiffness Δt²}.
//
// First order and strongly dissipative: on an undamped oscillator of frequency ω each step
// multiplies v + iωd by 1/(1 − iωΔt), so the amplitude falls by 1/√(1 + ω²Δt²) a step and
// the motion settles on the static solution. It sees only strand::Equations
// (core/api/equations.hpp) and keeps nothing between steps but the State.
#include "core/api/integrator.hpp"
#include "core/plugin/registry.hpp"

namespace example {

struct BackwardEulerSettings {
  double tolerance = 1e-10;     ///< converged when ||R|| <= tolerance · ||R|| of the predictor
  int max_iterations = 20;      ///< Newton iterations (linear solves) per step
  /// Also converged when ||R|| <= roundoff_floor · Equations::force_magnitude(): a residual
  /// made of round-off (a structure at rest) cannot be reduced by any ratio.
  double roundoff_floor = 1e-13;
};

class BackwardEuler final : public strand::Integrator {
 public:
  /// Throws std::invalid_argument unless 0 < tolerance < 1, max_iterations >= 1 and
  /// roundoff_floor >= 0.
  explicit BackwardEuler(const BackwardEulerSettings& settings);

  /// The consistent initial acceleration (strand::initial_acceleration), and the work vectors.
  strand::StepReport start(strand::Equations& equations, strand::State& state) override;
  /// One step t → t + dt; on failure (no convergence, singular matrix, NaN) the report says
  /// why and the state is unchanged.
  strand::StepReport step(strand::Equations& equations, strand::State& state, double dt) override;

 private:
  BackwardEulerSettings settings_;
  strand::Vector d_, v_, a_, r_, da_;  // the iterate and work vectors, sized in start()
};

/// The `backward_euler` integrator type: name, parameter schema and factory.
strand::IntegratorType backward_euler_type();

}  // namespace example
