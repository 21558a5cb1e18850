#pragma once
// A scenario resolved against the registry: the model, the integrator, run and output
// settings. Every `type:` is looked up in the registry and every block validated against
// its schema, so that a bad file fails here with its file, line and key.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/scenario/checks.hpp"
#include "core/model/model.hpp"
#include "core/plugin/plugin_ptr.hpp"
#include "core/plugin/registry.hpp"
#include "core/scenario/scenario_document.hpp"

namespace strand {

/// run.step_control: error-controlled step sizes (core/run/step_control.hpp).
struct StepControlSettings {
  double relative_tolerance = 1e-4;
  double absolute_tolerance = 1e-8;
};

/// How the driver steps through time.
struct RunSettings {
  double t_end = 0.0;
  double dt = 0.0;
  double dt_min = 0.0;          ///< smallest step the step control may cut to
  int grow_after = 4;           ///< successful steps before a cut step is doubled back
  std::string solver = "auto";  ///< linear solver name
  int threads = 1;              ///< threads for element evaluation and assembly
  /// Absent: steps of dt, halved only when Newton fails. Present: the step follows the
  /// local error estimate, at most dt.
  std::optional<StepControlSettings> step_control;
  bool fixed_step = false;        ///< a Newton failure stops the run instead of cutting the step
  bool check_tangents = false;    ///< compare every tangent with finite differences at t = 0
  double tangent_tolerance = 1e-6;  ///< largest accepted relative error of a tangent entry
};

struct ProbeSpec {
  enum class Kind { dof, signal, system };
  enum class Quantity { displacement, velocity, acceleration };
  /// Whole-model quantities (System::kinetic_energy, strain_energy, momenta).
  enum class SystemQuantity { kinetic_energy, strain_energy, total_energy, linear_momentum_x, linear_momentum_y, angular_momentum };
  std::string name;
  Kind kind = Kind::dof;
  DofId dof = -1;
  Quantity quantity = Quantity::displacement;
  std::size_t force = 0;   ///< index in Model::forces (signals)
  std::size_t signal = 0;  ///< index in that provider's signal_names()
  SystemQuantity system = SystemQuantity::total_energy;
};

/// Which states a frame writer (output.vtk, output.geometry) writes: every k-th accepted
/// step with the initial and the last state, or the first state at or after each time.
struct FrameSelection {
  int every = 1;
  std::vector<double> times;  ///< when not empty, used instead of every (ascending)
};

/// output.vtk: ParaView files in OUT/vtk/ (core/output/vtk_output.hpp).
struct VtkOutputSettings {
  FrameSelection frames;
};

/// output.geometry: the deformed beams as tubes in OUT/geometry/ (core/output/geometry_output.hpp).
struct GeometryOutputSettings {
  std::string format = "gltf2";  ///< gltf2, glb2, obj, stl, ply
  double radius = 0.0;
  int segments = 12;  ///< vertices around the tube
  FrameSelection frames;
};

struct OutputSettings {
  int every = 1;        ///< record every k-th accepted step
  int flush_every = 10; ///< flush files every k records
  std::vector<ProbeSpec> probes;
  std::optional<VtkOutputSettings> vtk;
  std::optional<GeometryOutputSettings> geometry;
};

/// sweep: what `strand sweep` reports of each run besides the stability verdict
/// (core/scenario/sweep_settings.hpp, core/analysis/sweep.hpp).
struct SweepReport {
  std::vector<std::string> final;  ///< probes whose last value is a column each
  std::optional<std::string> peak; ///< the probe whose |value| is watched (and guarded)
};

/// An independent value of one natural mode (modal_checks:), compared by `strand modes`.
struct ModalCheckSpec {
  enum class Quantity { period, frequency, omega };
  std::string name;
  int mode = 1;  ///< 1-based, in ascending |ω|, rigid-body modes included
  Quantity quantity = Quantity::period;
  double expected = 0.0;
  double abs_tolerance = std::numeric_limits<double>::infinity();
  double rel_tolerance = std::numeric_limits<double>::infinity();
  std::string source;  ///< where the expected value comes from
};

/// A type in use and where it came from (for run.json).
struct TypeUse {
  std::string kind, type, plugin, version, library;
};

struct Scenario {
  explicit Scenario(ScenarioDocument d) : doc(std::move(d)) {}
  ScenarioDocument doc;
  Model model;
  PluginPtr<Integrator> integrator;
  std::string integrator_type;
  RunSettings run;
  OutputSettings output;
  std::vector<CheckSpec> checks;
  std::vector<ModalCheckSpec> modal_checks;
  SweepReport sweep;
  std::vector<TypeUse> types_used;
  /// Keeps the libraries of nested objects (functions inside controllers) loaded.
  std::vector<std::shared_ptr<const void>> libraries;
};

/// Builds a scenario. Plugin directories the scenario names (plugins.paths, relative to the
/// file) are loaded into the registry first. Throws strand::Error with a located message.
Scenario build_scenario(ScenarioDocument doc, Registry& registry);

}  // namespace strand
