#pragma once
// The time loop: steps the integrator from 0 to t_end, cutting the step when Newton fails
// and growing it back (or stopping, with run.fixed_step), or with run.step_control choosing
// each step from the local error estimate (core/run/step_control.hpp); records probes, and
// reports what happened. With run.check_tangents the tangents are checked first
// (core/run/tangent_check.hpp).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/scenario/checks.hpp"
#include "core/scenario/scenario.hpp"
#include "core/assembly/system.hpp"
#include "core/run/tangent_check.hpp"

namespace strand {

/// A step not taken: Newton failed, or (run.step_control) its local error was too large.
struct StepCut {
  double t = 0.0;        ///< time the failed step started from
  double dt_failed = 0.0;
  double dt_next = 0.0;
  std::string reason;    ///< Newton's message, or "local error η = ... > 1"
};

struct RunReport {
  bool completed = false;
  bool interrupted = false;  ///< stopped by Ctrl-C / SIGTERM (results so far kept)
  std::string message;  ///< why it stopped early (empty when completed)
  int steps = 0;
  int newton_iterations = 0;
  int line_search_cuts = 0;
  int max_iterations_in_a_step = 0;
  double t_reached = 0.0;
  double stepping_seconds = 0.0;  ///< wall time of the time loop alone
  std::vector<StepCut> cuts;     ///< Newton failures and error rejections, in order
  int error_rejections = 0;      ///< of the cuts, steps rejected by run.step_control
  std::optional<TangentCheckReport> tangent_check;  ///< run.check_tangents' result
  std::vector<double> last_residuals;  ///< residual history of the last attempted step
  std::vector<CheckResult> checks;     ///< the scenario's checks on the recorded probes
  bool checks_passed() const;
};

/// Receives one row per recorded state: t then each probe's value.
using ProbeSink = std::function<void(const std::vector<double>& row)>;
/// Called with the initial state (so_far.steps = 0) and after every accepted step (progress,
/// frame output); may be empty.
using StepObserver = std::function<void(const RunReport& so_far, const State& state)>;

/// Values of every probe at a state (signals evaluated at that state).
std::vector<double> sample_probes(const Scenario& scenario, System& system, const State& state);

/// The time loop between two accepted steps: with it a run continues exactly as it would
/// have without stopping (core/run/checkpoint.hpp writes it to a file).
struct LoopState {
  State state;
  double dt = 0.0;             ///< the step size to try next (less than run.dt after a cut, or as step control chose)
  int good_since_cut = 0;      ///< accepted steps since the last cut or growth
  int since_record = 0;        ///< accepted steps since the last recorded row
  bool recorded_last = true;   ///< whether the state is the last recorded row
  RunReport report;            ///< steps, iterations, cuts, last residuals so far
  std::vector<double> checks;  ///< CheckTracker::save_state()
  // What the model keeps between steps besides the State:
  std::vector<double> integrator;                ///< Integrator::save_state()
  std::vector<std::vector<double>> controllers;  ///< System::save_controller_states()
  std::vector<double> solver;                    ///< System::save_solver_state()
};

/// Called with the loop's state after an accepted step (once the sink and observer have
/// seen it), or when interrupted, before the last row. A strand::Error it throws stops the
/// run as failed (RunReport::message), with the results so far kept.
using CheckpointSink = std::function<void(const LoopState& state)>;

struct LoopOptions {
  ProbeSink sink;
  StepObserver observer;              ///< may be empty
  CheckpointSink checkpoint;          ///< may be empty
  int checkpoint_every = 0;           ///< accepted steps between checkpoints (0: none)
  const LoopState* resume = nullptr;  ///< continue from this state instead of t = 0
  std::string resume_name;            ///< where it came from, for messages
};

/// Runs the scenario's time loop.
RunReport run_time_loop(Scenario& scenario, System& system, const LoopOptions& options);
RunReport run_time_loop(Scenario& scenario, System& system, const ProbeSink& sink,
                        const StepObserver& observer = {});

}  // namespace strand
