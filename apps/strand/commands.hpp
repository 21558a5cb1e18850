#pragma once
// The subcommands of the `strand` program. Each returns the process exit code.
#include <optional>
#include <string>
#include <vector>

#include "core/plugin/registry.hpp"
#include "core/scenario/scenario.hpp"

namespace strand::cli {

/// Exit codes a script can act on.
enum ExitCode : int {
  kOk = 0,
  kRunFailed = 1,   ///< the run stopped early (Newton failure, NaN, ...); results kept
  kBadInput = 2,    ///< the scenario, an option or a plugin is wrong
  kInternal = 3,    ///< a bug: please report
  kChecksFailed = 4,  ///< the run completed but a scenario check failed
  kInterrupted = 130,  ///< stopped by Ctrl-C / SIGTERM; results so far kept (128 + SIGINT)
};

struct ScenarioArgs {
  std::string file;
  std::vector<std::string> overrides;  ///< --set KEY=VALUE
  std::vector<std::string> allowed_plugin_dirs;  ///< --allow-plugin DIR
};

/// strand run: where to write and what to print.
struct RunCommandOptions {
  std::string out_dir;
  bool force = false;        ///< overwrite a folder that already holds results
  bool quiet = false;        ///< nothing but errors: no summary, no progress line
  std::string log = "text";  ///< progress on stderr: text (on a terminal only) or json (always)
  int checkpoint_every = 0;  ///< accepted steps between checkpoints in OUT/checkpoints (0: none)
  int checkpoint_keep = 2;   ///< newest checkpoints kept (0: all)
  std::string restart;       ///< checkpoint to continue from ("" for none)
};

struct PlotArgs {
  std::vector<std::string> inputs;  ///< run folders (probes.csv) or CSV files
  std::string x = "t";
  std::vector<std::string> y;
  std::vector<std::string> labels;  ///< one per input
  std::string output;
  std::string title, xlabel, ylabel;
  int width = 900, height = 500;
  bool points = false;
  bool quiet = false;
  // Table plots (sweep.csv): rows filtered, one line per value of a column, or a heat map.
  std::vector<std::string> where;  ///< COLUMN=TEXT: keep the rows whose COLUMN reads TEXT
  std::string series;              ///< one line per distinct value of this column
  std::vector<std::string> map;    ///< X Y Z: a heat map of Z over the (X, Y) grid
  std::string zlabel;              ///< colour-bar label (default: Z)
  std::string zclasses;            ///< "VALUE=LABEL[:COLOUR],...": Z as named classes
};

/// strand modes: what to compute and where to write it.
struct ModesOptions {
  int count = 10;               ///< modes of smallest |ω| (more when modal_checks ask for them)
  std::string method = "auto";  ///< auto, dense, spectra
  std::optional<double> shift;  ///< σ for the Spectra path (default: see ModalOptions)
  bool json = false;            ///< print a JSON object instead of the table
  std::string out_dir;          ///< write modes.csv and mode_shapes.csv here ("" for none)
};

/// strand stability: where to linearize and the frequency cut-off.
struct StabilityCommandOptions {
  std::string about = "rest";  ///< rest (the maneuver's final rest state) or initial
  std::string cutoff;          ///< ω_c, "nyquist" (π/Δt) or "" / "none"
  bool json = false;
};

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

int plot_command(const PlotArgs& args);
/// Loads the built-in plugins, the scenario file, its --set overrides and the plugin
/// directories the scenario names (only those allowed by --allow-plugin or on the search path).
Scenario load_scenario(const ScenarioArgs& args, Registry& registry);

int run_command(const ScenarioArgs& args, const RunCommandOptions& options);
int validate_command(const ScenarioArgs& args);
/// Exit code kChecksFailed when a modal_checks: entry fails.
int modes_command(const ScenarioArgs& args, const ModesOptions& options);
int plugins_command(bool json, bool markdown);
int stability_command(const ScenarioArgs& args, const StabilityCommandOptions& options);
/// kInterrupted when stopped by Ctrl-C (the finished rows are kept); failing points are rows.
int sweep_command(const SweepCommandOptions& options);
/// The scenario YAML that bench newton runs (before its --set).
std::string bench_newton_scenario(const BenchNewtonOptions& options);
/// kRunFailed (with the JSON still printed) when the run stops early.
int bench_newton_command(const BenchNewtonOptions& options);

}  // namespace strand::cli
