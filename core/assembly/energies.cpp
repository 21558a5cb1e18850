#include "core/assembly/energies.hpp"

#include <Eigen/SparseCore>
#include <string>

namespace strand {

Energies::Energies(const Model& model) : model_(model), dof_axis_(model.dof_count()) {
  for (DofId d = 0; d < model_.dof_count(); ++d) {
    const std::string& name = model_.dof_name(d);
    dof_axis_[d] = name == "ux" ? 0 : name == "uy" ? 1 : name == "rz" ? 2 : -1;
  }
}

void Energies::build_full_mass() {
  if (built_) return;
  std::vector<Eigen::Triplet<double>> full;
  std::vector<double> m;
  for (const auto& set : model_.element_sets) {
    const std::size_t n = set.dofs_per_element;
    m.resize(n * n);
    for (std::size_t e = 0; e < set.elements.size(); ++e) {
      set.elements[e]->mass(m);
      const auto dofs = set.element_dofs(e);
      for (std::size_t b = 0; b < n; ++b)
        for (std::size_t a = 0; a < n; ++a)
          if (m[b * n + a] != 0.0) full.emplace_back(dofs[a], dofs[b], m[b * n + a]);
    }
  }
  full_mass_.resize(model_.dof_count(), model_.dof_count());
  full_mass_.setFromTriplets(full.begin(), full.end());
  momentum_.setZero(model_.dof_count());
  built_ = true;
}

double Energies::kinetic(const Vector& v) {
  build_full_mass();
  momentum_.noalias() = full_mass_ * v;
  return 0.5 * v.dot(momentum_);
}

Momenta Energies::momenta(const Vector& d, const Vector& v) {
  build_full_mass();
  momentum_.noalias() = full_mass_ * v;
  Momenta out;
  for (std::size_t i = 0; i < model_.nodes.size(); ++i) {
    Eigen::Vector2d x = model_.nodes[i].position, p = Eigen::Vector2d::Zero();
    for (const auto& [name, dof] : model_.nodes[i].dofs) {
      const int axis = dof_axis_[dof];
      if (axis == 2) out.angular += momentum_[dof];
      if (axis != 0 && axis != 1) continue;
      x[axis] += d[dof];
      p[axis] = momentum_[dof];
    }
    out.linear += p;
    out.angular += x.x() * p.y() - x.y() * p.x();
  }
  return out;
}

}  // namespace strand
