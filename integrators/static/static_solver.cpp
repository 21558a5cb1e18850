#include "integrators/static/static_solver.hpp"

#include <cmath>
#include <limits>

#include "integrators/common/newton_on_accelerations.hpp"

namespace strand::static_solver {

namespace {

constexpr MatrixCoefficients kStiffnessOnly{0.0, 0.0, 1.0};  // J = ∂P/∂d − ∂F/∂d
}  // namespace

StepReport StaticIntegrator::start(Equations& equations, State& state) {
  StepReport report;
  const int n = equations.size();
  for (Vector* w : {&d_, &zero_, &r_, &dd_, &trial_dd_}) w->setZero(n);
  state.v.setZero(n);
  state.a.setZero(n);
  equations.evaluate(state.t, state.d, zero_, r_);
  if (!r_.allFinite()) {
    report.message = "the initial forces are not finite (NaN or infinity)";
    return report;
  }
  report.converged = true;
  return report;
}

double StaticIntegrator::residual(Equations& equations, double t, bool with_tangent) {
  equations.evaluate(t, d_, zero_, r_, with_tangent ? &kStiffnessOnly : nullptr);
  // A state an element refuses counts as one of infinite residual (as in solve_newton).
  return equations.refusal().empty() ? r_.norm() : std::numeric_limits<double>::infinity();
}

bool StaticIntegrator::trial_accepted(Equations& equations, double trial_norm, double norm, double correction_norm) {
  if (!std::isfinite(trial_norm)) return false;
  if (s_.line_search_test == LineSearchTest::residual) return trial_norm < norm;
  equations.solve(r_, trial_dd_);  // simplified correction J⁻¹ R(d + λΔd), J still factored
  return trial_dd_.norm() < correction_norm;
}

double StaticIntegrator::update(Equations& equations, double t, double norm, bool search, StepReport& report) {
  const double correction_norm = dd_.norm();
  // The natural-monotonicity test solves with the factors of J at the last iterate, so its
  // trials are evaluated without the tangent (which, assembled into the banded solver's band,
  // would overwrite those factors); the accepted iterate's tangent is assembled at the end.
  const bool natural = search && s_.line_search_test != LineSearchTest::residual;
  double length = 1.0;
  d_ += dd_;
  double trial = residual(equations, t, !natural);
  if (!search) return trial;
  for (int cut = 0; cut < s_.max_line_search_cuts && !trial_accepted(equations, trial, norm, correction_norm); ++cut) {
    const double back = 0.5 * length;  // retreat by half the current length
    d_ -= back * dd_;
    length -= back;
    ++report.line_search_cuts;
    trial = residual(equations, t, !natural);
  }
  if (natural) residual(equations, t, true);  // the same residual, with the tangent for the next factorization
  return trial;
}

StepReport StaticIntegrator::step(Equations& equations, State& state, double dt) {
  StepReport report;
  report.residual_norms.reserve(s_.max_iterations + 1);
  const double t1 = state.t + dt;

  d_ = state.d;  // predictor: the equilibrium at t, under the loads at t + dt
  double norm = residual(equations, t1);
  const double first = norm;
  report.residual_norms.push_back(norm);
  bool negligible_update = false;
  for (;;) {
    if (!std::isfinite(norm)) {
      report.message = alpha_family::nonfinite_residual_message(equations, report.residual_norms);
      return report;
    }
    // ||R(i)|| <= tol·||R(0)|| after at least one update (or R(0) = 0), R at round-off
    // level, or the last update negligible.
    const bool below_ratio = report.iterations > 0 ? norm <= s_.tolerance * first : norm == 0.0;
    if (below_ratio || norm <= s_.roundoff_floor * equations.force_magnitude() || negligible_update) break;
    if (report.iterations == s_.max_iterations) {
      report.message = "Newton did not converge in " + std::to_string(s_.max_iterations) +
                       " iterations (||R||: " + alpha_family::residual_history(report.residual_norms) + ")";
      return report;
    }
    if (!equations.factorize()) {
      report.message = "the tangent stiffness is singular (||R||: " + alpha_family::residual_history(report.residual_norms) + ")";
      return report;
    }
    equations.solve(r_, dd_);  // J Δd = R
    ++report.iterations;
    negligible_update = dd_.norm() <= s_.correction_tolerance * d_.norm();
    norm = update(equations, t1, norm, s_.line_search && !negligible_update, report);
    report.residual_norms.push_back(norm);
  }
  state.t = t1;
  state.d = d_;
  report.converged = true;
  return report;
}

}  // namespace strand::static_solver
