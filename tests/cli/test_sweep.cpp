// strand sweep and strand stability end to end: threads and processes give the same
// sweep.csv, --resume computes only the missing points, a failing point is a row, Ctrl-C
// keeps the finished rows; the stability JSON; the heat map of strand plot.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/analysis/sweep.hpp"
#include "test_support.hpp"

namespace strand {
namespace {

using Result = test::CommandResult;
Result shell(const std::string& command_line) { return test::run_shell(command_line); }
Result strand_cmd(const std::string& args) { return test::run_strand(args); }

const std::string kClosedLoop = STRAND_SOURCE_DIR "/apps/scenarios/slewing/closed_loop.yaml";

std::filesystem::path fresh_dir(const std::string& name) { return test::fresh_temp_dir("strand_sweep_test_", name); }

// A small sweep: 3 × 3 points of a short run (t = 8, past the maneuver's T = 5).
const std::string kSmallSweep = kClosedLoop +
                                " --set run.t_end=8 --grid controllers.slew.alpha1=0.1:0.3:3"
                                " --grid controllers.slew.beta_c=0:0.6:3 --cutoff nyquist --quiet";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) lines.push_back(line);
  return lines;
}

nlohmann::json json_file(const std::filesystem::path& path) {
  return nlohmann::json::parse(test::read_file(path.string()));
}

TEST(Sweep, GridAxesAndPointOrder) {
  const GridAxis a = parse_grid_axis("controllers.slew.alpha1=0:0.4:41");
  EXPECT_EQ(a.key, "controllers.slew.alpha1");
  EXPECT_EQ(a.count, 41);
  EXPECT_EQ(a.value(30), 0.3);  // as typed, not 0.30000000000000004
  EXPECT_EQ(a.value(40), 0.4);
  EXPECT_EQ(shortest_text(a.value(7)), "0.07");
  EXPECT_THROW(parse_grid_axis("alpha1=0:1"), Error);
  EXPECT_THROW(parse_grid_axis("alpha1=0:1:0"), Error);
  EXPECT_THROW(parse_grid_axis("alpha1=0:x:3"), Error);
  SweepDefinition d;
  d.axes = {parse_grid_axis("a=0:1:2"), parse_grid_axis("b=10:30:3")};
  EXPECT_EQ(d.point_count(), 6);
  EXPECT_EQ(d.point_values(0), (std::vector<double>{0, 10}));
  EXPECT_EQ(d.point_values(2), (std::vector<double>{0, 30}));  // the last axis varies fastest
  EXPECT_EQ(d.point_values(3), (std::vector<double>{1, 10}));
  EXPECT_EQ(d.grid_overrides(5), (std::vector<std::string>{"a=1", "b=30"}));
}

TEST(Sweep, ThreadsGiveTheSameFileAsOneThread) {
  const auto one = fresh_dir("one"), two = fresh_dir("two");
  const Result r1 = strand_cmd("sweep " + kSmallSweep + " --jobs 1 --out " + one.string());
  ASSERT_EQ(r1.code, 0) << r1.output;
  const Result r2 = strand_cmd("sweep " + kSmallSweep + " --jobs 2 --out " + two.string());
  ASSERT_EQ(r2.code, 0) << r2.output;
  const std::string csv = test::read_file((one / "sweep.csv").string());
  EXPECT_EQ(csv, test::read_file((two / "sweep.csv").string()));  // byte for byte, in grid order
  const auto lines = lines_of(csv);
  ASSERT_EQ(lines.size(), 10u);
  EXPECT_EQ(lines[0],
            "index,controllers.slew.alpha1,controllers.slew.beta_c,status,stable,largest_real_part,"
            "stable_below_cutoff,largest_real_part_below_cutoff,fuel,max_abs_v,max_abs_v_after,v_growth,steps,"
            "newton_iterations,step_cuts,t_reached,reason");
  EXPECT_EQ(lines[1].substr(0, 12), "0,0.1,0,ok,1");
  EXPECT_EQ(lines[9].substr(0, 14), "8,0.3,0.6,ok,0");  // the highest mesh mode grows at β_c = 0.6 ...
  EXPECT_NE(lines[9].find(",ok,0,"), std::string::npos);
  const auto j = json_file(two / "sweep.json");
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["points"], 9);
  EXPECT_EQ(j["jobs"], 2);
  std::filesystem::remove_all(one);
  std::filesystem::remove_all(two);
}

