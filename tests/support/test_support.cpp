#include "test_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/plugin/plugin_loader.hpp"

namespace strand::test {

Registry& builtin_registry() {
  static Registry registry = [] {
    Registry r;
    load_plugin_directory(r, STRAND_PLUGIN_DIR);
    if (!r.load_problems.empty()) throw Error("built-in plugins failed to load: " + r.load_problems.front());
    return r;
  }();
  return registry;
}

Scenario scenario_from_text(const std::string& yaml, const std::vector<std::string>& overrides) {
  ScenarioDocument doc = ScenarioDocument::load_string(yaml, "test.yaml");
  for (const auto& o : overrides) doc.apply_override(o);
  return build_scenario(std::move(doc), builtin_registry());
}

std::string scenario_error(const std::string& yaml, const std::vector<std::string>& overrides) {
  try {
    scenario_from_text(yaml, overrides);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

CommandResult run_shell(const std::string& command_line) {
  const std::string cmd = command_line + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

CommandResult run_strand(const std::string& args) { return run_shell(std::string(STRAND_EXECUTABLE) + " " + args); }

std::filesystem::path fresh_temp_dir(const std::string& prefix, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / (prefix + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace strand::test
