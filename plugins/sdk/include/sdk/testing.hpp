#pragma once
// Checks any plugin author can run on an element, a controller or a parameter schema:
//
//   check_element_tangent        ∂P/∂d (and ∂P/∂v) against central finite differences of P
//   check_controller_tangent     ∂F/∂d and ∂F/∂v against central finite differences of F
//   check_rigid_body_invariance  P ≈ 0 under rigid translations and rotations (2π multiples too)
//   check_schema_round_trip      defaults + required values validate, every key comes back with
//                                its type, an unknown key and a missing required key are refused
//
// Each returns a result struct with passed(), the worst value found and where, and report()
// (a readable paragraph). No test framework is needed; sdk/gtest.hpp adapts them to GoogleTest.
// Link strand::testing.
#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <numbers>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/api/controller.hpp"
#include "core/api/element.hpp"
#include "core/api/host_keys.hpp"
#include "core/api/params.hpp"
#include "core/plugin/registry.hpp"

namespace strand::sdk {

// --- states ------------------------------------------------------------------------------------

/// One state of an element: its DOF values in node-major order (as ElementEvaluation).
struct ElementState {
  std::vector<double> d;  ///< displacements
  std::vector<double> v;  ///< velocities
};

/// One state of a controller: the time and the sensed DOFs in Coupling::senses order.
struct ControllerState {
  double t = 0.0;
  std::vector<double> d;
  std::vector<double> v;
};

/// Ranges that random states are drawn from, uniformly in [−range, range].
struct RandomStates {
  int count = 20;
  double displacement = 1.0;  ///< ux, uy and any DOF not named "rz"
  double rotation = 1.0;      ///< rz, in radians
  double rate = 1.0;          ///< velocities: `rate` times the DOF's displacement range
  double t_max = 1.0;         ///< controller states: t in [0, t_max]
  unsigned seed = 1;
};

/// `ranges.count` states of an element with `nodes` nodes carrying `node_dofs` each (the
/// ElementType's node_dofs, e.g. {"ux", "uy", "rz"}).
std::vector<ElementState> random_element_states(int nodes, const std::vector<std::string>& node_dofs,
                                                const RandomStates& ranges = {});

/// `ranges.count` states of a controller's sensed DOFs. `sensed_dofs` names them ("ux",
/// "rz", ...) to pick the range of each; empty means every one uses `displacement`.
std::vector<ControllerState> random_controller_states(const Controller& controller,
                                                      const std::vector<std::string>& sensed_dofs = {},
                                                      const RandomStates& ranges = {});

// --- tangents ----------------------------------------------------------------------------------

struct TangentOptions {
  double step = 1e-6;              ///< central-difference step h, times step_scale[j] for DOF j
  std::vector<double> step_scale;  ///< one per DOF (element) or sensed DOF (controller); empty: 1
  double tolerance = 1e-6;         ///< largest accepted relative error
  double absolute_tolerance = 0.0; ///< entries with |analytic − fd| at most this always pass
};

/// One tangent entry compared with its finite difference.
struct TangentMismatch {
  std::string matrix;             ///< "dP/dd", "dP/dv", "dF/dd" or "dF/dv"; "" if none compared
  std::size_t state = 0;          ///< index into the states checked
  int row = -1;
  int column = -1;
  double analytic = 0.0;
  double finite_difference = 0.0;
  /// |analytic − finite_difference| / (largest |entry| of the analytic or finite-difference
  /// matrix at that state); 0 when both matrices are zero.
  double relative_error = 0.0;
};

struct TangentCheck {
  std::string subject;                ///< "element tangent" or "controller tangent"
  double tolerance = 0.0;
  std::size_t states_checked = 0;
  TangentMismatch worst;              ///< largest relative error over every matrix, state and entry
  std::vector<std::string> problems;  ///< entries over tolerance and broken evaluate() contracts
  bool passed() const { return problems.empty(); }
  std::string report() const;
};

/// Compares ∂P/∂d (and ∂P/∂v when velocity_dependent()) with central differences of P at each
/// state. Also reports as problems: output entries left unwritten or not finite (the outputs
/// are pre-filled with NaN), P changing when tangents are requested, and P depending on v
/// while velocity_dependent() is false.
TangentCheck check_element_tangent(const Element& element, std::span<const ElementState> states,
                                   const TangentOptions& options = {});

/// Compares ∂F/∂d and ∂F/∂v with central differences of F at each state. Also reports
/// unwritten or non-finite outputs (forces, tangents, signals) and F changing when tangents
/// or signals are requested.
TangentCheck check_controller_tangent(const Controller& controller,
                                      std::span<const ControllerState> states,
                                      const TangentOptions& options = {});

// --- rigid-body motions ------------------------------------------------------------------------

struct RigidBodyOptions {
  std::vector<Eigen::Vector2d> translations{{0.0, 0.0}, {1.5, -0.7}, {-40.0, 25.0}};
  /// Rotation angles ψ, with multiples of 2π: rz becomes ψ itself, not ψ reduced modulo 2π.
  std::vector<double> angles{0.0,
                             0.4,
                             -1.9,
                             std::numbers::pi,
                             2.0 * std::numbers::pi,
                             -2.0 * std::numbers::pi,
                             4.0 * std::numbers::pi,
                             2.0 * std::numbers::pi + 0.7};
  /// Rotation centres; empty: the first node, the centroid of the nodes and a far point.
  std::vector<Eigen::Vector2d> centres;
  /// Each motion is also checked moving, with the rigid velocity field of angular rate `rate`
  /// and translation rate `rate`·(0.6, −0.8); 0 checks at rest only.
  double rate = 1.0;
  double tolerance = 1e-9;   ///< largest accepted ‖P‖ / force_scale
  /// 0: the largest |entry| of ∂P/∂d at the reference state times max(1, element size).
  double force_scale = 0.0;
};

struct RigidBodyCheck {
  double tolerance = 0.0;
  double force_scale = 0.0;
  double worst = 0.0;                 ///< largest ‖P‖ / force_scale
  std::string worst_motion;           ///< the motion that gave it
  std::size_t motions_checked = 0;
  std::vector<std::string> problems;
  bool passed() const { return problems.empty(); }
  std::string report() const;
};

/// Applies rigid motions x = c + R(ψ)(X − c) + t to an element whose nodes are at `nodes`
/// and carry `node_dofs` (each one of "ux", "uy", "rz"; rz = ψ) and checks ‖P‖ ≈ 0. Throws
/// std::invalid_argument for another DOF name.
RigidBodyCheck check_rigid_body_invariance(const Element& element,
                                           std::span<const Eigen::Vector2d> nodes,
                                           const std::vector<std::string>& node_dofs,
                                           const RigidBodyOptions& options = {});

// --- parameter schemas -------------------------------------------------------------------------

/// Keys the scenario loader reads itself in an element set / a controller or load entry: the
/// loader's own lists (core/api/host_keys.hpp).
inline const std::vector<std::string>& element_host_keys = host_keys::element_set;
inline const std::vector<std::string>& controller_host_keys = host_keys::controller;

struct SchemaCheckOptions {
  std::vector<std::string> host_keys = controller_host_keys;  ///< element_host_keys for elements
  SchemaLookup nested_types;  ///< schemas of nested objects (`function` types); see schema_lookup

