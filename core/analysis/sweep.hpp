#pragma once
// Parameter sweeps: a scenario run (a time simulation, or the stability analysis alone) at
// every point of a grid of --set values, each point independent, on a pool of threads.
// Every point builds its own Scenario and System from the scenario text and its overrides;
// the Registry (plugins loaded before the sweep starts) is shared and only read, except
// that a scenario with a `plugins:` block loads into it, so such builds are serialized.
//
// Results are one CSV row per point (sweep.csv), written as points finish; numbers are the
// shortest text that reads back to the same double, so a row is the same whichever thread,
// process or machine computed it. Besides the stability verdict and the run's counts, a row
// holds what the scenario's sweep: block names (docs/scenario-format.md, "sweep"): the last
// value of each `final` probe, and the peaks of the `peak` probe.
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/plugin/registry.hpp"
#include "core/scenario/scenario.hpp"
#include "core/scenario/scenario_document.hpp"

namespace strand {

/// One grid axis, KEY=START:STOP:COUNT: COUNT evenly spaced values from START to STOP.
struct GridAxis {
  std::string key;  ///< any --set key, e.g. controllers.slew.alpha1
  double start = 0.0;
  double stop = 0.0;
  int count = 1;
  /// Value i: START + i (STOP − START)/(COUNT − 1) rounded to 12 significant digits;
  /// exactly STOP for the last.
  double value(int i) const;
};

/// Parses KEY=START:STOP:COUNT (COUNT ≥ 1; COUNT = 1 needs START = STOP). Throws strand::Error.
GridAxis parse_grid_axis(const std::string& text);

/// The shortest decimal text that reads back to x ("0.2", "1e-08", "nan").
std::string shortest_text(double x);

/// What a sweep computes. Two sweeps with equal definitions compute equal rows.
struct SweepDefinition {
  std::string file;                    ///< scenario file (names, relative plugin paths)
  std::string text;                    ///< its contents, read once
  std::vector<std::string> overrides;  ///< --set applied to every point, before the grid's
  std::vector<GridAxis> axes;          ///< the first axis varies slowest
  bool stability_only = false;         ///< no time simulation: the stability analysis alone
  // The peak probe P (sweep.peak) and its guards; without a peak probe nothing is watched.
  std::optional<double> after;         ///< max |P| after this time (default: the maneuver's T)
  std::optional<double> blowup;        ///< stop a run when |P| exceeds this (default: see below)
  /// After `after`, stop a run whose |P| exceeds this times its largest |P| up to `after`
  /// (the maneuver's own deflection): a vibration left by the maneuver that outgrows the
  /// maneuver grows. 0: off.
  double growth_bound = 1.5;
  std::string cutoff;                  ///< frequency cut-off text (parse_frequency_cutoff)

  int point_count() const;
  /// The scenario's sweep: block (text and overrides): what each row reports. Throws the
  /// located strand::Error of a bad block.
  SweepReport report() const;
  /// The grid values of point `index` (0 ≤ index < point_count()), one per axis.
  std::vector<double> point_values(int index) const;
  /// The --set assignments of point `index` after the overrides: KEY=VALUE per axis.
  std::vector<std::string> grid_overrides(int index) const;
  /// The definition as JSON (sweep.json; --resume requires it unchanged). The text itself is
  /// not stored, only the file name.
  nlohmann::json to_json() const;
};

/// What one point gave. Optional values are empty when not computed or not available.
struct SweepPointResult {
  int index = 0;
  std::vector<double> values;
  bool failed = false;
  bool interrupted = false;  ///< stopped by Ctrl-C: not a result, the point is to be redone
  std::string reason;        ///< why it failed
  // The stability analysis about the maneuver's final rest state.
  std::optional<bool> stable, stable_below_cutoff;
  std::optional<double> largest_real_part, largest_real_part_below_cutoff;
  // The time simulation. `reported` holds the sweep: block's columns (reported_columns):
  //  * the last value of each `final` probe, then for the `peak` probe P:
  //  * max_abs_P: max |P| over the run; max_abs_P_after: max |P| for t > after;
  //  * P_growth: max |P| over the late half of (after, t_end] / max |P| over the early half,
  //    > 1 when the vibration left after the maneuver grows.
  std::vector<std::optional<double>> reported;
  std::optional<int> steps, newton_iterations, step_cuts;
  std::optional<double> t_reached;
};

/// The scenario document of each point, for one thread: the text is parsed once and each
/// point gets a deep copy (yaml-cpp's Clone, 7 times faster than parsing; parsing was a
/// fifth of the time of a stability point) with the grid's values set. Copies have no line
/// numbers; located = true parses afresh instead, for messages.
class SweepDocuments {
 public:
  explicit SweepDocuments(const SweepDefinition& definition);
  ScenarioDocument document(int index, bool located = false);

 private:
  const SweepDefinition& definition_;
  std::optional<ScenarioDocument> base_;  ///< the text with the definition's overrides
};

/// Computes the points of one definition. The registry must hold the plugins already
/// (load_default_plugins); it must outlive the evaluator.
class SweepEvaluator {
 public:
  SweepEvaluator(SweepDefinition definition, Registry& registry);
  const SweepDefinition& definition() const { return definition_; }
  /// Never throws for a failing point: the failure is in the result. Safe to call from
  /// several threads at once, each with its own documents.
  SweepPointResult evaluate(int index, SweepDocuments& documents) const;
  SweepPointResult evaluate(int index) const;
  /// Builds point 0 (no run) so that a bad key or value fails before the sweep starts;
  /// throws the located strand::Error.
  void check_definition() const;

 private:
  /// The point's scenario; an error is thrown again from a parsed document (line numbers).
  Scenario build(SweepDocuments& documents, int index) const;

  SweepDefinition definition_;
  SweepReport report_;  ///< definition_.report()
  Registry& registry_;
  bool builds_load_plugins_ = false;  ///< the scenario has a plugins: block
  mutable std::mutex build_mutex_;
};

/// Evaluates the given points on `jobs` threads; on_result is called (one call at a time)
/// as each point finishes, in any order. Stops taking new points once interrupt_requested();
/// interrupted points are not reported. Returns false when interrupted.
bool evaluate_points(const SweepEvaluator& evaluator, const std::vector<int>& indices, int jobs,
                     const std::function<void(const SweepPointResult&)>& on_result);

/// The columns a sweep: block adds: its `final` probes' names, then max_abs_P,
/// max_abs_P_after and P_growth for its `peak` probe P.
std::vector<std::string> reported_columns(const SweepReport& report);

/// sweep.csv: the header and one line per point. Throws strand::Error when two columns
/// would have the same name (a probe named like one of the sweep's own columns).
std::vector<std::string> sweep_csv_columns(const SweepDefinition& definition);
std::string sweep_csv_header(const SweepDefinition& definition);
/// One row, without the newline. The reason is the last column (commas replaced by ';').
std::string sweep_csv_row(const SweepPointResult& result);

/// The complete rows of an existing sweep.csv by point index (an unterminated last line,
/// left by a killed sweep, is dropped). Throws strand::Error when the header differs from
/// `header` or a row's grid values are not those of its index.
std::vector<std::pair<int, std::string>> read_sweep_csv(const std::string& path, const SweepDefinition& definition);

}  // namespace strand
