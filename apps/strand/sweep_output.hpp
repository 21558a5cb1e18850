#pragma once
// The folder of a sweep: sweep.csv (rows appended and flushed as points finish, sorted into
// grid order when the sweep completes) and sweep.json (the definition and how it went).
// Used by the threaded and the MPI drivers of `strand sweep` (rank 0 only).
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/analysis/sweep.hpp"

namespace strand::cli {

class SweepOutput {
 public:
  /// Opens DIR for the sweep. An existing sweep.csv is an error unless resume (its complete
  /// rows are kept, the definition in sweep.json must be the same) or force (started afresh).
  SweepOutput(const std::filesystem::path& dir, const SweepDefinition& definition, bool resume, bool force);

  /// The points still to compute, ascending.
  const std::vector<int>& missing() const { return missing_; }
  int total() const { return total_; }
  int done() const { return static_cast<int>(rows_.size()); }
  int failed() const { return failed_; }
  int done_before() const { return done_before_; }  ///< rows kept from an earlier run

  /// Appends one finished point's row and flushes it.
  void add(int index, const std::string& row, bool failed);
  /// Writes sweep.json; when every point is done, also sorts sweep.csv into grid order.
  /// Returns true when the sweep is complete.
  bool finish(bool interrupted, double wall_seconds, int jobs, int ranks);

  std::filesystem::path csv_path() const { return dir_ / "sweep.csv"; }

 private:
  void write_json(const std::string& status, double wall_seconds, int jobs, int ranks) const;

  std::filesystem::path dir_;
  nlohmann::json definition_;
  std::string header_;
  int total_ = 0;
  int failed_ = 0;
  int done_before_ = 0;
  std::vector<std::pair<int, std::string>> rows_;
  std::vector<int> missing_;
  std::ofstream csv_;
};

/// "sweep: 812/1681 points (3 failed), 118 points/s, 7 s left" on stderr, redrawn at most a
/// few times a second, when stderr is a terminal; silent otherwise.
class SweepProgress {
 public:
  SweepProgress(int total, int done_before, bool enabled);
  void update(int done, int failed);
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  int total_, done_before_;
  bool enabled_, drawn_ = false;
  Clock::time_point started_, last_draw_;
};

struct SweepCommandOptions;
/// The closing message; kOk when complete, kInterrupted otherwise.
int report_sweep(const SweepCommandOptions& options, const SweepOutput& output, bool complete, double wall_seconds);

/// How each process of an MPI sweep reaches its points; implemented by sweep_mpi.cpp when
/// strand is built with MPI. Returns the exit code.
int mpi_sweep(const SweepCommandOptions& options, const SweepDefinition& definition, Registry& registry);
bool built_with_mpi();

}  // namespace strand::cli