TEST(Sweep, ResumeComputesOnlyTheMissingPoints) {
  const auto full = fresh_dir("full"), part = fresh_dir("part");
  ASSERT_EQ(strand_cmd("sweep " + kSmallSweep + " --jobs 2 --out " + full.string()).code, 0);
  const std::string complete = test::read_file((full / "sweep.csv").string());
  ASSERT_EQ(strand_cmd("sweep " + kSmallSweep + " --jobs 2 --out " + part.string()).code, 0);
  // Keep rows 2, 5 and 7 in another order, and half a row, as a killed sweep leaves them.
  const auto lines = lines_of(complete);
  {
    std::ofstream f(part / "sweep.csv", std::ios::trunc);
    f << lines[0] << "\n" << lines[8] << "\n" << lines[3] << "\n" << lines[6] << "\n" << lines[2].substr(0, 9);
  }
  const Result r = strand_cmd("sweep " + kSmallSweep + " --jobs 2 --resume --out " + part.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(test::read_file((part / "sweep.csv").string()), complete);
  const auto j = json_file(part / "sweep.json");
  EXPECT_EQ(j["done_before_this_run"], 3);
  EXPECT_EQ(j["done"], 9);

  // Nothing left: --resume computes nothing and leaves the file as it is.
  const Result again = strand_cmd("sweep " + kSmallSweep + " --resume --out " + part.string());
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_EQ(json_file(part / "sweep.json")["done_before_this_run"], 9);
  EXPECT_EQ(test::read_file((part / "sweep.csv").string()), complete);
  std::filesystem::remove_all(full);
  std::filesystem::remove_all(part);
}

TEST(Sweep, AnExistingSweepNeedsResumeOrForceAndTheSameGrid) {
  const auto dir = fresh_dir("existing");
  const std::string sweep = kClosedLoop + " --stability --grid controllers.slew.beta_c=0:1:3 --quiet --out " + dir.string();
  ASSERT_EQ(strand_cmd("sweep " + sweep).code, 0);
  const Result again = strand_cmd("sweep " + sweep);
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.output.find("--resume"), std::string::npos) << again.output;
  EXPECT_EQ(strand_cmd("sweep " + sweep + " --force").code, 0);
  const Result other = strand_cmd("sweep " + kClosedLoop + " --stability --grid controllers.slew.beta_c=0:1:5 --resume --out " +
                                  dir.string());
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.output.find("defined differently"), std::string::npos) << other.output;
  std::filesystem::remove_all(dir);
}

TEST(Sweep, AFailingPointIsARowNotAnAbort) {
  // β_c = 1 is unstable: the run is stopped when |v| passes --blowup. Δt = −0.3 is not a valid
  // scenario: that point's row says why. The other points complete.
  const auto dir = fresh_dir("failing");
  const Result r = strand_cmd("sweep " + kClosedLoop +
                              " --set run.t_end=30 --grid run.dt=0.3:-0.3:2 --grid controllers.slew.beta_c=0:1:2"
                              " --blowup 8 --growth-bound 0 --quiet --jobs 2 --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto lines = lines_of(test::read_file((dir / "sweep.csv").string()));
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[1].substr(0, 11), "0,0.3,0,ok,");
  EXPECT_EQ(lines[2].substr(0, 15), "1,0.3,1,failed,");
  EXPECT_NE(lines[2].find("passed the blow-up bound 8 at t = "), std::string::npos) << lines[2];
  EXPECT_EQ(lines[3].substr(0, 16), "2,-0.3,0,failed,");
  EXPECT_NE(lines[3].find("run.dt"), std::string::npos) << lines[3];
  EXPECT_EQ(json_file(dir / "sweep.json")["failed"], 3);
  std::filesystem::remove_all(dir);
}

