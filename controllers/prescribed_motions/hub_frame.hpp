#pragma once
// A sensor: the displacement of a node in the frame that turns with a hub node's rotation,
// e.g. the tip deflection of a beam clamped to a spinning hub. It applies no force (no
// equation rows, zero tangents) and publishes two signals:
//
//   r = (X_n + u_n) − (X_h + u_h),   ρ = R(−ψ) r − (X_n − X_h),   ψ = θ_h (the hub's rz)
//   u = ρ·e   (along the reference direction e = (X_n − X_h)/|X_n − X_h|)
//   w = ρ·(J e)  (across it, J e = e turned by +90°)
//
// (the hub's ux, uy are read when the hub node has them, else zero).
#include <Eigen/Core>
#include <optional>

#include "core/api/controller.hpp"

namespace strand::prescribed_motions {

class HubFrameSensor final : public Controller {
 public:
  /// hub_x, hub_y: the hub's translations when it has them. Throws strand::Error when the
  /// node's reference position coincides with the hub's.
  HubFrameSensor(const Eigen::Vector2d& hub_position, const Eigen::Vector2d& node_position, DofId hub_rz,
                 std::optional<DofId> hub_ux, std::optional<DofId> hub_uy, DofId node_ux, DofId node_uy);
  const Coupling& coupling() const override { return coupling_; }
  const std::vector<std::string>& signal_names() const override { return signal_names_; }
  void evaluate(const ControllerEvaluation& e) const override;

 private:
  Coupling coupling_;  // senses: hub rz, node ux, node uy, then hub ux, uy when present
  std::vector<std::string> signal_names_{"u", "w"};
  Eigen::Vector2d span_;       // X_n − X_h
  Eigen::Vector2d direction_;  // e
};

}  // namespace strand::prescribed_motions
