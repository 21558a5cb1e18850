// strand: run, check and inspect scenarios. See README.md and docs/.
#include <CLI/CLI.hpp>
#include <iostream>

#include "apps/strand/commands.hpp"
#include "core/api/error.hpp"

int main(int argc, char** argv) {
  using namespace strand::cli;
  CLI::App app{"strand — nonlinear structural dynamics with run-time plugins"};
  app.require_subcommand(1);

  ScenarioArgs args;
  auto add_scenario_options = [&](CLI::App* sub) {
    sub->add_option("file", args.file, "scenario file (YAML)")->required();
    sub->add_option("--set", args.overrides, "override a scenario value: KEY=VALUE (repeatable)");
    sub->add_option("--allow-plugin", args.allowed_plugin_dirs,
                    "let the scenario load plugins from this directory (repeatable; see docs/security.md)");
  };

  RunCommandOptions run_options;
  CLI::App* run = app.add_subcommand("run", "run a scenario and write probes.csv and run.json");
  add_scenario_options(run);
  run->add_option("--out", run_options.out_dir, "output folder")->required();
  CLI::Option* force = run->add_flag("--force", run_options.force, "overwrite a folder that already holds results");
  run->add_option("--checkpoint-every", run_options.checkpoint_every,
                  "write a restart file OUT/checkpoints/step_N.ckpt every N accepted steps (and at Ctrl-C)")
      ->check(CLI::PositiveNumber);
  run->add_option("--checkpoint-keep", run_options.checkpoint_keep,
                  "keep the newest K checkpoints (0: all)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  run->add_option("--restart", run_options.restart,
                  "continue the run in OUT from this checkpoint, exactly as it would have gone on")
      ->excludes(force);
  run->add_flag("--quiet", run_options.quiet, "print nothing but errors (no progress line)");
  run->add_option("--log", run_options.log,
                  "progress on stderr: text (a line redrawn in place, when stderr is a terminal) or json "
                  "(one JSON object per line, always)")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();

  CLI::App* validate = app.add_subcommand("validate", "check a scenario without running it");
  add_scenario_options(validate);

  bool json = false, markdown = false;
  CLI::App* plugins = app.add_subcommand("plugins", "list every registered type with its parameters");
  plugins->add_flag("--json", json, "machine-readable output");
  plugins->add_flag("--markdown", markdown, "the scenario reference (docs/scenario-reference.md)");

  ModesOptions modes_options;
  CLI::App* modes = app.add_subcommand("modes", "natural frequencies and mode shapes about the initial state");
  add_scenario_options(modes);
  modes->add_option("--count", modes_options.count, "number of modes (smallest |omega|)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  modes->add_option("--method", modes_options.method,
                    "eigensolver: dense (all modes), spectra (shift-invert), auto (dense up to 600 equations)")
      ->check(CLI::IsMember({"auto", "dense", "spectra"}))
      ->capture_default_str();
  modes->add_option("--shift", modes_options.shift, "spectra: shift sigma in omega^2 units (default: just below 0)");
  modes->add_flag("--json", modes_options.json, "print a JSON object instead of the table");
  modes->add_option("--out", modes_options.out_dir, "write modes.csv and mode_shapes.csv to this folder");

  StabilityCommandOptions stability_options;
  CLI::App* stability =
      app.add_subcommand("stability", "eigenvalues of the closed loop linearized about the maneuver's rest state");
  add_scenario_options(stability);
  stability->add_option("--about", stability_options.about,
                        "rest: the final rest state of the maneuver (rotated rigidly to theta0(T), t > T); "
                        "initial: the initial state")
      ->check(CLI::IsMember({"rest", "initial"}))
      ->capture_default_str();
  stability->add_option("--cutoff", stability_options.cutoff,
                        "also give the verdict for the modes with |lambda| <= OMEGA alone: a number, "
                        "'nyquist' (pi/dt) or 'none'");
  stability->add_flag("--json", stability_options.json, "print a JSON object instead of the table");

  SweepCommandOptions sweep_options;
  CLI::App* sweep = app.add_subcommand("sweep", "run a scenario at every point of a grid of --set values into DIR/sweep.csv");
  sweep->add_option("file", sweep_options.scenario.file, "scenario file (YAML)")->required();
  sweep->add_option("--set", sweep_options.scenario.overrides, "override a scenario value for every point: KEY=VALUE");
  sweep->add_option("--allow-plugin", sweep_options.scenario.allowed_plugin_dirs,
                    "let the scenario load plugins from this directory (repeatable; see docs/security.md)");
  sweep->add_option("--grid", sweep_options.grid,
                    "a grid axis KEY=START:STOP:COUNT (repeatable; the first varies slowest)")->required();
  sweep->add_option("--out", sweep_options.out_dir, "output folder (sweep.csv, sweep.json)")->required();
  sweep->add_option("--jobs", sweep_options.jobs, "threads (per process; default: every hardware thread, 1 with --mpi)")
      ->check(CLI::NonNegativeNumber);
  sweep->add_flag("--stability", sweep_options.stability, "the stability analysis alone, no time simulation");
  CLI::Option* resume =
      sweep->add_flag("--resume", sweep_options.resume, "complete an interrupted sweep: compute only the missing points");
  sweep->add_flag("--force", sweep_options.force, "start again in a folder that already holds a sweep")->excludes(resume);
  sweep->add_flag("--mpi", sweep_options.mpi, "share the points among the processes of mpirun; rank 0 writes");
  sweep->add_option("--after", sweep_options.after, "max |v| after this time (default: the maneuver's end T)");
  sweep->add_option("--blowup", sweep_options.blowup,
                    "stop a run (a failed point) when |v| exceeds this (default: 1.5 x the model's size)")
      ->check(CLI::PositiveNumber);
  sweep->add_option("--growth-bound", sweep_options.growth_bound,
                    "after T, stop a run (a failed point) when |v| exceeds this x its largest |v| up to T (0: off)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sweep->add_option("--cutoff", sweep_options.cutoff,
                    "stability verdict also for |lambda| <= OMEGA alone: a number, 'nyquist' (pi/dt) or 'none'");
  sweep->add_flag("--quiet", sweep_options.quiet, "print nothing but errors (no progress line)");

  PlotArgs plot_args;
  CLI::App* plot = app.add_subcommand("plot", "plot probes (or any CSV with a header) to a PNG with gnuplot");
  plot->add_option("inputs", plot_args.inputs, "run folders or CSV files")->required();
  plot->add_option("--x", plot_args.x, "column for the x axis")->capture_default_str();
  plot->add_option("--y", plot_args.y, "column to plot (repeatable; not with --map)");
  plot->add_option("--label", plot_args.labels, "legend label per input (repeatable)");
  plot->add_option("-o,--output", plot_args.output, "PNG file to write")->required();
  plot->add_option("--title", plot_args.title, "plot title");
  plot->add_option("--xlabel", plot_args.xlabel, "x axis label");
  plot->add_option("--ylabel", plot_args.ylabel, "y axis label");
  plot->add_option("--width", plot_args.width, "width in pixels")->capture_default_str();
  plot->add_option("--height", plot_args.height, "height in pixels")->capture_default_str();
  plot->add_flag("--points", plot_args.points, "mark the samples");
  plot->add_flag("--quiet", plot_args.quiet, "print nothing but errors");
  plot->add_option("--where", plot_args.where, "keep only the rows whose COLUMN reads TEXT: COLUMN=TEXT (repeatable)");
  plot->add_option("--series", plot_args.series, "one line per distinct value of this column (one input)");
  plot->add_option("--map", plot_args.map, "X Y Z: a heat map of column Z over the grid of columns X and Y")
      ->expected(3);
  plot->add_option("--zlabel", plot_args.zlabel, "--map: colour-bar label");
  plot->add_option("--zclasses", plot_args.zclasses,
                   "--map: Z holds classes, named and coloured: VALUE=LABEL[:COLOUR],... e.g. '0=unstable:red,1=stable:green'");

  BenchNewtonOptions bench_options;
  CLI::App* bench = app.add_subcommand("bench", "benchmarks of the numerics (docs/benchmarks.md)");
  bench->require_subcommand(1);
  CLI::App* bench_newton = bench->add_subcommand(
      "newton", "Newmark-Newton on a clamped SVQ beam of N elements under a harmonic tip force, built in memory");
  bench_newton->add_option("--elements", bench_options.elements, "number of beam elements N (DOFs: 3N clamped)")
      ->required()
      ->check(CLI::Range(1, 10000000));
  bench_newton->add_option("--steps", bench_options.steps, "number of time steps S (dt = 0.01)")
      ->required()
      ->check(CLI::Range(1, 1000000000));
  bench_newton->add_option("--support", bench_options.support, "root support: clamped or hinged")
      ->check(CLI::IsMember({"clamped", "hinged"}))
      ->capture_default_str();
  bench_newton->add_option("--set", bench_options.overrides,
                           "override a value of the generated scenario: KEY=VALUE (repeatable; run.solver=klu, ...)");
  bench_newton->add_flag("--json", bench_options.json, "print one JSON object");
  bench_newton->add_flag("--print-scenario", bench_options.print_scenario, "print the generated scenario YAML and stop");
  bench_newton->add_option("--out", bench_options.out_dir, "also write probes.csv and run.json to this folder");
  bench_newton->add_flag("--force", bench_options.force, "--out: overwrite a folder that already holds results");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kBadInput;
  }
  try {
    if (*run) return run_command(args, run_options);
    if (*validate) return validate_command(args);
    if (*plugins) return plugins_command(json, markdown);
    if (*plot) return plot_command(plot_args);
    if (*modes) return modes_command(args, modes_options);
    if (*stability) return stability_command(args, stability_options);
    if (*sweep) return sweep_command(sweep_options);
    if (*bench_newton) return bench_newton_command(bench_options);
  } catch (const strand::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return kInternal;
  }
  return kInternal;
}
