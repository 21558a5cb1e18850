#pragma once
// What a plugin factory may ask of the model while it is being built: DOFs of named nodes,
// reference positions, nested functions, and (for constraints) fixing DOFs. Errors are
// reported at the parameter that named the node.
#include <Eigen/Core>
#include <memory>
#include <string>

#include "core/api/params.hpp"
#include "core/api/time_function.hpp"
#include "core/api/types.hpp"

namespace strand {

class BuildContext {
 public:
  virtual ~BuildContext() = default;
  /// The DOF `dof_name` of the node named by the text parameter `node_key` of p. The DOF
  /// must exist (created by an element on that node).
  virtual DofId dof(const Params& p, const std::string& node_key, const std::string& dof_name) = 0;
  /// DOF names the node named by p's `node_key` carries, in creation order.
  virtual std::vector<std::string> dof_names(const Params& p, const std::string& node_key) = 0;
  /// Reference position of the node named by the text parameter `node_key` of p.
  virtual Eigen::Vector2d position(const Params& p, const std::string& node_key) = 0;
  /// Total translational mass (ux entries of the mass matrix) of the element set named by
  /// the text parameter `set_key` of p.
  virtual double element_set_mass(const Params& p, const std::string& set_key) = 0;
  /// Builds the nested function object parameter `key` of p.
  virtual std::unique_ptr<TimeFunction> function(const Params& p, const std::string& key) = 0;
  /// Fixes a DOF (eliminated from the equations, value zero). Constraints only.
  virtual void fix(DofId dof) = 0;
  /// Prescribes a DOF's motion d(t) = f(t) (eliminated; velocity f′ and acceleration f″
  /// enter the other equations through damping and inertia). Constraints only.
  virtual void prescribe(DofId dof, std::unique_ptr<TimeFunction> motion) = 0;
};

}  // namespace strand
