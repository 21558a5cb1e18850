#pragma once
// Time integrators advance the state by one step, asking the System for forces and the
// combined Newton matrix with their own coefficients: they never see an element.
#include <span>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/types.hpp"

namespace strand {

class System;

/// The state in equation space (fixed DOFs eliminated).
struct State {
  double t = 0.0;
  Vector d, v, a;
};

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
  virtual StepReport start(System& system, State& state) = 0;
  /// Advances state from t to t + dt. On failure the state is left unchanged.
  virtual StepReport step(System& system, State& state, double dt) = 0;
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

}  // namespace strand
