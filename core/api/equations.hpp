#pragma once
// The discrete equations M a + P(d, v) = F(t, d, v) in equation space (fixed and prescribed
// DOFs eliminated), as a time integrator sees them: the forces at a state, the Newton matrix
// with the integrator's own coefficients, its factorization and solves, and products with the
// mass matrix. An integrator sees nothing else of the model: it never meets an element, a
// controller, a sparse matrix or a linear solver. strand's implementation is the System
// (core/assembly/system.hpp); a plugin holds an Equations& and never depends on its layout.
#include <string_view>

#include "core/api/types.hpp"

namespace strand {

/// The state in equation space.
struct State {
  double t = 0.0;
  Vector d, v, a;
};

/// The Newton matrix J = mass·M + damping·(∂P/∂v − ∂F/∂v) + stiffness·(∂P/∂d − ∂F/∂d).
struct MatrixCoefficients {
  double mass = 0.0;
  double damping = 0.0;
  double stiffness = 0.0;
};

class Equations {
 public:
  virtual ~Equations() = default;

  /// The number of equations (the length of every vector below).
  virtual int size() const = 0;

  /// force = F(t, d, v) − P(d, v), or with accelerations a: F − P − M a (a Newmark residual in
  /// one pass). With coefficients, also assembles the Newton matrix for factorize().
  virtual void evaluate(double t, const Vector& d, const Vector& v, Vector& force,
                        const MatrixCoefficients* coefficients = nullptr, const Vector* accelerations = nullptr) = 0;
  /// Why the last evaluate() could not evaluate its state — which element refused it and
  /// the element's reason (core/api/element.hpp, Refusal) — or empty when it could. force and
  /// the Newton matrix are then meaningless: a Newton iteration treats the state as one of
  /// infinite residual.
  virtual std::string_view refusal() const = 0;
  /// r −= M a.
  virtual void subtract_mass_times(const Vector& a, Vector& r) const = 0;

  /// Numeric factorization of the Newton matrix of the last evaluate() with coefficients; false
  /// when singular. Each factorization needs such an evaluate() before it.
  virtual bool factorize() = 0;
  /// x = J⁻¹ b with the last factorization. An evaluate() with coefficients after factorize()
  /// may overwrite the factors (the band solver keeps both in one band): solve() then throws
  /// strand::Error, so a scheme that solves with old factors after a new evaluation (a
  /// natural-monotonicity line search) evaluates without coefficients in between.
  virtual void solve(const Vector& b, Vector& x) = 0;
  /// factorize() and then solve(b, x), in one pass where the solver can; x is unspecified
  /// when false.
  virtual bool factorize_and_solve(const Vector& b, Vector& x) = 0;
  /// Solves M x = b (initial accelerations); false when M is singular.
  virtual bool solve_mass(const Vector& b, Vector& x) = 0;

  /// A round-off yardstick for force: the norm of the sums of |contributions| per equation from
  /// the last evaluate(). A residual below ~1e-13 of it cannot be resolved further.
  virtual double force_magnitude() const = 0;
  /// The round-off of the internal forces from the last evaluate() that assembled the tangent:
  /// the norm over the equations of ε Σ_b |∂p_a/∂d_b|·h_b, h_b the element's size for a
  /// translation and 1 for a rotation — the force a relative error ε of the element's geometry
  /// makes. Newton uses it to tell a residual it cannot reduce.
  virtual double force_roundoff() const = 0;
  /// While held, evaluate() keeps force_roundoff() and force_magnitude() as they are instead of
  /// measuring them again: a Newton iteration measures them at its predictor and holds them for
  /// the iterates of the step (the yardsticks are orders of magnitude).
  virtual void hold_force_roundoff(bool hold) = 0;
  /// The largest absolute coordinate of any node's reference position: the size of the
  /// structure, for telling a correction made of round-off.
  virtual double reference_extent() const = 0;

  // --- energy–momentum stepping (every element a ConservingElement, core/api/conserving_element.hpp)

  /// The midpoint-rule forces of a step (t0, d0) → (t1, d1):
  ///   force = F(t_m, d_m, v_m) − P_alg(d0, d1) − M_fp (v_p(t1) − v_p(t0))/Δt
  /// with Δt = t1 − t0, t_m = (t0 + t1)/2, d_m = (d0 + d1)/2, v_m = (d1 − d0)/Δt. With
  /// coefficients, also assembles
  ///   J = mass·M D + stiffness·(∂P_alg/∂d1 − ½ ∂F/∂d) − damping·∂F/∂v,
  /// D = ∂Δq/∂d1 (diagonal: 1, or 1 + tan²(Δθ/2) for rotations). Throws strand::Error when an
  /// element set's type is not a ConservingElement.
  virtual void evaluate_algorithmic(double t0, double t1, const Vector& d0, const Vector& d1, Vector& force,
                                    const MatrixCoefficients* coefficients = nullptr) = 0;
  /// The step increment Δq: d1 − d0, with 2 tan(Δθ/2) for the equations of rotations.
  virtual void algorithmic_increment(const Vector& d0, const Vector& d1, Vector& dq) const = 0;
  /// Throws strand::Error naming the first element set (and its type) whose elements are not
  /// ConservingElements, or are velocity dependent; `needed_by` says who asks.
  virtual void require_conserving_elements(std::string_view needed_by) const = 0;
  /// Kinetic energy ½ vᵀ M v and stored energy Σ W_e(d), over every DOF (prescribed ones at
  /// their motion at t).
  virtual double kinetic_energy(double t, const Vector& v) = 0;
  virtual double strain_energy(double t, const Vector& d) = 0;
};

}  // namespace strand
