#pragma once
// Parameters declared once: each entry of a plugin's schema bound to the member of a
// settings struct that it fills (as Drake's DRAKE_NVP and MOOSE's validParams do).
//
//   ParamBinder<Section> b;
//   b.real("E", &Section::E, "Young's modulus").positive();
//   b.choice("mass", &Section::mass, {{"consistent", Mass::consistent}, {"lumped", Mass::lumped}},
//            "mass matrix").defaults_to("consistent");
//   type.schema = b.schema();                 // registration: what the scenario loader validates
//   Section s = b.read(params);               // factory: every bound member filled
//
// Name, type, default, range and doc are written once; the binder reads each value with the
// accessor its type needs. Members: double, int, long, bool, std::string, an enum (choice),
// std::vector<double>, std::vector<std::string>, and std::optional of any of these (declared
// optional: absent in the block means std::nullopt). A member of another type does not
// compile. Keys a factory reads by key rather than by value — nodes and element sets that
// BuildContext resolves, nested `function` objects — are declared through by_hand().
#include <concepts>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/api/params.hpp"

namespace strand {

namespace param_binding {

template <class T>
struct Optional : std::false_type {
  using value_type = T;
};
template <class T>
struct Optional<std::optional<T>> : std::true_type {
  using value_type = T;
};

/// The value a member holds: T for T and for std::optional<T>.
template <class M>
using Value = typename Optional<M>::value_type;

/// A member that holds a T, or an optional T.
template <class M, class T>
concept Holds = std::same_as<Value<M>, T>;

template <class M>
concept HoldsInteger = std::same_as<Value<M>, int> || std::same_as<Value<M>, long>;

template <class M>
concept HoldsEnum = std::is_enum_v<Value<M>>;

}  // namespace param_binding

template <class Settings>
class ParamBinder {
 public:
  template <param_binding::Holds<double> M>
  ParamBuilder real(const std::string& name, M Settings::*member, const std::string& doc) {
    return bind(schema_.real(name, doc), name, member, [](const Params& p, const std::string& n) { return p.real(n); });
  }

  /// An int member is range-checked when read: a larger integer is an error at the key.
  template <param_binding::HoldsInteger M>
  ParamBuilder integer(const std::string& name, M Settings::*member, const std::string& doc) {
    using I = param_binding::Value<M>;
    return bind(schema_.integer(name, doc), name, member, [](const Params& p, const std::string& n) {
      const long v = p.integer(n);
      if constexpr (!std::same_as<I, long>) {
        if (v < std::numeric_limits<I>::min() || v > std::numeric_limits<I>::max())
          throw p.error(n, "expected an integer from " + std::to_string(std::numeric_limits<I>::min()) + " to " +
                               std::to_string(std::numeric_limits<I>::max()) + " (got " + std::to_string(v) + ")");
      }
      return static_cast<I>(v);
    });
  }

  template <param_binding::Holds<bool> M>
  ParamBuilder boolean(const std::string& name, M Settings::*member, const std::string& doc) {
    return bind(schema_.boolean(name, doc), name, member,
                [](const Params& p, const std::string& n) { return p.boolean(n); });
  }

  template <param_binding::Holds<std::string> M>
  ParamBuilder text(const std::string& name, M Settings::*member, const std::string& doc) {
    return bind(schema_.text(name, doc), name, member, [](const Params& p, const std::string& n) { return p.text(n); });
  }

  /// A choice kept as its text.
  template <param_binding::Holds<std::string> M>
  ParamBuilder choice(const std::string& name, M Settings::*member, std::vector<std::string> choices,
                      const std::string& doc) {
    return bind(schema_.choice(name, std::move(choices), doc), name, member,
                [](const Params& p, const std::string& n) { return p.text(n); });
  }

  /// A choice read into an enum: each accepted text with the value it stands for, in the
  /// order the docs list them.
  template <param_binding::HoldsEnum M>
  ParamBuilder choice(const std::string& name, M Settings::*member,
                      std::vector<std::pair<std::string, param_binding::Value<M>>> choices, const std::string& doc) {
    std::vector<std::string> texts;
    for (const auto& c : choices) texts.push_back(c.first);
    return bind(schema_.choice(name, texts, doc), name, member,
                [table = std::move(choices)](const Params& p, const std::string& n) {
                  const std::string& given = p.text(n);
                  for (const auto& [t, value] : table)
                    if (t == given) return value;
                  throw p.error(n, "internal: '" + given + "' is not one of the choices bound to a value");
                });
  }

  template <param_binding::Holds<std::vector<double>> M>
  ParamBuilder real_list(const std::string& name, M Settings::*member, const std::string& doc) {
    return bind(schema_.real_list(name, doc), name, member,
                [](const Params& p, const std::string& n) { return p.real_list(n); });
  }

  template <param_binding::Holds<std::vector<std::string>> M>
  ParamBuilder text_list(const std::string& name, M Settings::*member, const std::string& doc) {
    return bind(schema_.text_list(name, doc), name, member,
                [](const Params& p, const std::string& n) { return p.text_list(n); });
  }

  /// Declares, in place, every parameter of `inner` and fills the sub-struct `member` from
  /// them (a group of parameters shared by several types, e.g. Newton settings).
  template <class Inner>
  void include(Inner Settings::*member, const ParamBinder<Inner>& inner) {
    schema_.append(inner.schema());
    readers_.push_back([member, inner](const Params& p, Settings& s) { inner.read(p, s.*member); });
  }

  /// The schema, for declaring a parameter the factory reads by key itself: a node or an
  /// element set (BuildContext::dof, position, element_set_mass take the key, to place their
  /// errors at it) or a nested object (BuildContext::function). Kept in declaration order
  /// with the bound ones.
  ParamSchema& by_hand() { return schema_; }

  /// What the scenario loader validates a block against.
  const ParamSchema& schema() const { return schema_; }

  /// Fills every bound member of `into` from parameters validated against schema(). An
  /// optional parameter that is absent leaves its member as it is (std::nullopt for an
  /// std::optional member, its initial value otherwise).
  void read(const Params& p, Settings& into) const {
    for (const auto& spec : schema_.specs())
      if ((spec.required || spec.default_value) && !p.has(spec.name))
        throw Error("internal: parameter '" + spec.name + "' of " + p.path() + " was not validated against the schema");
    for (const auto& reader : readers_) reader(p, into);
  }

  /// A value-initialized Settings with every bound member filled.
  Settings read(const Params& p) const {
    Settings s{};
    read(p, s);
    return s;
  }

 private:
  template <class M, class Get>
  ParamBuilder bind(ParamBuilder builder, const std::string& name, M Settings::*member, Get get) {
    if constexpr (param_binding::Optional<M>::value) builder.optional();
    readers_.push_back([name, member, getter = std::move(get)](const Params& p, Settings& s) {
      if (p.has(name)) s.*member = getter(p, name);
    });
    return builder;
  }

  ParamSchema schema_;
  std::vector<std::function<void(const Params&, Settings&)>> readers_;
};

}  // namespace strand
