#include "integrators/energy_momentum/energy_momentum.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "integrators/common/newton_on_accelerations.hpp"

namespace strand::energy_momentum {

StepReport EnergyMomentumIntegrator::start(Equations& equations, State& state) {
  equations.require_conserving_elements("the energy_momentum integrator");
  for (Vector* w : {&d_, &f_, &r_, &dd_, &dq_, &w_}) w->setZero(equations.size());
  return initial_acceleration(equations, state, f_);  // M a0 = F(t0, d0, v0) − P(d0, v0)
}

// With v1 = 2 Δq/Δt − v0, the inertia M (v1 − v0)/Δt = (2/Δt²) M (Δq − Δt v0).
double EnergyMomentumIntegrator::residual(Equations& equations, const State& start, double dt,
                                          const MatrixCoefficients* coefficients) {
  equations.evaluate_algorithmic(start.t, start.t + dt, start.d, d_, f_, coefficients);
  equations.algorithmic_increment(start.d, d_, dq_);
  w_ = (2.0 / (dt * dt)) * (dq_ - dt * start.v);
  r_ = f_;
  equations.subtract_mass_times(w_, r_);
  return r_.norm();
}

StepReport EnergyMomentumIntegrator::step(Equations& equations, State& state, double dt) {
  StepReport report;
  report.residual_norms.reserve(static_cast<std::size_t>(s_.max_iterations) + 2);
  // J = −∂R/∂d1 = (2/Δt²) M ∂Δq/∂d1 + ∂P_alg/∂d1 − ½ ∂F/∂d − (1/Δt) ∂F/∂v
  const MatrixCoefficients coefficients{2.0 / (dt * dt), 1.0 / dt, 1.0};

  // The size of the coordinates, for telling a round-off correction: max |X| over the nodes + |d|.
  double scale = 1.0 + state.d.lpNorm<Eigen::Infinity>();
  scale = std::max(scale, equations.reference_extent());

  // Predictor: the Taylor step with the last acceleration.
  d_ = state.d + dt * state.v + (0.5 * dt * dt) * state.a;
  double norm = residual(equations, state, dt, &coefficients);
  const double first = norm;
  report.residual_norms.push_back(norm);
  for (int i = 0;; ++i) {
    if (!std::isfinite(norm)) {
      report.message = "the residual became NaN or infinite (history: " + alpha_family::residual_history(report.residual_norms) + ")";
      return report;
    }
    const double previous = i > 0 ? report.residual_norms[report.residual_norms.size() - 2] : first;
    const double reference = s_.criterion == Criterion::initial_ratio ? first : previous;
    const bool below_ratio = i > 0 ? norm <= s_.tolerance * reference : norm == 0.0;
    if (below_ratio || norm <= s_.roundoff_floor * equations.force_magnitude()) break;
    if (i == s_.max_iterations) {
      report.message = "Newton did not converge in " + std::to_string(s_.max_iterations) +
                       " iterations (||R||: " + alpha_family::residual_history(report.residual_norms) + ")";
      return report;
    }
    if (!equations.factorize()) {
      report.message = "the effective matrix is singular (||R||: " + alpha_family::residual_history(report.residual_norms) + ")";
      return report;
    }
    equations.solve(r_, dd_);  // J Δd1 = R
    ++report.iterations;
    // d1 ← d1 + λ Δd1, λ halved while ||R|| does not decrease.
    double length = 1.0;
    d_ += dd_;
    double trial = residual(equations, state, dt, &coefficients);
    if (!(trial < 0.5 * norm) && dd_.lpNorm<Eigen::Infinity>() <= 1e-12 * scale) {
      // Round-off plateau: a full update below 1e-12 of the coordinates that does not even halve
      // ||R|| shows that ||R|| is the round-off of the internal forces (≈ ε·EA: strains are
      // measured from 1); near rest that can exceed tol·||R(0)||. Keep the better iterate.
      if (!(trial < norm)) d_ -= dd_;
      report.residual_norms.push_back(std::min(trial, norm));
      report.message = "stopped at the round-off of the residual";
      break;
    }
    for (int cut = 0; s_.line_search && cut < s_.max_line_search_cuts && !(trial < norm); ++cut) {
      const double back = 0.5 * length;
      d_ -= back * dd_;
      length -= back;
      ++report.line_search_cuts;
      trial = residual(equations, state, dt, &coefficients);
    }
    norm = trial;
    report.residual_norms.push_back(norm);
  }
  // v1 = 2 Δq/Δt − v0; the recorded acceleration is the step's mean (v1 − v0)/Δt.
  equations.algorithmic_increment(state.d, d_, dq_);
  w_ = (2.0 / dt) * dq_ - state.v;  // v1
  state.a = (w_ - state.v) / dt;
  state.v = w_;
  state.d = d_;
  state.t += dt;
  report.converged = true;
  return report;
}

}  // namespace strand::energy_momentum
