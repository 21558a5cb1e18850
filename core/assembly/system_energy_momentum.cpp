// The System's energy–momentum path (core/api/equations.hpp, evaluate_algorithmic): the
// midpoint-rule forces of a step with the elements' algorithmic internal forces
// (core/api/conserving_element.hpp), and the stored energy it conserves.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/api/error.hpp"
#include "core/assembly/system.hpp"

namespace strand {

void System::require_conserving_elements(std::string_view needed_by) const {
  for (std::size_t s = 0; s < model_.element_sets.size(); ++s) {
    const auto& set = model_.element_sets[s];
    const bool conserving = std::all_of(conserving_[s].begin(), conserving_[s].end(),
                                        [](const ConservingElement* e) { return e != nullptr; });
    if (!conserving || set.velocity_dependent)
      throw Error(std::string(needed_by) + " needs every element to be a ConservingElement (a stored energy and an " +
                  "algorithmic internal force, core/api/conserving_element.hpp) without velocity dependence; element set '" +
                  set.name + "' of type '" + set.type + "' " +
                  (conserving ? "is velocity dependent" : "does not implement it"));
  }
}

// Eliminated DOFs over the step: values at t0 and t1 for the elements; for the controllers
// and the inertia of the free DOFs the midpoint value, the chord rate and the mean acceleration
// (v_p(t1) − v_p(t0))/Δt. The cached time is cleared: the next set_time() recomputes.
void System::set_step_motions(double t0, double t1) {
  const double dt = t1 - t0;
  for (std::size_t i = 0; i < model_.prescribed.size(); ++i) {
    const auto& p = model_.prescribed[i];
    const TimeValue x0 = p.motion->evaluate(t0), x1 = p.motion->evaluate(t1);
    eliminated_d0_[i] = x0.value;
    eliminated_d1_[i] = x1.value;
    eliminated_d_[i] = 0.5 * (x0.value + x1.value);
    eliminated_v_[i] = (x1.value - x0.value) / dt;
    eliminated_a_[i] = (x1.rate - x0.rate) / dt;
    prescribed_accel_[static_cast<Eigen::Index>(i)] = eliminated_a_[i];
  }
  time_ = std::numeric_limits<double>::quiet_NaN();
}

void System::evaluate_algorithmic(double t0, double t1, const Vector& d0, const Vector& d1, Vector& force,
                                  const MatrixCoefficients* coefficients) {
  require_conserving_elements("System::evaluate_algorithmic");
  set_step_motions(t0, t1);
  force.setZero(size());
  force_magnitude_.setZero();
  measure_magnitude_ = true;  // always measured here (add_force_provider adds to it)
  if (coefficients) {
    force_roundoff_.setZero();
    start_jacobian(0.0);
  }

  for (std::size_t s = 0; s < model_.element_sets.size(); ++s) {
    const auto& set = model_.element_sets[s];
    auto& x = element_scratch_[s];
    const std::size_t n = set.dofs_per_element;
    for (std::size_t e = 0; e < set.elements.size(); ++e) {
      const auto element_dofs = set.element_dofs(e);
      for (std::size_t a = 0; a < n; ++a) {
        const DofId dof = element_dofs[a];
        const int eq = x.eq[a] = dofs_.equation(dof);
        x.d[a] = eq >= 0 ? d0[eq] : eliminated(eliminated_d0_, dof);
        x.d_end[a] = eq >= 0 ? d1[eq] : eliminated(eliminated_d1_, dof);
      }
      conserving_[s][e]->algorithmic_force(x.d, x.d_end, x.p, coefficients ? std::span<double>(x.k) : std::span<double>());
      for (std::size_t a = 0; a < n; ++a) {
        const int eq = x.eq[a];
        if (eq < 0) continue;
        force[eq] -= x.p[a];
        force_magnitude_[eq] += std::abs(x.p[a]);
      }
      if (!coefficients) continue;
      add_stiffness_magnitude(s, e, x);
      add_element_matrix(s, e, x.eq, x.k.data(), nullptr, coefficients->stiffness, 0.0);
    }
  }
  // Controllers and loads at the midpoint: ∂F_m/∂d1 = ½ ∂F/∂d + (1/Δt) ∂F/∂v.
  d_mid_ = 0.5 * (d0 + d1);
  v_mid_ = (d1 - d0) / (t1 - t0);
  const double t_mid = 0.5 * (t0 + t1);
  const MatrixCoefficients at_midpoint = coefficients ? MatrixCoefficients{0.0, coefficients->damping, 0.5 * coefficients->stiffness}
                                                      : MatrixCoefficients{};
  for (std::size_t c = 0; c < model_.forces.size(); ++c)
    add_force_provider(c, t_mid, d_mid_, v_mid_, force, coefficients ? &at_midpoint : nullptr);
  add_prescribed_inertia(force);
  if (coefficients && coefficients->mass != 0.0) {
    // mass·M D: column j scaled by ∂Δq_j/∂d1_j (1 + tan²(Δθ/2) for rotations).
    // The compressed Newton matrix has the mass matrix's pattern: the same value index; the
    // band the mass band's rows below its fill rows.
    for (int j = 0; j < size(); ++j) {
      double scale = coefficients->mass;
      if (rotation_equation_[j]) {
        const double t = std::tan(0.5 * (d1[j] - d0[j]));
        scale *= 1.0 + t * t;
      }
      if (band_ != nullptr) {
        band_->add_mass_column(j, scale);
        continue;
      }
      const double* m = mass_.valuePtr();
      double* values = jacobian_.valuePtr();
      for (int i = mass_.outerIndexPtr()[j]; i < mass_.outerIndexPtr()[j + 1]; ++i) values[i] += scale * m[i];
    }
  }
  force_magnitude_norm_ = force_magnitude_.norm();
  if (coefficients) force_roundoff_norm_ = force_roundoff_.norm();
}

void System::algorithmic_increment(const Vector& d0, const Vector& d1, Vector& dq) const {
  dq = d1 - d0;
  for (int e = 0; e < size(); ++e)
    if (rotation_equation_[e]) dq[e] = 2.0 * std::tan(0.5 * dq[e]);
}

double System::strain_energy(double t, const Vector& d) {
  require_conserving_elements("the strain energy");
  set_time(t);
  double energy = 0.0;
  for (std::size_t s = 0; s < model_.element_sets.size(); ++s) {
    const auto& set = model_.element_sets[s];
    auto& x = element_scratch_[s];
    for (std::size_t e = 0; e < set.elements.size(); ++e) {
      const auto element_dofs = set.element_dofs(e);
      for (std::size_t a = 0; a < element_dofs.size(); ++a) x.d[a] = dof_value(d, element_dofs[a], 0);
      energy += conserving_[s][e]->strain_energy(x.d);
    }
  }
  return energy;
}

}  // namespace strand
