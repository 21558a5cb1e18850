// strand bench newton: a clamped (or hinged) SVQ beam of N elements under a harmonic tip
// force, built in memory as scenario YAML and stepped with Newmark–Newton through the same
// machinery as `strand run` (so --set reaches run.solver, integrator.* and any run key).
// Prints the work done, the wall times and the peak memory; writes no files unless --out.
#include <sys/resource.h>
#include <time.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "apps/strand/command.hpp"
#include "core/api/error.hpp"
#include "core/plugin/plugin_loader.hpp"
#include "core/run/run_driver.hpp"
#include "core/run/run_job.hpp"
#include "core/scenario/scenario.hpp"
#include "core/assembly/system.hpp"

namespace strand::cli {

namespace {

using Clock = std::chrono::steady_clock;

/// strand bench newton: the size of the beam, its support, the run and what to print.
struct BenchNewtonOptions {
  int elements = 0;
  int steps = 0;
  std::string support = "clamped";     ///< clamped (ux, uy, rz fixed at the root) or hinged (ux, uy)
  std::vector<std::string> overrides;  ///< --set KEY=VALUE on the generated scenario
  bool json = false;                   ///< one JSON object instead of a line
  bool print_scenario = false;         ///< print the generated YAML and stop
  std::string out_dir;                 ///< write probes.csv and run.json here ("" for none)
  bool force = false;
};

// The beam and its load. Δt = 0.01 is the axial wave's transit time of one element
// (sqrt(E/ρ) = 100), so the step's matrix M + βΔt²K is mass-dominated at every N.
constexpr double kBenchElementLength = 1.0;
constexpr double kBenchTipForce = 100.0;      // F(t) = 100 sin(2π f t)
constexpr double kBenchForceFrequency = 5.0;  // f, Hz
constexpr double kBenchDt = 0.01;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The resident set now (VmRSS) and at its peak (ru_maxrss, the same as VmHWM), in bytes.
long long current_rss_bytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stoll(line.substr(6)) * 1024;  // "VmRSS:  1234 kB"
  return -1;
}

// CPU time of the whole process (every thread), which sharing the machine does not inflate.
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

long long peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<long long>(usage.ru_maxrss) * 1024;  // kilobytes on Linux
}


// Free DOFs: all DOFs less the eliminated ones (the equation count System will have).
int free_dofs(const Model& model) {
  int count = 0;
  for (DofId d = 0; d < model.dof_count(); ++d) count += model.fixed[d] ? 0 : 1;
  return count;
}

/// The scenario YAML that bench newton runs (before its --set).
std::string bench_newton_scenario(const BenchNewtonOptions& o) {
  // The slewing note's beam (apps/scenarios/slewing/open_loop.yaml): E = 10 000, G = 12 000,
  // A = 1, I = 1/10, ρ = 1, element length 1 (L = 10 at ten elements); the length grows with
  // N so that every element and the step's conditioning stay the same at every size.
  std::ostringstream y;
  y.precision(17);
  const double length = static_cast<double>(o.elements) * kBenchElementLength;
  y << "format_version: 1\n"
    << "description: strand bench newton, " << o.support << " SVQ beam of " << o.elements
    << " elements under a harmonic tip force\n"
    << "model:\n"
    << "  element_sets:\n"
    << "    - name: beam\n"
    << "      type: svq_beam2d\n"
    << "      line: {from: [0, 0], to: [" << length << ", 0], elements: " << o.elements << "}\n"
    << "      E: 10000\n"
    << "      G: 12000\n"
    << "      A: 1\n"
    << "      I: 0.1\n"
    << "      rho: 1\n"
    << "      shear_factor: 1\n"
    << "      mass: consistent\n"
    << "constraints:\n"
    << (o.support == "clamped" ? "  - {type: fixed, node: beam.start}\n"
                               : "  - {type: fixed, node: beam.start, dofs: [ux, uy]}\n")
    << "loads:\n"
    << "  - {type: nodal_force, name: tip, node: beam.end, dof: uy, value: " << kBenchTipForce
    << ", history: {type: harmonic, frequency: " << kBenchForceFrequency << "}}\n"
    << "integrator: {type: newmark, beta: 0.25, gamma: 0.5, tolerance: 1.0e-8}\n"
    << "run: {t_end: " << o.steps * kBenchDt << ", dt: " << kBenchDt << "}\n"
    << "output:\n"
    << "  probes:\n"
    << "    - {name: tip_uy, node: beam.end, dof: uy}\n";
  return y.str();
}

