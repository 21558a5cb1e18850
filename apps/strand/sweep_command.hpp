#pragma once
// The options of `strand sweep`, shared by its threaded driver (sweep_command.cpp, which also
// registers them) and its MPI driver (sweep_mpi.cpp).
#include <optional>
#include <string>
#include <vector>

#include "apps/strand/command.hpp"

namespace strand::cli {

/// strand sweep: the scenario, the grid and where the rows go.
struct SweepCommandOptions {
  ScenarioArgs scenario;          ///< the file and the --set applied to every point
  std::vector<std::string> grid;  ///< KEY=START:STOP:COUNT, first one varies slowest
  std::string out_dir;
  int jobs = 0;                   ///< threads (per process); 0: every hardware thread (1 with --mpi)
  bool stability = false;         ///< the stability analysis alone, no time simulation
  bool resume = false, force = false, mpi = false, quiet = false;
  std::optional<double> after;    ///< max |v| after this time (default: the maneuver's T)
  std::optional<double> blowup;   ///< |v| bound that stops a run (default: 1.5 × the model's size)
  double growth_bound = 1.5;      ///< after T, |v| bound as a multiple of the largest |v| up to T (0: off)
  std::string cutoff;             ///< as for strand stability
};

}  // namespace strand::cli
