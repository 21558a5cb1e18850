#pragma once
// What every subcommand of the `strand` program shares: the exit codes, the scenario options
// and the shape of a command. main.cpp lists the commands; each command's file registers its
// own options and says how it runs (see docs/architecture.md, "The strand command").
#include <functional>
#include <string>
#include <vector>

#include "core/plugin/registry.hpp"
#include "core/scenario/scenario.hpp"

namespace CLI {
class App;
}

namespace strand::cli {

/// Exit codes a script can act on.
enum ExitCode : int {
  kOk = 0,
  kRunFailed = 1,   ///< the run stopped early (Newton failure, NaN, ...); results kept
  kBadInput = 2,    ///< the scenario, an option or a plugin is wrong
  kInternal = 3,    ///< a bug: please report
  kChecksFailed = 4,  ///< the run completed but a scenario check failed
  kInterrupted = 130,  ///< stopped by Ctrl-C / SIGTERM; results so far kept (128 + SIGINT)
};

/// What a command does once the command line is parsed; returns the exit code. It owns the
/// storage its options were bound to.
using CommandAction = std::function<int()>;

/// Adds a command's options (and its own subcommands, if any) to its CLI11 subcommand and
/// returns the action to run when that subcommand is the one given.
using CommandSetup = CommandAction (*)(CLI::App& command);

/// The commands, one file each: what main.cpp's table lists.
CommandAction setup_run(CLI::App& command);        // scenario_commands.cpp
CommandAction setup_validate(CLI::App& command);   // scenario_commands.cpp
CommandAction setup_plugins(CLI::App& command);    // plugins_command.cpp
CommandAction setup_modes(CLI::App& command);      // modes_command.cpp
CommandAction setup_stability(CLI::App& command);  // stability_command.cpp
CommandAction setup_sweep(CLI::App& command);      // sweep_command.cpp
CommandAction setup_plot(CLI::App& command);       // plot_command.cpp
CommandAction setup_bench(CLI::App& command);      // bench_command.cpp

/// The scenario a command reads: FILE, --set, --allow-plugin.
struct ScenarioArgs {
  std::string file;
  std::vector<std::string> overrides;  ///< --set KEY=VALUE
  std::vector<std::string> allowed_plugin_dirs;  ///< --allow-plugin DIR
};

/// The help text of --set for a command that runs one scenario.
inline constexpr const char* kSetHelp = "override a scenario value: KEY=VALUE (repeatable)";

/// Adds FILE (required), --set and --allow-plugin, bound to `args`: the options every
/// command that reads a scenario takes.
void add_scenario_options(CLI::App& command, ScenarioArgs& args, const char* set_help = kSetHelp);

/// Loads the built-in plugins, the scenario file, its --set overrides and the plugin
/// directories the scenario names (only those allowed by --allow-plugin or on the search path).
Scenario load_scenario(const ScenarioArgs& args, Registry& registry);

}  // namespace strand::cli
