// The strand command end to end: run, validate, plugins, --set, --version, exit codes and messages.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/plugin/plugin_api.hpp"
#include "test_support.hpp"

namespace strand {
namespace {

using Result = test::CommandResult;
Result strand_cmd_raw(const std::string& command_line) { return test::run_shell(command_line); }
Result strand_cmd(const std::string& args) { return test::run_strand(args); }

const std::string kDemo = STRAND_SOURCE_DIR "/apps/scenarios/demo/spring_chain.yaml";

std::filesystem::path fresh_dir(const std::string& name) { return test::fresh_temp_dir("strand_cli_test_", name); }

TEST(Cli, RunWritesProbesAndRunJson) {
  const auto dir = fresh_dir("run");
  const Result r = strand_cmd("run " + kDemo + " --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string csv = test::read_file((dir / "probes.csv").string());
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,tip,tip_velocity,F");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 1001);  // header, t = 0 and 1000 steps
  const auto j = nlohmann::json::parse(test::read_file((dir / "run.json").string()));
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["steps"], 1000);
  EXPECT_EQ(j["newton_iterations"], 1000);  // linear: one iteration per step
  EXPECT_EQ(j["scenario"]["run"]["dt"], 0.005);
  EXPECT_GT(j["wall_seconds"].get<double>(), 0.0);
  bool found = false;
  for (const auto& p : j["plugins"]) found = found || (p["type"] == "newmark" && p["version"] == "1.0.0");
  EXPECT_TRUE(found) << j["plugins"].dump();
  std::filesystem::remove_all(dir);
}

TEST(Cli, SetChangesTheScenarioAndIsRecorded) {
  const auto dir = fresh_dir("set");
  const Result r = strand_cmd("run " + kDemo + " --out " + dir.string() + " --set run.dt=0.01 --set run.t_end=1");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(test::read_file((dir / "run.json").string()));
  EXPECT_EQ(j["steps"], 100);
  EXPECT_EQ(j["overrides"][0], "run.dt=0.01");
  EXPECT_EQ(j["scenario"]["run"]["t_end"], 1);
  std::filesystem::remove_all(dir);
}

TEST(Cli, ExistingResultsNeedForce) {
  const auto dir = fresh_dir("force");
  ASSERT_EQ(strand_cmd("run " + kDemo + " --out " + dir.string() + " --set run.t_end=1").code, 0);
  const Result again = strand_cmd("run " + kDemo + " --out " + dir.string() + " --set run.t_end=1");
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.output.find("already holds results"), std::string::npos) << again.output;
  EXPECT_EQ(strand_cmd("run " + kDemo + " --out " + dir.string() + " --set run.t_end=1 --force").code, 0);
  std::filesystem::remove_all(dir);
}

TEST(Cli, BadInputExitsWithCodeTwoAndALocatedMessage) {
  const Result r = strand_cmd("validate " + kDemo + " --set model.element_sets.springs.k=-5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("error: --set model.element_sets.springs.k=-5 model.element_sets[0].k: must be > 0 (got -5)"),
            std::string::npos)
      << r.output;
  const Result missing = strand_cmd("validate /nonexistent.yaml");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.output.find("/nonexistent.yaml: cannot open the scenario file"), std::string::npos);
}

TEST(Cli, ValidateSaysWhatItChecked) {
  const Result r = strand_cmd("validate " + kDemo);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("valid (5 nodes, 4 equations"), std::string::npos) << r.output;
}

TEST(Cli, PluginsJsonListsEveryTypeWithItsSchema) {
  const Result r = strand_cmd("plugins --json");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  bool newmark = false;
  for (const auto& t : j["types"])
    if (t["name"] == "newmark") {
      newmark = true;
      EXPECT_EQ(t["kind"], "integrator");
      EXPECT_EQ(t["parameters"][0]["name"], "beta");
      EXPECT_EQ(t["parameters"][0]["default"], 0.25);
    }
  EXPECT_TRUE(newmark);
  EXPECT_TRUE(j["problems"].empty()) << j["problems"].dump();
}

TEST(Cli, ScenarioReferenceInDocsIsUpToDate) {
  const Result r = strand_cmd("plugins --markdown");
  ASSERT_EQ(r.code, 0);
  EXPECT_EQ(r.output, test::read_file(STRAND_SOURCE_DIR "/docs/scenario-reference.md"))
      << "regenerate it: build/release/bin/strand plugins --markdown > docs/scenario-reference.md";
}

TEST(Cli, PlotWritesAPngAndNamesMissingColumns) {
  const auto dir = fresh_dir("plot");
  ASSERT_EQ(strand_cmd("run " + kDemo + " --out " + dir.string() + " --set run.t_end=1").code, 0);
  const std::string png = (dir / "tip.png").string();
  const Result ok = strand_cmd("plot " + dir.string() + " --y tip -o " + png);
  ASSERT_EQ(ok.code, 0) << ok.output;
  const std::string bytes = test::read_file(png);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  const Result bad = strand_cmd("plot " + dir.string() + " --y nope -o " + png);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("no column 'nope'; columns: t, tip, tip_velocity, F"), std::string::npos) << bad.output;
  std::filesystem::remove_all(dir);
}

