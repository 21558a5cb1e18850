// The benchmark suite run briefly: the kernels, `strand bench newton` and scripts/bench --quick
// produce what docs/benchmarks.md is rendered from, with sane values. No time is asserted on.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/linalg/linear_solver.hpp"
#include "test_support.hpp"

namespace strand {
namespace {

using nlohmann::json;
using test::run_shell;
using test::run_strand;

json parse_json(const std::string& text, const std::string& what) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    ADD_FAILURE() << what << " is not JSON (" << e.what() << "):\n" << text;
    return json::object();
  }
}

json bench_newton(const std::string& args) {
  const auto r = run_strand("bench newton " + args + " --json");
  EXPECT_EQ(r.code, 0) << r.output;
  return parse_json(r.output, "bench newton output");
}

// --- the kernels --------------------------------------------------------------------------------

class Kernels : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto dir = test::fresh_temp_dir("strand_bench_", "kernels");
    std::filesystem::create_directories(dir);
    const auto out = dir / "kernels.json";
    const auto r = run_shell(std::string(STRAND_BENCH_KERNELS) +
                             " --benchmark_filter='^BM_Element|/10$|/4096$' --benchmark_min_time=0.001"
                             " --benchmark_out_format=json --benchmark_out=" + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    report_ = parse_json(test::read_file(out.string()), "kernels.json");
  }
  static const json* find(const std::string& name) {
    for (const auto& b : report_["benchmarks"])
      if (b.value("name", "") == name) return &b;
    return nullptr;
  }
  static json report_;
};
json Kernels::report_;

TEST_F(Kernels, NoKernelReportsAnError) {
  ASSERT_TRUE(report_.contains("benchmarks"));
  ASSERT_FALSE(report_["benchmarks"].empty());
  for (const auto& b : report_["benchmarks"]) EXPECT_FALSE(b.value("error_occurred", false)) << b.dump();
}

TEST_F(Kernels, EverySolverFactorsAndSolvesTheBeamMatrix) {
  for (const std::string& name : linear_solver_names()) {
    for (const char* kind : {"BM_Analyze/", "BM_Factorize/", "BM_Solve/"})
      EXPECT_NE(find(kind + name + "/10"), nullptr) << kind << name << "/10 missing";
    const json* solve = find("BM_Solve/" + name + "/10");
    if (solve == nullptr) continue;
    // The residual of the solution is computed from the matrix, not from the solver.
    EXPECT_LT((*solve)["rel_residual"].get<double>(), 1e-10) << name;
  }
}

TEST_F(Kernels, SystemSizesAreTheBeams) {
  const json* b = find("BM_SystemEvaluate/10");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ((*b)["elements"].get<double>(), 10);
  EXPECT_EQ((*b)["dofs"].get<double>(), 30);  // 11 nodes × 3, the clamped root's 3 fixed
  // Block tridiagonal over the 10 free nodes: 10 diagonal and 2 × 9 off-diagonal 3×3 blocks.
  EXPECT_EQ((*b)["nonzeros"].get<double>(), 9 * (10 + 2 * 9));
  EXPECT_EQ((*b)["bytes"].get<double>(), 16.0 * 252 + 24.0 * 30);
  EXPECT_GT((*b)["ns_per_dof"].get<double>(), 0.0);
}

TEST_F(Kernels, StreamReportsItsBandwidth) {
  for (const char* name : {"BM_StreamCopy/4096", "BM_StreamTriad/4096"}) {
    const json* b = find(name);
    ASSERT_NE(b, nullptr) << name;
    EXPECT_GT((*b)["bytes_per_second"].get<double>(), 0.0) << name;
  }
  EXPECT_EQ((*find("BM_StreamTriad/4096"))["bytes"].get<double>(), 24.0 * 4096);
}

// --- strand bench newton ------------------------------------------------------------------------

