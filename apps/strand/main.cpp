// strand: run, check and inspect scenarios. See README.md and docs/.
//
// The commands are the table below; each one's options and action live in its own file (a
// CommandSetup, command.hpp). This file parses, runs the one command given and turns what
// escapes it into the exit code.
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "apps/strand/command.hpp"
#include "core/api/error.hpp"
#include "core/plugin/plugin_api.hpp"

namespace {

using namespace strand::cli;

struct CommandEntry {
  const char* name;
  const char* help;
  CommandSetup setup;
};

// In the order `strand --help` lists them.
const CommandEntry kCommands[] = {
    {"run", "run a scenario and write probes.csv and run.json", setup_run},
    {"validate", "check a scenario without running it", setup_validate},
    {"plugins", "list every registered type with its parameters", setup_plugins},
    {"modes", "natural frequencies and mode shapes about the initial state", setup_modes},
    {"stability", "eigenvalues of the closed loop linearized about the maneuver's rest state", setup_stability},
    {"sweep", "run a scenario at every point of a grid of --set values into DIR/sweep.csv", setup_sweep},
    {"plot", "plot probes (or any CSV with a header) to a PNG with gnuplot", setup_plot},
    {"bench", "benchmarks of the numerics (docs/benchmarks.md)", setup_bench},
};

/// "strand 0.1.0 (plugin ABI 9)": the project version (CMake) and the ABI plugins must match.
std::string version_text() {
  return std::string("strand ") + STRAND_VERSION + " (plugin ABI " + std::to_string(STRAND_ABI_VERSION) + ")";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"strand — nonlinear structural dynamics with run-time plugins"};
  app.require_subcommand(1);
  app.set_version_flag("--version", version_text(), "print the version of strand and of the plugin ABI");

  std::vector<std::pair<CLI::App*, CommandAction>> commands;
  for (const CommandEntry& c : kCommands) {
    CLI::App* sub = app.add_subcommand(c.name, c.help);
    commands.emplace_back(sub, c.setup(*sub));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kBadInput;
  }
  try {
    for (const auto& [sub, action] : commands)
      if (*sub) return action();
  } catch (const strand::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return kInternal;
  }
  return kInternal;
}
