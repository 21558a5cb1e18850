#pragma once
// A dead force on one DOF of a node, scaled by a load history given as a nested `function`
// object:
//
//   F(t) = value · history(t).
//
// It senses nothing (F depends on t alone), so it has no tangent: ∂F/∂d and ∂F/∂v are
// acts × senses = 1 × 0 matrices and the Newton matrix gets nothing from it.
#include <memory>
#include <string>
#include <vector>

#include "core/api/controller.hpp"
#include "core/api/time_function.hpp"
#include "core/plugin/registry.hpp"

namespace example {

class NodalLoad final : public strand::Controller {
 public:
  /// Throws std::invalid_argument for a null history or a non-finite value.
  NodalLoad(double value, std::unique_ptr<strand::TimeFunction> history, strand::DofId dof);

  /// acts_on = {dof}, senses = {}.
  const strand::Coupling& coupling() const override { return coupling_; }
  /// F: the force applied.
  const std::vector<std::string>& signal_names() const override;
  void evaluate(const strand::ControllerEvaluation& e) const override;

  /// F at time t.
  double force(double t) const { return value_ * history_->evaluate(t).value; }

 private:
  double value_;
  std::unique_ptr<strand::TimeFunction> history_;
  strand::Coupling coupling_;
};

/// The `nodal_load` load type: name, parameter schema and factory.
strand::ControllerType nodal_load_type();

}  // namespace example
