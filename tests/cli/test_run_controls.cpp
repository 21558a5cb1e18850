// The run: keys that change how the time loop goes, end to end through `strand run`:
// run.step_control (restarted bit for bit from a checkpoint in the middle, with rejected steps
// before and after it), run.fixed_step (a Newton failure stops the run: exit 1, results kept,
// run.json says why) and run.check_tangents (the worst tangent entry in the summary and
// run.json; a wrong tangent stops the run naming the element set and the entry). And their
// input errors, located.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/run/checkpoint.hpp"
#include "test_support.hpp"

namespace strand {
namespace {

namespace fs = std::filesystem;

const std::string kClosedLoop = STRAND_SOURCE_DIR "/apps/scenarios/slewing/closed_loop.yaml";

fs::path fresh_dir(const std::string& name) { return test::fresh_temp_dir("strand_run_controls_", name); }

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

nlohmann::json run_json(const fs::path& out) { return nlohmann::json::parse(bytes_of(out / "run.json")); }

std::vector<fs::path> checkpoints_in(const fs::path& out) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(out / "checkpoints"))
    if (e.path().extension() == ".ckpt") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// probes.csv's data rows.
long rows_of(const fs::path& out) {
  const std::string csv = bytes_of(out / "probes.csv");
  return static_cast<long>(std::count(csv.begin(), csv.end(), '\n')) - 1;
}

// ---------------------------------------------------------------------------------------
// run.step_control

class StepControlRestart : public testing::TestWithParam<std::string> {};

TEST_P(StepControlRestart, ContinuesBitForBitFromACheckpointInTheMiddle) {
  // The closed loop with error control up to Δt = 1.5: steps rejected all along. The run is
  // restarted from its middle checkpoint in a copy of its folder (later checkpoints and
  // run.json removed, as a killed run leaves them); everything comes out the same.
  const std::string args = kClosedLoop + " --set run.dt=1.5 --set 'run.step_control={relative_tolerance: 1.0e-4}'" +
                           " --set 'integrator=" + GetParam() + "'";
  const fs::path full = fresh_dir("full");
  const auto first = test::run_strand("run " + args + " --out " + full.string() +
                                      " --checkpoint-every 10 --checkpoint-keep 0 --quiet");
  ASSERT_EQ(first.code, 0) << first.output;
  const nlohmann::json j = run_json(full);
  const std::vector<fs::path> all = checkpoints_in(full);
  ASSERT_GE(all.size(), 3u);
  // The first checkpoint with half the rejections behind it: rejected steps on both sides.
  const int rejections = j["step_rejections"].get<int>();
  fs::path from;
  int rejections_before = 0;
  for (const fs::path& c : all) {
    rejections_before = read_checkpoint(c).loop.report.error_rejections;
    if (2 * rejections_before >= rejections) {
      from = c;
      break;
    }
  }
  ASSERT_GT(rejections_before, 0);
  ASSERT_LT(rejections_before, rejections) << "rejections after the checkpoint too";
  ASSERT_NE(from, all.back());

  const fs::path copy = fresh_dir("copy");
  fs::copy(full, copy, fs::copy_options::recursive);
  for (const fs::path& c : checkpoints_in(copy))
    if (c.filename() > from.filename()) fs::remove(c);
  fs::remove(copy / "run.json");
  const auto again = test::run_strand("run " + args + " --out " + copy.string() + " --restart " +
                                      (copy / "checkpoints" / from.filename()).string() +
                                      " --checkpoint-every 10 --checkpoint-keep 0 --quiet");
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_EQ(bytes_of(copy / "probes.csv"), bytes_of(full / "probes.csv"));
  nlohmann::json a = run_json(full), b = run_json(copy);
  for (auto* x : {&a, &b}) {
    x->erase("wall_seconds");
    x->erase("stepping_seconds");
  }
  EXPECT_EQ(a, b);
  EXPECT_EQ(bytes_of(copy / "checkpoints" / all.back().filename()), bytes_of(all.back()))
      << "the last checkpoint (state, integrator, controllers, step size) differs";
  std::printf("[ step control restart ] %s: %ld steps, %d rejected (%d before the checkpoint restarted from)\n",
              GetParam().c_str(), j["steps"].get<long>(), j["step_rejections"].get<int>(), rejections_before);
  fs::remove_all(full);
  fs::remove_all(copy);
}

std::string integrator_name(const testing::TestParamInfo<std::string>& info) {
  static const std::vector<std::string> names = {"newmark", "hht", "generalized_alpha"};
  return names[info.index];
}

INSTANTIATE_TEST_SUITE_P(Integrators, StepControlRestart,
                         testing::Values("{type: newmark}", "{type: hht, alpha: -0.05}",
                                         "{type: generalized_alpha, rho_inf: 0.8}"),
                         integrator_name);

TEST(StepControl, RunJsonListsTheRejectionsAmongTheCuts) {
  const fs::path out = fresh_dir("rejections");
  const auto r = test::run_strand("run " + kClosedLoop + " --set run.dt=1.5 --set 'run.step_control={}' --out " +
                                  out.string() + " --quiet");
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = run_json(out);
  int listed = 0;
  for (const auto& c : j["step_cuts"])
    if (c["reason"].get<std::string>().rfind("local error η = ", 0) == 0) {
      ++listed;
      EXPECT_LT(c["dt_next"].get<double>(), c["dt_failed"].get<double>()) << c.dump();
    }
  EXPECT_GT(listed, 0);
  EXPECT_EQ(listed, j["step_rejections"].get<int>());
  EXPECT_EQ(rows_of(out), j["steps"].get<long>() + 1);
  fs::remove_all(out);
}

TEST(StepControl, WithoutTheKeyRunJsonHasNoRejectionCount) {
  const fs::path out = fresh_dir("plain");
  ASSERT_EQ(test::run_strand("run " + kClosedLoop + " --set run.t_end=3 --out " + out.string() + " --quiet").code, 0);
  EXPECT_FALSE(run_json(out).contains("step_rejections"));
  EXPECT_FALSE(run_json(out).contains("tangent_check"));
  fs::remove_all(out);
}

// ---------------------------------------------------------------------------------------
// run.fixed_step

TEST(FixedStep, ANewtonFailureStopsTheRunInsteadOfCuttingTheStep) {
  // Δt = 1.5 on the closed loop: Newton fails at some step, which the driver otherwise halves
  // (tests/validation/test_step_control.cpp); with fixed_step the run stops there.
  const fs::path out = fresh_dir("fixed");
  const auto r = test::run_strand("run " + kClosedLoop + " --set run.dt=1.5 --set run.fixed_step=true --out " +
                                  out.string() + " --quiet");
  ASSERT_EQ(r.code, 1) << r.output;
  for (const char* part : {"the run stopped early: at t = ", "(dt = 1.5", "Newton did not converge",
                           "run.fixed_step is true, so the step is not cut", "results up to t = "})
    EXPECT_NE(r.output.find(part), std::string::npos) << part << "\n" << r.output;
  const nlohmann::json j = run_json(out);
  EXPECT_EQ(j["status"], "failed");
  EXPECT_NE(j["message"].get<std::string>().find("run.fixed_step is true"), std::string::npos);
  EXPECT_TRUE(j["step_cuts"].empty());
  EXPECT_FALSE(j["last_residuals"].empty());
  EXPECT_LT(j["t_reached"].get<double>(), 30.0);
  EXPECT_EQ(rows_of(out), j["steps"].get<long>() + 1);  // every accepted step kept
  fs::remove_all(out);
}

TEST(FixedStep, ARunThatConvergesIsTheSameWithIt) {
  // Without failures the key changes nothing: the same probes.csv bytes.
  const fs::path a = fresh_dir("fixed_a"), b = fresh_dir("fixed_b");
  ASSERT_EQ(test::run_strand("run " + kClosedLoop + " --set run.t_end=6 --out " + a.string() + " --quiet").code, 0);
  ASSERT_EQ(test::run_strand("run " + kClosedLoop + " --set run.t_end=6 --set run.fixed_step=true --out " + b.string() +
                             " --quiet").code,
            0);
  EXPECT_EQ(bytes_of(a / "probes.csv"), bytes_of(b / "probes.csv"));
  fs::remove_all(a);
  fs::remove_all(b);
}

// ---------------------------------------------------------------------------------------
// run.check_tangents

TEST(CheckTangents, TheSlewingClosedLoopPassesAndReportsItsWorstEntry) {
  const fs::path out = fresh_dir("tangents");
  const auto r = test::run_strand("run " + kClosedLoop + " --set run.t_end=3 --set run.check_tangents=true --out " +
                                  out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("run.check_tangents: worst tangent entry at t = 0: "), std::string::npos) << r.output;
  const nlohmann::json c = run_json(out)["tangent_check"];
  EXPECT_TRUE(c["passed"].get<bool>()) << c.dump(2);
  EXPECT_DOUBLE_EQ(c["tolerance"].get<double>(), 1e-6);
  EXPECT_GT(c["tangents_checked"].get<int>(), 10);  // the beam's elements and the controller
  EXPECT_LE(c["worst"]["relative_error"].get<double>(), 1e-6);
  for (const char* key : {"where", "matrix", "row", "column", "row_dof", "column_dof", "analytic", "finite_difference"})
    EXPECT_TRUE(c["worst"].contains(key)) << key;
  std::printf("[ check tangents ] closed loop: %s\n", c["summary"].get<std::string>().c_str());
  fs::remove_all(out);
}

// A spring whose ∂P/∂d entry (2, 0) is half its value (tests/plugins/bad_tangent.cpp).
fs::path bad_tangent_scenario(const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path file = dir / "bad_tangent.yaml";
  std::ofstream(file) << "format_version: 1\n"
                         "plugins: {paths: [\"" STRAND_TEST_PLUGIN_DIR "\"]}\n"
                         "model:\n"
                         "  nodes: [{name: a, x: 0}, {name: b, x: 1}]\n"
                         "  element_sets:\n"
                         "    - {name: good, type: linear_spring, k: 10, connectivity: [[a, b]]}\n"
                         "    - {name: wrong, type: test_bad_tangent_spring, k: 10, connectivity: [[a, b]]}\n"
                         "    - {name: mass, type: point_mass, m: 1, connectivity: [[b]]}\n"
                         "constraints: [{type: fixed, node: a}]\n"
                         "integrator: {type: newmark}\n"
                         "run: {t_end: 1, dt: 0.1, check_tangents: true}\n"
                         "output: {probes: [{name: x, node: b, dof: ux}]}\n";
  return file;
}

TEST(CheckTangents, AWrongTangentStopsTheRunNamingTheElementSetAndTheEntry) {
  const fs::path dir = fresh_dir("bad_tangent");
  const fs::path out = dir / "out";
  const auto r = test::run_shell("env STRAND_PLUGIN_PATH=" STRAND_TEST_PLUGIN_DIR " " STRAND_EXECUTABLE " run " +
                                 bad_tangent_scenario(dir).string() + " --out " + out.string() + " --quiet 2>&1");
  ASSERT_EQ(r.code, 1) << r.output;
  for (const char* part : {"the run stopped early: run.check_tangents: a tangent differs from its finite difference",
                           "element set 'wrong' (test_bad_tangent_spring), element 0, dP/dd(2, 0) [b.ux, a.ux]",
                           "relative error 0.5 (tolerance 1e-06"})
    EXPECT_NE(r.output.find(part), std::string::npos) << part << "\n" << r.output;
  const nlohmann::json j = run_json(out);
  EXPECT_EQ(j["status"], "failed");
  EXPECT_EQ(j["steps"], 0);
  EXPECT_EQ(rows_of(out), 1);  // the initial state is kept
  const nlohmann::json& worst = j["tangent_check"]["worst"];
  EXPECT_FALSE(j["tangent_check"]["passed"].get<bool>());
  EXPECT_EQ(worst["where"], "element set 'wrong' (test_bad_tangent_spring), element 0");
  EXPECT_EQ(worst["matrix"], "dP/dd");
  EXPECT_EQ(worst["row"], 2);
  EXPECT_EQ(worst["column"], 0);
  EXPECT_NEAR(worst["relative_error"].get<double>(), 0.5, 1e-6);

  // A looser tolerance lets it run.
  const fs::path loose = dir / "loose";
  const auto ok = test::run_shell("env STRAND_PLUGIN_PATH=" STRAND_TEST_PLUGIN_DIR " " STRAND_EXECUTABLE " run " +
                                  bad_tangent_scenario(dir).string() + " --set run.tangent_tolerance=0.6 --out " +
                                  loose.string() + " --quiet 2>&1");
  EXPECT_EQ(ok.code, 0) << ok.output;
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------
// Input errors

const std::string kOscillator =
    "format_version: 1\n"
    "model:\n"
    "  nodes: [{name: n0, x: 0}, {name: n1, x: 1}]\n"
    "  element_sets:\n"
    "    - {name: spring, type: linear_spring, k: 1, connectivity: [[n0, n1]]}\n"
    "    - {name: mass, type: point_mass, m: 1, connectivity: [[n1]]}\n"
    "constraints: [{type: fixed, node: n0}, {type: fixed, node: n1, dofs: [uy]}]\n"
    "integrator: {type: newmark}\n"
    "run: {t_end: 1, dt: 0.1}\n";

TEST(RunControlErrors, AreLocatedAndSayWhatIsExpected) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"run.step_control={relative_tolerance: -1}", "run.step_control.relative_tolerance: must be > 0 (got -1)"},
      {"run.step_control={rtol: 1}", "run.step_control"},
      {"run.step_control=3", "run.step_control"},
      {"run.tangent_tolerance=1e-3", "run.tangent_tolerance: is used only with check_tangents: true"},
      {"run.fixed_step=yes please", "run.fixed_step"},
  };
  for (const auto& [override, expected] : cases) {
    const std::string message = test::scenario_error(kOscillator, {override});
    EXPECT_NE(message.find(expected), std::string::npos) << override << ": " << message;
  }
  // In the file: located at the line.
  std::string in_file = kOscillator;
  in_file.replace(in_file.find("dt: 0.1}"), 8, "dt: 0.1, step_control: {absolute_tolerance: 0}}");
  const std::string located = test::scenario_error(in_file);
  EXPECT_EQ(located.rfind("test.yaml:9:", 0), 0u) << located;
  EXPECT_NE(located.find("run.step_control.absolute_tolerance: must be > 0 (got 0)"), std::string::npos) << located;
  const std::string both = test::scenario_error(kOscillator, {"run.fixed_step=true", "run.step_control={}"});
  EXPECT_NE(both.find("run.fixed_step: cannot be true with run.step_control"), std::string::npos) << both;
  const std::string energy = test::scenario_error(kOscillator, {"integrator={type: energy_momentum}", "run.step_control={}"});
  EXPECT_NE(energy.find("run.step_control: step control needs an integrator of the Newmark family"), std::string::npos)
      << energy;
  EXPECT_NE(energy.find("'energy_momentum'"), std::string::npos) << energy;
  EXPECT_EQ(test::scenario_error(kOscillator, {"run.step_control={absolute_tolerance: 1e-9}", "run.check_tangents=true",
                                               "run.tangent_tolerance=1e-5"}),
            "");
}

}  // namespace
}  // namespace strand
