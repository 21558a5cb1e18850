#include "core/run/run_job.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>

#include "core/run/checkpoint.hpp"
#include "core/output/frame_output.hpp"
#include "core/output/result_files.hpp"

namespace strand {

namespace {

nlohmann::json describe_tangent_check(const TangentCheckReport& c) {
  nlohmann::json j = {{"passed", c.passed()}, {"t", c.t}, {"tolerance", c.tolerance},
                      {"tangents_checked", c.tangents_checked}, {"summary", c.describe()}};
  if (c.matrix.empty()) return j;
  // The worst entry; an infinite error (a tangent not finite) is written as null.
  j["worst"] = {{"where", c.where}, {"matrix", c.matrix}, {"row", c.row}, {"column", c.column},
                {"row_dof", c.row_dof}, {"column_dof", c.column_dof}, {"analytic", c.analytic},
                {"finite_difference", c.finite_difference},
                {"relative_error", std::isfinite(c.worst_relative_error) ? nlohmann::json(c.worst_relative_error)
                                                                          : nlohmann::json(nullptr)}};
  return j;
}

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
  if (sc.run.step_control) j["step_rejections"] = r.error_rejections;  // of the step_cuts, by the local error
  if (r.tangent_check) j["tangent_check"] = describe_tangent_check(*r.tangent_check);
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

namespace {

namespace fs = std::filesystem;

// The checkpoint to restart from, checked against this scenario.
Checkpoint checkpoint_for(const Scenario& scenario, const fs::path& file) {
  Checkpoint c = read_checkpoint(file);
  if (c.fingerprint != scenario_fingerprint(scenario))
    throw Error(file.string() + ": the checkpoint was written by a run of another scenario than " + scenario.doc.file() +
                " (the document after --set overrides, or the plugin versions, differ)");
  return c;
}

// Step number of a checkpoint file name step_NNNNNNNNN.ckpt (-1 for any other name).
long checkpoint_step(const fs::path& file) {
  const std::string name = file.filename().string();
  if (name.rfind("step_", 0) != 0 || file.extension() != ".ckpt") return -1;
  const std::string digits = name.substr(5, name.size() - 5 - 5);
  if (digits.empty() || digits.size() > 18 || digits.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stol(digits);
}

// Removes checkpoints older than `step` beyond the newest keep - 1 of them; later ones (left
// by the run a restart continues) are kept: this run writes them again when it gets there.
void prune_checkpoints(const fs::path& dir, long step, int keep) {
  if (keep <= 0) return;
  std::vector<std::pair<long, fs::path>> older;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const long s = checkpoint_step(entry.path());
    if (s >= 0 && s < step) older.emplace_back(s, entry.path());
  }
  std::sort(older.begin(), older.end(), std::greater<>());
  for (std::size_t i = static_cast<std::size_t>(keep - 1); i < older.size(); ++i) {
    std::error_code ec;
    fs::remove(older[i].second, ec);
  }
}

}  // namespace

RunReport run_job(Scenario& scenario, const fs::path& out_dir, const RunJobOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  std::optional<Checkpoint> resume;
  if (!options.restart.empty()) resume = checkpoint_for(scenario, options.restart);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw Error(out_dir.string() + ": cannot create the output folder: " + ec.message());
  if (!resume)
    for (const char* name : {"probes.csv", "run.json"})
      if (fs::exists(out_dir / name) && !options.force)
        throw Error(out_dir.string() + ": already holds results (" + name + "); use --force to overwrite");
  const fs::path checkpoint_dir = out_dir / "checkpoints";
  if (!resume && fs::is_directory(checkpoint_dir))  // --force: an earlier run's checkpoints go with its results
    for (const auto& entry : fs::directory_iterator(checkpoint_dir))
      if (checkpoint_step(entry.path()) >= 0) fs::remove(entry.path(), ec);
  if (options.checkpoint_every > 0) {
    fs::create_directories(checkpoint_dir, ec);
    if (ec) throw Error(checkpoint_dir.string() + ": cannot create the folder: " + ec.message());
  }

  System system(scenario.model, scenario.run.solver, scenario.run.threads);
  std::vector<std::string> names;
  for (const auto& p : scenario.output.probes) names.push_back(p.name);
  // On a restart, probes.csv is checked and cut back before anything else is written.
  ProbeCsvWriter csv = resume ? ProbeCsvWriter(out_dir / "probes.csv", {resume->output.probe_bytes, resume->output.probe_crc},
                                               scenario.output.flush_every)
                              : ProbeCsvWriter(out_dir / "probes.csv", names, scenario.output.flush_every);

  // Frames (output.vtk, output.geometry) from the observer; the last state is kept for the
  // frame an `every` schedule writes at the end.
  auto frame_outputs = make_frame_outputs(scenario, out_dir);
  State last_state;
  if (resume) {
    const nlohmann::json& frames = resume->output.frames;
    if (frames.size() != frame_outputs.size())
      throw Error(options.restart.string() + ": the checkpoint has " + std::to_string(frames.size()) +
                  " frame outputs, the scenario " + std::to_string(frame_outputs.size()));
    try {
      for (std::size_t i = 0; i < frame_outputs.size(); ++i) frame_outputs[i].restore_state(frames[i]);
    } catch (const std::exception& e) {
      throw Error(options.restart.string() + ": the checkpoint's frame output does not fit: " + e.what());
    }
    last_state = resume->loop.state;
  }
  write_file_atomically(out_dir / "run.json", describe_run(scenario, system, RunReport{}, "running", 0.0).dump(2) + "\n");

  // run.json is refreshed as the run goes (at most about once a second), so that a killed run
  // still says how far it got.
  auto last_status = std::chrono::steady_clock::now();
  const StepObserver observer = [&](const RunReport& so_far, const State& state) {
    if (options.observer) options.observer(so_far, state);
    for (auto& writer : frame_outputs) writer.observe(system, state, so_far.steps);
    if (!frame_outputs.empty()) last_state = state;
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
  const std::uint64_t fingerprint = scenario_fingerprint(scenario);
  LoopOptions loop;
  loop.sink = [&](const std::vector<double>& row) { csv.write(row); };
  loop.observer = observer;
  loop.checkpoint_every = options.checkpoint_every;
  if (options.checkpoint_every > 0)
    loop.checkpoint = [&](const LoopState& state) {
      Checkpoint c{fingerprint, state, {}};
      const ProbeCsvWriter::Position p = csv.position();
      sync_path(out_dir / "probes.csv");  // the rows the checkpoint counts on are on disk before it
      c.output.probe_bytes = p.bytes;
      c.output.probe_crc = p.crc;
      for (const auto& writer : frame_outputs) c.output.frames.push_back(writer.save_state());
      char name[32];
      std::snprintf(name, sizeof name, "step_%09d.ckpt", state.report.steps);
      write_checkpoint(checkpoint_dir / name, c);
      prune_checkpoints(checkpoint_dir, state.report.steps, options.checkpoint_keep);
    };
  if (resume) {
    loop.resume = &resume->loop;
    loop.resume_name = options.restart.string();
  }
  const RunReport report = run_time_loop(scenario, system, loop);
  csv.flush();
  for (auto& writer : frame_outputs) writer.finish(system, last_state);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  write_file_atomically(out_dir / "run.json",
                        describe_run(scenario, system, report,
                                     report.completed ? "completed" : report.interrupted ? "interrupted" : "failed", wall)
                                .dump(2) + "\n");
  return report;
}

}  // namespace strand
