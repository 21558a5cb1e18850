#pragma once
// A writer of frames of the whole model (ParaView files, tubes): it writes every state it is
// given; which states are frames is decided by its caller (core/output/frame_output.hpp).
#include <nlohmann/json.hpp>

#include "core/assembly/system.hpp"

namespace strand {

class FrameWriter {
 public:
  virtual ~FrameWriter() = default;
  /// Writes state as the next frame.
  virtual void write_frame(System& system, const State& state) = 0;
  /// After the last frame (one-file formats write their file here).
  virtual void close() {}
  /// The frames written so far, for checkpoints, and back (on a writer just made for the
  /// same output folder: rewrites the index files as they were).
  virtual nlohmann::json save_frames() const = 0;
  virtual void restore_frames(const nlohmann::json& frames) = 0;
};

}  // namespace strand
