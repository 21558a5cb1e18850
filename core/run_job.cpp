#include "core/run_job.hpp"

#include <chrono>

#include "core/frame_output.hpp"
#include "core/output.hpp"

namespace strand {

namespace {

nlohmann::json describe_run(const Scenario& sc, const System& system, const RunReport& r,
                            const std::string& status, double wall_seconds) {
  nlohmann::json j;
  j["status"] = status;
  j["scenario_file"] = sc.doc.file();
  j["overrides"] = sc.doc.overrides();
  j["scenario"] = yaml_to_json(sc.doc.root());
  nlohmann::json plugins = nlohmann::json::array();
  for (const auto& u : sc.types_used)
    plugins.push_back({{"kind", u.kind}, {"type", u.type}, {"plugin", u.plugin}, {"version", u.version},
                       {"library", u.library}});
  j["plugins"] = plugins;
  j["equations"] = system.size();
  j["linear_solver"] = system.solver().name();
  j["integrator"] = sc.integrator_type;
  j["steps"] = r.steps;
  j["newton_iterations"] = r.newton_iterations;
  j["max_newton_iterations_in_a_step"] = r.max_iterations_in_a_step;
  j["line_search_cuts"] = r.line_search_cuts;
  nlohmann::json cuts = nlohmann::json::array();
  for (const auto& c : r.cuts)
    cuts.push_back({{"t", c.t}, {"dt_failed", c.dt_failed}, {"dt_next", c.dt_next}, {"reason", c.reason}});
  j["step_cuts"] = cuts;
  j["t_end"] = sc.run.t_end;
  j["t_reached"] = r.t_reached;
  j["wall_seconds"] = wall_seconds;
  j["stepping_seconds"] = r.stepping_seconds;
  nlohmann::json checks = nlohmann::json::array();
  for (const auto& c : r.checks)
    checks.push_back({{"name", c.spec->name}, {"probe", c.spec->probe}, {"value", c.value},
                      {"expected", c.spec->expected}, {"abs_error", c.abs_error}, {"rel_error", c.rel_error},
                      {"passed", c.passed}, {"source", c.spec->source}});
  j["checks"] = checks;
  if (!r.message.empty()) {
    j["message"] = r.message;
    j["last_residuals"] = r.last_residuals;
  }
  return j;
}

}  // namespace

RunReport run_job(Scenario& scenario, const std::filesystem::path& out_dir, const RunJobOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw Error(out_dir.string() + ": cannot create the output folder: " + ec.message());
  for (const char* name : {"probes.csv", "run.json"})
    if (fs::exists(out_dir / name) && !options.force)
      throw Error(out_dir.string() + ": already holds results (" + name + "); use --force to overwrite");

  System system(scenario.model, scenario.run.solver, scenario.run.threads);
  std::vector<std::string> names;
  for (const auto& p : scenario.output.probes) names.push_back(p.name);
  ProbeCsvWriter csv(out_dir / "probes.csv", names, scenario.output.flush_every);
  write_file_atomically(out_dir / "run.json", describe_run(scenario, system, RunReport{}, "running", 0.0).dump(2) + "\n");

  // Frames (output.vtk, output.geometry) from the observer; the last state is kept for the
  // frame an `every` schedule writes at the end.
  const auto frame_writers = make_frame_writers(scenario, out_dir);
  State last_state;
  // run.json is refreshed as the run goes (at most about once a second), so that a killed run
  // still says how far it got.
  auto last_status = std::chrono::steady_clock::now();
  const StepObserver observer = [&](const RunReport& so_far, const State& state) {
    if (options.observer) options.observer(so_far, state);
    for (const auto& writer : frame_writers) writer->observe(system, state, so_far.steps);
    if (!frame_writers.empty()) last_state = state;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_status < std::chrono::seconds(1)) return;
    last_status = now;
    csv.flush();
    RunReport partial = so_far;
    partial.t_reached = state.t;
    write_file_atomically(out_dir / "run.json",
                          describe_run(scenario, system, partial, "running",
                                       std::chrono::duration<double>(now - started).count()).dump(2) + "\n");
  };
  RunReport report = run_time_loop(scenario, system, [&](const std::vector<double>& row) { csv.write(row); }, observer);
  csv.flush();
  for (const auto& writer : frame_writers) writer->finish(system, last_state);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  write_file_atomically(out_dir / "run.json",
                        describe_run(scenario, system, report,
                                     report.completed ? "completed" : report.interrupted ? "interrupted" : "failed", wall)
                                .dump(2) + "\n");
  return report;
}

}  // namespace strand