/// kRunFailed (with the JSON still printed) when the run stops early.
int bench_newton_command(const BenchNewtonOptions& o) {
  const auto started = Clock::now();
  const long long baseline_rss = current_rss_bytes();
  if (o.support != "clamped" && o.support != "hinged")
    throw Error("--support: expected clamped or hinged, got '" + o.support + "'");
  const std::string yaml = bench_newton_scenario(o);
  if (o.print_scenario) {
    std::cout << yaml;
    return kOk;
  }

  Registry registry;  // declared first: outlives every object its plugins made
  load_default_plugins(registry);
  ScenarioDocument doc = ScenarioDocument::load_string(yaml, "bench-newton.yaml");
  for (const auto& assignment : o.overrides) doc.apply_override(assignment);
  Scenario scenario = build_scenario(std::move(doc), registry);
  const long long scenario_rss = current_rss_bytes();
  const int dofs = free_dofs(scenario.model);
  std::string solver_used;

  RunReport report;
  double setup_seconds = 0.0, start_seconds = 0.0;
  double tip_uy = 0.0;
  long long system_rss = -1;
  double cpu_before_stepping = 0.0;
  if (o.out_dir.empty()) {
    System system(scenario.model, scenario.run.solver, scenario.run.threads);
    solver_used = system.solver().name();
    system_rss = current_rss_bytes();
    setup_seconds = seconds_since(started);
    cpu_before_stepping = process_cpu_seconds();
    const auto loop_started = Clock::now();
    // The observer's first call comes after the integrator's start (the initial acceleration).
    const StepObserver observer = [&](const RunReport& so_far, const State&) {
      if (so_far.steps == 0) start_seconds = seconds_since(loop_started);
    };
    report = run_time_loop(scenario, system, [&](const std::vector<double>& row) { tip_uy = row.back(); }, observer);
  } else {
    RunJobOptions job;
    job.force = o.force;
    setup_seconds = seconds_since(started);
    cpu_before_stepping = process_cpu_seconds();
    report = run_job(scenario, o.out_dir, job);  // its time includes building the System and writing
    std::ifstream run_json(std::filesystem::path(o.out_dir) / "run.json");
    solver_used = nlohmann::json::parse(run_json, nullptr, false).value("linear_solver", std::string("?"));
  }
  const double cpu_stepping = process_cpu_seconds() - cpu_before_stepping;
  const double total_seconds = seconds_since(started);
  const double iterations = static_cast<double>(report.newton_iterations);

  nlohmann::json j;
  j["benchmark"] = "newton";
  j["elements"] = o.elements;
  j["support"] = o.support;
  j["length"] = static_cast<double>(o.elements) * kBenchElementLength;
  j["dofs"] = dofs;
  j["steps"] = report.steps;
  j["dt"] = scenario.run.dt;
  j["completed"] = report.completed;
  if (!report.completed) j["message"] = report.message;
  j["newton_iterations"] = report.newton_iterations;
  j["max_newton_iterations_in_a_step"] = report.max_iterations_in_a_step;
  j["line_search_cuts"] = report.line_search_cuts;
  j["step_cuts"] = report.cuts.size();
  j["solver"] = scenario.run.solver;
  j["solver_used"] = solver_used;
  // ||R|| of the last step's Newton iterations, for the convergence order at this size.
  j["last_step_residuals"] = report.last_residuals;
  j["threads"] = scenario.run.threads;
  j["hardware_threads"] = std::thread::hardware_concurrency();
  j["overrides"] = o.overrides;
  j["seconds_total"] = total_seconds;
  j["seconds_setup"] = setup_seconds;
  j["seconds_stepping"] = report.stepping_seconds;
  if (o.out_dir.empty()) {
    j["seconds_start"] = start_seconds;
    j["tip_uy"] = tip_uy;
  }
  j["ns_per_dof_iteration"] = iterations > 0 ? 1e9 * report.stepping_seconds / (dofs * iterations) : 0.0;
  // The same with the CPU time of the stepping (all threads), for a machine shared with others.
  j["cpu_seconds_stepping"] = cpu_stepping;
  j["cpu_seconds_total"] = process_cpu_seconds();
  j["cpu_ns_per_dof_iteration"] = iterations > 0 ? 1e9 * cpu_stepping / (dofs * iterations) : 0.0;
  const long long peak = peak_rss_bytes();
  j["peak_rss_bytes"] = peak;
  j["baseline_rss_bytes"] = baseline_rss;
  // Where the memory goes: the resident set after the scenario (model, elements) was built and
  // after the System (pattern, matrices, scratch), before any factorization.
  j["rss_after_scenario_bytes"] = scenario_rss;
  if (system_rss >= 0) j["rss_after_system_bytes"] = system_rss;
  j["bytes_per_dof"] = static_cast<double>(peak) / dofs;

  if (o.json) {
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "bench newton: " << o.elements << " elements, " << dofs << " DOFs, " << report.steps << " steps, "
              << report.newton_iterations << " Newton iterations, " << solver_used << ", " << scenario.run.threads
              << " thread(s): stepping " << report.stepping_seconds << " s ("
              << j["ns_per_dof_iteration"].get<double>() << " ns per DOF and iteration), total " << total_seconds
              << " s, peak RSS " << peak / (1024.0 * 1024.0) << " MiB (" << j["bytes_per_dof"].get<double>()
              << " B/DOF)\n";
  }
  if (!report.completed) {
    std::cerr << "error: bench newton: the run stopped early: " << report.message << "\n";
    return kRunFailed;
  }
  return kOk;
}

}  // namespace

