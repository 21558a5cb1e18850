#pragma once
// A linear axial spring between two nodes (ux, uy), acting along its reference axis:
// P = k (n·(u2 − u1)) [−n; n]. Massless; use point_mass for inertia.
#include <Eigen/Core>

#include "core/api/element.hpp"

namespace strand::spring_mass {

class LinearSpring final : public Element {
 public:
  /// Throws std::invalid_argument for k <= 0 or coincident nodes.
  LinearSpring(double stiffness, const Eigen::Vector2d& x1, const Eigen::Vector2d& x2);
  void mass(std::span<double> m) const override;
  void evaluate(const ElementEvaluation& e) const override;

 private:
  double k_;
  Eigen::Vector2d axis_;  // unit vector from node 1 to node 2
};

}  // namespace strand::spring_mass
