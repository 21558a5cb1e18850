// strand sweep: a scenario at every point of a grid of --set values, on threads (or MPI
// processes), into DIR/sweep.csv.
#include <malloc.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "apps/strand/command.hpp"
#include "apps/strand/sweep_command.hpp"
#include "apps/strand/sweep_output.hpp"
#include "core/api/error.hpp"
#include "core/run/interrupt.hpp"
#include "core/output/result_files.hpp"
#include "core/plugin/plugin_loader.hpp"

namespace strand::cli {

namespace fs = std::filesystem;

// --- SweepOutput ------------------------------------------------------------------------------

SweepOutput::SweepOutput(const fs::path& dir, const SweepDefinition& definition, bool resume, bool force)
    : dir_(dir), definition_(definition.to_json()), header_(sweep_csv_header(definition)),
      total_(definition.point_count()) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw Error(dir_.string() + ": cannot create the output folder: " + ec.message());
  const bool exists = fs::exists(csv_path());
  if (exists && resume) {
    const fs::path json = dir_ / "sweep.json";
    if (fs::exists(json)) {
      std::ifstream in(json);
      const nlohmann::json previous = nlohmann::json::parse(in, nullptr, false);
      if (previous.is_discarded() || previous.value("definition", nlohmann::json()) != definition_)
        throw Error(dir_.string() + ": the sweep there was defined differently (sweep.json: " +
                    (previous.is_discarded() ? std::string("unreadable") : previous["definition"].dump()) +
                    "); use another --out folder or --force");
    }
    rows_ = read_sweep_csv(csv_path().string(), definition);
    for (const auto& [index, row] : rows_)
      if (row.find(",failed,") != std::string::npos) ++failed_;
  } else if (exists && !force) {
    throw Error(dir_.string() + ": already holds a sweep (sweep.csv); use --resume to complete it or --force to start "
                "again");
  }
  done_before_ = done();
  std::vector<bool> present(total_, false);
  for (const auto& r : rows_) present[r.first] = true;
  for (int i = 0; i < total_; ++i)
    if (!present[i]) missing_.push_back(i);

  // The kept rows (without a half-written last line), then appends.
  std::string text = header_ + "\n";
  for (const auto& r : rows_) text += r.second + "\n";
  write_file_atomically(csv_path(), text);
  csv_.open(csv_path(), std::ios::app);
  if (!csv_) throw Error(csv_path().string() + ": cannot open for writing");
  write_json("running", 0.0, 0, 0);
}

void SweepOutput::add(int index, const std::string& row, bool failed) {
  csv_ << row << '\n';
  csv_.flush();
  if (!csv_) throw Error(csv_path().string() + ": write failed (disk full?)");
  rows_.emplace_back(index, row);
  if (failed) ++failed_;
}

bool SweepOutput::finish(bool interrupted, double wall_seconds, int jobs, int ranks) {
  const bool complete = done() == total_;
  csv_.close();
  if (complete) {
    std::sort(rows_.begin(), rows_.end());
    std::string text = header_ + "\n";
    for (const auto& r : rows_) text += r.second + "\n";
    write_file_atomically(csv_path(), text);
  }
  write_json(complete ? "completed" : interrupted ? "interrupted" : "incomplete", wall_seconds, jobs, ranks);
  return complete;
}

void SweepOutput::write_json(const std::string& status, double wall_seconds, int jobs, int ranks) const {
  const nlohmann::json j{{"status", status},          {"definition", definition_},
                         {"points", total_},          {"done", done()},
                         {"failed", failed_},         {"done_before_this_run", done_before_},
                         {"wall_seconds", wall_seconds}, {"jobs", jobs},
                         {"ranks", ranks}};
  write_file_atomically(dir_ / "sweep.json", j.dump(2) + "\n");
}

// --- SweepProgress ----------------------------------------------------------------------------

SweepProgress::SweepProgress(int total, int done_before, bool enabled)
    : total_(total), done_before_(done_before), enabled_(enabled), started_(Clock::now()), last_draw_(started_) {}

void SweepProgress::update(int done, int failed) {
  if (!enabled_) return;
  const auto now = Clock::now();
  if (done < total_ && now - last_draw_ < std::chrono::milliseconds(200)) return;
  last_draw_ = now;
  const double seconds = std::chrono::duration<double>(now - started_).count();
  const double rate = seconds > 0 ? (done - done_before_) / seconds : 0.0;
  std::ostringstream line;
  line << "\rsweep: " << done << "/" << total_ << " points (" << failed << " failed), " << std::fixed
       << std::setprecision(rate < 10 ? 2 : 0) << rate << " points/s";
  if (rate > 0 && done < total_) line << ", " << std::setprecision(0) << (total_ - done) / rate << " s left";
  line << "    ";
  std::cerr << line.str() << std::flush;
  drawn_ = true;
}

void SweepProgress::finish() {
  if (drawn_) std::cerr << "\n";
  drawn_ = false;
}

// --- the command ------------------------------------------------------------------------------

namespace {

std::string read_text(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file + ": cannot read the scenario file");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

SweepDefinition make_definition(const SweepCommandOptions& o) {
  SweepDefinition d;
  d.file = o.scenario.file;
  d.text = read_text(o.scenario.file);
  d.overrides = o.scenario.overrides;
  for (const auto& g : o.grid) d.axes.push_back(parse_grid_axis(g));
  d.stability_only = o.stability;
  d.after = o.after;
  d.blowup = o.blowup;
  d.growth_bound = o.growth_bound;
  d.cutoff = o.cutoff;
  return d;
}

/// Ranks of an MPI job started without --mpi would each run the whole sweep into one folder.
void refuse_mpi_job_without_mpi_flag() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* size = std::getenv(variable); size && std::atoi(size) > 1)
      throw Error("strand sweep runs as one of " + std::string(size) + " MPI processes: add --mpi");
}

