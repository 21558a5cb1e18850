// Loading safety seen from the command line: with the deliberately broken test plugins on the
// search path (ABI and build-signature mismatch, not a plugin, no entry point, throwing
// registration, duplicate type name), `strand plugins`, `strand validate` and `strand run`
// keep every good plugin, name each broken library file with its problem, and go on.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/plugin/plugin_api.hpp"
#include "core/plugin/registry.hpp"
#include "test_support.hpp"

namespace strand {
namespace {

namespace fs = std::filesystem;

struct Result {
  int code;
  std::string out;  // stdout
  std::string err;  // stderr
};

fs::path scratch_dir() {
  const fs::path dir = fs::temp_directory_path() / ("strand_plugins_command_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

/// Runs strand with STRAND_PLUGIN_PATH set to `plugin_path` ("" unsets it).
Result strand_with_plugin_path(const std::string& plugin_path, const std::string& args) {
  const fs::path err_file = scratch_dir() / "stderr.txt";
  const std::string env = plugin_path.empty() ? "env -u STRAND_PLUGIN_PATH " : "env STRAND_PLUGIN_PATH=" + plugin_path + " ";
  const std::string cmd = env + STRAND_EXECUTABLE + " " + args + " 2>" + err_file.string();
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, test::read_file(err_file.string())};
}

std::string test_plugin(const std::string& name) {
  return (fs::path(STRAND_TEST_PLUGIN_DIR) / ("strand_plugin_" + name + ".so")).lexically_normal().string();
}

/// Each broken test plugin and the problem its message must state. The directory is loaded
/// in file-name order, so "duplicate" registers test_two first and "good" is the duplicate.
const std::vector<std::pair<std::string, std::string>> kBroken = {
    {"bad_abi", "plugin ABI version mismatch: need " + std::to_string(STRAND_ABI_VERSION) + ", got 999"},
    {"bad_signature", "plugin build signature mismatch"},
    {"good", "'test_two' is already registered by " + test_plugin("duplicate")},
    {"no_abi", "not a strand plugin"},
    {"no_entry", "no registration entry point 'strand_plugin_register'"},
    {"throwing", "failed during registration: license server unreachable"},
};

TEST(PluginsCommand, ListsTheGoodPluginsAndWarnsOncePerBrokenFile) {
  const Result r = strand_with_plugin_path(STRAND_TEST_PLUGIN_DIR, "plugins");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  for (const char* listed : {"integrator newmark", "element svq_beam2d", "controller shadow_beam",
                             "function test_two  (test_duplicate 0.1.0)"})
    EXPECT_NE(r.out.find(listed), std::string::npos) << listed << "\n" << r.out;
  for (const auto& [name, problem] : kBroken)
    EXPECT_NE(r.err.find("warning: " + test_plugin(name) + ": "), std::string::npos) << name << "\n" << r.err;
  for (const auto& [name, problem] : kBroken) EXPECT_NE(r.err.find(problem), std::string::npos) << problem << "\n" << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), static_cast<long>(kBroken.size())) << r.err;
}

TEST(PluginsCommand, JsonListsTheProblemsAndTheDirectoriesSearched) {
  const Result r = strand_with_plugin_path(STRAND_TEST_PLUGIN_DIR, "plugins --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["problems"].size(), kBroken.size()) << j["problems"].dump(2);
  for (std::size_t i = 0; i < kBroken.size(); ++i) {
    const std::string problem = j["problems"][i];
    EXPECT_EQ(problem.rfind(test_plugin(kBroken[i].first) + ": ", 0), 0u) << problem;
    EXPECT_NE(problem.find(kBroken[i].second), std::string::npos) << problem;
  }
  bool searched = false;
  for (const auto& d : j["searched_directories"]) searched = searched || fs::path(d.get<std::string>()) == fs::path(STRAND_TEST_PLUGIN_DIR).lexically_normal();
  EXPECT_TRUE(searched) << j["searched_directories"].dump();
}

TEST(PluginsCommand, WithoutThePathThereAreNoProblems) {
  const Result r = strand_with_plugin_path("", "plugins");
  ASSERT_EQ(r.code, 0);
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out.find("test_two"), std::string::npos);
}

/// A one-spring scenario whose load history is a function type from the test plugins.
std::string scenario_with_history(const std::string& history_type) {
  const fs::path file = scratch_dir() / ("history_" + history_type + ".yaml");
  std::ofstream(file) << "format_version: 1\n"
                         "plugins: {paths: [\"" STRAND_TEST_PLUGIN_DIR "\"]}\n"
                         "model:\n"
                         "  nodes: [{name: a, x: 0}, {name: b, x: 1}]\n"
                         "  element_sets:\n"
                         "    - {name: spring, type: linear_spring, k: 10, connectivity: [[a, b]]}\n"
                         "    - {name: mass, type: point_mass, m: 1, connectivity: [[b]]}\n"
                         "constraints: [{type: fixed, node: a}, {type: fixed, node: b, dofs: [uy]}]\n"
                         "loads: [{type: nodal_force, name: push, node: b, dof: ux, value: 1.5, history: {type: "
                      << history_type
                      << "}}]\n"
                         "integrator: {type: newmark}\n"
                         "run: {t_end: 0.1, dt: 0.05}\n"
                         "output: {probes: [{signal: push.F}]}\n";
  return file.string();
}

// The scenario names the directory in plugins.paths too; strand loads a scenario's plugin
// directory only when it is also on the search path (or allowed with --allow-plugin).
TEST(PluginsCommand, ARunUsesTheGoodPluginsOfABrokenDirectory) {
  const fs::path out = scratch_dir() / "run";
  fs::remove_all(out);
  const Result r =
      strand_with_plugin_path(STRAND_TEST_PLUGIN_DIR, "run " + scenario_with_history("test_two") + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const std::string csv = test::read_file((out / "probes.csv").string());
  EXPECT_NE(csv.find("0.1,3"), std::string::npos) << csv;  // F = 1.5 · test_two(t) = 3
}

TEST(PluginsCommand, AnUnknownTypeListsTheLoadProblems) {
  const Result r = strand_with_plugin_path(STRAND_TEST_PLUGIN_DIR, "validate " + scenario_with_history("nope"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown function type 'nope'; known: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("test_two"), std::string::npos) << r.err;
  for (const auto& [name, problem] : kBroken)
    EXPECT_NE(r.err.find("note: " + test_plugin(name) + ": "), std::string::npos) << name << "\n" << r.err;
}

TEST(PluginsCommand, ATypeWithoutAFactoryIsRefusedAtRegistration) {
  // Not only a command-line matter: an empty make would otherwise fail as
  // "internal error: bad_function_call" when a scenario first uses the type.
  Registry registry;
  Registrar registrar(TypeOrigin{"/plugins/strand_plugin_forgetful.so", "forgetful", "1"}, nullptr);
  registrar.add(ElementType{"forgotten_make", "", {}, 2, {"ux"}, nullptr});
  try {
    registrar.commit(registry);
    FAIL() << "commit accepted a type without a factory";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/plugins/strand_plugin_forgetful.so: registers the element type "
                                         "'forgotten_make' without a factory"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(registry.elements().empty());
}

}  // namespace
}  // namespace strand
