#pragma once
// Helpers shared by the tests: the built-in plugins, scenarios from strings, error capture.
#include <filesystem>
#include <string>

#include "core/plugin/registry.hpp"
#include "core/scenario/scenario.hpp"
#include "test_paths.hpp"

namespace strand::test {

/// A registry holding every built-in plugin of this build.
Registry& builtin_registry();

/// Builds a scenario from YAML text (named "test.yaml" in messages) with the built-in plugins.
Scenario scenario_from_text(const std::string& yaml, const std::vector<std::string>& overrides = {});

/// The message of the strand::Error that building the scenario throws ("" when none).
std::string scenario_error(const std::string& yaml, const std::vector<std::string>& overrides = {});

/// Reads a whole file.
std::string read_file(const std::string& path);

/// Exit code and combined stdout/stderr of a shell command (-1 when killed by a signal).
struct CommandResult {
  int code;
  std::string output;
};
CommandResult run_shell(const std::string& command_line);
/// The built strand program with these arguments.
CommandResult run_strand(const std::string& args);
/// An empty path under the temporary directory, unique to this test process.
std::filesystem::path fresh_temp_dir(const std::string& prefix, const std::string& name);

}  // namespace strand::test