int threaded_sweep(const SweepCommandOptions& options, const SweepDefinition& definition, Registry& registry) {
  const auto started = std::chrono::steady_clock::now();
  const SweepEvaluator evaluator(definition, registry);
  evaluator.check_definition();
  SweepOutput output(options.out_dir, definition, options.resume, options.force);
  const int jobs = options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  SweepProgress progress(output.total(), output.done(), !options.quiet && isatty(STDERR_FILENO));
  install_interrupt_handlers();
  const bool finished = evaluate_points(evaluator, output.missing(), jobs, [&](const SweepPointResult& r) {
    output.add(r.index, sweep_csv_row(r), r.failed);
    progress.update(output.done(), output.failed());
  });
  progress.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const bool complete = output.finish(!finished, wall, jobs, 1);
  return report_sweep(options, output, complete, wall);
}

}  // namespace

int report_sweep(const SweepCommandOptions& options, const SweepOutput& output, bool complete, double wall_seconds) {
  const int computed = output.done() - output.done_before();
  if (!complete) {
    std::cerr << "strand: " << options.scenario.file << ": sweep interrupted after " << output.done() << " of "
              << output.total() << " points; finished rows are in " << output.csv_path().string()
              << " (--resume completes it)\n";
    return kInterrupted;
  }
  if (!options.quiet) {
    std::cout << options.scenario.file << ": sweep of " << output.total() << " points completed (" << computed
              << " computed now in " << std::setprecision(3) << wall_seconds << " s, " << output.failed()
              << " failed); wrote " << output.csv_path().string() << "\n";
  }
  return kOk;
}

namespace {

// Every point allocates and frees its scenario, system and eigenproblem. glibc would give the
// freed memory back to the kernel after each (brk, madvise), and each time the kernel
// flushes the TLB of every core running one of the sweep's threads: 5 % of a 2-thread
// Fig. 5 map's time, and 45 % more CPU time than 1 thread (perf, 2026-12-12). A sweep keeps
// what it freed instead, for the next point: at most a point's own peak per thread.
void keep_freed_memory() {
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // the largest glibc accepts; larger blocks are mapped alone
}

/// kInterrupted when stopped by Ctrl-C (the finished rows are kept); failing points are rows.
int sweep_command(const SweepCommandOptions& options) {
  if (options.grid.empty()) throw Error("strand sweep: give at least one --grid KEY=START:STOP:COUNT");
  keep_freed_memory();
  Registry registry;  // declared first: outlives every object its plugins made
  const SweepDefinition definition = make_definition(options);
  load_default_plugins(registry);
  registry.allowed_directories = options.scenario.allowed_plugin_dirs;
  if (options.mpi) {
    if (!built_with_mpi())
      throw Error("strand sweep --mpi: this strand was built without MPI (install libopenmpi-dev openmpi-bin "
                  "libboost-mpi-dev, e.g. with scripts/setup, and configure again)");
    return mpi_sweep(options, definition, registry);
  }
  refuse_mpi_job_without_mpi_flag();
  return threaded_sweep(options, definition, registry);
}

}  // namespace

CommandAction setup_sweep(CLI::App& command) {
  auto o = std::make_shared<SweepCommandOptions>();
  add_scenario_options(command, o->scenario, "override a scenario value for every point: KEY=VALUE");
  command.add_option("--grid", o->grid, "a grid axis KEY=START:STOP:COUNT (repeatable; the first varies slowest)")
      ->required();
  command.add_option("--out", o->out_dir, "output folder (sweep.csv, sweep.json)")->required();
  command.add_option("--jobs", o->jobs, "threads (per process; default: every hardware thread, 1 with --mpi)")
      ->check(CLI::NonNegativeNumber);
  command.add_flag("--stability", o->stability, "the stability analysis alone, no time simulation");
  CLI::Option* resume =
      command.add_flag("--resume", o->resume, "complete an interrupted sweep: compute only the missing points");
  command.add_flag("--force", o->force, "start again in a folder that already holds a sweep")->excludes(resume);
  command.add_flag("--mpi", o->mpi, "share the points among the processes of mpirun; rank 0 writes");
  command.add_option("--after", o->after, "max |v| after this time (default: the maneuver's end T)");
  command.add_option("--blowup", o->blowup,
                     "stop a run (a failed point) when |v| exceeds this (default: 1.5 x the model's size)")
      ->check(CLI::PositiveNumber);
  command.add_option("--growth-bound", o->growth_bound,
                     "after T, stop a run (a failed point) when |v| exceeds this x its largest |v| up to T (0: off)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command.add_option("--cutoff", o->cutoff,
                     "stability verdict also for |lambda| <= OMEGA alone: a number, 'nyquist' (pi/dt) or 'none'");
  command.add_flag("--quiet", o->quiet, "print nothing but errors (no progress line)");
  return [o] { return sweep_command(*o); };
}

#ifndef STRAND_WITH_MPI
bool built_with_mpi() { return false; }
int mpi_sweep(const SweepCommandOptions&, const SweepDefinition&, Registry&) { return kInternal; }
#endif

}  // namespace strand::cli
