#include "core/analysis/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>
#include <type_traits>

#include "core/api/error.hpp"
#include "core/run/interrupt.hpp"
#include "core/run/run_driver.hpp"
#include "core/scenario/scenario.hpp"
#include "core/scenario/sweep_settings.hpp"
#include "core/analysis/stability.hpp"
#include "core/assembly/system.hpp"

namespace strand {

namespace {

double parse_number(const std::string& text, const std::string& what, const std::string& whole) {
  double x = 0.0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), x);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(x))
    throw Error("--grid " + whole + ": " + what + " '" + text + "' is not a number");
  return x;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream s(text);
  for (std::string part; std::getline(s, part, separator);) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

/// Thrown from the probe sink to stop a run whose |P| left a bound; `reason` says which.
struct BlowUp {
  std::string reason;
};

/// The diagonal of the box around the reference nodes (the beam's length L).
double model_extent(const Model& model) {
  if (model.nodes.empty()) return 0.0;
  Eigen::Vector2d lo = model.nodes.front().position, hi = lo;
  for (const Node& n : model.nodes) {
    lo = lo.cwiseMin(n.position);
    hi = hi.cwiseMax(n.position);
  }
  return (hi - lo).norm();
}

std::optional<std::size_t> probe_named(const Scenario& scenario, const std::string& name) {
  for (std::size_t i = 0; i < scenario.output.probes.size(); ++i)
    if (scenario.output.probes[i].name == name) return i;
  return std::nullopt;
}

std::string format_number(double x) {
  std::ostringstream o;
  o.precision(6);
  o << x;
  return o.str();
}

/// Records what the sweep reads from a run: the `final` probes and |P| of the peak probe P at
/// every step. After T, the interval (T, t_end] is halved: the ratio of the largest |P| in the
/// late half to that in the early half says whether the vibration left after the maneuver
/// grows (> 1) or decays.
struct RunTracker {
  std::vector<std::size_t> final_columns;  // positions in a recorded row, one per final probe
  std::vector<double> finals;              // their last values
  std::optional<std::size_t> peak_column;
  std::string peak;  // P's name, for messages
  double after = std::numeric_limits<double>::infinity();
  double halfway = std::numeric_limits<double>::infinity();
  double blowup = std::numeric_limits<double>::infinity();
  double growth_bound = 0.0;  // × max |P| up to `after`, for t > after (0: off)
  double max_abs = 0.0, t = 0.0;
  double max_before = 0.0;  // max |P| for t <= after
  std::optional<double> early, late;  // max |P| in (T, halfway] and (halfway, t_end]

  void observe(const std::vector<double>& row) {
    t = row[0];
    for (std::size_t k = 0; k < final_columns.size(); ++k) finals[k] = row[final_columns[k]];
    if (!peak_column) return;
    const double abs_value = std::abs(row[*peak_column]);
    const auto abs_name = [&] { return "|" + peak + "|"; };  // for messages only: no string per step
    if (!(abs_value <= blowup))  // NaN too
      throw BlowUp{abs_name() + " = " + format_number(abs_value) + " passed the blow-up bound " + format_number(blowup) +
                   " at t = " + format_number(t)};
    max_abs = std::max(max_abs, abs_value);
    if (t <= after) {
      max_before = max_abs;
      return;
    }
    if (growth_bound > 0.0 && max_before > 0.0 && abs_value > growth_bound * max_before)
      throw BlowUp{abs_name() + " = " + format_number(abs_value) + " passed " + format_number(growth_bound) +
                   " x the largest " + abs_name() + " up to T = " + format_number(after) + " (" +
                   format_number(max_before) + ") at t = " + format_number(t) +
                   ": the vibration after the maneuver grows"};
    std::optional<double>& half = t <= halfway ? early : late;
    half = std::max(half.value_or(0.0), abs_value);
  }
};

