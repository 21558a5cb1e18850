#pragma once
// Time integrators advance the state by one step, asking the equations (core/api/equations.hpp)
// for forces and the combined Newton matrix with their own coefficients: they never see an
// element.
#include <span>
#include <string>
#include <vector>

#include "core/api/equations.hpp"
#include "core/api/error.hpp"
#include "core/api/types.hpp"

namespace strand {

/// Outcome of one step. Expected numerical failure is a status, not an exception.
struct StepReport {
  bool converged = false;
  int iterations = 0;                   ///< Newton iterations (linear solves)
  std::vector<double> residual_norms;   ///< ||R|| at each iteration, the first being the predictor's
  std::string message;                  ///< why it failed, when it did
  int line_search_cuts = 0;             ///< step-length reductions taken inside Newton
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  /// Makes the state consistent before the first step (initial acceleration from M a = F − P).
  virtual StepReport start(Equations& equations, State& state) = 0;
  /// Advances state from t to t + dt. On failure the state is left unchanged.
  virtual StepReport step(Equations& equations, State& state, double dt) = 0;
  /// What the integrator keeps from one step to the next that changes the next step's numbers
  /// (HHT's (F − P)_n, generalized-α's auxiliary acceleration), for checkpoints; empty when
  /// every step starts from the State alone.
  virtual std::vector<double> save_state() const { return {}; }
  /// Inverse of save_state, called after start() (which sized the work vectors). Throws
  /// strand::Error when the data do not fit this integrator.
  virtual void restore_state(std::span<const double> state) {
    if (!state.empty())
      throw Error("the integrator keeps no state between steps, but " + std::to_string(state.size()) +
                  " values were given to restore");
  }
};

/// The consistent initial acceleration M a = F(t, d, v) − P(d, v) of state (what start() of a
/// second-order scheme does); force is the caller's work vector and holds F − P after. The
/// report is converged, or says why the acceleration could not be found.
inline StepReport initial_acceleration(Equations& equations, State& state, Vector& force) {
  StepReport report;
  equations.evaluate(state.t, state.d, state.v, force);
  if (!force.allFinite()) {
    report.message = "the initial forces are not finite (NaN or infinity)";
    return report;
  }
  if (!equations.solve_mass(force, state.a)) {
    report.message = "the mass matrix is singular: every free DOF needs mass for the initial acceleration";
    return report;
  }
  report.converged = true;
  return report;
}

}  // namespace strand
