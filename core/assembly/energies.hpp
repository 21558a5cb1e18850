#pragma once
// Energy and momenta of a state over every DOF of the model (prescribed DOFs at their motion),
// for probes and the energy–momentum checks: never on the Newton path. The mass matrix over
// every DOF they need is built on first use, since on a large model it costs as much memory as
// the Newton matrix.
#include <Eigen/Core>
#include <vector>

#include "core/api/types.hpp"
#include "core/model/model.hpp"

namespace strand {

struct Momenta {
  Eigen::Vector2d linear = Eigen::Vector2d::Zero();  ///< (Σ (M v) over ux, Σ (M v) over uy)
  double angular = 0.0;  ///< about the origin: Σ_nodes x × (M v)_(ux, uy) + Σ (M v)_rz, x = X + u
};

class Energies {
 public:
  explicit Energies(const Model& model);
  /// ½ vᵀ M v; v: every DOF's rate (DofId order).
  double kinetic(const Vector& v);
  /// The linear and angular momenta; d, v: every DOF's value and rate.
  Momenta momenta(const Vector& d, const Vector& v);

 private:
  void build_full_mass();

  const Model& model_;
  std::vector<int> dof_axis_;  // which axis a DOF is: 0 ux, 1 uy, 2 rz, −1 other
  SparseMatrix full_mass_;
  Vector momentum_;  // M v per DOF
  bool built_ = false;
};

}  // namespace strand
