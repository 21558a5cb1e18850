#pragma once
// The Newton iteration that the α-family integrators (hht, generalized_alpha) share with
// newmark: each scheme supplies its residual R (what it evaluates, at which state and time)
// and how its iterate moves along a correction Δ; this file holds what is common —
//
//   J Δ = R,  iterate ← iterate + λ Δ,
//
// the convergence test (residual ratio, ||R|| below the round-off floor, or a round-off
// plateau: a full update that does not halve an ||R|| already near the internal forces'
// round-off, Equations::force_roundoff(), measured at the predictor and held for the step), the
// backtracking line search on ||R|| (λ halved while the full update does not decrease
// ||R||), the iteration limit and the StepReport. Header-only, no allocation: the residual
// and the correction are the caller's vectors, sized in start().
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/api/integrator.hpp"

namespace strand::alpha_family {

/// How a Newton iteration is judged converged (as in newmark).
enum class Criterion {
  initial_ratio,     ///< ||R(i)|| <= tol·||R(0)|| (R(0) is the predictor's residual)
  successive_ratio,  ///< ||R(i+1)|| <= tol·||R(i)||
};

struct NewtonSettings {
  double tolerance = 1e-8;
  int max_iterations = 20;
  Criterion criterion = Criterion::initial_ratio;
  /// A residual below roundoff_floor·Equations::force_magnitude() counts as converged.
  double roundoff_floor = 1e-13;
  /// A full update that does not halve ||R|| while ||R|| <= plateau_factor·Equations::force_roundoff()
  /// ends the iteration as converged at the better iterate: Newton cannot reduce a residual
  /// made of round-off (near rest, stiff axial members, many equations), while any residual it
  /// can reduce it at least halves. 0 disables the test.
  double plateau_factor = 100.0;
  /// Backtracking on ||R|| when a full Newton update does not decrease the residual.
  bool line_search = true;
  int max_line_search_cuts = 8;
};

/// "1.234e+00, 5.678e-03, ..." for messages.
inline std::string residual_history(const std::vector<double>& norms) {
  std::ostringstream s;
  s.precision(3);
  s << std::scientific;
  for (std::size_t i = 0; i < norms.size(); ++i) s << (i ? ", " : "") << norms[i];
  return s.str();
}

/// Why an iteration met a residual that is not finite: an element's refusal of the state
/// (Equations::refusal), or NaN / infinity in the forces.
inline std::string nonfinite_residual_message(const Equations& equations, const std::vector<double>& norms) {
  const std::string_view refusal = equations.refusal();
  return (refusal.empty() ? std::string("the residual became NaN or infinite") : std::string(refusal)) +
         " (||R||: " + residual_history(norms) + ")";
}

/// Whether the next residual is expected below the convergence threshold, from the last two:
/// quadratic convergence, ||R(i+1)|| ≈ C ||R(i)||² with C = ||R(i)|| / ||R(i−1)||², predicts
/// ||R(i)||³ / ||R(i−1)||², and it must lie a factor kPredictionMargin below the threshold.
/// The iterate it is right about needs no tangent (it ends the step); when wrong, the tangent
/// is assembled at the same iterate in a second evaluation.
inline bool predicts_convergence(double previous, double current, double threshold) {
  constexpr double kPredictionMargin = 100.0;
  if (!(current < previous) || !(previous > 0.0)) return false;  // not converging (or done)
  const double ratio = current / previous;
  return current * ratio * ratio * kPredictionMargin <= threshold;
}

/// Runs Newton from the iterate the caller has set up (its predictor).
///   residual(tangent): evaluates R into r at the current iterate, with tangent also the Newton
///               matrix (Equations::evaluate with the scheme's MatrixCoefficients);
///               returns ||R||. Without tangent, R alone (the same vector up to the order of
///               its sums): asked for where quadratic convergence predicts the end of the step
///               (predicts_convergence), so that a step's last evaluation, which only confirms
///               convergence, assembles no matrix.
///   move(λ):    iterate ← iterate + λ·correction.
/// On return the last residual() call was at the final iterate (converged or not).
template <class Residual, class Move>
StepReport solve_newton(Equations& equations, const NewtonSettings& s, const Vector& r, Vector& correction,
                        Residual&& evaluate_residual, Move&& move) {
  // A state an element refuses (Equations::refusal) counts as one of infinite residual: the
  // line search backs off from it, and a step that ends there fails with the element's reason.
  const auto residual = [&](bool tangent) {
    const double norm = evaluate_residual(tangent);
    return equations.refusal().empty() ? norm : std::numeric_limits<double>::infinity();
  };
  StepReport report;
  report.residual_norms.reserve(static_cast<std::size_t>(s.max_iterations) + 1);
  double norm = residual(true);  // measures the round-off yardstick, held for the step's iterates
  bool have_tangent = true;      // the Newton matrix is the current iterate's
  report.residual_norms.push_back(norm);
  struct HeldRoundoff {
    Equations& equations;
    explicit HeldRoundoff(Equations& s) : equations(s) { equations.hold_force_roundoff(true); }
    ~HeldRoundoff() { equations.hold_force_roundoff(false); }
    HeldRoundoff(const HeldRoundoff&) = delete;
    HeldRoundoff& operator=(const HeldRoundoff&) = delete;
  } held(equations);
  for (int i = 0;; ++i) {
    if (!std::isfinite(norm)) {
      report.message = nonfinite_residual_message(equations, report.residual_norms);
      return report;
    }
    const double first = report.residual_norms.front();
    const double previous = i > 0 ? report.residual_norms[report.residual_norms.size() - 2] : first;
    const double reference = s.criterion == Criterion::initial_ratio ? first : previous;
    const bool below_ratio = i > 0 ? norm <= s.tolerance * reference : norm == 0.0;
    const double floor = s.roundoff_floor * equations.force_magnitude();
    if (below_ratio || norm <= floor) break;
    if (i == s.max_iterations) {
      report.message = "Newton did not converge in " + std::to_string(s.max_iterations) +
                       " iterations (||R||: " + residual_history(report.residual_norms) + ")";
      return report;
    }
    if (!have_tangent) residual(true);  // the prediction missed: the matrix at this iterate
    if (!equations.factorize_and_solve(r, correction)) {  // J Δ = R
      report.message = "the effective matrix is singular (||R||: " + residual_history(report.residual_norms) + ")";
      return report;
    }
    ++report.iterations;
    double length = 1.0;
    move(1.0);
    // The next ratio test's threshold (successive_ratio: against this ||R||).
    const double threshold = std::max(s.tolerance * (s.criterion == Criterion::initial_ratio ? first : norm), floor);
    have_tangent = !(i > 0 && predicts_convergence(previous, norm, threshold));
    double trial = residual(have_tangent);
    if (!(trial < 0.5 * norm) && std::isfinite(trial) && std::min(trial, norm) <= s.plateau_factor * equations.force_roundoff()) {
      if (!(trial < norm)) {
        move(-1.0);  // keep the better iterate (and its residual in the caller's vector)
        residual(false);
      }
      report.residual_norms.push_back(std::min(trial, norm));
      report.message = "stopped at the round-off of the residual";
      break;
    }
    for (int cut = 0; s.line_search && cut < s.max_line_search_cuts && !(trial < norm); ++cut) {
      const double back = 0.5 * length;  // retreat by half the current length
      move(-back);
      length -= back;
      ++report.line_search_cuts;
      trial = residual(true);
      have_tangent = true;
    }
    norm = trial;
    report.residual_norms.push_back(norm);
  }
  report.converged = true;
  return report;
}

}  // namespace strand::alpha_family
