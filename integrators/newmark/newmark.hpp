#pragma once
// Newmark's method with Newton iterations on the accelerations, exactly as Section 4 of the
// slewing note (Eischen, Silverberg & Wang, after Simo & Vu-Quoc 1986), with the
// controller's partial derivatives inside the effective matrix (Eq. 17).
#include <string>

#include "core/integrator.hpp"
#include "core/system.hpp"
#include "integrators/common/newton_on_accelerations.hpp"

namespace strand::newmark {

struct NewmarkSettings {
  double beta = 0.25;
  double gamma = 0.5;
  /// The Newton iteration shared with hht and generalized_alpha (integrators/common): ratio
  /// test, round-off floor, line search.
  alpha_family::NewtonSettings newton;
};

class NewmarkIntegrator final : public Integrator {
 public:
  explicit NewmarkIntegrator(const NewmarkSettings& settings) : s_(settings) {}
  StepReport start(System& system, State& state) override;
  StepReport step(System& system, State& state, double dt) override;

 private:
  double residual(System& system, double t, const MatrixCoefficients* coefficients);
  NewmarkSettings s_;
  Vector d_, v_, a_, f_, r_, da_;  // iterates and work vectors, sized once
};

}  // namespace strand::newmark
