#pragma once
// A controller (or a load): generalized forces on the DOFs it acts on, computed from the
// DOFs it senses, with the exact partial derivatives so that Newton stays quadratic.
// It may publish named signals that probes record, and declare the state of rest it steers
// the model to.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/api/types.hpp"

namespace strand {

/// Which DOFs a controller writes forces to (rows) and which it reads (columns).
/// The assembler adds these couplings to the sparsity pattern once, at set-up.
struct Coupling {
  std::vector<DofId> acts_on;
  std::vector<DofId> senses;
};

/// Buffers for one controller evaluation.
struct ControllerEvaluation {
  double t = 0.0;
  std::span<const double> d;    ///< sensed displacements, in Coupling::senses order
  std::span<const double> v;    ///< sensed velocities
  std::span<double> f;          ///< out: force F^c on each acts_on DOF
  std::span<double> df_dd;      ///< out: ∂F^c/∂d, column-major acts×senses; empty if not wanted
  std::span<double> df_dv;      ///< out: ∂F^c/∂v, column-major acts×senses; empty if not wanted
  std::span<double> signals;    ///< out: one value per signal_names() entry; empty if not wanted
};

/// A state of rest a controller steers the model to and then holds: the reference
/// configuration turned rigidly in the plane by `angle` (counterclockwise) about the reference
/// position of the node that carries the DOF `pivot`, every velocity zero, from time `from` on.
/// The stability analysis linearizes about it (core/analysis/stability.hpp) and sweeps watch
/// the vibration after `from`. A rest of another shape (two joints at different angles, a
/// rotation in space) needs a richer description here, and a new plugin ABI version.
struct RestState {
  DofId pivot = -1;    ///< any DOF of the node turned about (e.g. the hinge's rotation)
  double angle = 0.0;  ///< [rad]
  double from = 0.0;   ///< when the model is at rest there (the end of the maneuver)
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual const Coupling& coupling() const = 0;
  /// Names of the published signals, in the order evaluate() writes them.
  virtual const std::vector<std::string>& signal_names() const = 0;
  /// Forces (and, when asked, tangents and signals) at time t and the sensed state.
  /// Must not change the controller: Newton calls it many times per step.
  virtual void evaluate(const ControllerEvaluation& e) const = 0;
  /// Called once per accepted step with the converged state at the new time, dt being the
  /// step just taken: this is where running integrals (fuel) are updated.
  virtual void accept_step(const ControllerEvaluation& /*at_new_state*/, double /*dt*/) {}
  /// Internal state for checkpoints (running integrals); empty for stateless controllers.
  virtual std::vector<double> save_state() const { return {}; }
  virtual void restore_state(std::span<const double> /*state*/) {}
  /// The rest state this controller steers the model to, when it has one; at most one
  /// controller of a model may declare one. Default: none.
  virtual std::optional<RestState> rest_state() const { return std::nullopt; }
};

}  // namespace strand