  /// For an element type's schema (the loader reads name, type, line, geometry, connectivity).
  static SchemaCheckOptions for_element(SchemaLookup nested = {}) { return {element_host_keys, std::move(nested)}; }
  /// For a controller or load type's schema (the loader reads name, type).
  static SchemaCheckOptions for_controller(SchemaLookup nested = {}) {
    return {controller_host_keys, std::move(nested)};
  }
};

struct SchemaCheck {
  std::string yaml;                   ///< the block built from the defaults and the given values
  std::vector<std::string> problems;
  bool passed() const { return problems.empty(); }
  std::string report() const;
};

/// Builds a block from every default of `schema` plus `given_values` (a YAML map holding at
/// least each required key that has no default), validates it as the scenario loader does
/// (strand::validate_params) and checks that every key with a default or a given value comes
/// back with its declared type (and the default's value), that optional keys without a value
/// stay absent, that no key is one the host reads itself, that an unknown key is refused and
/// that leaving out each required key is refused.
SchemaCheck check_schema_round_trip(const ParamSchema& schema, const std::string& given_values = "{}",
                                    const SchemaCheckOptions& options = {});

// --- helpers for tests -------------------------------------------------------------------------

/// Validated parameters from a YAML map, as a scenario would give them ("test.yaml" in errors).
Params params_from_yaml(const ParamSchema& schema, const std::string& yaml,
                        const SchemaCheckOptions& options = {});

/// Finds the schemas of nested object types (kind "function", ...) in a registry.
SchemaLookup schema_lookup(const Registry& registry);

/// The built-in plugin directory of the strand this program is linked with: lib/strand/plugins
/// beside the libstrand_core.so that is loaded (build tree or install prefix).
std::filesystem::path builtin_plugin_directory();

/// The built-in plugins, loaded once; throws strand::Error when one fails to load.
const Registry& builtin_registry();

}  // namespace strand::sdk
