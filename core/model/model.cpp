#include "core/model/model.hpp"

#include <algorithm>

#include "core/api/error.hpp"

namespace strand {

int Model::add_node(const std::string& name, const Eigen::Vector2d& position) {
  if (node_index_.count(name)) throw Error("duplicate node name '" + name + "'");
  const int index = static_cast<int>(nodes.size());
  nodes.push_back({name, position, {}});
  nodes.back().dofs.reserve(3);  // (ux, uy, rz) for the beams: no growth to 4
  node_index_[name] = index;
  return index;
}

void Model::add_alias(const std::string& alias, int node) {
  if (node_index_.count(alias)) throw Error("duplicate node name '" + alias + "'");
  node_index_[alias] = node;
}

std::optional<int> Model::find_node(const std::string& name) const {
  auto it = node_index_.find(name);
  if (it == node_index_.end()) return std::nullopt;
  return it->second;
}

std::optional<DofId> Model::find_dof(int node, const std::string& dof_name) const {
  for (const auto& [n, id] : nodes[node].dofs)
    if (n == dof_name) return id;
  return std::nullopt;
}

DofId Model::dof(int node, const std::string& dof_name) {
  if (auto existing = find_dof(node, dof_name)) return *existing;
  const DofId id = dof_count();
  nodes[node].dofs.emplace_back(dof_name, id);
  dof_node_.push_back(node);
  auto known = std::find(distinct_dof_names_.begin(), distinct_dof_names_.end(), dof_name);
  if (known == distinct_dof_names_.end()) {
    if (distinct_dof_names_.size() == 65535) throw Error("model: more than 65535 distinct DOF names");
    known = distinct_dof_names_.insert(known, dof_name);
  }
  dof_name_index_.push_back(static_cast<std::uint16_t>(known - distinct_dof_names_.begin()));
  fixed.push_back(false);
  initial_d.push_back(0.0);
  initial_v.push_back(0.0);
  return id;
}

std::string Model::describe_dof(DofId d) const {
  return nodes[dof_node_[d]].name + "." + dof_name(d);
}

std::vector<std::string> Model::node_names() const {
  std::vector<std::string> names;
  for (const auto& [name, index] : node_index_) names.push_back(name);
  return names;
}

DofMap::DofMap(const Model& model) : equation_(model.dof_count(), -1) {
  for (DofId d = 0; d < model.dof_count(); ++d) {
    if (model.fixed[d]) continue;
    equation_[d] = static_cast<int>(dof_of_equation_.size());
    dof_of_equation_.push_back(d);
  }
}

}  // namespace strand
