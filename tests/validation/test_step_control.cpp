// Step control end to end: the run driver halves a step whose Newton iteration fails (down to
// run.dt_min) and grows it back after run.grow_after good steps. Checked through the strand
// command on the slewing beam: a too-large Δt that the cuts rescue (cuts listed in run.json,
// exit code 0), and the unstable closed loop (β_c = 1) that finally cannot go on: exit code 1,
// a message with the time, the step and the residual history, run.json "failed" with the
// message and last_residuals, probes.csv holding every accepted step up to the failure.
// In process: a failed step leaves the state, and what each integrator keeps between steps
// ((F − P)_n of hht, the auxiliary acceleration of generalized_alpha), as they were. And the
// error control of core/run/step_control.hpp: its local error estimate against the true local
// error, a driver-like adaptive loop whose rejected steps are redone from the state before,
// and run.step_control in the driver against the closed form of a suddenly loaded oscillator.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/run/run_driver.hpp"
#include "core/run/step_control.hpp"
#include "test_support.hpp"

namespace strand {
namespace {

const std::string kOpenLoop = STRAND_SOURCE_DIR "/apps/scenarios/slewing/open_loop.yaml";
const std::string kClosedLoop = STRAND_SOURCE_DIR "/apps/scenarios/slewing/closed_loop.yaml";

struct Result {
  int code;
  std::string output;  // stdout and stderr
};

Result strand_cmd(const std::string& args) {
  const std::string cmd = std::string(STRAND_EXECUTABLE) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("strand_step_control_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

// probes.csv: header and rows of numbers.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  bool ends_with_newline = false;
};

Csv read_csv(const std::filesystem::path& file) {
  Csv csv;
  const std::string text = test::read_file(file.string());
  csv.ends_with_newline = !text.empty() && text.back() == '\n';
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) csv.header.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream r(line);
    for (std::string cell; std::getline(r, cell, ',');) row.push_back(std::stod(cell));
    csv.rows.push_back(row);
  }
  return csv;
}

TEST(StepControl, CutsRescueATooLargeStepAndAreListedInRunJson) {
  // Closed loop at Δt = 1.5 (five times the note's): Newton fails at some steps, the driver
  // halves them and grows Δt back; the run completes.
  const auto dir = fresh_dir("rescued");
  const Result r = strand_cmd("run " + kClosedLoop + " --out " + dir.string() + " --quiet --set run.dt=1.5");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(test::read_file((dir / "run.json").string()));
  EXPECT_EQ(j["status"], "completed");
  ASSERT_GT(j["step_cuts"].size(), 0u);
  for (const auto& c : j["step_cuts"]) {
    EXPECT_DOUBLE_EQ(c["dt_next"].get<double>(), c["dt_failed"].get<double>() / 2.0);
    EXPECT_NE(c["reason"].get<std::string>().find("Newton did not converge"), std::string::npos) << c.dump();
  }
  const Csv csv = read_csv(dir / "probes.csv");
  ASSERT_EQ(static_cast<long>(csv.rows.size()), j["steps"].get<long>() + 1);
  EXPECT_DOUBLE_EQ(csv.rows.back()[0], 30.0);
  // After a cut Δt is doubled back (after grow_after good steps): some step is twice the one before.
  const double first_cut = j["step_cuts"][0]["t"].get<double>();
  bool grown_back = false;
  for (std::size_t i = 2; i < csv.rows.size(); ++i) {
    const double h0 = csv.rows[i - 1][0] - csv.rows[i - 2][0], h1 = csv.rows[i][0] - csv.rows[i - 1][0];
    if (csv.rows[i - 2][0] >= first_cut && std::abs(h1 - 2.0 * h0) < 1e-9) grown_back = true;
  }
  EXPECT_TRUE(grown_back);
  std::printf("[ step control ] closed loop, dt = 1.5: %ld steps, %zu cuts, first at t = %g\n", j["steps"].get<long>(),
              j["step_cuts"].size(), first_cut);
  std::filesystem::remove_all(dir);
}

class StepControlFailure : public testing::TestWithParam<std::string> {};

TEST_P(StepControlFailure, UnstableClosedLoopStopsWithAClearMessageAndKeepsTheResults) {
  // β_c = 1: the closed loop is unstable, the beam whips round, Newton fails even at dt_min.
  const auto dir = fresh_dir("failed");
  const std::string integrator = GetParam();
  const Result r = strand_cmd("run " + kClosedLoop + " --out " + dir.string() + " --set controllers.slew.beta_c=1 " +
                              (integrator.empty() ? "" : "--set \"integrator=" + integrator + "\""));
  ASSERT_EQ(r.code, 1) << r.output;
  // The message: where (time, step, Δt), why (Newton's residual history), and that Δt is at dt_min.
  for (const char* part : {"the run stopped early: at t = ", ", step ", "(dt = ", "Newton did not converge in 20 iterations (||R||: ",
                           "the step cannot be cut below dt_min", "results up to t = "})
    EXPECT_NE(r.output.find(part), std::string::npos) << part << "\n" << r.output;

  const auto j = nlohmann::json::parse(test::read_file((dir / "run.json").string()));
  EXPECT_EQ(j["status"], "failed");
  const std::string message = j["message"];
  EXPECT_NE(r.output.find(message), std::string::npos) << "the printed message is run.json's";
  ASSERT_EQ(j["last_residuals"].size(), 21u);  // R(0) and 20 iterations
  EXPECT_GT(j["step_cuts"].size(), 10u);
  EXPECT_LT(j["t_reached"].get<double>(), 30.0);
  // The message's step number is the failed one: one past the accepted steps.
  EXPECT_NE(message.find("step " + std::to_string(j["steps"].get<long>() + 1) + " "), std::string::npos) << message;
  // The last cut is the one that reached dt_min; its Δt is the message's.
  const double dt_min = j["scenario"]["run"].contains("dt_min") ? j["scenario"]["run"]["dt_min"].get<double>() : 0.3 / 1024;
  EXPECT_NEAR(j["step_cuts"].back()["dt_next"].get<double>(), dt_min, 1e-12);

  // probes.csv: every accepted step up to the failure, whole rows, the last at t_reached.
  const Csv csv = read_csv(dir / "probes.csv");
  EXPECT_TRUE(csv.ends_with_newline);
  ASSERT_EQ(static_cast<long>(csv.rows.size()), j["steps"].get<long>() + 1);
  for (const auto& row : csv.rows) ASSERT_EQ(row.size(), csv.header.size());
  for (std::size_t i = 1; i < csv.rows.size(); ++i) ASSERT_GT(csv.rows[i][0], csv.rows[i - 1][0]);
  EXPECT_NEAR(csv.rows.back()[0], j["t_reached"].get<double>(), 1e-9);
  std::printf("[ step control ] %s: stopped at t = %.4f after %ld steps and %zu cuts\n",
              integrator.empty() ? "newmark" : integrator.c_str(), j["t_reached"].get<double>(), j["steps"].get<long>(),
              j["step_cuts"].size());
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Integrators, StepControlFailure,
                         testing::Values("", "{type: hht, alpha: -0.05}", "{type: generalized_alpha, rho_inf: 0.8}"),
                         [](const testing::TestParamInfo<std::string>& i) {
                           return i.index == 0 ? std::string("newmark") : i.index == 1 ? std::string("hht") : std::string("generalized_alpha");
                         });

// ---------------------------------------------------------------------------------------
// In process: failed steps change nothing.

Scenario load(const std::string& file, const std::vector<std::string>& overrides) {
  ScenarioDocument doc = ScenarioDocument::load_file(file);
  for (const auto& o : overrides) doc.apply_override(o);
  return build_scenario(std::move(doc), test::builtin_registry());
}

bool same(const State& a, const State& b) { return a.t == b.t && a.d == b.d && a.v == b.v && a.a == b.a; }

struct Drive {
  std::vector<double> accepted;  // Δt of each accepted step, in order
  int failures = 0;
  State end;
};

// Steps like run_time_loop (halve on failure, double after grow_after good steps) until
// `failures_wanted` failed attempts and 10 accepted steps after the last of them. Every failed
// attempt must leave the state exactly as it was.
Drive drive(const std::vector<std::string>& overrides, int failures_wanted) {
  Scenario sc = load(kClosedLoop, overrides);
  System system(sc.model, sc.run.solver);
  State s = system.initial_state();
  EXPECT_TRUE(sc.integrator->start(system, s).converged);
  Drive out;
  double dt = sc.run.dt;
  int good = 0, after_last_failure = 0;
  while (s.t < sc.run.t_end - 1e-9 && !(out.failures >= failures_wanted && after_last_failure >= 10)) {
    const State before = s;
    const StepReport r = sc.integrator->step(system, s, dt);
    if (!r.converged) {
      EXPECT_TRUE(same(s, before)) << "a failed step changed the state at t = " << before.t;
      ++out.failures;
      after_last_failure = 0;
      dt /= 2.0;
      good = 0;
      if (dt < sc.run.dt_min) break;
      continue;
    }
    system.accept_step(s.t, s.d, s.v, dt);
    out.accepted.push_back(dt);
    ++after_last_failure;
    if (dt < sc.run.dt && ++good >= sc.run.grow_after) {
      dt = std::min(sc.run.dt, 2.0 * dt);
      good = 0;
    }
  }
  out.end = s;
  return out;
}

// The accepted steps alone, on a fresh integrator that never failed.
State replay(const std::vector<std::string>& overrides, const std::vector<double>& steps) {
  Scenario sc = load(kClosedLoop, overrides);
  System system(sc.model, sc.run.solver);
  State s = system.initial_state();
  EXPECT_TRUE(sc.integrator->start(system, s).converged);
  for (const double dt : steps) {
    const StepReport r = sc.integrator->step(system, s, dt);
    EXPECT_TRUE(r.converged) << "t = " << s.t << ": " << r.message;
    if (!r.converged) break;
    system.accept_step(s.t, s.d, s.v, dt);
  }
  return s;
}

class RetryConsistency : public testing::TestWithParam<std::string> {};

TEST_P(RetryConsistency, FailedStepsLeaveNoTrace) {
  // The unstable closed loop with plain Newton: many failed attempts. The run with them and
  // the replay of its accepted steps alone end in bitwise the same state.
  const std::vector<std::string> overrides = {"controllers.slew.beta_c=1", "integrator=" + GetParam()};
  const Drive d = drive(overrides, 5);
  ASSERT_GE(d.failures, 5) << "the case must exercise failed steps (reached t = " << d.end.t << ")";
  const State r = replay(overrides, d.accepted);
  EXPECT_TRUE(same(r, d.end)) << "t " << r.t << " vs " << d.end.t << ", |Δd| = " << (r.d - d.end.d).norm();
  std::printf("[ retry ] %s: %d failed attempts, %zu accepted steps to t = %.4f, replay identical: %s\n", GetParam().c_str(),
              d.failures, d.accepted.size(), d.end.t, same(r, d.end) ? "yes" : "no");
}

std::string retry_case_name(const testing::TestParamInfo<std::string>& info) {
  static const std::vector<std::string> names = {"newmark", "hht", "generalized_alpha_end_of_step",
                                                 "generalized_alpha_interpolated_state"};
  return names[info.index];
}

INSTANTIATE_TEST_SUITE_P(Integrators, RetryConsistency,
                         testing::Values("{type: newmark, line_search: false}", "{type: hht, alpha: -0.05, line_search: false}",
                                         "{type: generalized_alpha, rho_inf: 0.8, line_search: false}",
                                         "{type: generalized_alpha, rho_inf: 0.8, forces_at: interpolated_state, line_search: false}"),
                         retry_case_name);

// ---------------------------------------------------------------------------------------
// Error-controlled stepping (core/run/step_control.hpp; in the driver as run.step_control).

std::string oscillator(const std::string& integrator) {
  return "format_version: 1\n"
         "model:\n"
         "  nodes: [{name: n0, x: 0}, {name: n1, x: 1}]\n"
         "  element_sets:\n"
         "    - {name: spring, type: linear_spring, k: 1, connectivity: [[n0, n1]]}\n"
         "    - {name: mass, type: point_mass, m: 1, connectivity: [[n1]]}\n"
         "constraints: [{type: fixed, node: n0}, {type: fixed, node: n1, dofs: [uy]}]\n"
         "integrator: " + integrator + "\n"
         "run: {t_end: 1, dt: 0.1}\n";
}

const std::vector<std::string> kErrorControlled = {
    "{type: newmark, beta: 0.25, gamma: 0.5, tolerance: 1.0e-12}", "{type: hht, alpha: -0.1, tolerance: 1.0e-12}",
    "{type: generalized_alpha, rho_inf: 0.8, tolerance: 1.0e-12}",
    "{type: generalized_alpha, rho_inf: 0.8, forces_at: interpolated_state, tolerance: 1.0e-12}"};

TEST(ErrorEstimate, IsTheLocalDisplacementErrorOfNewmarkAndOfTheSameOrderForTheOthers) {
  // ẍ = −x from the exact state at t0 = 0.3 (x = cos t): one step of Δt; the true local error
  // d_{n+1} − cos(t0 + Δt) against the estimate e.
  constexpr double t0 = 0.3;
  for (const auto& integrator : kErrorControlled) {
    Scenario sc = test::scenario_from_text(oscillator(integrator));
    System system(sc.model, sc.run.solver);
    State s = system.initial_state();
    ASSERT_TRUE(sc.integrator->start(system, s).converged);
    std::printf("[ estimate ] %s: estimate / true local error at dt = 0.1, 0.05, 0.025:", integrator.c_str());
    double ratio = 0.0;
    for (const double dt : {0.1, 0.05, 0.025}) {
      State before;
      before.t = t0;
      before.d = Vector::Constant(1, std::cos(t0));
      before.v = Vector::Constant(1, -std::sin(t0));
      before.a = Vector::Constant(1, -std::cos(t0));
      State after = before;
      ASSERT_TRUE(sc.integrator->step(system, after, dt).converged);
      const double truth = after.d[0] - std::cos(t0 + dt);
      const double estimate = after.d[0] - before.d[0] - dt * before.v[0] - dt * dt * (before.a[0] / 3.0 + after.a[0] / 6.0);
      ratio = estimate / truth;
      std::printf(" %.4f", ratio);
    }
    std::printf("\n");
    if (integrator.find("newmark") != std::string::npos) {
      EXPECT_NEAR(ratio, 1.0, 0.05);  // asymptotically exact for Newmark (the deviation is O(Δt))
    } else {
      EXPECT_GT(ratio, 0.3);  // same order, a constant factor
      EXPECT_LT(ratio, 3.0);
    }
  }
}

struct AdaptiveRun {
  State end;
  std::vector<double> accepted;  // Δt of the accepted steps
  int rejected = 0;
};

// A driver-like loop with the error control: a converged step is accepted when η ≤ 1, else
// the state is restored and the step redone with the smaller Δt.
AdaptiveRun adaptive(const std::string& integrator, double t_end, const ErrorControlSettings& control) {
  Scenario sc = load(kOpenLoop, {"integrator=" + integrator});
  System system(sc.model, sc.run.solver);
  State s = system.initial_state();
  EXPECT_TRUE(sc.integrator->start(system, s).converged);
  Vector work(system.size());
  AdaptiveRun out;
  double dt = 0.05;
  while (t_end - s.t > 1e-12) {
    const double h = std::min(dt, t_end - s.t);
    const State before = s;
    const StepReport r = sc.integrator->step(system, s, h);
    if (!r.converged) {
      dt = h / 2.0;
      continue;
    }
    const double eta = scaled_local_error(before, s, h, control, work);
    dt = std::min(0.3, next_step_size(h, eta, control));
    if (eta > 1.0) {
      s = before;  // rejected: redo from the state before
      ++out.rejected;
      continue;
    }
    system.accept_step(s.t, s.d, s.v, h);
    out.accepted.push_back(h);
  }
  out.end = s;
  return out;
}

State fixed_steps(const std::string& integrator, const std::vector<double>& steps) {
  Scenario sc = load(kOpenLoop, {"integrator=" + integrator});
  System system(sc.model, sc.run.solver);
  State s = system.initial_state();
  EXPECT_TRUE(sc.integrator->start(system, s).converged);
  for (const double dt : steps) {
    EXPECT_TRUE(sc.integrator->step(system, s, dt).converged);
    system.accept_step(s.t, s.d, s.v, dt);
  }
  return s;
}

TEST(AdaptiveStepping, ErrorFallsWithTheToleranceOnTheSlewingOpenLoop) {
  // The open loop over 0 ≤ t ≤ 8 (the maneuver and three periods after it), each integrator
  // at three tolerances: the error of d at t = 8 against the same scheme at Δt = 0.0002 falls
  // with the tolerance, and the rejected-and-redone steps leave no trace (a replay of the
  // accepted steps alone is bitwise the same).
  constexpr double kEnd = 8.0;
  for (const auto& integrator : kErrorControlled) {
    const State ref = fixed_steps(integrator, std::vector<double>(40000, 0.0002));
    ASSERT_NEAR(ref.t, kEnd, 1e-9);
    std::printf("[ adaptive ] %s:", integrator.c_str());
    double previous = std::numeric_limits<double>::infinity();
    for (const double tol : {1e-3, 1e-4, 1e-5}) {
      ErrorControlSettings control;
      control.relative_tolerance = control.absolute_tolerance = tol;
      const AdaptiveRun run = adaptive(integrator, kEnd, control);
      const double error = (run.end.d - ref.d).norm();
      const double smallest = *std::min_element(run.accepted.begin(), run.accepted.end());
      const double largest = *std::max_element(run.accepted.begin(), run.accepted.end());
      std::printf("  tol %.0e: %zu steps (dt %.4f..%.4f), %d rejected, |e_d(8)| %.2e;", tol, run.accepted.size(), smallest,
                  largest, run.rejected, error);
      EXPECT_LT(error, previous) << integrator << " tol " << tol;
      previous = error;
      const State replayed = fixed_steps(integrator, run.accepted);
      EXPECT_TRUE(same(replayed, run.end)) << integrator << " tol " << tol;
    }
    std::printf("\n");
  }
}

// ---------------------------------------------------------------------------------------
// run.step_control in run_time_loop.

// A unit oscillator (m = k = 1, ω = 1) at rest, loaded by F = 1 ramped on in 0.01 s at
// t0 = 5: a quiet spell, then a near-sudden load.
constexpr double kLoadStart = 5.0, kLoadFull = 5.01;

std::string suddenly_loaded(const std::string& run) {
  return "format_version: 1\n"
         "model:\n"
         "  nodes: [{name: n0, x: 0}, {name: n1, x: 1}]\n"
         "  element_sets:\n"
         "    - {name: spring, type: linear_spring, k: 1, connectivity: [[n0, n1]]}\n"
         "    - {name: mass, type: point_mass, m: 1, connectivity: [[n1]]}\n"
         "constraints: [{type: fixed, node: n0}, {type: fixed, node: n1, dofs: [uy]}]\n"
         "loads: [{type: nodal_force, name: push, node: n1, dof: ux, value: 1,\n"
         "         history: {type: linear_ramp, t0: 5, t1: 5.01}}]\n"
         "integrator: {type: newmark, beta: 0.25, gamma: 0.5, tolerance: 1.0e-12}\n"
         "run: " + run + "\n"
         "output: {probes: [{name: x, node: n1, dof: ux}]}\n";
}

// The closed form: the response to a ramp a·s from rest is a (s − sin s) (ω = 1), and the
// load is the difference of two ramps of slope 1/(t1 − t0).
double suddenly_loaded_x(double t) {
  const auto ramp = [](double s) { return s > 0.0 ? s - std::sin(s) : 0.0; };
  return (ramp(t - kLoadStart) - ramp(t - kLoadFull)) / (kLoadFull - kLoadStart);
}

struct Measured {
  RunReport report;
  double max_error = 0.0;  // over the recorded states, against the closed form
};

Measured measure_suddenly_loaded(const std::string& run) {
  Scenario sc = test::scenario_from_text(suddenly_loaded(run));
  System system(sc.model, sc.run.solver);
  Measured m;
  m.report = run_time_loop(sc, system, [&](const std::vector<double>& row) {
    m.max_error = std::max(m.max_error, std::abs(row[1] - suddenly_loaded_x(row[0])));
  });
  EXPECT_TRUE(m.report.completed) << m.report.message;
  return m;
}

TEST(DriverStepControl, ReachesTheAccuracyOfFixedStepsInFewerSteps) {
  // Over 0 ≤ t ≤ 17 (the quiet spell, the onset, two periods): the error-controlled run, then
  // fixed steps halved from 0.2 until they are as accurate; the fixed run takes more steps.
  const Measured adaptive = measure_suddenly_loaded(
      "{t_end: 17, dt: 1, step_control: {relative_tolerance: 1.0e-4, absolute_tolerance: 1.0e-6}}");
  ASSERT_GT(adaptive.report.error_rejections, 0);
  std::printf("[ driver step control ] rtol 1e-4: %d steps, %d rejected, max |x - exact| %.2e\n", adaptive.report.steps,
              adaptive.report.error_rejections, adaptive.max_error);
  bool matched = false;
  for (double dt = 0.2; dt > 1e-4 && !matched; dt /= 2.0) {
    const Measured fixed = measure_suddenly_loaded("{t_end: 17, dt: " + std::to_string(dt) + "}");
    std::printf("[ driver step control ] fixed dt %.6f: %d steps, max |x - exact| %.2e\n", dt, fixed.report.steps,
                fixed.max_error);
    if (fixed.max_error > adaptive.max_error) continue;
    matched = true;
    EXPECT_LT(adaptive.report.steps, fixed.report.steps);
  }
  EXPECT_TRUE(matched) << "no fixed step down to 1e-4 is as accurate as the error-controlled run";
}

TEST(DriverStepControl, RejectionsAreRecordedAsCutsWithTheirLocalError) {
  const Measured m = measure_suddenly_loaded("{t_end: 8, dt: 1, step_control: {relative_tolerance: 1.0e-4}}");
  const RunReport& r = m.report;
  int rejections = 0;
  for (const StepCut& c : r.cuts) {
    if (c.reason.rfind("local error η = ", 0) != 0) continue;
    ++rejections;
    EXPECT_LT(c.dt_next, c.dt_failed) << c.reason;
    EXPECT_NE(c.reason.find(" > 1"), std::string::npos) << c.reason;
  }
  EXPECT_EQ(rejections, r.error_rejections);
  EXPECT_EQ(rejections, static_cast<int>(r.cuts.size()));  // Newton never fails on this linear problem
  // Before the load nothing moves (η = 0): the quiet spell goes in steps of run.dt = 1, and
  // the first rejected step is the one over the load's onset.
  ASSERT_FALSE(r.cuts.empty());
  EXPECT_DOUBLE_EQ(r.cuts.front().t, kLoadStart);
  EXPECT_DOUBLE_EQ(r.cuts.front().dt_failed, 1.0);
  std::printf("[ driver step control ] first rejection: %s, dt %g -> %g\n", r.cuts.front().reason.c_str(),
              r.cuts.front().dt_failed, r.cuts.front().dt_next);
}

}  // namespace
}  // namespace strand
