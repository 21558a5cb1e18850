#pragma once
// Whole-model frames written as a run goes (output.vtk, output.geometry): which states to
// write (FrameSchedule), and the writers (core/output/frame_writer.hpp) fed the states the
// schedule picks by the run's step observer (never from inside Newton).
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>
#include <vector>

#include "core/output/frame_writer.hpp"
#include "core/scenario/scenario.hpp"

namespace strand {

/// Decides which states are frames. Every k: the initial state, each k-th accepted step and
/// the last state. Times: the first state at or after each time (one frame when a step
/// passes several).
class FrameSchedule {
 public:
  explicit FrameSchedule(FrameSelection selection) : selection_(std::move(selection)) {}
  /// Call once per state, in order: steps accepted so far (0 for the initial state), time.
  bool due(int steps, double t);
  /// After the run: true when the last state seen was not a frame but should be.
  bool last_missing() const { return seen_any_ && selection_.times.empty() && !last_was_frame_; }
  /// Where the schedule stands, for checkpoints, and back.
  nlohmann::json save_state() const;
  void restore_state(const nlohmann::json& state);

 private:
  FrameSelection selection_;
  std::size_t next_time_ = 0;
  bool seen_any_ = false;
  bool last_was_frame_ = false;
};

/// A writer of frames with its schedule: feeds it the states the schedule picks.
class FrameOutput {
 public:
  FrameOutput(FrameSelection selection, std::unique_ptr<FrameWriter> writer)
      : schedule_(std::move(selection)), writer_(std::move(writer)) {}
  /// The initial state (steps 0) and each accepted step.
  void observe(System& system, const State& state, int steps);
  /// After the run, with the last state: writes it when the schedule asks, then closes.
  void finish(System& system, const State& last);
  /// For checkpoints: the schedule and the frames written so far. restore_state, on an output
  /// just made for the same output folder, rewrites its index files (run.pvd, frames.csv) as
  /// they were at the checkpoint; the frames' own files are those already in the folder.
  nlohmann::json save_state() const;
  void restore_state(const nlohmann::json& state);

 private:
  FrameSchedule schedule_;
  std::unique_ptr<FrameWriter> writer_;
};

/// The frame outputs the scenario asks for, writing into out_dir (vtk/, geometry/).
std::vector<FrameOutput> make_frame_outputs(const Scenario& scenario, const std::filesystem::path& out_dir);

}  // namespace strand
