#pragma once
// Static equilibrium by Newton's method, with time as the load parameter: each step finds
// the displacements d(t + Δt) with
//
//   R(d) = F(t + Δt, d) − P(d) = 0,
//
// iterating  J Δd = R,  d ← d + λ Δd  with the tangent  J = ∂P/∂d − ∂F/∂d  (the equations'
// Newton matrix with MatrixCoefficients{mass 0, damping 0, stiffness 1}); λ = 1 unless the
// optional line search halves it. Loads ramped in t (e.g. `history: {type: linear_ramp,
// t1: 1}`) are applied in load steps of the run's Δt; the run driver cuts a load step that
// fails in half and grows it back, which is the globalization by default. Velocities and
// accelerations are zero throughout. See README.md.
#include "core/api/integrator.hpp"

namespace strand::static_solver {

/// What the line search asks of a trial point d + λ Δd before it accepts it.
enum class LineSearchTest {
  /// The simplified Newton correction shrinks: ||J⁻¹ R(d + λΔd)|| < ||Δd|| with the tangent
  /// J that gave Δd (Deuflhard's natural monotonicity test; one back-substitution a trial).
  /// Unaffected by a scaling of the equations.
  correction,
  /// The residual shrinks: ||R(d + λΔd)|| < ||R(d)||, as in the newmark integrator.
  residual,
};

struct StaticSettings {
  /// Converged when ||R(i)|| <= tolerance·||R(0)||, R(0) the residual at the start of the
  /// load step (the previous equilibrium under the new load).
  double tolerance = 1e-10;
  /// Also converged after a negligible update ||Δd|| <= correction_tolerance·||d||: Newton's
  /// error after it is of order ||Δd||². Needed where round-off in R stays above
  /// tolerance·||R(0)|| and above the round-off floor (stiff axial terms of slender beams).
  double correction_tolerance = 1e-12;
  int max_iterations = 25;
  /// A residual below roundoff_floor·(force magnitude) counts as converged.
  double roundoff_floor = 1e-13;
  /// Backtracking (halving λ, at most max_line_search_cuts times) while the trial point
  /// fails line_search_test. Off by default: see README.md for the measurements.
  bool line_search = false;
  LineSearchTest line_search_test = LineSearchTest::correction;
  int max_line_search_cuts = 8;
};

class StaticIntegrator final : public Integrator {
 public:
  explicit StaticIntegrator(const StaticSettings& settings) : s_(settings) {}
  /// Sizes the work vectors and sets v = a = 0; no mass solve (the model needs no mass).
  StepReport start(Equations& equations, State& state) override;
  /// Equilibrium under the loads at t + dt, starting from the equilibrium at t.
  StepReport step(Equations& equations, State& state, double dt) override;

 private:
  /// R = F(t, d_) − P(d_) into r_, and the tangent J; returns ||R||.
  double residual(Equations& equations, double t, bool with_tangent = true);
  /// d_ ← d_ + λ Δd, λ = 1 or, with search, from the line search; returns ||R|| there.
  double update(Equations& equations, double t, double norm, bool search, StepReport& report);
  /// Whether the line search accepts the trial point just evaluated (see LineSearchTest).
  bool trial_accepted(Equations& equations, double trial_norm, double norm, double correction_norm);

  StaticSettings s_;
  // Iterate, zero velocities, residual, Newton update, simplified correction; sized in start().
  Vector d_, zero_, r_, dd_, trial_dd_;
};

}  // namespace strand::static_solver
