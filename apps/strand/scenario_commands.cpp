// strand run / strand validate, and the scenario options every scenario command shares.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "apps/strand/command.hpp"
#include "core/run/interrupt.hpp"
#include "core/plugin/plugin_loader.hpp"
#include "core/run/progress.hpp"
#include "core/run/run_job.hpp"
#include "core/scenario/scenario.hpp"
#include "core/assembly/system.hpp"

namespace strand::cli {

// --- shared by every command that reads a scenario --------------------------------------------

void add_scenario_options(CLI::App& command, ScenarioArgs& args, const char* set_help) {
  command.add_option("file", args.file, "scenario file (YAML)")->required();
  command.add_option("--set", args.overrides, set_help);
  command.add_option("--allow-plugin", args.allowed_plugin_dirs,
                     "let the scenario load plugins from this directory (repeatable; see docs/security.md)");
}

Scenario load_scenario(const ScenarioArgs& args, Registry& registry) {
  load_default_plugins(registry);
  registry.allowed_directories = args.allowed_plugin_dirs;
  ScenarioDocument doc = ScenarioDocument::load_file(args.file);
  for (const auto& o : args.overrides) doc.apply_override(o);
  return build_scenario(std::move(doc), registry);
}

// --- strand run -------------------------------------------------------------------------------

namespace {

/// strand run: where to write and what to print.
struct RunCommandOptions {
  std::string out_dir;
  bool force = false;        ///< overwrite a folder that already holds results
  bool quiet = false;        ///< nothing but errors: no summary, no progress line
  std::string log = "text";  ///< progress on stderr: text (on a terminal only) or json (always)
  int checkpoint_every = 0;  ///< accepted steps between checkpoints in OUT/checkpoints (0: none)
  int checkpoint_keep = 2;   ///< newest checkpoints kept (0: all)
  std::string restart;       ///< checkpoint to continue from ("" for none)
};

// The progress display the options ask for: JSON lines whenever --log json (even with
// --quiet: they were asked for by name), a redrawn line when stderr is a terminal, else none.
std::unique_ptr<ProgressReporter> progress_for(const RunCommandOptions& o, double t_end) {
  if (o.log == "json") return std::make_unique<ProgressReporter>(ProgressReporter::Style::json_lines, std::cerr, t_end);
  if (!o.quiet && isatty(STDERR_FILENO))
    return std::make_unique<ProgressReporter>(ProgressReporter::Style::terminal_line, std::cerr, t_end);
  return nullptr;
}

int run_command(const ScenarioArgs& args, const RunCommandOptions& run_options) {
  Registry registry;  // declared first: outlives every object its plugins made
  Scenario scenario = load_scenario(args, registry);
  const std::string& out_dir = run_options.out_dir;
  const bool quiet = run_options.quiet;
  RunJobOptions options;
  options.force = run_options.force;
  options.checkpoint_every = run_options.checkpoint_every;
  options.checkpoint_keep = run_options.checkpoint_keep;
  options.restart = run_options.restart;
  const std::unique_ptr<ProgressReporter> progress = progress_for(run_options, scenario.run.t_end);
  if (progress) options.observer = [&](const RunReport& so_far, const State& state) { progress->on_step(so_far, state.t); };
  install_interrupt_handlers();
  const RunReport r = run_job(scenario, out_dir, options);
  if (progress) progress->finish(r);
  if (r.tangent_check && !quiet && r.tangent_check->passed())
    std::cout << args.file << ": run.check_tangents: " << r.tangent_check->describe() << "\n";
  if (r.interrupted) {
    std::cerr << "strand: " << args.file << ": " << r.message << "; results so far are in " << out_dir << "\n";
    return kInterrupted;
  }
  if (!r.completed) {
    std::cerr << "error: " << args.file << ": the run stopped early: " << r.message << "\n"
              << "  results up to t = " << r.t_reached << " are in " << out_dir << "\n";
    return kRunFailed;
  }
  if (!quiet) {
    std::cout << args.file << ": completed t = " << r.t_reached << " in " << r.steps << " steps, "
              << r.newton_iterations << " Newton iterations, " << r.cuts.size() << " step cuts; wrote "
              << out_dir << "/probes.csv and run.json\n";
    for (const auto& c : r.checks) std::cout << format_check(c) << "\n";
  }
  if (!r.checks_passed()) {
    for (const auto& c : r.checks)
      if (!c.passed) std::cerr << "error: " << args.file << ": " << format_check(c) << "\n";
    return kChecksFailed;
  }
  return kOk;
}

}  // namespace

CommandAction setup_run(CLI::App& command) {
  auto args = std::make_shared<ScenarioArgs>();
  auto o = std::make_shared<RunCommandOptions>();
  add_scenario_options(command, *args);
  command.add_option("--out", o->out_dir, "output folder")->required();
  CLI::Option* force = command.add_flag("--force", o->force, "overwrite a folder that already holds results");
  command.add_option("--checkpoint-every", o->checkpoint_every,
                     "write a restart file OUT/checkpoints/step_N.ckpt every N accepted steps (and at Ctrl-C)")
      ->check(CLI::PositiveNumber);
  command.add_option("--checkpoint-keep", o->checkpoint_keep, "keep the newest K checkpoints (0: all)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command.add_option("--restart", o->restart,
                     "continue the run in OUT from this checkpoint, exactly as it would have gone on")
      ->excludes(force);
  command.add_flag("--quiet", o->quiet, "print nothing but errors (no progress line)");
  command.add_option("--log", o->log,
                     "progress on stderr: text (a line redrawn in place, when stderr is a terminal) or json "
                     "(one JSON object per line, always)")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  return [args, o] { return run_command(*args, *o); };
}

// --- strand validate --------------------------------------------------------------------------

namespace {

int validate_command(const ScenarioArgs& args) {
  Registry registry;
  Scenario scenario = load_scenario(args, registry);
  System system(scenario.model, scenario.run.solver, scenario.run.threads);  // checks the pattern and solver name too
  std::cout << args.file << ": valid (" << scenario.model.nodes.size() << " nodes, " << system.size()
            << " equations, " << scenario.model.forces.size() << " controllers/loads, "
            << scenario.output.probes.size() << " probes)\n";
  return kOk;
}

}  // namespace

CommandAction setup_validate(CLI::App& command) {
  auto args = std::make_shared<ScenarioArgs>();
  add_scenario_options(command, *args);
  return [args] { return validate_command(*args); };
}

}  // namespace strand::cli