TEST(Cli, InterruptKeepsTheResultsSoFar) {
  const auto dir = fresh_dir("interrupt");
  // A run far too long to finish, stopped by SIGINT after a moment.
  const Result r = strand_cmd_raw("timeout --preserve-status --signal=INT 1 " + std::string(STRAND_EXECUTABLE) +
                                  " run " + kDemo + " --out " + dir.string() + " --set run.t_end=1e6");
  EXPECT_EQ(r.code, 130) << r.output;
  EXPECT_NE(r.output.find("interrupted at t = "), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(test::read_file((dir / "run.json").string()));
  EXPECT_EQ(j["status"], "interrupted");
  const std::string csv = test::read_file((dir / "probes.csv").string());
  const auto rows = std::count(csv.begin(), csv.end(), '\n') - 1;
  EXPECT_GT(rows, 10);
  EXPECT_EQ(csv.back(), '\n');  // the last row is whole
  EXPECT_GE(j["steps"].get<long>() + 1, rows);
  std::filesystem::remove_all(dir);
}

TEST(Cli, ScenarioCannotLoadPluginsFromOutsideTheSearchPathUnlessAllowed) {
  // The demo with its tip force's history from the test plugin `test_two` (f = 2), found in a
  // directory the scenario names.
  const auto dir = fresh_dir("allow");
  std::filesystem::create_directories(dir);
  std::string yaml = test::read_file(kDemo);
  yaml.replace(yaml.find("format_version: 1"), 17,
               "format_version: 1\nplugins: {paths: [\"" STRAND_TEST_PLUGIN_DIR "\"]}");
  yaml.replace(yaml.find("value: 1.0}"), 11, "value: 1.0, history: {type: test_two}}");
  const std::string file = (dir / "scenario.yaml").string();
  std::ofstream(file) << yaml;
  const Result refused = strand_cmd("validate " + file);
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_NE(refused.output.find("is not on the plugin search path; plugins are code"), std::string::npos)
      << refused.output;
  EXPECT_NE(refused.output.find("--allow-plugin"), std::string::npos);
  const Result allowed = strand_cmd("validate " + file + " --allow-plugin " STRAND_TEST_PLUGIN_DIR);
  EXPECT_EQ(allowed.code, 0) << allowed.output;
  std::filesystem::remove_all(dir);
}

TEST(Cli, UnknownSubcommandIsAnError) {
  EXPECT_NE(strand_cmd("frobnicate").code, 0);
}

TEST(Cli, VersionIsTheProjectVersionAndThePluginAbi) {
  // The version project() gives in the top CMakeLists.txt, which the build passes to strand.
  const std::string cmake = test::read_file(STRAND_SOURCE_DIR "/CMakeLists.txt");
  // (std::regex is avoided: GCC 12 warns falsely inside it under -O1 with the sanitizers.)
  const std::string marker = "project(strand VERSION ";
  const std::size_t at = cmake.find(marker);
  ASSERT_NE(at, std::string::npos);
  const std::size_t begin = at + marker.size();
  const std::string version = cmake.substr(begin, cmake.find_first_not_of("0123456789.", begin) - begin);
  ASSERT_FALSE(version.empty());
  const Result r = strand_cmd("--version");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output, "strand " + version + " (plugin ABI " + std::to_string(STRAND_ABI_VERSION) + ")\n");
  // With a command after it, --version still only prints the version.
  const Result with_command = strand_cmd("--version validate /nonexistent.yaml");
  EXPECT_EQ(with_command.code, 0) << with_command.output;
  EXPECT_EQ(with_command.output, r.output);
}

TEST(Cli, EveryCommandIsListedWithItsHelp) {
  const Result r = strand_cmd("--help");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* line : {"run", "validate", "plugins", "modes", "stability", "sweep", "plot", "bench", "--version"})
    EXPECT_NE(r.output.find(line), std::string::npos) << line << " missing from:\n" << r.output;
  EXPECT_NE(r.output.find("check a scenario without running it"), std::string::npos) << r.output;
  // A command without its required options is bad input (2), naming the option.
  const Result missing = strand_cmd("sweep " + kDemo + " --out /tmp/strand_cli_test_never");
  EXPECT_EQ(missing.code, 2) << missing.output;
  EXPECT_NE(missing.output.find("--grid is required"), std::string::npos) << missing.output;
  const Result bench = strand_cmd("bench");
  EXPECT_EQ(bench.code, 2) << bench.output;
}

}  // namespace
}  // namespace strand
