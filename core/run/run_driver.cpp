#include "core/run/run_driver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <cstdio>

#include "core/api/error.hpp"
#include "core/run/interrupt.hpp"
#include "core/run/step_control.hpp"

namespace strand {

namespace {

double system_quantity(ProbeSpec::SystemQuantity quantity, System& system, const State& s) {
  using Q = ProbeSpec::SystemQuantity;
  switch (quantity) {
    case Q::kinetic_energy: return system.kinetic_energy(s.t, s.v);
    case Q::strain_energy: return system.strain_energy(s.t, s.d);
    case Q::total_energy: return system.kinetic_energy(s.t, s.v) + system.strain_energy(s.t, s.d);
    case Q::linear_momentum_x: return system.momenta(s.t, s.d, s.v).linear.x();
    case Q::linear_momentum_y: return system.momenta(s.t, s.d, s.v).linear.y();
    case Q::angular_momentum: return system.momenta(s.t, s.d, s.v).angular;
  }
  return 0.0;
}

}  // namespace

std::vector<double> sample_probes(const Scenario& scenario, System& system, const State& state) {
  std::vector<double> row;
  row.reserve(scenario.output.probes.size() + 1);
  row.push_back(state.t);
  system.set_time(state.t);
  std::vector<std::vector<double>> signals(scenario.model.forces.size());
  for (const auto& probe : scenario.output.probes) {
    if (probe.kind == ProbeSpec::Kind::signal) {
      auto& values = signals[probe.force];
      if (values.empty()) {
        values.resize(scenario.model.forces[probe.force].controller->signal_names().size());
        system.signals(probe.force, state.t, state.d, state.v, values);
      }
      row.push_back(values[probe.signal]);
      continue;
    }
    if (probe.kind == ProbeSpec::Kind::system) {
      row.push_back(system_quantity(probe.system, system, state));
      continue;
    }
    const int derivative = static_cast<int>(probe.quantity);  // displacement 0, velocity 1, acceleration 2
    const Vector& source = derivative == 0 ? state.d : derivative == 1 ? state.v : state.a;
    row.push_back(system.dof_value(source, probe.dof, derivative));
  }
  return row;
}

bool RunReport::checks_passed() const {
  for (const auto& c : checks)
    if (!c.passed) return false;
  return true;
}

namespace {

std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

// Puts a saved loop state back into the model (after Integrator::start has sized its work
// vectors): integrator, controllers, linear solver. The driver's own variables are the caller's.
void restore_model(Scenario& scenario, System& system, const LoopState& saved) {
  const auto n = static_cast<Eigen::Index>(system.size());
  if (saved.state.d.size() != n || saved.state.v.size() != n || saved.state.a.size() != n)
    throw Error("the saved state has " + std::to_string(saved.state.d.size()) + " equations, the model " +
                std::to_string(n));
  scenario.integrator->restore_state(saved.integrator);
  system.restore_controller_states(saved.controllers);
  system.restore_solver_state(saved.solver);
}

}  // namespace

RunReport run_time_loop(Scenario& scenario, System& system, const ProbeSink& sink, const StepObserver& observer) {
  LoopOptions options;
  options.sink = sink;
  options.observer = observer;
  return run_time_loop(scenario, system, options);
}

RunReport run_time_loop(Scenario& scenario, System& system, const LoopOptions& options) {
  using clock = std::chrono::steady_clock;
  const auto started = clock::now();
  const RunSettings& run = scenario.run;
  RunReport report;
  CheckTracker checks(scenario.checks);
  const ProbeSink record = [&](const std::vector<double>& row) {
    checks.observe(row);
    options.sink(row);
  };
  State state = system.initial_state();
  // On a restart too: start() sizes the integrator's work vectors (and factors the mass
  // matrix) as in the run that wrote the checkpoint; the saved state then replaces its result.
  StepReport first = scenario.integrator->start(system, state);
  if (!first.converged) {
    report.message = "at t = 0: " + first.message;
    return report;
  }

  // Times are n·dt from the last grid point, so that uniform steps do not drift.
  const double end = run.t_end;
  double dt = run.dt;
  int good_since_cut = 0;
  int since_record = 0;
  bool recorded_last = true;
  if (const LoopState* saved = options.resume) {
    try {
      restore_model(scenario, system, *saved);
      checks.restore_state(saved->checks);
    } catch (const std::exception& e) {
      throw Error(options.resume_name + ": the checkpoint does not fit the model: " + e.what());
    }
    state = saved->state;
    dt = saved->dt;
    good_since_cut = saved->good_since_cut;
    since_record = saved->since_record;
    recorded_last = saved->recorded_last;
    report = saved->report;  // the tangent check's result too (it is made once, at t = 0)
  } else {
    record(sample_probes(scenario, system, state));
    if (options.observer) options.observer(report, state);  // the initial state (steps = 0)
    if (run.check_tangents) {
      report.tangent_check = check_tangents(system, state, run.tangent_tolerance);
      if (!report.tangent_check->passed())
        report.message = "run.check_tangents: a tangent differs from its finite difference: " +
                         report.tangent_check->describe();
    }
  }
  // Returns false (the run stops, its results kept) when the checkpoint cannot be written.
  const auto checkpoint = [&] {
    LoopState s{state, dt, good_since_cut, since_record, recorded_last, report, checks.save_state(),
                scenario.integrator->save_state(), system.save_controller_states(), system.save_solver_state()};
    try {
      options.checkpoint(s);
    } catch (const Error& e) {
      report.message = "at t = " + std::to_string(state.t) + ", step " + std::to_string(report.steps) +
                       ": cannot write the checkpoint: " + e.what();
      return false;
    }
    return true;
  };
  // run.step_control: the state before each step, for the error estimate and a rejection.
  ErrorControlSettings control;
  if (run.step_control) {
    control.relative_tolerance = run.step_control->relative_tolerance;
    control.absolute_tolerance = run.step_control->absolute_tolerance;
  }
  State before;
  Vector error_work;
  while (report.message.empty() && end - state.t > 1e-12 * end) {
    if (interrupt_requested()) {
      if (options.checkpoint && !checkpoint()) break;
      report.interrupted = true;
      report.message = "interrupted at t = " + std::to_string(state.t) + " after " + std::to_string(report.steps) + " steps";
      break;
    }
    double h = std::min(dt, end - state.t);
    if (end - (state.t + h) < 1e-9 * h) h = end - state.t;
    if (run.step_control) before = state;
    StepReport step = scenario.integrator->step(system, state, h);
    report.last_residuals = step.residual_norms;
    report.newton_iterations += step.iterations;
    report.line_search_cuts += step.line_search_cuts;
    if (!step.converged) {
      const std::string where = "at t = " + std::to_string(state.t) + ", step " + std::to_string(report.steps + 1) +
                                " (dt = " + std::to_string(h) + "): " + step.message;
      if (run.fixed_step) {
        report.message = where + "; run.fixed_step is true, so the step is not cut";
        break;
      }
      const double next = h / 2.0;
      if (next < run.dt_min) {
        report.message = where + "; the step cannot be cut below dt_min = " + std::to_string(run.dt_min);
        break;
      }
      report.cuts.push_back({state.t, h, next, step.message});
      dt = next;
      good_since_cut = 0;
      continue;
    }
    if (!state.d.allFinite() || !state.v.allFinite() || !state.a.allFinite()) {
      // Whatever the integrator's own checks, never accept a state with NaN or infinity.
      report.message = "at t = " + std::to_string(state.t) + ", step " + std::to_string(report.steps + 1) +
                       ": the integrator returned a state with NaN or infinity";
      break;
    }
    if (run.step_control) {
      // Too large a local error: the step is redone from the state before with the smaller
      // step (hht and generalized_alpha recognise that state); at dt_min it is accepted.
      const double eta = scaled_local_error(before, state, h, control, error_work);
      const double next = std::clamp(next_step_size(h, eta, control), run.dt_min, run.dt);
      if (eta > 1.0 && h > run.dt_min) {
        std::swap(state, before);
        report.cuts.push_back({state.t, h, next, "local error η = " + short_number(eta) + " > 1"});
        ++report.error_rejections;
        dt = next;
        continue;
      }
      dt = next;
    }
    ++report.steps;
    report.max_iterations_in_a_step = std::max(report.max_iterations_in_a_step, step.iterations);
    system.accept_step(state.t, state.d, state.v, h);
    if (!run.step_control && dt < run.dt && ++good_since_cut >= run.grow_after) {
      dt = std::min(run.dt, 2.0 * dt);
      good_since_cut = 0;
    }
    recorded_last = false;
    if (++since_record >= scenario.output.every) {
      record(sample_probes(scenario, system, state));
      since_record = 0;
      recorded_last = true;
    }
    if (options.observer) options.observer(report, state);
    if (options.checkpoint && options.checkpoint_every > 0 && report.steps % options.checkpoint_every == 0 &&
        !checkpoint())
      break;
  }
  if (!recorded_last) record(sample_probes(scenario, system, state));
  report.checks = checks.results();
  report.t_reached = state.t;
  report.completed = report.message.empty();
  report.stepping_seconds = std::chrono::duration<double>(clock::now() - started).count();
  return report;
}

}  // namespace strand
