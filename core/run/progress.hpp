#pragma once
// Progress of a run, for a person (one line on a terminal, redrawn in place) or a program
// (one JSON object per line): simulated time, steps, Newton iterations, rate, time left.
// Fed by the run's StepObserver; updates are throttled (at most ten a second).
#include <functional>
#include <nlohmann/json.hpp>
#include <ostream>

#include "core/run/run_driver.hpp"

namespace strand {

class ProgressReporter {
 public:
  enum class Style { terminal_line, json_lines };
  /// Seconds on a steady clock; replaceable for tests.
  using Clock = std::function<double()>;

  ProgressReporter(Style style, std::ostream& out, double t_end, Clock clock = {});
  /// After each accepted step (and for the initial state): prints when the last update is at
  /// least min_interval old.
  void on_step(const RunReport& so_far, double t);
  /// Once, after the run: a last update (JSON: event "end" with the status); the terminal
  /// line is cleared.
  void finish(const RunReport& report);

  /// The values of one update (JSON event "progress").
  nlohmann::json snapshot(const RunReport& so_far, double t, double now) const;
  /// The terminal line of a snapshot.
  static std::string line_of(const nlohmann::json& snapshot);

  static constexpr double min_interval = 0.1;  ///< seconds between updates

 private:
  void emit(const nlohmann::json& snapshot);

  Style style_;
  std::ostream& out_;
  double t_end_;
  Clock clock_;
  double started_;
  double last_update_ = -1e300;
  bool line_shown_ = false;
};

}  // namespace strand
