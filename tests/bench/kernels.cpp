// Google Benchmark kernels of the Newton iteration's parts, on the beam of `strand bench
// newton` (docs/benchmarks.md): one SVQ element's force and tangent, every element of a beam
// of N elements, the assembly of the whole system (System::evaluate), the symbolic analysis,
// numeric (re)factorization and solve of every linear solver linear_solver_names() lists, and
// a stream kernel (copy, triad) for the machine's memory bandwidth.
//
// Each kernel with an N reports "bytes": a model of the memory traffic one call needs at
// least (stated at each kernel), so the renderer can set the time against the bandwidth bound
// bytes / (measured triad bandwidth). Models, not measurements of the traffic.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "core/api/error.hpp"
#include "core/linalg/banded_lu_solver.hpp"
#include "core/linalg/linear_solver.hpp"
#include "core/plugin/plugin_loader.hpp"
#include "core/scenario/scenario.hpp"
#include "core/assembly/system.hpp"
#include "test_paths.hpp"

namespace {

using strand::Scenario;
using strand::System;
using strand::Vector;

// The built-in plugins of this build, loaded as `strand` loads them; from
// STRAND_BENCH_PLUGIN_DIR when set (a copy of a build, compared with another, takes its own).
strand::Registry& registry() {
  static strand::Registry r = [] {
    strand::Registry loaded;
    const char* directory = std::getenv("STRAND_BENCH_PLUGIN_DIR");
    strand::load_plugin_directory(loaded, directory != nullptr ? directory : STRAND_PLUGIN_DIR);
    if (!loaded.load_problems.empty()) throw strand::Error("plugins failed to load: " + loaded.load_problems.front());
    return loaded;
  }();
  return r;
}

// The beam of `strand bench newton` (apps/strand/bench_command.cpp): the slewing note's section,
// elements of length 1, clamped at x = 0. Controlled: hinged at x = 0 instead and slewed by the
// note's shadow-beam controller (closed_loop.yaml's gains), which senses the tip: its Newton
// matrix is the beam's band with one far-reaching equation, the root rotation.
std::unique_ptr<Scenario> beam_scenario(int elements, bool controlled = false) {
  std::ostringstream y;
  y << "format_version: 1\n"
       "model:\n"
       "  element_sets:\n"
       "    - {name: beam, type: svq_beam2d, line: {from: [0, 0], to: ["
    << elements << ", 0], elements: " << elements
    << "}, E: 10000, G: 12000, A: 1, I: 0.1, rho: 1, mass: consistent}\n"
       "constraints:\n";
  if (controlled) {
    y << "  - {type: fixed, node: beam.start, dofs: [ux, uy]}\n"
         "controllers:\n"
         "  - {type: shadow_beam, name: slew, root: beam.start, tip: beam.end, beam: beam, alpha1: 0.2, alpha2: 0.2,\n"
         "     beta_c: 0.2, path: {type: rest_to_rest_quintic, theta_start: 0, theta_end: 1.5707963267948966, t_end: 5}}\n";
  } else {
    y << "  - {type: fixed, node: beam.start}\n";
  }
  y << "integrator: {type: newmark}\n"
       "run: {t_end: 1, dt: 0.01}\n";
  auto doc = strand::ScenarioDocument::load_string(y.str(), "bench-kernels.yaml");
  return std::make_unique<Scenario>(strand::build_scenario(std::move(doc), registry()));
}

// Newmark's Newton-matrix coefficients (β = 1/4, γ = 1/2, Δt = 0.01).
constexpr double kDt = 0.01;
const strand::MatrixCoefficients kNewmark{1.0, 0.5 * kDt, 0.25 * kDt * kDt};

// A deformed state: every node displaced and rotated by a different amount, so no element
// sees the reference configuration (where sin and cos could take short cuts).
Vector deformed(int size, double scale) {
  Vector d(size);
  for (int i = 0; i < size; ++i) d[i] = scale * std::sin(0.7 * i + 0.3);
  return d;
}

// A beam with its System and its Newton matrix at a deformed state. "klu" keeps the Newton matrix
// compressed (the pattern the solver kernels factor); "banded" assembles into the band, as the
// default ("auto") does for a beam.
struct Beam {
  explicit Beam(int elements, int threads = 1, const std::string& solver = "klu", bool controlled = false)
      : scenario(beam_scenario(elements, controlled)), system(scenario->model, solver, threads), d(deformed(system.size(), 0.05)),
        v(deformed(system.size(), 0.5)) {
    system.evaluate(kDt, d, v, force, &kNewmark);
    if (system.assembles_in_band()) {  // the band's entries (jacobian() would copy them)
      const auto band = dynamic_cast<const strand::BandedLuSolver&>(system.solver()).bandwidth();
      kd = std::max(band.lower, band.upper);
      nonzero_count = static_cast<double>(band.lower + band.upper + 1) * system.size();
      return;
    }
    const auto& a = system.jacobian();
    for (int j = 0; j < a.outerSize(); ++j)
      for (int p = a.outerIndexPtr()[j]; p < a.outerIndexPtr()[j + 1]; ++p) kd = std::max(kd, std::abs(a.innerIndexPtr()[p] - j));
    nonzero_count = static_cast<double>(a.nonZeros());
  }
  std::unique_ptr<Scenario> scenario;
  System system;
  Vector d, v, force;
  int kd = 0;                  // half bandwidth max |i − j| of the pattern (5 in node order: 3 DOFs a node)
  double nonzero_count = 0.0;  // of the compressed matrix, or the band's entries