// After the maneuver, a run whose |v| outgrows 1.5 × the maneuver's own largest |v| is stopped
// as growing (the default); the stable point's vibration only decays, so it stays below.
TEST(Sweep, ARunOutgrowingTheManeuverIsStoppedAsGrowing) {
  const auto dir = fresh_dir("growth");
  const std::string args = "sweep " + kClosedLoop +
                           " --set controllers.slew.alpha2=0 --set run.t_end=60 --grid controllers.slew.beta_c=0.3:0.8:2"
                           " --quiet --jobs 2 --out ";
  ASSERT_EQ(strand_cmd(args + dir.string()).code, 0);
  const auto lines = lines_of(test::read_file((dir / "sweep.csv").string()));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[1].substr(0, 9), "0,0.3,ok,") << lines[1];
  EXPECT_EQ(lines[2].substr(0, 13), "1,0.8,failed,") << lines[2];
  EXPECT_NE(lines[2].find(" x the largest |v| up to T = 5 ("), std::string::npos) << lines[2];
  EXPECT_NE(lines[2].find("the vibration after the maneuver grows"), std::string::npos) << lines[2];
  EXPECT_EQ(json_file(dir / "sweep.json")["definition"]["growth_bound"], 1.5);

  // The bound is 1.5 × that |v|: the stopping |v| and the one up to T in the reason agree.
  const std::string& row = lines[2];
  const auto number_after = [&](const std::string& key) { return std::stod(row.substr(row.find(key) + key.size())); };
  const double stopped = number_after("|v| = "), before = number_after("up to T = 5 (");
  EXPECT_GT(stopped, 1.5 * before);
  EXPECT_GT(before, 1.0);

  // --growth-bound 0: only the blow-up bound (1.5 L = 15) stops the run, later.
  const auto off = fresh_dir("growth_off");
  ASSERT_EQ(strand_cmd(args + off.string() + " --growth-bound 0").code, 0);
  const auto off_lines = lines_of(test::read_file((off / "sweep.csv").string()));
  ASSERT_EQ(off_lines.size(), 3u);
  EXPECT_EQ(off_lines[1], lines[1]);
  EXPECT_NE(off_lines[2].find("passed the blow-up bound 15"), std::string::npos) << off_lines[2];
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(off);
}

// The closed loop with its own probes and sweep: block in place of the file's (`block` is
// YAML text starting with "sweep:", or "" for none), written to `dir`/scenario.yaml.
std::string scenario_with_sweep_block(const std::filesystem::path& dir, const std::string& block) {
  std::string text = test::read_file(kClosedLoop);
  text = text.substr(0, text.find("output:"));
  text += "output:\n  probes:\n    - {signal: slew.theta1}\n    - {signal: slew.fuel, name: spent}\n"
          "    - {signal: slew.v, name: tip}\n" + block;
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "scenario.yaml").string();
  std::ofstream(file) << text;
  return file;
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream s(line);
  for (std::string field; std::getline(s, field, ',');) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();  // an empty last field
  return fields;
}

// A scenario without `v` and `fuel` probes names what its sweep reports: the columns are its
// probes' names, and the numbers those of the same signals under the slewing file's names.
TEST(SweepBlock, TheScenarioNamesTheColumnsItsSweepReports) {
  const auto dir = fresh_dir("block");
  const std::string grid = " --set run.t_end=8 --grid controllers.slew.alpha1=0.1:0.3:2 --quiet --out ";
  const std::string own = scenario_with_sweep_block(dir, "sweep:\n  final: [theta1, spent]\n  peak: tip\n");
  ASSERT_EQ(strand_cmd("sweep " + own + grid + (dir / "own").string()).code, 0);
  ASSERT_EQ(strand_cmd("sweep " + kClosedLoop + grid + (dir / "file").string()).code, 0);
  const auto lines = lines_of(test::read_file((dir / "own" / "sweep.csv").string()));
  const auto reference = lines_of(test::read_file((dir / "file" / "sweep.csv").string()));
  ASSERT_EQ(lines.size(), 3u);
  ASSERT_EQ(reference.size(), 3u);
  EXPECT_EQ(lines[0],
            "index,controllers.slew.alpha1,status,stable,largest_real_part,stable_below_cutoff,"
            "largest_real_part_below_cutoff,theta1,spent,max_abs_tip,max_abs_tip_after,tip_growth,steps,"
            "newton_iterations,step_cuts,t_reached,reason");
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto f = fields_of(lines[i]), g = fields_of(reference[i]);
    ASSERT_EQ(f.size(), 17u) << lines[i];
    ASSERT_EQ(g.size(), 16u) << reference[i];
    EXPECT_EQ(f[2], "ok");
    for (int k = 0; k < 5; ++k) EXPECT_EQ(f[2 + k], g[2 + k]) << k;  // status and stability
    EXPECT_GT(std::abs(std::stod(f[7])), 1.0);                       // θ1 near π/2 at t = 8
    for (int k = 0; k < 4; ++k) EXPECT_EQ(f[8 + k], g[7 + k]) << k;  // fuel, the peaks of v
    for (int k = 0; k < 5; ++k) EXPECT_EQ(f[12 + k], g[11 + k]) << k;
  }
  std::filesystem::remove_all(dir);
}