/// Keeps only the probes the sweep reads (the sweep: block's), recorded at every step, and no
/// checks: output settings, not numerics.
void track_only_reported_probes(Scenario& scenario, const SweepReport& report, RunTracker& tracker) {
  std::vector<ProbeSpec> kept;
  auto column_of = [&](const std::string& name) -> std::size_t {
    for (std::size_t k = 0; k < kept.size(); ++k)
      if (kept[k].name == name) return k + 1;  // after t
    const auto i = probe_named(scenario, name);
    if (!i) throw Error(scenario.doc.file() + ": sweep: no probe '" + name + "' at this point");
    kept.push_back(scenario.output.probes[*i]);
    return kept.size();
  };
  if (report.peak) {
    tracker.peak_column = column_of(*report.peak);
    tracker.peak = *report.peak;
  }
  for (const std::string& name : report.final) tracker.final_columns.push_back(column_of(name));
  tracker.finals.assign(report.final.size(), 0.0);
  scenario.output.probes = kept;
  scenario.output.every = 1;
  scenario.checks.clear();
}

void simulate(const SweepDefinition& definition, const SweepReport& report, Scenario& scenario, System& system,
              SweepPointResult& r) {
  RunTracker tracker;
  track_only_reported_probes(scenario, report, tracker);
  if (definition.after) tracker.after = *definition.after;
  else if (const auto end = find_maneuver_end(scenario.model)) tracker.after = end->time;
  tracker.halfway = 0.5 * (tracker.after + scenario.run.t_end);
  tracker.blowup = definition.blowup ? *definition.blowup : 1.5 * model_extent(scenario.model);
  tracker.growth_bound = definition.growth_bound;

  int steps = 0, iterations = 0, cuts = 0;  // so far, for a run stopped by BlowUp
  const StepObserver count = [&](const RunReport& partial, const State&) {
    steps = partial.steps;
    iterations = partial.newton_iterations;
    cuts = static_cast<int>(partial.cuts.size());
  };
  try {
    const RunReport run =
        run_time_loop(scenario, system, [&](const std::vector<double>& row) { tracker.observe(row); }, count);
    count(run, State{});
    tracker.t = run.t_reached;
    if (run.interrupted) r.interrupted = true;
    else if (!run.completed) {
      r.failed = true;
      r.reason = run.message;
    }
  } catch (const BlowUp& b) {
    r.failed = true;
    r.reason = b.reason;
  }
  r.steps = steps;
  r.newton_iterations = iterations;
  r.step_cuts = cuts;
  r.t_reached = tracker.t;
  std::size_t k = 0;
  for (; k < tracker.finals.size(); ++k) r.reported[k] = tracker.finals[k];
  if (!tracker.peak_column) return;
  r.reported[k] = tracker.max_abs;
  if (tracker.early) r.reported[k + 1] = std::max(*tracker.early, tracker.late.value_or(0.0));
  if (tracker.early && tracker.late && *tracker.early > 0.0) r.reported[k + 2] = *tracker.late / *tracker.early;
}

void analyze_stability(const SweepDefinition& definition, const Scenario& scenario, System& system,
                       SweepPointResult& r) {
  StabilityOptions options;
  options.cutoff = parse_frequency_cutoff(definition.cutoff, scenario.run.dt);
  const State state = default_linearization_state(system);
  const StabilityResult s = stability_analysis(system, state.t, state.d, state.v, options);
  r.stable = s.all.stable;
  r.largest_real_part = s.all.largest_real_part;
  r.stable_below_cutoff = s.below_cutoff.stable;
  r.largest_real_part_below_cutoff = s.below_cutoff.largest_real_part;
}

void add_reason(SweepPointResult& r, const std::string& reason) {
  r.failed = true;
  r.reason += (r.reason.empty() ? "" : "; ") + reason;
}

