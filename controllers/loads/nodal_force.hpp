#pragma once
// A dead (direction-fixed) generalized force on one DOF: F(t) = value · f(t). A force on
// ux/uy, a moment on rz. It senses nothing, so its tangents are zero.
#include <memory>

#include "core/api/controller.hpp"
#include "core/api/time_function.hpp"

namespace strand::loads {

class NodalForce final : public Controller {
 public:
  NodalForce(DofId dof, double value, std::unique_ptr<TimeFunction> history);
  const Coupling& coupling() const override { return coupling_; }
  const std::vector<std::string>& signal_names() const override { return signal_names_; }
  void evaluate(const ControllerEvaluation& e) const override;

 private:
  Coupling coupling_;
  std::vector<std::string> signal_names_{"F"};
  double value_;
  std::unique_ptr<TimeFunction> history_;  // null: constant
};

}  // namespace strand::loads
