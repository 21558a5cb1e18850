#include "core/plugin/registry.hpp"

namespace strand {

namespace {

template <class T>
std::vector<std::string> keys(const Registry::Table<T>& table) {
  std::vector<std::string> out;
  for (const auto& [name, entry] : table) out.push_back(name);
  return out;
}

template <class T>
const ParamSchema* schema_in(const Registry::Table<T>& table, const std::string& type) {
  auto it = table.find(type);
  return it == table.end() ? nullptr : &it->second.type.schema;
}

std::string describe(const TypeOrigin& o) {
  return o.library.empty() ? std::string("the host program") : o.library;
}

// The factory a plugin type must provide; an empty one would fail only when a scenario uses it.
bool has_factory(const ElementType& t) { return static_cast<bool>(t.make); }
bool has_factory(const ConstraintType& t) { return static_cast<bool>(t.apply); }
bool has_factory(const ControllerType& t) { return static_cast<bool>(t.make); }
bool has_factory(const IntegratorType& t) { return static_cast<bool>(t.make); }
bool has_factory(const FunctionType& t) { return static_cast<bool>(t.make); }

template <class T>
void check_new(const Registry::Table<T>& table, const std::vector<T>& staged, const char* kind,
               const TypeOrigin& origin) {
  for (std::size_t i = 0; i < staged.size(); ++i) {
    const std::string& name = staged[i].name;
    if (name.empty()) throw Error(describe(origin) + ": registers a " + std::string(kind) + " type with an empty name");
    auto it = table.find(name);
    if (it != table.end())
      throw Error(describe(origin) + ": " + kind + " type '" + name +
                  "' is already registered by " + describe(it->second.origin));
    for (std::size_t j = 0; j < i; ++j)
      if (staged[j].name == name)
        throw Error(describe(origin) + ": registers the " + std::string(kind) + " type '" + name +
                    "' twice");
    if (!has_factory(staged[i]))
      throw Error(describe(origin) + ": registers the " + std::string(kind) + " type '" + name +
                  "' without a factory (its make or apply function is empty)");
  }
}

template <class T>
void move_in(Registry::Table<T>& table, std::vector<T>& staged, const TypeOrigin& origin,
             const std::shared_ptr<const void>& library) {
  for (auto& t : staged) {
    std::string name = t.name;
    table.emplace(name, RegisteredType<T>{library, std::move(t), origin});
  }
  staged.clear();
}

}  // namespace

std::vector<std::string> Registry::names(const std::string& k) const {
  if (k == kind::element) return keys(elements_);
  if (k == kind::constraint) return keys(constraints_);
  if (k == kind::controller) return keys(controllers_);
  if (k == kind::load) return keys(loads_);
  if (k == kind::integrator) return keys(integrators_);
  if (k == kind::function) return keys(functions_);
  return {};
}

const ParamSchema* Registry::schema(const std::string& k, const std::string& type) const {
  if (k == kind::element) return schema_in(elements_, type);
  if (k == kind::constraint) return schema_in(constraints_, type);
  if (k == kind::controller) return schema_in(controllers_, type);
  if (k == kind::load) return schema_in(loads_, type);
  if (k == kind::integrator) return schema_in(integrators_, type);
  if (k == kind::function) return schema_in(functions_, type);
  return nullptr;
}

std::string Registry::unknown_type_message(const std::string& k, const std::string& type) const {
  std::string msg = "unknown " + k + " type '" + type + "'; known: ";
  const auto known = names(k);
  if (known.empty()) msg += "(none)";
  for (std::size_t i = 0; i < known.size(); ++i) msg += (i ? ", " : "") + known[i];
  msg += "; plugin directories searched: ";
  if (searched_directories.empty()) msg += "(none)";
  for (std::size_t i = 0; i < searched_directories.size(); ++i)
    msg += (i ? ", " : "") + searched_directories[i];
  for (const auto& p : load_problems) msg += "\n  note: " + p;
  return msg;
}

void Registrar::commit(Registry& r) {
  check_new(r.elements_, elements_, kind::element, origin_);
  check_new(r.constraints_, constraints_, kind::constraint, origin_);
  check_new(r.controllers_, controllers_, kind::controller, origin_);
  check_new(r.loads_, loads_, kind::load, origin_);
  check_new(r.integrators_, integrators_, kind::integrator, origin_);
  check_new(r.functions_, functions_, kind::function, origin_);
  move_in(r.elements_, elements_, origin_, library_);
  move_in(r.constraints_, constraints_, origin_, library_);
  move_in(r.controllers_, controllers_, origin_, library_);
  move_in(r.loads_, loads_, origin_, library_);
  move_in(r.integrators_, integrators_, origin_, library_);
  move_in(r.functions_, functions_, origin_, library_);
}

}  // namespace strand