// Without a sweep: block a sweep reports no probe (and watches none): the same rows without
// the four columns. --blowup then has nothing to act on: an error.
TEST(SweepBlock, WithoutTheBlockNoProbeColumns) {
  const auto dir = fresh_dir("no_block");
  const std::string plain = scenario_with_sweep_block(dir, "");
  const std::string grid = " --set run.t_end=8 --grid controllers.slew.alpha1=0.2:0.2:1 --quiet --out ";
  ASSERT_EQ(strand_cmd("sweep " + plain + grid + (dir / "out").string()).code, 0);
  ASSERT_EQ(strand_cmd("sweep " + kClosedLoop + grid + (dir / "file").string()).code, 0);
  const auto lines = lines_of(test::read_file((dir / "out" / "sweep.csv").string()));
  const auto reference = lines_of(test::read_file((dir / "file" / "sweep.csv").string()));
  ASSERT_EQ(lines.size(), 2u);
  ASSERT_EQ(reference.size(), 2u);
  EXPECT_EQ(lines[0],
            "index,controllers.slew.alpha1,status,stable,largest_real_part,stable_below_cutoff,"
            "largest_real_part_below_cutoff,steps,newton_iterations,step_cuts,t_reached,reason");
  EXPECT_EQ(lines[1].substr(0, 9), "0,0.2,ok,");
  const auto f = fields_of(lines[1]), g = fields_of(reference[1]);
  ASSERT_EQ(f.size(), 12u);
  ASSERT_EQ(g.size(), 16u);
  for (int k = 0; k < 7; ++k) EXPECT_EQ(f[k], g[k]) << k;
  for (int k = 7; k < 12; ++k) EXPECT_EQ(f[k], g[k + 4]) << k;  // the same run, steps to reason
  const Result blowup = strand_cmd("sweep " + plain + " --grid controllers.slew.alpha1=0.2:0.2:1 --blowup 8 --out " +
                                   (dir / "blowup").string());
  EXPECT_EQ(blowup.code, 2);
  EXPECT_NE(blowup.output.find("sweep: {peak: PROBE}"), std::string::npos) << blowup.output;
  std::filesystem::remove_all(dir);
}

// The block is validated like every other: a bad key, an unknown probe and a column name the
// sweep already has are errors naming the file, the line and the key.
TEST(SweepBlock, ABadBlockIsALocatedError) {
  const auto dir = fresh_dir("bad_block");
  auto error_of = [&](const std::string& block) {
    const std::string file = scenario_with_sweep_block(dir, block);
    const Result r = strand_cmd("sweep " + file + " --grid controllers.slew.alpha1=0.2:0.2:1 --out " + (dir / "out").string());
    EXPECT_EQ(r.code, 2) << r.output;
    return r.output;
  };
  const std::string file = (dir / "scenario.yaml").string();
  const std::string bad_key = error_of("sweep:\n  final: [spent]\n  peek: tip\n");
  EXPECT_NE(bad_key.find(file + ":"), std::string::npos) << bad_key;
  EXPECT_NE(bad_key.find(" sweep.peek: unknown key 'peek'; expected one of: final, peak"), std::string::npos) << bad_key;
  const std::string unknown = error_of("sweep: {peak: v}\n");
  EXPECT_NE(unknown.find(" sweep.peak: unknown probe 'v'; probes: theta1, spent, tip"), std::string::npos) << unknown;
  const std::string twice = error_of("sweep: {final: [spent, spent]}\n");
  EXPECT_NE(twice.find("sweep.final: probe 'spent' is listed twice"), std::string::npos) << twice;
  // The same file is refused by every command, not only by sweeps.
  EXPECT_EQ(strand_cmd("validate " + file).code, 2);
  const std::string clash = strand_cmd("sweep " + scenario_with_sweep_block(dir, "sweep: {final: [steps]}\n") +
                                       " --set output.probes[1].name=steps --grid controllers.slew.alpha1=0.2:0.2:1 --out " +
                                       (dir / "out").string()).output;
  EXPECT_NE(clash.find("sweep.csv would have two columns 'steps'"), std::string::npos) << clash;
  std::filesystem::remove_all(dir);
}

TEST(Sweep, InterruptKeepsTheFinishedRows) {
  const auto dir = fresh_dir("interrupt");
  const std::string sweep = kClosedLoop + " --set run.t_end=30 --grid controllers.slew.alpha1=0:0.4:20000 --jobs 2 --quiet --out " +
                            dir.string();
  const Result r =
      shell("timeout --preserve-status --signal=INT 1.5 " + std::string(STRAND_EXECUTABLE) + " sweep " + sweep);
  EXPECT_EQ(r.code, 130) << r.output;
  EXPECT_NE(r.output.find("--resume completes it"), std::string::npos) << r.output;
  EXPECT_EQ(json_file(dir / "sweep.json")["status"], "interrupted");
  const std::string csv = test::read_file((dir / "sweep.csv").string());
  EXPECT_EQ(csv.back(), '\n');  // whole rows only
  const auto rows = lines_of(csv).size() - 1;
  EXPECT_GT(rows, 2u);
  EXPECT_LT(rows, 20000u);  // a grid far too large to finish in 1.5 s, however fast the machine
  std::filesystem::remove_all(dir);
}