  int dofs() const { return system.size(); }
  double nonzeros() const { return nonzero_count; }
  int half_bandwidth() const { return kd; }
  // Bytes of band LU factors, n (2 kd + 1) values: what a factorization writes and a solve reads.
  double factor_bytes() const { return 8.0 * dofs() * (2.0 * half_bandwidth() + 1.0); }
};

// Google Benchmark calls a kernel several times while it settles the iteration count: the
// beams are built once a size and kept.
Beam& beam_of(int elements, int threads = 1, const std::string& solver = "klu", bool controlled = false) {
  static std::map<std::tuple<int, int, std::string, bool>, std::unique_ptr<Beam>> beams;
  auto& beam = beams[{elements, threads, solver, controlled}];
  if (!beam) beam = std::make_unique<Beam>(elements, threads, solver, controlled);
  return *beam;
}

void set_size_counters(benchmark::State& state, const Beam& beam, double bytes) {
  state.counters["elements"] = static_cast<double>(state.range(0));
  state.counters["dofs"] = beam.dofs();
  state.counters["nonzeros"] = beam.nonzeros();
  state.counters["bytes"] = bytes;
  state.SetBytesProcessed(static_cast<std::int64_t>(static_cast<double>(state.iterations()) * bytes));
  // Per DOF and call, in ns: 1 / (iterations · dofs/1e9 / seconds).
  state.counters["ns_per_dof"] =
      benchmark::Counter(beam.dofs() / 1e9, benchmark::Counter::kIsIterationInvariantRate |
                                                benchmark::Counter::kInvert);
}

// --- one element ------------------------------------------------------------------------------

void element_kernel(benchmark::State& state, bool tangent) {
  const auto scenario = beam_scenario(1);
  const strand::Element& element = *scenario->model.element_sets.at(0).elements.at(0);
  std::vector<double> d{0.01, -0.02, 0.1, 0.03, 0.05, -0.2}, v(6, 0.0), p(6), k(36);
  strand::ElementEvaluation eval{d, v, p, {}, {}};
  if (tangent) eval.k = k;
  for (auto _ : state) {
    element.evaluate(eval);
    benchmark::DoNotOptimize(p.data());
    benchmark::DoNotOptimize(k.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_ElementForceTangent(benchmark::State& state) { element_kernel(state, true); }
void BM_ElementForce(benchmark::State& state) { element_kernel(state, false); }
BENCHMARK(BM_ElementForceTangent);
BENCHMARK(BM_ElementForce);

// --- every element of a beam, alone: no gather, no scatter -------------------------------------
// Bytes: an element's interface traffic, d in (6), p and k out (6 + 36): 8 · 48 per element.

void BM_ElementsAll(benchmark::State& state) {
  const Beam& beam = beam_of(static_cast<int>(state.range(0)));
  const auto& elements = beam.scenario->model.element_sets.at(0).elements;
  std::vector<double> d{0.01, -0.02, 0.1, 0.03, 0.05, -0.2}, v(6, 0.0), p(6), k(36);
  const strand::ElementEvaluation eval{d, v, p, k, {}};
  for (auto _ : state) {
    for (const auto& element : elements) {
      element->evaluate(eval);
      benchmark::DoNotOptimize(k.data());
    }
    benchmark::ClobberMemory();
  }
  set_size_counters(state, beam, 8.0 * 48.0 * static_cast<double>(elements.size()));
}

// --- assembly: System::evaluate ----------------------------------------------------------------
// Bytes with the matrix: the Newton matrix's values written and the mass matrix's read once
// (16 per nonzero), d and v read and the force written (24 per DOF). Force only: 24 per DOF.

// One System::evaluate with the Newton matrix, as Newmark's iteration makes it.
void evaluate_newton(Beam& beam) {
  beam.system.evaluate(kDt, beam.d, beam.v, beam.force, &kNewmark);
  benchmark::DoNotOptimize(beam.force.data());
  benchmark::ClobberMemory();
}

void evaluate_kernel(benchmark::State& state, Beam& beam, double bytes) {
  for (auto _ : state) evaluate_newton(beam);
  set_size_counters(state, beam, bytes);
}

void BM_SystemEvaluate(benchmark::State& state) {
  Beam& beam = beam_of(static_cast<int>(state.range(0)));
  evaluate_kernel(state, beam, 16.0 * beam.nonzeros() + 24.0 * beam.dofs());
}

// Into the band (the default for a beam). Bytes: the band written, 8 (3 kd + 1) a DOF (its kd
// fill rows included), the mass band read, 8 (2 kd + 1), d, v read and the force written, 24.
double band_assembly_bytes(const Beam& beam) {
  const double kd = beam.half_bandwidth();
  return beam.dofs() * (8.0 * (3.0 * kd + 1.0) + 8.0 * (2.0 * kd + 1.0) + 24.0);
}

void BM_SystemEvaluateBand(benchmark::State& state) {
  Beam& beam = beam_of(static_cast<int>(state.range(0)), 1, "banded");
  evaluate_kernel(state, beam, band_assembly_bytes(beam));
}

// The same on `run.threads` = range(1) threads (colored parallel assembly, sets of ≥ 2048
// elements). One System a size for every thread count (System::set_threads): on this kind of
// virtual machine the memory a process is given can change a large kernel's time by a third
// from one process to the next, so thread counts are compared on the same memory.
void BM_SystemEvaluateThreads(benchmark::State& state) {
  Beam& beam = beam_of(static_cast<int>(state.range(0)), 2, "banded");
  beam.system.set_threads(static_cast<int>(state.range(1)));
  evaluate_kernel(state, beam, band_assembly_bytes(beam));
  state.counters["threads"] = static_cast<double>(state.range(1));
}

// Pure arithmetic, no memory traffic: `threads` threads each doing the same fixed work, for
// the wall seconds it takes. 2 · t(1) / t(2) is the speed-up two threads can have on this
// machine at that moment: on a shared virtual machine both virtual CPUs are not always given a
// core of their own (a second thread then slows the first), and that changes within seconds
// (measured here: 1.1 to 1.9 from one second to the next).
double arithmetic_seconds(int threads) {
  constexpr long kSteps = 20'000'000;  // some 75 ms a thread: as long as a 2-thread evaluation at 10^6
  std::vector<double> sums(static_cast<std::size_t>(threads), 0.0);
  const auto work = [&sums](int t) {
    double x = 0.1 * t, sum = 0.0;
    for (long i = 0; i < kSteps; ++i) {
      x = x * 1.0000001 + 1e-9;
      sum += std::sin(x);
    }
    sums[static_cast<std::size_t>(t)] = sum;
  };
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> others;
  for (int t = 1; t < threads; ++t) others.emplace_back(work, t);
  work(0);
  for (auto& other : others) other.join();
  benchmark::DoNotOptimize(sums.data());
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The goal's speed-up of element evaluation and assembly, 1 against 2 threads: each iteration
// evaluates once on one thread and once on two, on the same System, so both see the same
// memory and the same spells of load, and times the arithmetic reference on 1 and 2 threads
// next to them. Counters: the mean ms of a call on each, their ratio, and the reference's.
void BM_SystemEvaluateSpeedup(benchmark::State& state) {
  Beam& beam = beam_of(static_cast<int>(state.range(0)), 2, "banded");
  double seconds[2] = {0.0, 0.0}, arithmetic[2] = {0.0, 0.0};
  for (auto _ : state) {
    for (int threads = 1; threads <= 2; ++threads) {
      beam.system.set_threads(threads);
      const auto start = std::chrono::steady_clock::now();
      evaluate_newton(beam);
      seconds[threads - 1] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      arithmetic[threads - 1] += arithmetic_seconds(threads);
    }
  }
  beam.system.set_threads(2);
  const double calls = static_cast<double>(state.iterations());
  state.counters["ms_1_thread"] = 1e3 * seconds[0] / calls;
  state.counters["ms_2_threads"] = 1e3 * seconds[1] / calls;
  state.counters["speedup"] = seconds[1] > 0.0 ? seconds[0] / seconds[1] : 0.0;
  state.counters["arithmetic_speedup"] = arithmetic[1] > 0.0 ? 2.0 * arithmetic[0] / arithmetic[1] : 0.0;
  set_size_counters(state, beam, band_assembly_bytes(beam));
}

void BM_SystemForce(benchmark::State& state) {
  Beam& beam = beam_of(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    beam.system.evaluate(kDt, beam.d, beam.v, beam.force);
    benchmark::DoNotOptimize(beam.force.data());
    benchmark::ClobberMemory();
  }
  set_size_counters(state, beam, 24.0 * beam.dofs());
}

// --- linear solvers on the beam's Newton matrix -------------------------------------------------

std::unique_ptr<strand::LinearSolver> solver_for(const std::string& name, const Beam& beam) {
  return strand::make_linear_solver(name, beam.system.jacobian(), false);  // as System makes it: "auto" from the pattern
}

// Symbolic analysis of the pattern (with the solver's construction). Bytes: the pattern read,
// 4 per nonzero and column.
void analyze_kernel(benchmark::State& state, const std::string& name) {
  const Beam& beam = beam_of(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    auto solver = solver_for(name, beam);
    solver->analyze(beam.system.jacobian());
    benchmark::DoNotOptimize(solver.get());
  }
  set_size_counters(state, beam, 4.0 * (beam.nonzeros() + beam.dofs()));
}

// The solver `name` analyzed and factored on the beam's Newton matrix, or null (and the
// kernel marked skipped) when the matrix was reported singular.
std::unique_ptr<strand::LinearSolver> factored(benchmark::State& state, const std::string& name, const Beam& beam) {
  auto solver = solver_for(name, beam);
  solver->analyze(beam.system.jacobian());
  if (solver->factorize(beam.system.jacobian())) return solver;
  state.SkipWithError("the beam's Newton matrix was reported singular");
  return nullptr;
}

// Numeric factorization after a first one (KLU's refactorization path, the others afresh), as
// at every Newton iteration. Bytes: A read (values and row indices, 12 per nonzero) and band LU
// factors written.
void factorize_kernel(benchmark::State& state, const std::string& name) {
  const Beam& beam = beam_of(static_cast<int>(state.range(0)));
  const auto& a = beam.system.jacobian();
  const auto solver = factored(state, name, beam);
  if (!solver) return;
  for (auto _ : state) benchmark::DoNotOptimize(solver->factorize(a));
  set_size_counters(state, beam, 12.0 * beam.nonzeros() + beam.factor_bytes());
}

// Solves with the factors of `name` on the beam's matrix, refactoring before each solve or not;
// reports the relative residual ||A x − b|| / ||b|| of the solution, a check that the factors
// are right. Returns the solver (null when the matrix was reported singular).
std::unique_ptr<strand::LinearSolver> solve_loop(benchmark::State& state, const std::string& name, const Beam& beam,
                                                 bool refactor) {
  const auto& a = beam.system.jacobian();
  auto solver = factored(state, name, beam);
  if (!solver) return nullptr;
  const Vector b = deformed(beam.dofs(), 1.0);
  Vector x(beam.dofs());
  for (auto _ : state) {
    if (refactor) benchmark::DoNotOptimize(solver->factorize(a));
    solver->solve(b, x);
    benchmark::DoNotOptimize(x.data());
    benchmark::ClobberMemory();
  }
  state.counters["rel_residual"] = (a * x - b).norm() / b.norm();
  return solver;
}

// A solve with the factors. Bytes: band factors read, b read, x written.
void solve_kernel(benchmark::State& state, const std::string& name) {
  const Beam& beam = beam_of(static_cast<int>(state.range(0)));
  if (solve_loop(state, name, beam, false)) set_size_counters(state, beam, beam.factor_bytes() + 16.0 * beam.dofs());
}

// A Newton iteration's linear algebra, factorization and solve, on the controlled beam's matrix
// (a band and the root rotation's row reaching the tip): KLU against the banded LU with that
// equation as its border, the choice of "auto". Reports the border's size.
void controlled_kernel(benchmark::State& state, const std::string& name) {
  const Beam& beam = beam_of(static_cast<int>(state.range(0)), 1, "klu", true);
  const auto solver = solve_loop(state, name, beam, true);
  if (!solver) return;
  if (const auto* banded = dynamic_cast<const strand::BandedLuSolver*>(solver.get()))
    state.counters["border"] = static_cast<double>(banded->border().size());
  set_size_counters(state, beam, 12.0 * beam.nonzeros() + 16.0 * beam.dofs());  // A, b and x: no band model for KLU
}

// --- stream: the machine's memory bandwidth ----------------------------------------------------
// Bytes as STREAM counts them: copy a = b moves 16 per element, triad a = b + s c moves 24.

void BM_StreamCopy(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<double> a(n, 0.0), b(n, 1.0);
  for (auto _ : state) {
    std::copy(b.begin(), b.end(), a.begin());
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  if (a[n - 1] != 1.0) state.SkipWithError("copy gave a wrong result");
  state.counters["bytes"] = 16.0 * static_cast<double>(n);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * 16 * n));
}

void BM_StreamTriad(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  const double s = 3.0;
  for (auto _ : state) {
    double* __restrict pa = a.data();
    const double* __restrict pb = b.data();
    const double* __restrict pc = c.data();
    for (std::size_t i = 0; i < n; ++i) pa[i] = pb[i] + s * pc[i];
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  if (a[n - 1] != 7.0) state.SkipWithError("triad gave a wrong result");
  state.counters["bytes"] = 24.0 * static_cast<double>(n);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * 24 * n));
}

// 4096 doubles stay in L1 (the cache's bandwidth); 2^25 (256 MiB an array, 768 MiB for triad)
// in no cache (the development VM reports a 480 MiB L3).
BENCHMARK(BM_StreamCopy)->Arg(1 << 12)->Arg(1 << 25);
BENCHMARK(BM_StreamTriad)->Arg(1 << 12)->Arg(1 << 25);

// Beam sizes: N = 10 … 10^5 elements (3N DOFs).
constexpr int kSizes[] = {10, 100, 1000, 10000, 100000};
// Dense LU is O(n^3): above this many DOFs it would take minutes a size (see the table).
constexpr int kDenseMaxDofs = 2000;

void register_beam_kernels() {
  for (const int n : kSizes) {
    benchmark::RegisterBenchmark("BM_ElementsAll", BM_ElementsAll)->Arg(n)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark("BM_SystemEvaluate", BM_SystemEvaluate)->Arg(n)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark("BM_SystemEvaluateBand", BM_SystemEvaluateBand)->Arg(n)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark("BM_SystemForce", BM_SystemForce)->Arg(n)->Unit(benchmark::kMicrosecond);
  }
  for (const int n : {100000, 1000000})
    for (const int threads : {1, 2})
      benchmark::RegisterBenchmark("BM_SystemEvaluateThreads", BM_SystemEvaluateThreads)
          ->Args({n, threads})
          ->Unit(benchmark::kMillisecond)
          ->MinTime(2.0)  // a call at 10^6 takes 0.1-0.3 s: enough of them to see past the noise
          ->UseRealTime();
  for (const int n : {100000, 1000000})
    benchmark::RegisterBenchmark("BM_SystemEvaluateSpeedup", BM_SystemEvaluateSpeedup)
        ->Arg(n)
        ->Unit(benchmark::kMillisecond)
        ->MinTime(4.0)    // pairs of calls: as many of each as BM_SystemEvaluateThreads makes
        ->Repetitions(5)  // spells of load on a shared machine last seconds: the median of 5
        ->UseRealTime();
  for (const std::string name : {"klu", "banded"})
    for (const int n : kSizes)
      benchmark::RegisterBenchmark(("BM_FactorSolveControlled/" + name).c_str(), controlled_kernel, name)
          ->Arg(n)
          ->Unit(benchmark::kMicrosecond);
  for (const std::string& name : strand::linear_solver_names()) {
    for (const int n : kSizes) {
      if (name == "dense" && 3 * n > kDenseMaxDofs) continue;
      benchmark::RegisterBenchmark(("BM_Analyze/" + name).c_str(), analyze_kernel, name)->Arg(n)->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark(("BM_Factorize/" + name).c_str(), factorize_kernel, name)->Arg(n)->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark(("BM_Solve/" + name).c_str(), solve_kernel, name)->Arg(n)->Unit(benchmark::kMicrosecond);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    register_beam_kernels();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
    benchmark::AddCustomContext("dense_max_dofs", std::to_string(kDenseMaxDofs));
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
  } catch (const std::exception& e) {
    std::cerr << "strand_bench_kernels: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
