#pragma once
// The model: nodes with named DOFs, element sets, controllers and loads, fixed DOFs and
// initial conditions. It is plain data built once by the scenario loader.
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/api/controller.hpp"
#include "core/api/element.hpp"
#include "core/plugin/plugin_ptr.hpp"
#include "core/api/time_function.hpp"
#include "core/api/types.hpp"

namespace strand {

struct Node {
  std::string name;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< reference position
  std::vector<std::pair<std::string, DofId>> dofs;     ///< named DOFs, in creation order
};

/// Elements of one type. dofs holds dofs_per_element global DOF ids per element.
struct ElementSet {
  std::string name;
  std::string type;
  int nodes_per_element = 0;
  int dofs_per_element = 0;
  std::vector<std::string> node_dofs;
  std::vector<int> nodes;  ///< nodes_per_element node indices per element
  std::vector<DofId> dofs;
  std::vector<PluginPtr<Element>> elements;
  bool velocity_dependent = false;

  std::span<const DofId> element_dofs(std::size_t e) const {
    return {dofs.data() + e * dofs_per_element, static_cast<std::size_t>(dofs_per_element)};
  }
};

/// A controller or a load: a generalized force provider with exact tangents.
/// A DOF whose motion is given: d(t) = motion(t), eliminated like a fixed DOF.
struct PrescribedMotion {
  DofId dof = -1;
  PluginPtr<TimeFunction> motion;
};

struct ForceProvider {
  std::string name;
  std::string type;
  bool is_load = false;
  PluginPtr<Controller> controller;
};

class Model {
 public:
  /// Adds a node; returns its index. Throws strand::Error on a duplicate name.
  int add_node(const std::string& name, const Eigen::Vector2d& position);
  /// Adds another name for an existing node (e.g. beam.end).
  void add_alias(const std::string& alias, int node);
  std::optional<int> find_node(const std::string& name) const;
  /// The DOF of a node, created on first request when create is true.
  std::optional<DofId> find_dof(int node, const std::string& dof_name) const;
  DofId dof(int node, const std::string& dof_name);

  int dof_count() const { return static_cast<int>(dof_node_.size()); }
  int dof_node(DofId d) const { return dof_node_[d]; }
  const std::string& dof_name(DofId d) const { return distinct_dof_names_[dof_name_index_[d]]; }
  /// "beam.3.uy"
  std::string describe_dof(DofId d) const;
  /// Node names (aliases included), sorted, for messages.
  std::vector<std::string> node_names() const;

  std::vector<Node> nodes;
  std::vector<ElementSet> element_sets;
  std::vector<ForceProvider> forces;  ///< controllers and loads, in scenario order
  std::vector<PrescribedMotion> prescribed;  ///< eliminated DOFs with a given motion (also fixed)
  std::vector<bool> fixed;            ///< per DofId: eliminated (held at zero or prescribed)
  std::vector<double> initial_d;      ///< per DofId
  std::vector<double> initial_v;      ///< per DofId

 private:
  std::map<std::string, int> node_index_;
  std::vector<int> dof_node_;
  // A DOF's name as an index into the few distinct names ("ux", "uy", "rz", ...): 2 bytes
  // per DOF instead of a string's 32.
  std::vector<std::uint16_t> dof_name_index_;
  std::vector<std::string> distinct_dof_names_;
};

/// Numbers the free DOFs as equations; fixed DOFs get -1 and are eliminated.
class DofMap {
 public:
  explicit DofMap(const Model& model);
  int equation_count() const { return static_cast<int>(dof_of_equation_.size()); }
  int equation(DofId d) const { return equation_[d]; }
  DofId dof(int equation) const { return dof_of_equation_[equation]; }
  int dof_count() const { return static_cast<int>(equation_.size()); }

 private:
  std::vector<int> equation_;
  std::vector<DofId> dof_of_equation_;
};

}  // namespace strand
