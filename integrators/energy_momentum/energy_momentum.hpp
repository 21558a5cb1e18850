#pragma once
// The energy–momentum conserving scheme (Simo & Tarnow 1992; Simo, Tarnow & Doblaré 1995):
// the midpoint rule for the inertia with the elements' algorithmic internal force,
//
//   M (v1 − v0)/Δt = F(t_m, d_m, v_m) − P_alg(d0, d1)          (balance of momentum)
//   Δq/Δt          = (v0 + v1)/2                               (midpoint velocity)
//
// Δq = d1 − d0, with 2 tan(Δθ/2) for the plane rotations (rz): the Cayley form, which
// moves a rigidly rotating body exactly along the midpoint's infinitesimal rotation. It keeps
// the energy (exactly, without loads), the linear momentum and the angular momentum of free
// systems, to the Newton tolerance. Every element must implement ConservingElement
// (core/api/conserving_element.hpp). See README.md.
#include "core/api/integrator.hpp"

namespace strand::energy_momentum {

/// How a Newton iteration is judged converged (as in newmark).
enum class Criterion {
  initial_ratio,     ///< ||R(i)|| <= tol·||R(0)|| (R(0) is the predictor's residual)
  successive_ratio,  ///< ||R(i+1)|| <= tol·||R(i)||
};

struct EnergyMomentumSettings {
  double tolerance = 1e-10;
  int max_iterations = 20;
  Criterion criterion = Criterion::initial_ratio;
  /// A residual below roundoff_floor·(force magnitude) counts as converged. So does a residual
  /// that a full Newton update below 1e-12 of the coordinates does not halve (round-off).
  double roundoff_floor = 1e-13;
  /// Backtracking on ||R|| when a full Newton update increases the residual.
  bool line_search = true;
  int max_line_search_cuts = 8;
};

class EnergyMomentumIntegrator final : public Integrator {
 public:
  explicit EnergyMomentumIntegrator(const EnergyMomentumSettings& settings) : s_(settings) {}
  StepReport start(Equations& equations, State& state) override;
  StepReport step(Equations& equations, State& state, double dt) override;

 private:
  /// r = F_m − P_alg − (2/Δt²) M (Δq − Δt v0) at d1 = d_; returns ||r||.
  double residual(Equations& equations, const State& start, double dt, const MatrixCoefficients* coefficients);
  EnergyMomentumSettings s_;
  Vector d_, f_, r_, dd_, dq_, w_;  // iterate d1, forces, residual, correction, Δq, work; sized once
};

}  // namespace strand::energy_momentum