TEST(BenchNewton, ReportsTheWorkTimesAndMemoryOfTheRun) {
  const json j = bench_newton("--elements 10 --steps 3");
  EXPECT_EQ(j["benchmark"], "newton");
  EXPECT_EQ(j["elements"], 10);
  EXPECT_EQ(j["dofs"], 3 * (10 + 1) - 3);  // clamped: ux, uy, rz of the root fixed
  EXPECT_EQ(j["steps"], 3);
  EXPECT_EQ(j["completed"], true);
  EXPECT_GE(j["newton_iterations"].get<int>(), 3);  // at least one a step
  EXPECT_GE(j["max_newton_iterations_in_a_step"].get<int>(), 1);
  EXPECT_EQ(j["solver"], "auto");
  EXPECT_EQ(j["solver_used"], "banded");  // auto: a chain of elements numbered along it is banded
  EXPECT_GE(j["threads"].get<int>(), 1);
  const double total = j["seconds_total"], stepping = j["seconds_stepping"], setup = j["seconds_setup"];
  for (double s : {total, stepping, setup}) EXPECT_TRUE(std::isfinite(s) && s >= 0.0);
  EXPECT_LE(stepping + setup, total);
  EXPECT_DOUBLE_EQ(j["ns_per_dof_iteration"].get<double>(),
                   1e9 * stepping / (30.0 * j["newton_iterations"].get<double>()));
  const double cpu = j["cpu_seconds_stepping"];
  EXPECT_TRUE(std::isfinite(cpu) && cpu >= 0.0);
  EXPECT_LE(cpu, j["cpu_seconds_total"].get<double>());
  EXPECT_DOUBLE_EQ(j["cpu_ns_per_dof_iteration"].get<double>(), 1e9 * cpu / (30.0 * j["newton_iterations"].get<double>()));
  const double peak = j["peak_rss_bytes"], baseline = j["baseline_rss_bytes"];
  EXPECT_GT(baseline, 0.0);
  EXPECT_GE(peak, baseline);
  EXPECT_DOUBLE_EQ(j["bytes_per_dof"].get<double>(), peak / 30.0);
  const double after_scenario = j["rss_after_scenario_bytes"], after_system = j["rss_after_system_bytes"];
  EXPECT_GT(after_scenario, 0.0);
  EXPECT_LE(after_scenario, peak);
  EXPECT_LE(after_system, peak);
}

TEST(BenchNewton, HingedRootKeepsItsRotation) {
  const json j = bench_newton("--elements 10 --steps 1 --support hinged");
  EXPECT_EQ(j["dofs"], 3 * (10 + 1) - 2);
}

// The same scenario through `strand run`: the bench steps what the run steps.
TEST(BenchNewton, TipDeflectionIsThatOfStrandRun) {
  const auto dir = test::fresh_temp_dir("strand_bench_", "run");
  std::filesystem::create_directories(dir);
  const auto scenario = run_strand("bench newton --elements 20 --steps 5 --print-scenario");
  ASSERT_EQ(scenario.code, 0) << scenario.output;
  std::ofstream(dir / "bench.yaml") << scenario.output;
  const auto run = run_strand("run " + (dir / "bench.yaml").string() + " --out " + (dir / "out").string() + " --quiet");
  ASSERT_EQ(run.code, 0) << run.output;
  std::istringstream csv(test::read_file((dir / "out" / "probes.csv").string()));
  std::string line, last;
  while (std::getline(csv, line))
    if (!line.empty()) last = line;
  const double run_tip = std::stod(last.substr(last.rfind(',') + 1));
  const json j = bench_newton("--elements 20 --steps 5");
  EXPECT_NE(run_tip, 0.0);
  EXPECT_NEAR(j["tip_uy"].get<double>(), run_tip, 1e-12 * std::abs(run_tip));
}

TEST(BenchNewton, EverySolverGivesTheSameRun) {
  const json reference = bench_newton("--elements 10 --steps 3 --set run.solver=klu");
  for (const std::string& name : linear_solver_names()) {
    const json j = bench_newton("--elements 10 --steps 3 --set run.solver=" + name);
    EXPECT_EQ(j["solver"], name);
    if (name != "auto") {
      EXPECT_EQ(j["solver_used"], name);
    }
    EXPECT_EQ(j["completed"], true) << name;
    EXPECT_NEAR(j["tip_uy"].get<double>(), reference["tip_uy"].get<double>(),
                1e-8 * std::abs(reference["tip_uy"].get<double>()))
        << name;
  }
}

