#include "backward_euler.hpp"

#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace example {

namespace {

/// "||R||: 1.2e+00, 3.4e-05" for failure messages.
std::string residual_history(const std::vector<double>& norms) {
  std::ostringstream s;
  s.precision(2);
  s << std::scientific << "||R||:";
  for (std::size_t i = 0; i < norms.size(); ++i) s << (i ? ", " : " ") << norms[i];
  return s.str();
}

}  // namespace

BackwardEuler::BackwardEuler(const BackwardEulerSettings& settings) : settings_(settings) {
  if (!(settings.tolerance > 0.0 && settings.tolerance < 1.0))
    throw std::invalid_argument("backward_euler: tolerance must be in (0, 1)");
  if (settings.max_iterations < 1) throw std::invalid_argument("backward_euler: max_iterations must be >= 1");
  if (!(settings.roundoff_floor >= 0.0)) throw std::invalid_argument("backward_euler: roundoff_floor must be >= 0");
}

strand::StepReport BackwardEuler::start(strand::Equations& equations, strand::State& state) {
  const int n = equations.size();
  for (strand::Vector* w : {&d_, &v_, &a_, &r_, &da_}) w->setZero(n);
  return strand::initial_acceleration(equations, state, r_);  // M a0 = F − P at t0
}

strand::StepReport BackwardEuler::step(strand::Equations& equations, strand::State& state, double dt) {
  const double t1 = state.t + dt;
  const strand::MatrixCoefficients coefficients{1.0, dt, dt * dt};
  // Predictor a1 = a0; d1 and v1 follow from the scheme. The iterate lives in d_, v_, a_ so
  // that a failed step leaves the state as it was.
  a_ = state.a;
  v_ = state.v + dt * a_;
  d_ = state.d + dt * v_;

  strand::StepReport report;
  for (int i = 0;; ++i) {
    // R = F − P − M a at the iterate, and the Newton matrix J for factorize_and_solve. (The
    // tangent of the last evaluation, which only confirms convergence, goes unused; the
    // built-in schemes skip it where they expect the step to end.)
    equations.evaluate(t1, d_, v_, r_, &coefficients, &a_);
    if (!equations.refusal().empty()) {  // an element cannot evaluate this state: the step fails
      report.message = std::string(equations.refusal());
      return report;
    }
    const double norm = r_.norm();
    report.residual_norms.push_back(norm);
    if (!std::isfinite(norm)) {
      report.message = "the residual became NaN or infinite (" + residual_history(report.residual_norms) + ")";
      return report;
    }
    const bool below_ratio = i > 0 ? norm <= settings_.tolerance * report.residual_norms.front() : norm == 0.0;
    if (below_ratio || norm <= settings_.roundoff_floor * equations.force_magnitude()) break;
    if (i == settings_.max_iterations) {
      report.message = "Newton did not converge in " + std::to_string(i) + " iterations (" +
                       residual_history(report.residual_norms) + ")";
      return report;
    }
    if (!equations.factorize_and_solve(r_, da_)) {  // J Δa = R
      report.message = "the Newton matrix is singular (" + residual_history(report.residual_norms) + ")";
      return report;
    }
    ++report.iterations;
    a_ += da_;
    v_ += dt * da_;
    d_ += (dt * dt) * da_;
  }
  report.converged = true;
  state.t = t1;
  state.d.swap(d_);  // the iterate becomes the state; the old vectors are the next step's work space
  state.v.swap(v_);
  state.a.swap(a_);
  return report;
}

strand::IntegratorType backward_euler_type() {
  strand::IntegratorType type;
  type.name = "backward_euler";
  type.doc = "backward Euler with Newton on the accelerations: first order, strongly dissipative "
             "(amplitude factor 1/sqrt(1 + (omega dt)^2) a step)";
  type.schema.real("tolerance", "Newton converged when ||R|| <= tolerance · ||R|| of the predictor")
      .defaults_to(1e-10).positive().below(1.0);
  type.schema.integer("max_iterations", "Newton iterations per step before the step fails").defaults_to(20L).at_least(1);
  type.schema.real("roundoff_floor", "also converged when ||R|| <= roundoff_floor · the size of the forces")
      .defaults_to(1e-13).non_negative();
  type.make = [](const strand::Params& p) -> std::unique_ptr<strand::Integrator> {
    return std::make_unique<BackwardEuler>(BackwardEulerSettings{
        p.real("tolerance"), static_cast<int>(p.integer("max_iterations")), p.real("roundoff_floor")});
  };
  return type;
}

}  // namespace example
