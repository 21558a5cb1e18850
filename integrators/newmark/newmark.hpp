#pragma once
// Newmark's method with Newton iterations on the accelerations, exactly as Section 4 of the
// slewing note (Eischen, Silverberg & Wang, after Simo & Vu-Quoc 1986), with the
// controller's partial derivatives inside the effective matrix (Eq. 17).
#include <span>
#include <string>
#include <vector>

#include "core/api/integrator.hpp"
#include "integrators/common/newton_on_accelerations.hpp"

namespace strand::newmark {

/// The accelerations a(0) Newton starts a step from; d(0) and v(0) follow from Newmark's
/// update (Eqs. 15–16 of the note give them for a(0) = 0). Any choice converges to the same
/// step within the Newton tolerance; a closer start needs fewer iterations.
enum class Predictor {
  zero,      ///< a(0) = 0: the note's Eqs. 15–16
  constant,  ///< a(0) = a_n
  /// a(0) = a_{n−1} (a_n on the first step): exact for a constant acceleration and for one
  /// that alternates in sign every step — what modes far above 1/Δt do under the
  /// trapezoidal rule, whose amplification factor tends to −1 there. Those unresolved modes
  /// ring on undamped after a maneuver and dominate the accelerations; from a(0) = 0 or
  /// a_n, Newton starts a whole oscillation amplitude away from them.
  two_step,
};

struct NewmarkSettings {
  double beta = 0.25;
  double gamma = 0.5;
  Predictor predictor = Predictor::zero;
  /// The Newton iteration shared with hht and generalized_alpha (integrators/common): ratio
  /// test, round-off floor, line search.
  alpha_family::NewtonSettings newton;
};

class NewmarkIntegrator final : public Integrator {
 public:
  explicit NewmarkIntegrator(const NewmarkSettings& settings) : s_(settings) {}
  StepReport start(Equations& equations, State& state) override;
  StepReport step(Equations& equations, State& state, double dt) override;
  /// The acceleration before the last (for the two-step predictor).
  std::vector<double> save_state() const override;
  void restore_state(std::span<const double> state) override;

 private:
  double residual(Equations& equations, double t, const MatrixCoefficients* coefficients);
  NewmarkSettings s_;
  Vector d_, v_, a_, r_, da_;  // iterates and work vectors, sized once
  Vector a_before_;             // a_{n−1} before the last step (two-step predictor only)
  bool has_before_ = false;         // false until a step was taken
};

}  // namespace strand::newmark
