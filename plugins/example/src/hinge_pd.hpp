#pragma once
// A collocated PD law on the rotation θ of one node (a root angle), following a desired path
// θ0(t) given as a nested `function` object:
//
//   torque = −kp (θ − θ0(t)) − kd (θ̇ − θ0′(t)),   ∂torque/∂θ = −kp,   ∂torque/∂θ̇ = −kd.
//
// Running state: the peak |torque| over the accepted steps (an actuator-sizing figure).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/api/controller.hpp"
#include "core/plugin/registry.hpp"
#include "core/api/time_function.hpp"

namespace example {

struct HingePdGains {
  double kp = 0.0;  ///< torque per radian of angle error
  double kd = 0.0;  ///< torque per radian per unit time of rate error
};

class HingePd final : public strand::Controller {
 public:
  /// Throws std::invalid_argument for a null path or negative or non-finite gains.
  HingePd(const HingePdGains& gains, std::unique_ptr<strand::TimeFunction> path, strand::DofId rotation);

  /// acts_on = senses = {rotation}.
  const strand::Coupling& coupling() const override { return coupling_; }
  /// theta0, error (θ − θ0), torque, peak_torque.
  const std::vector<std::string>& signal_names() const override;
  void evaluate(const strand::ControllerEvaluation& e) const override;
  /// peak = max(peak, |torque|) at the converged state of the step just taken.
  void accept_step(const strand::ControllerEvaluation& at_new_state, double dt) override;
  std::vector<double> save_state() const override { return {peak_torque_}; }
  /// Inverse of save_state; throws std::invalid_argument unless state holds one value.
  void restore_state(std::span<const double> state) override;

  /// The law at time t, angle θ and rate θ̇.
  double torque(double t, double theta, double theta_rate) const;
  double peak_torque() const { return peak_torque_; }

 private:
  HingePdGains gains_;
  std::unique_ptr<strand::TimeFunction> path_;
  strand::Coupling coupling_;
  double peak_torque_ = 0.0;
};

/// The `hinge_pd` controller type: name, parameter schema and factory.
strand::ControllerType hinge_pd_type();

}  // namespace example
