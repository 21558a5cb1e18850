#include "controllers/prescribed_motions/hub_frame.hpp"

#include <Eigen/Geometry>
#include <algorithm>

#include "core/api/error.hpp"

namespace strand::prescribed_motions {

HubFrameSensor::HubFrameSensor(const Eigen::Vector2d& hub_position, const Eigen::Vector2d& node_position, DofId hub_rz,
                               std::optional<DofId> hub_ux, std::optional<DofId> hub_uy, DofId node_ux,
                               DofId node_uy)
    : span_(node_position - hub_position) {
  if (!(span_.norm() > 0.0)) throw Error("hub_frame: the node's reference position coincides with the hub's");
  direction_ = span_ / span_.norm();
  coupling_.senses = {hub_rz, node_ux, node_uy};
  if (hub_ux) coupling_.senses.push_back(*hub_ux);
  if (hub_uy) coupling_.senses.push_back(*hub_uy);
}

void HubFrameSensor::evaluate(const ControllerEvaluation& e) const {
  // No force: nothing acts (f is empty), every tangent entry is zero.
  std::fill(e.df_dd.begin(), e.df_dd.end(), 0.0);
  std::fill(e.df_dv.begin(), e.df_dv.end(), 0.0);
  if (e.signals.empty()) return;
  const double psi = e.d[0];
  Eigen::Vector2d hub_u = Eigen::Vector2d::Zero();
  if (e.d.size() > 3) hub_u.x() = e.d[3];
  if (e.d.size() > 4) hub_u.y() = e.d[4];
  const Eigen::Vector2d r = span_ + Eigen::Vector2d(e.d[1], e.d[2]) - hub_u;
  const Eigen::Vector2d rho = Eigen::Rotation2Dd(-psi) * r - span_;  // ρ = R(−ψ) r − (X_n − X_h)
  e.signals[0] = rho.dot(direction_);
  e.signals[1] = rho.dot(Eigen::Vector2d(-direction_.y(), direction_.x()));
}

}  // namespace strand::prescribed_motions
