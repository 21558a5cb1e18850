#pragma once
// Parameter schemas (what a plugin type accepts) and validated parameter values.
// Every plugin type declares a ParamSchema; the scenario loader validates the YAML block
// against it and hands the plugin a Params object holding typed values and their locations.
// A plugin normally declares its schema through a ParamBinder (core/api/param_binder.hpp),
// which also fills its settings struct from the Params.
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "core/api/error.hpp"
#include "core/api/source_location.hpp"

namespace strand {

enum class ParamType { real, integer, boolean, text, choice, real_list, text_list, object };

/// Name of a type as printed in messages and docs ("number", "list of numbers", ...).
std::string to_string(ParamType type);

struct ObjectSpec;
using ParamValue = std::variant<double, long, bool, std::string, std::vector<double>,
                                std::vector<std::string>, std::shared_ptr<const ObjectSpec>>;

/// One parameter a type accepts.
struct ParamSpec {
  std::string name;
  std::string doc;
  ParamType type = ParamType::real;
  bool required = true;
  std::optional<ParamValue> default_value;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::vector<std::string> choices;  ///< for ParamType::choice
  std::string object_kind;           ///< for ParamType::object: the plugin kind ("function")
  int list_size = -1;                ///< for lists: exact length, -1 for any non-empty length

  /// Human-readable constraint, e.g. "number > 0", "one of: consistent, lumped".
  std::string expectation() const;
};

/// Fluent editor of one ParamSpec inside a schema: s.real("E", "Young's modulus").positive().
class ParamBuilder {
 public:
  explicit ParamBuilder(ParamSpec& spec) : spec_(spec) {}
  ParamBuilder& defaults_to(ParamValue value);
  /// A text default: defaults_to("lumped") (a bare literal would otherwise become a bool).
  ParamBuilder& defaults_to(const char* text) { return defaults_to(ParamValue(std::string(text))); }
  ParamBuilder& optional();  ///< not required, no default: ask Params::has()
  ParamBuilder& positive();  ///< > 0
  ParamBuilder& non_negative();  ///< >= 0
  ParamBuilder& at_least(double v);
  ParamBuilder& above(double v);
  ParamBuilder& at_most(double v);
  ParamBuilder& below(double v);
  ParamBuilder& size(int n);  ///< exact list length

 private:
  ParamSpec& spec_;
};

/// The parameters a plugin type accepts, in declaration order.
class ParamSchema {
 public:
  ParamBuilder real(const std::string& name, const std::string& doc);
  ParamBuilder integer(const std::string& name, const std::string& doc);
  ParamBuilder boolean(const std::string& name, const std::string& doc);
  ParamBuilder text(const std::string& name, const std::string& doc);
  ParamBuilder choice(const std::string& name, std::vector<std::string> choices,
                      const std::string& doc);
  ParamBuilder real_list(const std::string& name, const std::string& doc);
  ParamBuilder text_list(const std::string& name, const std::string& doc);
  /// A nested plugin object of the given kind, written as a map with a `type:` key.
  ParamBuilder object(const std::string& name, const std::string& kind, const std::string& doc);

  /// Adds every parameter of `other`, in its order (a group shared by several schemas).
  void append(const ParamSchema& other);

  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(const std::string& name) const;

 private:
  ParamBuilder add(const std::string& name, const std::string& doc, ParamType type);
  std::vector<ParamSpec> specs_;
};

/// Validated values of one block, each with the location it came from.
class Params {
 public:
  Params() = default;
  Params(std::string path, SourceLocation block_location)
      : path_(std::move(path)), block_location_(std::move(block_location)) {}

  bool has(const std::string& name) const { return values_.count(name) != 0; }
  double real(const std::string& name) const;
  long integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  const std::vector<double>& real_list(const std::string& name) const;
  const std::vector<std::string>& text_list(const std::string& name) const;
  const ObjectSpec& object(const std::string& name) const;

  /// An error located at a parameter: "file:line:col path.name: message".
  Error error(const std::string& name, const std::string& message) const;
  /// An error located at the whole block: "file:line:col path: message".
  Error error(const std::string& message) const;

  const std::string& path() const { return path_; }
  const SourceLocation& location() const { return block_location_; }
  SourceLocation location(const std::string& name) const;

  void set(const std::string& name, ParamValue value, SourceLocation where);
  const std::map<std::string, std::pair<ParamValue, SourceLocation>>& values() const {
    return values_;
  }

 private:
  const ParamValue& get(const std::string& name) const;
  std::string path_;
  SourceLocation block_location_;
  std::map<std::string, std::pair<ParamValue, SourceLocation>> values_;
};

/// A nested plugin object: its kind, type name and validated parameters.
struct ObjectSpec {
  std::string kind;
  std::string type;
  Params params;
};

/// Formats "where path: message" the way every input error reads.
Error located_error(const SourceLocation& where, const std::string& path,
                    const std::string& message);

/// Finds the schema of a nested object type (kind "function", type "quintic"); throws a
/// located error for an unknown type.
using SchemaLookup = std::function<const ParamSchema&(const std::string& kind,
                                                      const std::string& type,
                                                      const SourceLocation& where,
                                                      const std::string& path)>;

}  // namespace strand