// `strand bench` holds its benchmarks as subcommands of its own; `newton` is the one.
CommandAction setup_bench(CLI::App& command) {
  command.require_subcommand(1);
  auto o = std::make_shared<BenchNewtonOptions>();
  CLI::App* newton = command.add_subcommand(
      "newton", "Newmark-Newton on a clamped SVQ beam of N elements under a harmonic tip force, built in memory");
  newton->add_option("--elements", o->elements, "number of beam elements N (DOFs: 3N clamped)")
      ->required()
      ->check(CLI::Range(1, 10000000));
  newton->add_option("--steps", o->steps, "number of time steps S (dt = 0.01)")
      ->required()
      ->check(CLI::Range(1, 1000000000));
  newton->add_option("--support", o->support, "root support: clamped or hinged")
      ->check(CLI::IsMember({"clamped", "hinged"}))
      ->capture_default_str();
  newton->add_option("--set", o->overrides,
                     "override a value of the generated scenario: KEY=VALUE (repeatable; run.solver=klu, ...)");
  newton->add_flag("--json", o->json, "print one JSON object");
  newton->add_flag("--print-scenario", o->print_scenario, "print the generated scenario YAML and stop");
  newton->add_option("--out", o->out_dir, "also write probes.csv and run.json to this folder");
  newton->add_flag("--force", o->force, "--out: overwrite a folder that already holds results");
  // require_subcommand(1): `strand bench` parses only with `newton` given.
  return [newton, o] { return *newton ? bench_newton_command(*o) : kInternal; };
}

}  // namespace strand::cli