template <class T>
std::string optional_text(const std::optional<T>& x) {
  if (!x) return "";
  if constexpr (std::is_same_v<T, bool>) return *x ? "1" : "0";
  else if constexpr (std::is_same_v<T, int>) return std::to_string(*x);
  else return shortest_text(*x);
}

}  // namespace

double GridAxis::value(int i) const {
  if (count <= 1) return start;
  if (i == count - 1) return stop;
  // Rounded to 12 significant digits, so that 0:0.4:41 gives 0.01, 0.3, ... as typed and
  // not 0.30000000000000004.
  const double x = start + i * ((stop - start) / (count - 1));
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", x);
  return std::strtod(text, nullptr);
}

GridAxis parse_grid_axis(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error("--grid " + text + ": expected KEY=START:STOP:COUNT, e.g. controllers.slew.alpha1=0:0.4:41");
  const std::vector<std::string> range = split(text.substr(eq + 1), ':');
  if (range.size() != 3) throw Error("--grid " + text + ": expected KEY=START:STOP:COUNT");
  GridAxis axis;
  axis.key = text.substr(0, eq);
  axis.start = parse_number(range[0], "START", text);
  axis.stop = parse_number(range[1], "STOP", text);
  int count = 0;
  const auto r = std::from_chars(range[2].data(), range[2].data() + range[2].size(), count);
  if (r.ec != std::errc() || r.ptr != range[2].data() + range[2].size() || count < 1)
    throw Error("--grid " + text + ": COUNT '" + range[2] + "' is not a whole number ≥ 1");
  if (count == 1 && axis.start != axis.stop) throw Error("--grid " + text + ": COUNT = 1 needs START = STOP");
  axis.count = count;
  return axis;
}

std::string shortest_text(double x) {
  if (std::isnan(x)) return "nan";
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, r.ptr);
}

int SweepDefinition::point_count() const {
  long long n = 1;
  for (const auto& a : axes) {
    n *= a.count;
    if (n > std::numeric_limits<int>::max()) throw Error("the sweep grid has too many points");
  }
  return static_cast<int>(n);
}

std::vector<double> SweepDefinition::point_values(int index) const {
  std::vector<double> values(axes.size());
  for (std::size_t k = axes.size(); k-- > 0;) {
    values[k] = axes[k].value(index % axes[k].count);
    index /= axes[k].count;
  }
  return values;
}

std::vector<std::string> SweepDefinition::grid_overrides(int index) const {
  std::vector<std::string> out;
  const std::vector<double> values = point_values(index);
  for (std::size_t k = 0; k < axes.size(); ++k) out.push_back(axes[k].key + "=" + shortest_text(values[k]));
  return out;
}

nlohmann::json SweepDefinition::to_json() const {
  nlohmann::json grid = nlohmann::json::array();
  for (const auto& a : axes) grid.push_back({{"key", a.key}, {"start", a.start}, {"stop", a.stop}, {"count", a.count}});
  return {{"file", file},
          {"overrides", overrides},
          {"grid", grid},
          {"mode", stability_only ? "stability" : "simulation"},
          {"after", after ? nlohmann::json(*after) : nlohmann::json(nullptr)},
          {"blowup", blowup ? nlohmann::json(*blowup) : nlohmann::json(nullptr)},
          {"growth_bound", growth_bound},
          {"cutoff", cutoff}};
}

namespace {

ScenarioDocument parsed_with_overrides(const SweepDefinition& definition) {
  ScenarioDocument doc = ScenarioDocument::load_string(definition.text, definition.file);
  for (const auto& o : definition.overrides) doc.apply_override(o);
  return doc;
}

}  // namespace

SweepReport SweepDefinition::report() const { return read_sweep_report(parsed_with_overrides(*this)); }

SweepEvaluator::SweepEvaluator(SweepDefinition definition, Registry& registry)
    : definition_(std::move(definition)), registry_(registry) {
  const ScenarioDocument doc = ScenarioDocument::load_string(definition_.text, definition_.file);
  builds_load_plugins_ = doc.root().IsMap() && doc.root()["plugins"];
  report_ = definition_.report();
}

