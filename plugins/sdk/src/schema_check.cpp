// A parameter schema through the scenario validator and back.
#include <algorithm>
#include <cstdio>
#include <sstream>
#include <type_traits>

#include "problems.hpp"
#include "sdk/testing.hpp"

#include "core/scenario/scenario_document.hpp"

namespace strand::sdk {

namespace {

using detail::Problems;

/// The key added to check that unknown keys are refused.
constexpr const char* kUnknownKey = "sdk_unknown_key";

std::string exact(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", x);  // reads back to the same double
  return text;
}

/// A default value as a user would write it in YAML; an undefined node for an object.
YAML::Node to_yaml(const ParamValue& value) {
  return std::visit(
      [](const auto& x) -> YAML::Node {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, double>) {
          return YAML::Node(exact(x));
        } else if constexpr (std::is_same_v<T, long> || std::is_same_v<T, std::string>) {
          return YAML::Node(x);
        } else if constexpr (std::is_same_v<T, bool>) {
          return YAML::Node(x ? "true" : "false");
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          YAML::Node list(YAML::NodeType::Sequence);
          for (double e : x) list.push_back(exact(e));
          return list;
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
          YAML::Node list(YAML::NodeType::Sequence);
          for (const auto& e : x) list.push_back(e);
          return list;
        } else {
          return YAML::Node(YAML::NodeType::Undefined);
        }
      },
      value);
}

/// The ParamValue alternative a declared type is read into.
std::size_t alternative_of(ParamType type) {
  switch (type) {
    case ParamType::real: return 0;
    case ParamType::integer: return 1;
    case ParamType::boolean: return 2;
    case ParamType::text:
    case ParamType::choice: return 3;
    case ParamType::real_list: return 4;
    case ParamType::text_list: return 5;
    case ParamType::object: return 6;
  }
  return std::variant_npos;
}

const char* alternative_name(std::size_t index) {
  static const char* const names[] = {"a number",        "an integer",      "a boolean",      "a text",
                                      "a list of numbers", "a list of texts", "a nested object"};
  return index < std::size(names) ? names[index] : "nothing";
}

/// Validates `block` as the scenario loader would; the error message, or "" when it passes.
std::string validation_error(const ParamSchema& schema, const YAML::Node& block, const SchemaCheckOptions& options,
                             Params* out = nullptr) {
  const ScenarioDocument doc = ScenarioDocument::load_string(YAML::Dump(block), "schema-check.yaml");
  try {
    Params params = validate_params(schema, doc.root(), "block", doc, options.host_keys, options.nested_types);
    if (out) *out = std::move(params);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

/// The block: every given value, and the default of every other key that has one.
YAML::Node defaults_plus(const ParamSchema& schema, const YAML::Node& given, Problems& problems) {
  YAML::Node block(YAML::NodeType::Map);
  for (const auto& spec : schema.specs()) {
    if (given[spec.name]) {
      block[spec.name] = YAML::Clone(given[spec.name]);
    } else if (spec.default_value) {
      const YAML::Node value = to_yaml(*spec.default_value);
      if (value.IsDefined()) {
        block[spec.name] = value;
      } else {
        problems.add("key '" + spec.name + "': a nested-object default cannot be written out; give a value for it");
      }
    } else if (spec.required) {
      problems.add("key '" + spec.name + "' is required and has no default: give a value for it");
    }
  }
  for (const auto& kv : given) {  // values for keys the schema does not declare: validation refuses them
    const std::string key = kv.first.as<std::string>();
    if (!block[key]) block[key] = YAML::Clone(kv.second);
  }
  return block;
}

/// Every key is present exactly when it has a value, with its declared type (and default).
void expect_round_trip(const ParamSchema& schema, const YAML::Node& given, const Params& params, Problems& problems) {
  for (const auto& spec : schema.specs()) {
    const bool expected = given[spec.name] || spec.default_value;
    if (!params.has(spec.name)) {
      if (expected) problems.add("key '" + spec.name + "' is missing after validation");
      continue;
    }
    if (!expected) {
      problems.add("key '" + spec.name + "' has a value though it has no default and none was given");
      continue;
    }
    const ParamValue& value = params.values().at(spec.name).first;
    if (value.index() != alternative_of(spec.type)) {
      problems.add("key '" + spec.name + "' comes back as " + alternative_name(value.index()) + ", not as " +
                   alternative_name(alternative_of(spec.type)) + " (" + to_string(spec.type) + ")");
      continue;
    }
    if (!given[spec.name] && spec.type != ParamType::object && !(value == *spec.default_value))
      problems.add("key '" + spec.name + "' does not come back equal to its default");
  }
}

void expect_refused(const std::string& what, const std::string& error, const std::string& expected_text,
                    Problems& problems) {
  if (error.empty()) {
    problems.add(what + " was accepted");
  } else if (error.find(expected_text) == std::string::npos) {
    problems.add(what + " was refused with an unexpected message (expected \"" + expected_text + "\"): " + error);
  }
}

}  // namespace

std::string SchemaCheck::report() const {
  std::ostringstream out;
  out << "schema round trip: " << (passed() ? "passed" : "FAILED") << "\n  block:\n";
  std::istringstream lines(yaml);
  for (std::string line; std::getline(lines, line);) out << "    " << line << "\n";
  for (const auto& p : problems) out << "  " << p << "\n";
  std::string text = out.str();
  text.pop_back();
  return text;
}

SchemaCheck check_schema_round_trip(const ParamSchema& schema, const std::string& given_values,
                                    const SchemaCheckOptions& options) {
  SchemaCheck check;
  Problems problems(check.problems);
  YAML::Node given;
  try {
    given = ScenarioDocument::load_string(given_values, "given values").root();
  } catch (const Error& e) {
    problems.add(std::string("the given values are not a YAML map: ") + e.what());
    problems.finish();
    return check;
  }
  for (const auto& spec : schema.specs())
    if (contains(options.host_keys, spec.name))
      problems.add("key '" + spec.name + "' is one the scenario loader reads itself; the plugin never sees it");

  const YAML::Node block = defaults_plus(schema, given, problems);
  check.yaml = YAML::Dump(block);
  Params params;
  const std::string error = validation_error(schema, block, options, &params);
  if (!error.empty()) {
    problems.add("the defaults plus the given values do not validate: " + error);
    problems.finish();
    return check;
  }
  expect_round_trip(schema, given, params, problems);

  YAML::Node with_unknown = YAML::Clone(block);
  with_unknown[kUnknownKey] = 1;
  expect_refused("an unknown key", validation_error(schema, with_unknown, options),
                 std::string("unknown key '") + kUnknownKey + "'", problems);
  for (const auto& spec : schema.specs()) {
    if (!spec.required || spec.default_value) continue;
    YAML::Node without = YAML::Clone(block);
    without.remove(spec.name);
    expect_refused("leaving out the required key '" + spec.name + "'", validation_error(schema, without, options),
                   "missing required key '" + spec.name + "'", problems);
  }
  problems.finish();
  return check;
}

Params params_from_yaml(const ParamSchema& schema, const std::string& yaml, const SchemaCheckOptions& options) {
  const ScenarioDocument doc = ScenarioDocument::load_string(yaml, "test.yaml");
  return validate_params(schema, doc.root(), "", doc, options.host_keys, options.nested_types);
}

SchemaLookup schema_lookup(const Registry& registry) {
  return [&registry](const std::string& kind, const std::string& type, const SourceLocation& where,
                     const std::string& path) -> const ParamSchema& {
    const ParamSchema* schema = registry.schema(kind, type);
    if (!schema) throw located_error(where, path, registry.unknown_type_message(kind, type));
    return *schema;
  };
}

}  // namespace strand::sdk
