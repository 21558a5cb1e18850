// strand run --checkpoint-every / --restart end to end: a run restarted from a checkpoint in
// the middle continues bit for bit as the uninterrupted run (probes.csv byte for byte, run.json
// but for timings, the final state's raw bits), for each integrator with state between steps,
// through step cuts, with VTK frames; and a bad checkpoint is a clear error, exit code 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/run/checkpoint.hpp"
#include "test_support.hpp"

namespace strand {
namespace {

namespace fs = std::filesystem;
using Result = test::CommandResult;

const std::string kScenarios = STRAND_SOURCE_DIR "/apps/scenarios/";
const std::string kClosedLoop = kScenarios + "slewing/closed_loop.yaml";
const std::string kOpenLoop = kScenarios + "slewing/open_loop.yaml";
const std::string kSpinUp = kScenarios + "beam_dynamics/spin_up.yaml";
const std::string kFlyingBeam = kScenarios + "beam_dynamics/flying_beam.yaml";

fs::path fresh_dir(const std::string& name) { return test::fresh_temp_dir("strand_restart_test_", name); }

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<fs::path> checkpoints_in(const fs::path& out) {
  std::vector<fs::path> files;
  if (!fs::exists(out / "checkpoints")) return files;
  for (const auto& e : fs::directory_iterator(out / "checkpoints"))
    if (e.path().extension() == ".ckpt") files.push_back(e.path());
  std::sort(files.begin(), files.end());  // step_NNNNNNNNN: in step order
  return files;
}

// run.json without the fields that are timings.
nlohmann::json run_json_without_timings(const fs::path& out) {
  nlohmann::json j = nlohmann::json::parse(bytes_of(out / "run.json"));
  j.erase("wall_seconds");
  j.erase("stepping_seconds");
  return j;
}

bool same_bits(const Vector& a, const Vector& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

struct Runs {
  fs::path full;    // the uninterrupted run
  fs::path copy;    // its folder, restarted from `from`
  fs::path from;    // the checkpoint in copy/ restarted from
  Result restarted;
};

// Copies the folder of a finished run as a run killed after checkpoint `from` would have
// left it: rows after the checkpoint and half a row at the end of probes.csv, no final
// run.json, no later checkpoints. Then restarts it from that checkpoint.
Runs restart_in_copy(const fs::path& full, const fs::path& from, const std::string& scenario_args, const std::string& name,
                     int every) {
  Runs r{full, fresh_dir(name + "_copy"), {}, {}};
  fs::copy(full, r.copy, fs::copy_options::recursive);
  for (const fs::path& c : checkpoints_in(r.copy))
    if (c.filename() > from.filename()) fs::remove(c);
  fs::remove(r.copy / "run.json");
  std::ofstream(r.copy / "probes.csv", std::ios::app) << "0.123,4";  // a row cut short by the kill
  r.from = r.copy / "checkpoints" / from.filename();
  r.restarted = test::run_strand("run " + scenario_args + " --out " + r.copy.string() + " --restart " + r.from.string() +
                                 " --checkpoint-every " + std::to_string(every) + " --checkpoint-keep 0 --quiet");
  return r;
}

// Runs the scenario uninterrupted with checkpoints every `every` steps (all kept), restarts a
// copy from the checkpoint chosen by `pick` and expects the very same results.
void expect_restart_matches(const std::string& scenario_args, int every, const std::string& name,
                            const std::function<fs::path(const std::vector<fs::path>&)>& pick, int expected_code = 0) {
  const fs::path full = fresh_dir(name);
  const Result first = test::run_strand("run " + scenario_args + " --out " + full.string() + " --checkpoint-every " +
                                        std::to_string(every) + " --checkpoint-keep 0 --quiet");
  ASSERT_EQ(first.code, expected_code) << first.output;
  const std::vector<fs::path> all = checkpoints_in(full);
  ASSERT_GE(all.size(), 3u) << "too few checkpoints to restart from the middle";
  const fs::path from = pick(all);
  const Checkpoint saved = read_checkpoint(from);
  ASSERT_GT(saved.loop.report.steps, 0);
  const Checkpoint last = read_checkpoint(all.back());
  ASSERT_LT(saved.loop.report.steps, last.loop.report.steps);

  const Runs r = restart_in_copy(full, from, scenario_args, name, every);
  ASSERT_EQ(r.restarted.code, expected_code) << r.restarted.output;
  EXPECT_EQ(bytes_of(r.copy / "probes.csv"), bytes_of(full / "probes.csv")) << "probes.csv differs after a restart";
  EXPECT_EQ(run_json_without_timings(r.copy), run_json_without_timings(full));
  // The final state, integrator, controller and solver state: the last checkpoint, written
  // again by the restarted run, holds the same bytes (raw doubles).
  const fs::path again = r.copy / "checkpoints" / all.back().filename();
  ASSERT_TRUE(fs::exists(again)) << again;
  EXPECT_EQ(bytes_of(again), bytes_of(all.back()));
  const Checkpoint end_full = read_checkpoint(all.back()), end_restarted = read_checkpoint(again);
  EXPECT_TRUE(same_bits(end_full.loop.state.d, end_restarted.loop.state.d));
  EXPECT_TRUE(same_bits(end_full.loop.state.v, end_restarted.loop.state.v));
  EXPECT_TRUE(same_bits(end_full.loop.state.a, end_restarted.loop.state.a));
  fs::remove_all(full);
  fs::remove_all(r.copy);
}

fs::path middle(const std::vector<fs::path>& all) { return all[all.size() / 2]; }

TEST(Restart, NewmarkClosedLoopSlewingWithFuelAndVtkFrames) {
  // The shadow-beam controller carries its fuel integral between steps; frames every 7 steps.
  const std::string args = kClosedLoop + " --set 'output.vtk={every: 7}'";
  expect_restart_matches(args, 10, "closed_loop", middle);
}

TEST(Restart, NewmarkTwoStepPredictorKeepsTheAccelerationBeforeTheLast) {
  expect_restart_matches(kClosedLoop + " --set integrator.predictor=two_step --set run.t_end=15", 9, "two_step", middle);
}

TEST(Restart, VtkSeriesContinuesAsUninterrupted) {
  const std::string args = kClosedLoop + " --set run.t_end=9 --set 'output.vtk={every: 4}'";
  const fs::path full = fresh_dir("vtk");
  ASSERT_EQ(test::run_strand("run " + args + " --out " + full.string() + " --checkpoint-every 5 --checkpoint-keep 0 --quiet").code, 0);
  const std::vector<fs::path> all = checkpoints_in(full);
  ASSERT_GE(all.size(), 3u);
  const Runs r = restart_in_copy(full, all[2], args, "vtk", 5);  // step 15: frames 0..3 written before it
  ASSERT_EQ(r.restarted.code, 0) << r.restarted.output;
  EXPECT_EQ(bytes_of(r.copy / "vtk" / "run.pvd"), bytes_of(full / "vtk" / "run.pvd"));
  int frames = 0;
  for (const auto& e : fs::directory_iterator(full / "vtk")) {
    if (e.path().extension() != ".vtu") continue;
    ++frames;
    EXPECT_EQ(bytes_of(r.copy / "vtk" / e.path().filename()), bytes_of(e.path())) << e.path().filename();
  }
  EXPECT_EQ(frames, 1 + 30 / 4 + 1);  // the initial state, every 4th of 30 steps, the last
  fs::remove_all(full);
  fs::remove_all(r.copy);
}

TEST(Restart, GeometryFramesContinueAsUninterrupted) {
  // glTF keeps every frame in memory until the end (the checkpoint holds their centerlines);
  // OBJ writes a file per frame. Both list the frames in frames.csv.
  for (const std::string format : {"gltf2", "obj"}) {
    const std::string args = kClosedLoop + " --set run.t_end=9 --set 'output.geometry={format: " + format +
                             ", radius: 0.2, every: 4}'";
    const fs::path full = fresh_dir("geometry_" + format);
    ASSERT_EQ(test::run_strand("run " + args + " --out " + full.string() + " --checkpoint-every 5 --checkpoint-keep 0 --quiet").code, 0);
    const std::vector<fs::path> all = checkpoints_in(full);
    ASSERT_GE(all.size(), 3u);
    const Runs r = restart_in_copy(full, all[2], args, "geometry_" + format, 5);
    ASSERT_EQ(r.restarted.code, 0) << r.restarted.output;
    int files = 0;
    for (const auto& e : fs::directory_iterator(full / "geometry")) {
      ++files;
      EXPECT_EQ(bytes_of(r.copy / "geometry" / e.path().filename()), bytes_of(e.path())) << format << ": " << e.path().filename();
    }
    EXPECT_EQ(files, format == "obj" ? 1 + 9 : 3);  // frames.csv and 9 frames; or with deformed.gltf and .bin
    fs::remove_all(full);
    fs::remove_all(r.copy);
  }
}

TEST(Restart, KluReusedPivotOrderIsRestored) {
  // KLU refactors with the pivot order of its last fresh factorization: restored from the
  // matrix saved in the checkpoint.
  expect_restart_matches(kClosedLoop + " --set run.solver=klu", 10, "klu", middle);
}

TEST(Restart, HhtKeepsItsForceVector) {
  expect_restart_matches(kOpenLoop + " --set 'integrator={type: hht, alpha: -0.1}' --set run.t_end=15", 5, "hht", middle);
}

TEST(Restart, GeneralizedAlphaKeepsItsAuxiliaryAcceleration) {
  // A row every 3rd step, a checkpoint every 7th: checkpoints between records.
  expect_restart_matches(kClosedLoop + " --set 'integrator={type: generalized_alpha, rho_inf: 0.6}' --set output.every=3",
                         7, "generalized_alpha", middle);
}

TEST(Restart, EnergyMomentumSpinUpWithChecks) {
  // spin_up: a prescribed hub motion, a row every 5th step, checks over the recorded probes
  // (they fail: their values are for t_end = 30, exit code 4 both times); checkpoints every 7.
  expect_restart_matches(kSpinUp + " --set run.t_end=1", 7, "spin_up", middle, 4);
}

TEST(Restart, EnergyMomentumFlyingBeam) {
  expect_restart_matches(kFlyingBeam + " --set run.t_end=4", 6, "flying_beam", middle, 4);
}

TEST(Restart, FromTheMiddleOfAStepCut) {
  // Plain Newton cuts the open-loop slewing step (docs/validation/slewing.md); restart from
  // a checkpoint taken while the step is still cut, before it has grown back.
  const auto while_cut = [](const std::vector<fs::path>& all) {
    for (const fs::path& f : all) {
      const Checkpoint c = read_checkpoint(f);
      if (c.loop.dt < 0.3 && !c.loop.report.cuts.empty() && c.loop.good_since_cut > 0) return f;
    }
    ADD_FAILURE() << "no checkpoint with a cut step";
    return all[all.size() / 2];
  };
  expect_restart_matches(kOpenLoop + " --set integrator.line_search=false --set run.t_end=10", 1, "cut", while_cut);
}

TEST(Restart, APerturbedStateGivesOtherNumbers) {
  // The comparison above is of full-precision data: a relative 1e-12 in one displacement of
  // the checkpoint changes probes.csv. (A single ulp may not: the predictor d + Δt v + ... can
  // round it away, depending on the last bits of the state.)
  const fs::path full = fresh_dir("perturbed");
  ASSERT_EQ(test::run_strand("run " + kClosedLoop + " --out " + full.string() + " --checkpoint-every 10 --checkpoint-keep 0 --quiet").code, 0);
  const std::vector<fs::path> all = checkpoints_in(full);
  ASSERT_GE(all.size(), 3u);
  const fs::path from = middle(all);
  Checkpoint c = read_checkpoint(from);
  c.loop.state.d[c.loop.state.d.size() - 1] *= 1.0 + 1e-12;
  write_checkpoint(from, c);
  const Runs r = restart_in_copy(full, from, kClosedLoop, "perturbed", 10);
  ASSERT_EQ(r.restarted.code, 0) << r.restarted.output;
  EXPECT_NE(bytes_of(r.copy / "probes.csv"), bytes_of(full / "probes.csv"));
  fs::remove_all(full);
  fs::remove_all(r.copy);
}

TEST(Restart, KeepsTheNewestCheckpoints) {
  const fs::path out = fresh_dir("keep");
  ASSERT_EQ(test::run_strand("run " + kClosedLoop + " --set run.t_end=6 --out " + out.string() + " --checkpoint-every 3 --quiet").code, 0);
  const std::vector<fs::path> left = checkpoints_in(out);
  ASSERT_EQ(left.size(), 2u);  // --checkpoint-keep 2 by default
  EXPECT_EQ(left[0].filename(), "step_000000015.ckpt");  // 20 steps, every 3rd: 3, 6, ..., 18
  EXPECT_EQ(left[1].filename(), "step_000000018.ckpt");
  for (const auto& e : fs::directory_iterator(out / "checkpoints")) EXPECT_EQ(e.path().extension(), ".ckpt") << e.path();
  // A new run over these results (--force) removes them with the results it replaces.
  ASSERT_EQ(test::run_strand("run " + kClosedLoop + " --set run.t_end=6 --out " + out.string() +
                             " --force --checkpoint-every 7 --quiet").code, 0);
  const std::vector<fs::path> after = checkpoints_in(out);
  ASSERT_EQ(after.size(), 2u);
  EXPECT_EQ(after[0].filename(), "step_000000007.ckpt");
  EXPECT_EQ(after[1].filename(), "step_000000014.ckpt");
  fs::remove_all(out);
}

TEST(Restart, CtrlCWritesACheckpointToContinueFrom) {
  // A run far too long to finish, stopped by SIGINT after a moment, twice: the second run
  // continues from the checkpoint the first wrote at the interrupt (the periodic ones never
  // come). probes.csv then holds every row once, in order.
  const std::string demo = kScenarios + "demo/spring_chain.yaml --set run.t_end=1e6";
  const fs::path out = fresh_dir("interrupt");
  const std::string run = "timeout --preserve-status --signal=INT 1 " + std::string(STRAND_EXECUTABLE) + " run " +
                          demo + " --out " + out.string() + " --checkpoint-every 1000000000 --quiet";
  const Result first = test::run_shell(run);
  ASSERT_EQ(first.code, 130) << first.output;
  const std::vector<fs::path> written = checkpoints_in(out);
  ASSERT_EQ(written.size(), 1u);
  const Checkpoint c = read_checkpoint(written[0]);
  const auto j = nlohmann::json::parse(bytes_of(out / "run.json"));
  EXPECT_EQ(j["status"], "interrupted");
  EXPECT_EQ(c.loop.report.steps, j["steps"].get<int>());
  const std::string csv_first = bytes_of(out / "probes.csv");
  ASSERT_GE(csv_first.size(), c.output.probe_bytes);

  const Result second = test::run_shell(run + " --restart " + written[0].string());
  ASSERT_EQ(second.code, 130) << second.output;
  const std::string csv = bytes_of(out / "probes.csv");
  EXPECT_EQ(csv.substr(0, c.output.probe_bytes), csv_first.substr(0, c.output.probe_bytes));
  std::istringstream rows(csv);
  std::string line;
  std::getline(rows, line);  // header
  double last_t = -1.0;
  long count = 0;
  while (std::getline(rows, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    EXPECT_GT(t, last_t) << "row " << count << " repeats or goes back in time";
    last_t = t;
    ++count;
  }
  const auto j2 = nlohmann::json::parse(bytes_of(out / "run.json"));
  EXPECT_GT(j2["steps"].get<int>(), c.loop.report.steps);
  EXPECT_EQ(count, j2["steps"].get<long>() + 1);  // every step recorded, and t = 0
  fs::remove_all(out);
}

TEST(Restart, ACheckpointThatCannotBeWrittenStopsTheRunWithItsResults) {
  const fs::path out = fresh_dir("unwritable");
  fs::create_directories(out / "checkpoints" / "step_000000010.ckpt.tmp");  // a folder where the file goes
  const Result r = test::run_strand("run " + kClosedLoop + " --out " + out.string() + " --checkpoint-every 10");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot write the checkpoint"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("step_000000010.ckpt.tmp"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(bytes_of(out / "run.json"));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_EQ(j["steps"], 10);
  const std::string csv = bytes_of(out / "probes.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 11);  // header, t = 0 and 10 steps
  fs::remove_all(out);
}

// --- bad checkpoints: exit code 2, the file named, what is wrong said --------------------------

struct BadCase {
  fs::path out;
  fs::path checkpoint;
};

// A finished short run with a checkpoint at step 10 (of 20) to spoil.
BadCase bad_case(const std::string& name) {
  BadCase b{fresh_dir("bad_" + name), {}};
  const Result r = test::run_strand("run " + kClosedLoop + " --set run.t_end=6 --out " + b.out.string() +
                                    " --checkpoint-every 10 --checkpoint-keep 0 --quiet");
  EXPECT_EQ(r.code, 0) << r.output;
  b.checkpoint = b.out / "checkpoints" / "step_000000010.ckpt";
  return b;
}

void expect_bad_restart(const BadCase& b, const std::string& extra_args, const std::string& message,
                        const fs::path& named) {
  const std::string probes_before = bytes_of(b.out / "probes.csv");
  const Result r = test::run_strand("run " + kClosedLoop + " --set run.t_end=6 " + extra_args + " --out " +
                                    b.out.string() + " --restart " + b.checkpoint.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(named.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  if (named == b.checkpoint) {
    EXPECT_EQ(bytes_of(b.out / "probes.csv"), probes_before) << "results touched";
  }
  fs::remove_all(b.out);
}

void overwrite(const fs::path& file, const std::string& bytes) { std::ofstream(file, std::ios::binary) << bytes; }

TEST(RestartErrors, MissingFile) {
  BadCase b = bad_case("missing");
  b.checkpoint = b.out / "checkpoints" / "step_000000099.ckpt";
  expect_bad_restart(b, "", "cannot open the checkpoint", b.checkpoint);
}

TEST(RestartErrors, NotACheckpoint) {
  const BadCase b = bad_case("not");
  overwrite(b.checkpoint, "t,theta\n0,1\n");
  expect_bad_restart(b, "", "not a strand checkpoint", b.checkpoint);
}

TEST(RestartErrors, Truncated) {
  const BadCase b = bad_case("truncated");
  const std::string bytes = bytes_of(b.checkpoint);
  overwrite(b.checkpoint, bytes.substr(0, bytes.size() - 100));
  expect_bad_restart(b, "", "truncated or damaged checkpoint", b.checkpoint);
}

TEST(RestartErrors, CorruptPayload) {
  const BadCase b = bad_case("corrupt");
  std::string bytes = bytes_of(b.checkpoint);
  bytes[bytes.size() / 2] ^= 0x10;
  overwrite(b.checkpoint, bytes);
  expect_bad_restart(b, "", "corrupt checkpoint: the CRC-32", b.checkpoint);
}

TEST(RestartErrors, FutureFormatVersion) {
  const BadCase b = bad_case("version");
  std::string bytes = bytes_of(b.checkpoint);
  bytes[8] = 9;
  overwrite(b.checkpoint, bytes);
  expect_bad_restart(b, "", "checkpoint format version 9", b.checkpoint);
}

TEST(RestartErrors, OtherScenarioValues) {
  const BadCase b = bad_case("other");
  expect_bad_restart(b, "--set controllers.slew.beta_c=0.31", "written by a run of another scenario", b.checkpoint);
}

TEST(RestartErrors, OtherOutputFolder) {
  BadCase b = bad_case("folder");
  const fs::path elsewhere = fresh_dir("bad_folder_elsewhere");
  fs::create_directories(elsewhere);
  overwrite(elsewhere / "probes.csv", "t,theta1\n0,0\n");
  const Result r = test::run_strand("run " + kClosedLoop + " --set run.t_end=6 --out " + elsewhere.string() +
                                    " --restart " + b.checkpoint.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find((elsewhere / "probes.csv").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fewer than the"), std::string::npos) << r.output;
  fs::remove_all(elsewhere);
  fs::remove_all(b.out);
}

TEST(RestartErrors, ProbesOfAnotherRun) {
  const BadCase b = bad_case("probes");
  std::string csv = bytes_of(b.out / "probes.csv");
  csv[csv.find('\n') + 3] ^= 1;  // a digit of the first row
  overwrite(b.out / "probes.csv", csv);
  expect_bad_restart(b, "", "differ from those of the run that wrote the checkpoint", b.out / "probes.csv");
}

TEST(RestartErrors, ForceAndRestartExclude) {
  const BadCase b = bad_case("force");
  const Result r = test::run_strand("run " + kClosedLoop + " --out " + b.out.string() + " --force --restart " +
                                    b.checkpoint.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("excludes"), std::string::npos) << r.output;
  fs::remove_all(b.out);
}

}  // namespace
}  // namespace strand
