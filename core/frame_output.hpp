#pragma once
// Whole-model frames written as a run goes (output.vtk, output.geometry): which states to
// write, and the writers, fed by the run's step observer (never from inside Newton).
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>
#include <vector>

#include "core/params.hpp"
#include "core/scenario.hpp"
#include "core/system.hpp"

namespace strand {

/// Keys of output.vtk: and output.geometry: (validated by the scenario loader).
ParamSchema vtk_output_schema();
ParamSchema geometry_output_schema();
/// Settings from validated blocks (every and times are exclusive: a located error).
VtkOutputSettings vtk_output_settings(const Params& p);
GeometryOutputSettings geometry_output_settings(const Params& p);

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

/// A writer of frames of the whole model.
class FrameWriter {
 public:
  explicit FrameWriter(FrameSelection selection) : schedule_(std::move(selection)) {}
  virtual ~FrameWriter() = default;
  /// The initial state (steps 0) and each accepted step.
  void observe(System& system, const State& state, int steps);
  /// After the run, with the last state: writes it when the schedule asks, then closes.
  void finish(System& system, const State& last);
  /// For checkpoints: the schedule and the frames written so far. restore_state, on a writer
  /// just made for the same output folder, rewrites its index files (run.pvd, frames.csv) as
  /// they were at the checkpoint; the frames' own files are those already in the folder.
  nlohmann::json save_state() const;
  void restore_state(const nlohmann::json& state);

 protected:
  virtual void write_frame(System& system, const State& state) = 0;
  virtual void close() {}
  virtual nlohmann::json save_frames() const = 0;
  virtual void restore_frames(const nlohmann::json& frames) = 0;

 private:
  FrameSchedule schedule_;
};

/// The writers the scenario's output asks for, writing into out_dir (vtk/, geometry/).
std::vector<std::unique_ptr<FrameWriter>> make_frame_writers(const Scenario& scenario,
                                                             const std::filesystem::path& out_dir);

}  // namespace strand