#ifdef STRAND_TEST_MPIEXEC
TEST(Sweep, TwoMpiProcessesWriteTheThreadedFile) {
  const auto threads = fresh_dir("mpi_threads"), ranks = fresh_dir("mpi_ranks");
  ASSERT_EQ(strand_cmd("sweep " + kSmallSweep + " --jobs 2 --out " + threads.string()).code, 0);
  // Under AddressSanitizer (otherwise ignored): full allocation stacks for the ranks, so that
  // tests/sanitizers/lsan.supp can name Open MPI's own leaks.
  const Result r = shell("ASAN_OPTIONS=\"${ASAN_OPTIONS:-}:fast_unwind_on_malloc=0\" " + std::string(STRAND_TEST_MPIEXEC) +
                         " --allow-run-as-root --oversubscribe -np 2 " + STRAND_EXECUTABLE + " sweep " + kSmallSweep +
                         " --mpi --out " + ranks.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(test::read_file((ranks / "sweep.csv").string()), test::read_file((threads / "sweep.csv").string()));
  EXPECT_EQ(json_file(ranks / "sweep.json")["ranks"], 2);
  std::filesystem::remove_all(threads);
  std::filesystem::remove_all(ranks);
}
#else
TEST(Sweep, MpiFlagSaysWhenNotBuiltWithMpi) {
  const Result r = strand_cmd("sweep " + kSmallSweep + " --mpi --out /tmp/strand_no_mpi");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("built without MPI"), std::string::npos) << r.output;
}
#endif

TEST(StabilityCommand, JsonHasTheEigenvaluesAndBothVerdicts) {
  const Result r = strand_cmd("stability " + kClosedLoop + " --json --cutoff nyquist");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["equations"], 31);
  ASSERT_EQ(j["eigenvalues"].size(), 62u);
  EXPECT_EQ(j["eigenvalues"][0].size(), 2u);  // [re, im]
  EXPECT_EQ(j["linearized_about"]["about"], "rest");
  EXPECT_NEAR(j["linearized_about"]["angle"].get<double>(), 1.5707963267948966, 1e-15);
  EXPECT_FALSE(j["stable"]);  // the highest mesh mode
  EXPECT_TRUE(j["stable_below_cutoff"]);
  EXPECT_NEAR(j["cutoff"].get<double>(), 10.471975511965978, 1e-12);
  EXPECT_LT(j["largest_real_part_below_cutoff"].get<double>(), -0.1);

  const Result text = strand_cmd("stability " + kClosedLoop + " --cutoff nyquist");
  ASSERT_EQ(text.code, 0) << text.output;
  EXPECT_NE(text.output.find("all modes: UNSTABLE"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("(cut-off): stable"), std::string::npos) << text.output;
}

TEST(Plot, MapDrawsAHeatMapOfASweep) {
  const auto dir = fresh_dir("map");
  ASSERT_EQ(strand_cmd("sweep " + kClosedLoop +
                       " --stability --grid controllers.slew.alpha1=0:0.4:3 --grid controllers.slew.beta_c=0:1:4 --quiet"
                       " --cutoff nyquist --out " + dir.string()).code,
            0);
  const std::string png = (dir / "map.png").string();
  const Result r = strand_cmd("plot " + dir.string() +
                              " --map controllers.slew.alpha1 controllers.slew.beta_c stable_below_cutoff"
                              " --zclasses '0=unstable:red,1=stable:green' --quiet -o " + png);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
  const std::string lines = (dir / "lines.png").string();
  const Result s = strand_cmd("plot " + dir.string() +
                              " --x controllers.slew.beta_c --y largest_real_part_below_cutoff --series controllers.slew.alpha1"
                              " --where status=ok --quiet -o " + lines);
  ASSERT_EQ(s.code, 0) << s.output;
  EXPECT_GT(std::filesystem::file_size(lines), 1000u);
  const Result bad = strand_cmd("plot " + dir.string() + " --map controllers.slew.alpha1 nope stable -o " + png);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("no column 'nope'"), std::string::npos) << bad.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace strand
