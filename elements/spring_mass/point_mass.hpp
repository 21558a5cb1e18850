#pragma once
// A point mass on one node (ux, uy): M = m I, no internal force.
#include "core/api/element.hpp"

namespace strand::spring_mass {

class PointMass final : public Element {
 public:
  explicit PointMass(double mass);  ///< throws std::invalid_argument for m <= 0
  void mass(std::span<double> m) const override;
  void evaluate(const ElementEvaluation& e) const override;

 private:
  double m_;
};

}  // namespace strand::spring_mass
