#pragma once
// A whole run: the scenario stepped to the end with probes.csv and run.json in a folder.
#include <filesystem>

#include "core/run/run_driver.hpp"
#include "core/scenario/scenario.hpp"

namespace strand {

struct RunJobOptions {
  bool force = false;  ///< overwrite a folder that already holds results
  StepObserver observer;
  /// Write out_dir/checkpoints/step_NNNNNNNNN.ckpt every this many accepted steps, and when
  /// interrupted (0: never).
  int checkpoint_every = 0;
  /// Keep the newest this many checkpoints up to the one just written (0: keep all).
  int checkpoint_keep = 2;
  /// Continue from this checkpoint (written by a run of the same scenario into out_dir):
  /// probes.csv is cut back to the rows it had then and continued (empty: start at t = 0).
  std::filesystem::path restart;
};

/// Runs the scenario and writes out_dir/probes.csv and out_dir/run.json. Throws
/// strand::Error when the folder holds results and force is false (unless restarting), or
/// when the checkpoint to restart from is unreadable or not of this scenario and folder.
RunReport run_job(Scenario& scenario, const std::filesystem::path& out_dir, const RunJobOptions& options);

}  // namespace strand
