#pragma once
// A nonlinear rotational spring–damper at a hinge: a moment between the rotations θ1, θ2 of
// two nodes,
//
//   M = k Δθ + k3 Δθ³ + c Δθ̇,   Δθ = θ2 − θ1,
//
// acting +M on node 2 and −M on node 1 (P = M [−1, 1]; M a + P = F). Massless.
#include <span>

#include "core/api/element.hpp"
#include "core/plugin/registry.hpp"

namespace example {

struct HingeSpringProperties {
  double k = 0.0;   ///< linear stiffness: moment per radian
  double k3 = 0.0;  ///< cubic stiffness: moment per radian³ (negative softens)
  double c = 0.0;   ///< damping: moment per radian per unit time
};

class HingeSpring final : public strand::Element {
 public:
  /// Throws std::invalid_argument unless k ≥ 0, c ≥ 0 and all three are finite.
  explicit HingeSpring(const HingeSpringProperties& properties);

  void mass(std::span<double> m) const override;  ///< zero: the hinge has no inertia
  void evaluate(const strand::ElementEvaluation& e) const override;
  bool velocity_dependent() const override { return true; }  ///< the damper: c ≠ 0 makes P depend on v

  /// M at a relative rotation Δθ and rate Δθ̇.
  double moment(double relative_rotation, double relative_rate) const;

 private:
  HingeSpringProperties properties_;
};

/// The `hinge_spring` element type: name, parameter schema, DOFs and factory.
strand::ElementType hinge_spring_type();

}  // namespace example
