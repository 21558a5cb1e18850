#pragma once
// The registry of every plugin type, by kind and name. Plugins fill it through a Registrar
// in their single registration entry point; the scenario loader resolves `type:` names here.
#include <Eigen/Core>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/api/build_context.hpp"
#include "core/api/controller.hpp"
#include "core/api/element.hpp"
#include "core/api/integrator.hpp"
#include "core/api/params.hpp"
#include "core/api/time_function.hpp"

namespace strand {

struct ElementType {
  std::string name;
  std::string doc;
  ParamSchema schema;
  int nodes_per_element = 2;
  std::vector<std::string> node_dofs;  ///< DOF names each node carries, e.g. {"ux","uy","rz"}
  /// Makes one element from its parameters and its nodes' reference positions.
  std::function<std::unique_ptr<Element>(const Params&, std::span<const Eigen::Vector2d>)> make;
};

/// Controllers and loads share one interface: generalized forces with exact tangents.
struct ControllerType {
  std::string name;
  std::string doc;
  ParamSchema schema;
  std::function<std::unique_ptr<Controller>(const Params&, BuildContext&)> make;
};

struct ConstraintType {
  std::string name;
  std::string doc;
  ParamSchema schema;
  std::function<void(const Params&, BuildContext&)> apply;
};

struct IntegratorType {
  std::string name;
  std::string doc;
  ParamSchema schema;
  std::function<std::unique_ptr<Integrator>(const Params&)> make;
};

struct FunctionType {
  std::string name;
  std::string doc;
  ParamSchema schema;
  std::function<std::unique_ptr<TimeFunction>(const Params&, BuildContext&)> make;
};

/// Which library a type came from.
struct TypeOrigin {
  std::string library;  ///< file path ("" for types registered by the host, e.g. in tests)
  std::string plugin;   ///< plugin name from its ABI record
  std::string version;  ///< plugin version from its ABI record
};

template <class T>
struct RegisteredType {
  std::shared_ptr<const void> library;  ///< keeps the library loaded; first, so released last
  T type;                               ///< its factories are plugin code
  TypeOrigin origin;
};

/// Kind names as written in messages and `strand plugins`.
namespace kind {
inline constexpr const char* element = "element";
inline constexpr const char* constraint = "constraint";
inline constexpr const char* controller = "controller";
inline constexpr const char* load = "load";
inline constexpr const char* integrator = "integrator";
inline constexpr const char* function = "function";
}  // namespace kind

class Registrar;

class Registry {
 public:
  template <class T>
  using Table = std::map<std::string, RegisteredType<T>>;

  const Table<ElementType>& elements() const { return elements_; }
  const Table<ConstraintType>& constraints() const { return constraints_; }
  const Table<ControllerType>& controllers() const { return controllers_; }
  const Table<ControllerType>& loads() const { return loads_; }
  const Table<IntegratorType>& integrators() const { return integrators_; }
  const Table<FunctionType>& functions() const { return functions_; }

  /// Names of all types of a kind, sorted.
  std::vector<std::string> names(const std::string& kind) const;
  /// Schema of a type, or nullptr when unknown.
  const ParamSchema* schema(const std::string& kind, const std::string& type) const;
  /// "unknown controller type 'x'; known: a, b; plugin directories searched: ..."
  std::string unknown_type_message(const std::string& kind, const std::string& type) const;

  /// Plugin directories searched and problems met while loading (shown in messages).
  std::vector<std::string> searched_directories;
  std::vector<std::string> load_problems;
  /// Plugin directories a scenario may name in `plugins.paths` besides the search path
  /// (the command line's --allow-plugin). Plugins are code: a scenario file alone cannot
  /// make strand load a library from anywhere else.
  std::vector<std::string> allowed_directories;

 private:
  friend class Registrar;
  Table<ElementType> elements_;
  Table<ConstraintType> constraints_;
  Table<ControllerType> controllers_;
  Table<ControllerType> loads_;
  Table<IntegratorType> integrators_;
  Table<FunctionType> functions_;
};

/// Handed to a plugin's registration entry point. Types are staged and enter the registry
/// only on commit(), so a plugin that throws half-way registers nothing.
class Registrar {
 public:
  Registrar(TypeOrigin origin, std::shared_ptr<const void> library)
      : origin_(std::move(origin)), library_(std::move(library)) {}

  void add(ElementType type) { elements_.push_back(std::move(type)); }
  void add(ConstraintType type) { constraints_.push_back(std::move(type)); }
  void add_controller(ControllerType type) { controllers_.push_back(std::move(type)); }
  void add_load(ControllerType type) { loads_.push_back(std::move(type)); }
  void add(IntegratorType type) { integrators_.push_back(std::move(type)); }
  void add(FunctionType type) { functions_.push_back(std::move(type)); }

  /// Moves the staged types into the registry. A name already registered for the same kind
  /// is an Error naming both libraries; then nothing is committed.
  void commit(Registry& registry);

 private:
  TypeOrigin origin_;
  std::shared_ptr<const void> library_;
  std::vector<ElementType> elements_;
  std::vector<ConstraintType> constraints_;
  std::vector<ControllerType> controllers_;
  std::vector<ControllerType> loads_;
  std::vector<IntegratorType> integrators_;
  std::vector<FunctionType> functions_;
};

}  // namespace strand