SweepDocuments::SweepDocuments(const SweepDefinition& definition) : definition_(definition) {}

ScenarioDocument SweepDocuments::document(int index, bool located) {
  if (!base_ && !located) base_ = parsed_with_overrides(definition_);
  ScenarioDocument doc = located ? parsed_with_overrides(definition_) : base_->unlocated_copy();
  for (const auto& o : definition_.grid_overrides(index)) doc.apply_override(o);
  return doc;
}

void SweepEvaluator::check_definition() const {
  std::lock_guard lock(build_mutex_);
  SweepDocuments documents(definition_);
  Scenario scenario = build_scenario(documents.document(0, true), registry_);
  System system(scenario.model, scenario.run.solver);
  parse_frequency_cutoff(definition_.cutoff, scenario.run.dt);
  sweep_csv_columns(definition_);
  if (!definition_.stability_only && !report_.peak && (definition_.blowup || definition_.after))
    throw Error(definition_.file + ": --blowup and --after act on the probe the sweep watches; name it in the "
                "scenario's sweep: {peak: PROBE}");
}

Scenario SweepEvaluator::build(SweepDocuments& documents, int index) const {
  try {
    return build_scenario(documents.document(index), registry_);
  } catch (const Error&) {
    // The same error again from a parsed document, for its line numbers.
    return build_scenario(documents.document(index, true), registry_);
  }
}

SweepPointResult SweepEvaluator::evaluate(int index) const {
  SweepDocuments documents(definition_);
  return evaluate(index, documents);
}

SweepPointResult SweepEvaluator::evaluate(int index, SweepDocuments& documents) const {
  SweepPointResult r;
  r.index = index;
  r.values = definition_.point_values(index);
  r.reported.assign(reported_columns(report_).size(), std::nullopt);
  try {
    std::unique_lock lock(build_mutex_, std::defer_lock);
    if (builds_load_plugins_) lock.lock();  // build_scenario loads the scenario's plugins
    Scenario scenario = build(documents, index);
    if (lock) lock.unlock();
    System system(scenario.model, scenario.run.solver);
    if (!definition_.stability_only) simulate(definition_, report_, scenario, system, r);
    if (r.interrupted) return r;
    try {
      analyze_stability(definition_, scenario, system, r);
    } catch (const Error& e) {
      add_reason(r, e.what());
    }
  } catch (const Error& e) {
    add_reason(r, e.what());
  } catch (const std::exception& e) {
    add_reason(r, std::string("internal error: ") + e.what());
  }
  return r;
}

bool evaluate_points(const SweepEvaluator& evaluator, const std::vector<int>& indices, int jobs,
                     const std::function<void(const SweepPointResult&)>& on_result) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> interrupted{false}, stop{false};
  std::mutex report_mutex;
  std::exception_ptr report_error;
  auto work = [&] {
    SweepDocuments documents(evaluator.definition());
    while (!stop) {
      if (interrupt_requested()) {
        interrupted = true;
        return;
      }
      const std::size_t i = next++;
      if (i >= indices.size()) return;
      const SweepPointResult r = evaluator.evaluate(indices[i], documents);
      if (r.interrupted) {
        interrupted = true;
        return;
      }
      std::lock_guard lock(report_mutex);
      if (report_error) return;
      try {
        on_result(r);
      } catch (...) {
        report_error = std::current_exception();
        stop = true;
      }
    }
  };
  const int threads = std::max(1, std::min<int>(jobs, static_cast<int>(indices.size())));
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (report_error) std::rethrow_exception(report_error);
  return !interrupted;
}

std::vector<std::string> reported_columns(const SweepReport& report) {
  std::vector<std::string> columns = report.final;
  if (report.peak)
    for (const std::string& c : {"max_abs_" + *report.peak, "max_abs_" + *report.peak + "_after", *report.peak + "_growth"})
      columns.push_back(c);
  return columns;
}