TEST(BenchNewton, WritesNoFilesUnlessAsked) {
  const auto dir = test::fresh_temp_dir("strand_bench_", "cwd");
  std::filesystem::create_directories(dir);
  const auto r = run_shell("cd " + dir.string() + " && " + STRAND_EXECUTABLE + " bench newton --elements 5 --steps 2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("bench newton: 5 elements, 15 DOFs, 2 steps"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  const auto out = run_strand("bench newton --elements 5 --steps 2 --json --out " + (dir / "out").string());
  ASSERT_EQ(out.code, 0) << out.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "probes.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "run.json"));
}

TEST(BenchNewton, BadArgumentsAreNamedWithExitCode2) {
  struct Case {
    std::string args, expected;
  };
  const Case cases[] = {
      {"--elements 0 --steps 3", "--elements"},
      {"--elements 10000001 --steps 3", "--elements"},
      {"--elements ten --steps 3", "--elements"},
      {"--elements 10 --steps 0", "--steps"},
      {"--elements 10", "--steps is required"},
      {"--elements 10 --steps 3 --support pinned", "--support"},
      {"--elements 10 --steps 3 --set run.solver=nope", "run.solver: expected one of"},
      {"--elements 10 --steps 3 --set run.bogus=1", "bogus"},
      {"--elements 10 --steps 3 --set nokey", "KEY=VALUE"},
  };
  for (const auto& c : cases) {
    const auto r = run_strand("bench newton " + c.args);
    EXPECT_EQ(r.code, 2) << c.args << ": " << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.args << ": " << r.output;
  }
  EXPECT_EQ(run_strand("bench").code, 2);
}

// --- scripts/bench --quick ----------------------------------------------------------------------

TEST(BenchScript, QuickRunRendersTheDocSectionFromItsJson) {
  const auto dir = test::fresh_temp_dir("strand_bench_", "script");
  std::filesystem::create_directories(dir);
  const auto doc = dir / "benchmarks.md";
  std::filesystem::copy_file(std::string(STRAND_SOURCE_DIR) + "/docs/benchmarks.md", doc);
  const auto r = run_shell(std::string(STRAND_SOURCE_DIR) + "/scripts/bench " + (dir / "out").string() +
                           " --quick --no-build --build-dir " + std::filesystem::path(STRAND_EXECUTABLE).parent_path().parent_path().string() +
                           " --doc " + doc.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* name : {"kernels.json", "newton.json", "open_loop.json", "machine.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / name)) << name;
  const json newton = parse_json(test::read_file((dir / "out" / "newton.json").string()), "newton.json");
  ASSERT_TRUE(newton.is_array());
  EXPECT_FALSE(newton.empty());
  const std::string text = test::read_file(doc.string());
  const auto begin = text.find("<!-- BEGIN scripts/bench -->"), end = text.find("<!-- END scripts/bench -->");
  ASSERT_NE(begin, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  EXPECT_LT(begin, end);
  EXPECT_NE(text.find("## Parameter sweeps"), std::string::npos);  // the hand-kept section stays
  const std::string section = text.substr(begin, end - begin);
  // Rows come from the JSON: the default solver's run at N = 10 names what auto chose.
  EXPECT_NE(section.find("Against the goals of issue #10"), std::string::npos) << section;
  EXPECT_NE(section.find("| 10 | 30 | auto → " + newton[0]["solver_used"].get<std::string>() + " |"), std::string::npos)
      << section;
}

}  // namespace
}  // namespace strand

namespace strand {
namespace {

// A stiff beam (EA = 1e8) under a tiny tip force (1e-3) from rest: 1e-8 of the predictor's
// ||R|| lies below the round-off of the internal forces (≈ ε·EA per equation), so Newton
// stalls there. The round-off plateau ends it as converged; without it the step fails.
TEST(BenchNewton, RoundoffPlateauEndsNewtonWhereTheRatioTestCannot) {
  const std::string stiff = "bench newton --elements 100 --steps 3 --set model.element_sets.beam.E=1e8 "
                            "--set loads.tip.value=1e-3 --set run.dt=1e-3 --set run.t_end=0.03";
  const auto with_plateau = run_strand(stiff + " --json");
  ASSERT_EQ(with_plateau.code, 0) << with_plateau.output;
  const json j = json::parse(with_plateau.output);
  EXPECT_EQ(j["step_cuts"], 0);
  const auto without = run_strand(stiff + " --set integrator.roundoff_plateau=0");
  EXPECT_NE(without.code, 0) << without.output;
  EXPECT_NE(without.output.find("Newton did not converge"), std::string::npos) << without.output;
}

}  // namespace
}  // namespace strand
