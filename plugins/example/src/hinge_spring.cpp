#include "hinge_spring.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "core/api/param_binder.hpp"

namespace example {

HingeSpring::HingeSpring(const HingeSpringProperties& properties) : properties_(properties) {
  const auto& [k, k3, c] = properties;
  if (!std::isfinite(k) || !std::isfinite(k3) || !std::isfinite(c))
    throw std::invalid_argument("hinge_spring: k, k3 and c must be finite");
  if (k < 0.0 || c < 0.0) throw std::invalid_argument("hinge_spring: k and c must be >= 0");
}

void HingeSpring::mass(std::span<double> m) const { std::fill(m.begin(), m.end(), 0.0); }

double HingeSpring::moment(double relative_rotation, double relative_rate) const {
  const auto& [k, k3, c] = properties_;
  const double dtheta = relative_rotation;
  return k * dtheta + k3 * dtheta * dtheta * dtheta + c * relative_rate;
}

void HingeSpring::evaluate(const strand::ElementEvaluation& e) const {
  // DOFs (θ1, θ2): Δθ = B d with B = [−1, 1], so P = Bᵀ M, ∂P/∂d = Bᵀ (∂M/∂Δθ) B and
  // ∂P/∂v = Bᵀ c B. Every entry of the outputs is written; nothing is allocated.
  constexpr double B[2] = {-1.0, 1.0};
  const double dtheta = e.d[1] - e.d[0];
  const double dtheta_rate = e.v[1] - e.v[0];
  const double M = moment(dtheta, dtheta_rate);
  for (int i = 0; i < 2; ++i) e.p[i] = B[i] * M;

  const double dM_ddtheta = properties_.k + 3.0 * properties_.k3 * dtheta * dtheta;
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 2; ++i) {
      if (!e.k.empty()) e.k[j * 2 + i] = B[i] * dM_ddtheta * B[j];  // column-major
      if (!e.c.empty()) e.c[j * 2 + i] = B[i] * properties_.c * B[j];
    }
  }
}

strand::ElementType hinge_spring_type() {
  strand::ElementType type;
  type.name = "hinge_spring";
  type.doc = "nonlinear rotational spring–damper between the rotations of two nodes: "
             "M = k Δθ + k3 Δθ³ + c Δθ̇ with Δθ = θ2 − θ1 (massless)";
  // Each parameter once: its key, the member it fills, its doc, range and default.
  using P = HingeSpringProperties;
  strand::ParamBinder<P> params;
  params.real("k", &P::k, "linear stiffness (moment per radian)").non_negative();
  params.real("k3", &P::k3, "cubic stiffness (moment per radian³; negative softens)").defaults_to(0.0);
  params.real("c", &P::c, "damping (moment per radian per unit time)").defaults_to(0.0).non_negative();
  type.schema = params.schema();
  type.nodes_per_element = 2;
  type.node_dofs = {"rz"};
  type.make = [params](const strand::Params& p, std::span<const Eigen::Vector2d> /*positions*/) {
    return std::make_unique<HingeSpring>(params.read(p));
  };
  return type;
}

}  // namespace example