std::vector<std::string> sweep_csv_columns(const SweepDefinition& definition) {
  std::vector<std::string> columns{"index"};
  for (const auto& a : definition.axes) columns.push_back(a.key);
  for (const char* c : {"status", "stable", "largest_real_part", "stable_below_cutoff", "largest_real_part_below_cutoff"})
    columns.push_back(c);
  for (const std::string& c : reported_columns(definition.report())) columns.push_back(c);
  for (const char* c : {"steps", "newton_iterations", "step_cuts", "t_reached", "reason"}) columns.push_back(c);
  for (auto c = columns.begin(); c != columns.end(); ++c)
    if (std::find(columns.begin(), c, *c) != c)
      throw Error(definition.file + ": sweep.csv would have two columns '" + *c +
                  "'; give the probe the sweep: block names another name (output.probes[].name)");
  return columns;
}

std::string sweep_csv_header(const SweepDefinition& definition) {
  std::string header;
  for (const auto& c : sweep_csv_columns(definition)) header += (header.empty() ? "" : ",") + c;
  return header;
}

std::string sweep_csv_row(const SweepPointResult& r) {
  std::string reason = r.reason;
  std::replace(reason.begin(), reason.end(), ',', ';');
  std::replace(reason.begin(), reason.end(), '\n', ' ');
  std::replace(reason.begin(), reason.end(), '\r', ' ');
  std::string row = std::to_string(r.index);
  for (double v : r.values) row += "," + shortest_text(v);
  for (const std::string& field :
       {std::string(r.failed ? "failed" : "ok"), optional_text(r.stable), optional_text(r.largest_real_part),
        optional_text(r.stable_below_cutoff), optional_text(r.largest_real_part_below_cutoff)})
    row += "," + field;
  for (const std::optional<double>& value : r.reported) row += "," + optional_text(value);
  for (const std::string& field : {optional_text(r.steps), optional_text(r.newton_iterations),
                                   optional_text(r.step_cuts), optional_text(r.t_reached), reason})
    row += "," + field;
  return row;
}

std::vector<std::pair<int, std::string>> read_sweep_csv(const std::string& path, const SweepDefinition& definition) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::vector<std::pair<int, std::string>> rows;
  std::vector<bool> seen(definition.point_count(), false);
  const std::size_t column_count = sweep_csv_columns(definition).size();
  const std::string expected_header = sweep_csv_header(definition);
  std::size_t begin = 0;
  bool header = true;
  for (std::size_t end; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1) {
    const std::string line = text.substr(begin, end - begin);
    if (header) {
      if (line != expected_header)
        throw Error(path + ": the columns differ from this sweep's (" + expected_header +
                    "); use another --out folder or --force");
      header = false;
      continue;
    }
    const std::vector<std::string> fields = split(line, ',');
    int index = -1;
    const auto r = std::from_chars(fields[0].data(), fields[0].data() + fields[0].size(), index);
    const bool index_ok = r.ec == std::errc() && index >= 0 && index < definition.point_count();
    if (!index_ok || fields.size() != column_count)
      throw Error(path + ": malformed row '" + line + "'");
    const std::vector<double> values = definition.point_values(index);
    for (std::size_t k = 0; k < values.size(); ++k)
      if (fields[k + 1] != shortest_text(values[k]))
        throw Error(path + ": row " + fields[0] + " has " + definition.axes[k].key + " = " + fields[k + 1] +
                    ", but this sweep's point " + fields[0] + " has " + shortest_text(values[k]) +
                    "; the grid changed: use another --out folder or --force");
    if (seen[index]) throw Error(path + ": point " + fields[0] + " appears twice");
    seen[index] = true;
    rows.emplace_back(index, line);
  }
  if (header) throw Error(path + ": no header row");
  return rows;
}

}  // namespace strand
