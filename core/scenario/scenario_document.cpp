#include "core/scenario/scenario_document.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/api/host_keys.hpp"

namespace strand {

namespace {

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string scalar_text(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

// One step of an override key: a map key, or a list index, or a list entry's name.
struct PathStep {
  std::string key;
  int index = -1;
};

std::vector<PathStep> parse_override_key(const std::string& key, const std::string& text) {
  std::vector<PathStep> steps;
  std::size_t i = 0;
  auto bad = [&] { return Error("--set " + text + ": malformed key '" + key +
                                "' (expected e.g. integrator.dt or controllers[0].alpha1)"); };
  while (i < key.size()) {
    if (key[i] == '.') {
      if (i == 0 || i + 1 == key.size() || key[i + 1] == '.') throw bad();
      ++i;
      continue;
    }
    if (key[i] == '[') {
      const std::size_t close = key.find(']', i);
      if (close == std::string::npos || close == i + 1) throw bad();
      const std::string digits = key.substr(i + 1, close - i - 1);
      if (!std::all_of(digits.begin(), digits.end(), ::isdigit)) throw bad();
      steps.push_back({"", std::stoi(digits)});
      i = close + 1;
      continue;
    }
    std::size_t end = key.find_first_of(".[", i);
    if (end == std::string::npos) end = key.size();
    steps.push_back({key.substr(i, end - i), -1});
    i = end;
  }
  if (steps.empty()) throw bad();
  return steps;
}

std::vector<std::string> map_keys(const YAML::Node& map) {
  std::vector<std::string> keys;
  for (const auto& kv : map) keys.push_back(kv.first.as<std::string>());
  return keys;
}

}  // namespace

namespace {
void reject_duplicate_keys(const YAML::Node& node, const std::string& file);
}  // namespace

ScenarioDocument ScenarioDocument::load_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw Error(path.string() + ": cannot open the scenario file");
  std::stringstream text;
  text << in.rdbuf();
  return load_string(text.str(), path.string());
}

namespace {
// yaml-cpp keeps both entries of a repeated map key and reads the first: refuse the file.
void reject_duplicate_keys(const YAML::Node& node, const std::string& file) {
  if (node.IsMap()) {
    std::vector<std::string> seen;
    for (const auto& kv : node) {
      // Every reader takes keys as names: a map or a list as a key (YAML's "? ...") is refused here.
      if (!kv.first.IsScalar())
        throw Error(file + ":" + std::to_string(kv.first.Mark().line + 1) + ":" + std::to_string(kv.first.Mark().column + 1) +
                    " a map key must be a plain name (got a " + (kv.first.IsMap() ? "map" : kv.first.IsSequence() ? "list" : "null") +
                    " as a key)");
      const std::string key = kv.first.Scalar();
      if (std::find(seen.begin(), seen.end(), key) != seen.end())
        throw Error(file + ":" + std::to_string(kv.first.Mark().line + 1) + ":" + std::to_string(kv.first.Mark().column + 1) +
                    " duplicate key '" + key + "' (each key may appear once in a map)");
      seen.push_back(key);
      reject_duplicate_keys(kv.second, file);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) reject_duplicate_keys(item, file);
  }
}
}  // namespace

ScenarioDocument ScenarioDocument::load_string(const std::string& text, const std::string& name) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap())
      throw Error(name + ": expected a YAML map at the top level (model:, integrator:, ...)");
    reject_duplicate_keys(root, name);
    return ScenarioDocument(root, name);
  } catch (const YAML::Exception& e) {
    throw Error(name + ":" + std::to_string(e.mark.line + 1) + ":" +
                std::to_string(e.mark.column + 1) + " YAML syntax error: " + e.msg);
  }
}

ScenarioDocument ScenarioDocument::unlocated_copy() const {
  ScenarioDocument copy(YAML::Clone(root_), file_);
  copy.override_paths_ = override_paths_;
  copy.override_texts_ = override_texts_;
  copy.has_lines_ = false;
  return copy;
}

std::filesystem::path ScenarioDocument::directory() const {
  return std::filesystem::absolute(std::filesystem::path(file_)).parent_path();
}

void ScenarioDocument::apply_override(const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error("--set " + assignment + ": expected KEY=VALUE");
  const std::string key = assignment.substr(0, eq);
  const std::string value_text = assignment.substr(eq + 1);
  const std::vector<PathStep> steps = parse_override_key(key, assignment);
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    throw Error("--set " + assignment + ": the value is not valid YAML: " + e.msg);
  }

  YAML::Node node = root_;
  std::string canonical;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const PathStep& step = steps[s];
    const bool last = s + 1 == steps.size();
    if (node.IsSequence()) {
      int index = step.index;
      if (index < 0) {  // a list entry addressed by its name
        for (std::size_t i = 0; i < node.size(); ++i)
          if (node[i].IsMap() && node[i]["name"] && node[i]["name"].as<std::string>() == step.key)
            index = static_cast<int>(i);
        if (index < 0)
          throw Error("--set " + assignment + ": no entry named '" + step.key + "' in " +
                      (canonical.empty() ? "the file" : canonical));
      }
      if (index >= static_cast<int>(node.size()))
        throw Error("--set " + assignment + ": " + canonical + " has " +
                    std::to_string(node.size()) + " entries, no [" + std::to_string(index) + "]");
      canonical += "[" + std::to_string(index) + "]";
      if (last) {
        node[index] = value;
      } else {
        YAML::Node next = node[index];
        node.reset(next);
      }
      continue;
    }
    if (step.index >= 0)
      throw Error("--set " + assignment + ": " + (canonical.empty() ? "the top level" : canonical) +
                  " is not a list");
    if (!node.IsMap() && !(last && node.IsNull()))
      throw Error("--set " + assignment + ": " + canonical + " is not a map");
    canonical = child_path(canonical, step.key);
    if (last) {
      node[step.key] = value;
    } else {
      if (!node[step.key])
        throw Error("--set " + assignment + ": no key '" + canonical + "' in the scenario" +
                    (node.IsMap() ? " (keys here: " + join(map_keys(node)) + ")" : ""));
      YAML::Node next = node[step.key];
      node.reset(next);
    }
  }
  override_paths_.push_back(canonical);
  override_texts_.push_back(assignment);
}

SourceLocation ScenarioDocument::locate(const YAML::Node& node, const std::string& path) const {
  for (std::size_t i = override_paths_.size(); i-- > 0;) {
    const std::string& p = override_paths_[i];
    if (path == p || (path.size() > p.size() && path.compare(0, p.size(), p) == 0 &&
                      (path[p.size()] == '.' || path[p.size()] == '['))) {
      SourceLocation loc;
      loc.file = file_;
      loc.override_text = override_texts_[i];
      return loc;
    }
  }
  SourceLocation loc;
  loc.file = file_;
  if (has_lines_ && node && node.Mark().line >= 0) {
    loc.line = node.Mark().line + 1;
    loc.column = node.Mark().column + 1;
  }
  return loc;
}

namespace {

// Converts one YAML value to the declared type, or throws a located error.
class ValueReader {
 public:
  ValueReader(const ParamSpec& spec, const YAML::Node& node, const std::string& path,
              const ScenarioDocument& doc, const SchemaLookup& lookup)
      : spec_(spec), node_(node), path_(path), doc_(doc), lookup_(lookup) {}

  ParamValue read() const {
    switch (spec_.type) {
      case ParamType::real: return checked_real(node_, path_);
      case ParamType::integer: return integer();
      case ParamType::boolean: return boolean();
      case ParamType::text: return text(node_, path_);
      case ParamType::choice: return choice();
      case ParamType::real_list: return real_list();
      case ParamType::text_list: return text_list();
      case ParamType::object: return object();
    }
    throw fail("unsupported parameter type");
  }

 private:
  Error fail(const std::string& msg, const YAML::Node& at, const std::string& path) const {
    return located_error(doc_.locate(at, path), path, msg);
  }
  Error fail(const std::string& msg) const { return fail(msg, node_, path_); }
  Error wrong_type(const YAML::Node& at, const std::string& path) const {
    return fail("expected " + spec_.expectation() + " (got " + scalar_text(at) + ")", at, path);
  }

  double checked_real(const YAML::Node& at, const std::string& path) const {
    double v = 0;
    if (!at.IsScalar()) throw wrong_type(at, path);
    try {
      v = at.as<double>();
    } catch (const YAML::Exception&) {
      throw wrong_type(at, path);
    }
    if (!std::isfinite(v)) throw fail("must be a finite number (got " + scalar_text(at) + ")", at, path);
    check_range(v, at, path);
    return v;
  }

  void check_range(double v, const YAML::Node& at, const std::string& path) const {
    const bool low = spec_.min_exclusive ? !(v > spec_.min) : !(v >= spec_.min);
    const bool high = spec_.max_exclusive ? !(v < spec_.max) : !(v <= spec_.max);
    if (low || high) {
      std::ostringstream got;
      got.precision(12);
      got << v;
      throw fail("must be " + spec_.expectation().substr(spec_.expectation().find(' ') + 1) +
                     " (got " + got.str() + ")",
                 at, path);
    }
  }

  ParamValue integer() const {
    long v = 0;
    if (!node_.IsScalar()) throw wrong_type(node_, path_);
    try {
      v = node_.as<long>();
    } catch (const YAML::Exception&) {
      throw wrong_type(node_, path_);
    }
    check_range(static_cast<double>(v), node_, path_);
    return v;
  }

  ParamValue boolean() const {
    if (!node_.IsScalar()) throw wrong_type(node_, path_);
    try {
      return node_.as<bool>();
    } catch (const YAML::Exception&) {
      throw wrong_type(node_, path_);
    }
  }

  std::string text(const YAML::Node& at, const std::string& path) const {
    if (!at.IsScalar()) throw wrong_type(at, path);
    return at.Scalar();
  }

  ParamValue choice() const {
    const std::string v = text(node_, path_);
    if (std::find(spec_.choices.begin(), spec_.choices.end(), v) == spec_.choices.end())
      throw fail("expected " + spec_.expectation() + " (got '" + v + "')");
    return v;
  }

  void check_list(const YAML::Node& list) const {
    if (!list.IsSequence()) throw wrong_type(list, path_);
    if (spec_.list_size > 0 && static_cast<int>(list.size()) != spec_.list_size)
      throw fail("expected " + spec_.expectation() + " (got " + std::to_string(list.size()) +
                 " entries)");
    if (list.size() == 0) throw fail("expected a non-empty " + spec_.expectation());
  }

  ParamValue real_list() const {
    check_list(node_);
    std::vector<double> out;
    for (std::size_t i = 0; i < node_.size(); ++i)
      out.push_back(checked_real(node_[i], path_ + "[" + std::to_string(i) + "]"));
    return out;
  }

  ParamValue text_list() const {
    check_list(node_);
    std::vector<std::string> out;
    for (std::size_t i = 0; i < node_.size(); ++i)
      out.push_back(text(node_[i], path_ + "[" + std::to_string(i) + "]"));
    return out;
  }

  ParamValue object() const {
    if (!node_.IsMap() || !node_["type"])
      throw fail("expected " + spec_.expectation() + " (got " + scalar_text(node_) + ")");
    auto spec = std::make_shared<ObjectSpec>();
    spec->kind = spec_.object_kind;
    spec->type = text(node_["type"], path_ + ".type");
    if (!lookup_) throw fail("nested objects are not accepted here");
    const ParamSchema& schema =
        lookup_(spec->kind, spec->type, doc_.locate(node_["type"], path_ + ".type"), path_ + ".type");
    spec->params = validate_params(schema, node_, path_, doc_, host_keys::nested_object, lookup_);
    return std::shared_ptr<const ObjectSpec>(spec);
  }

  const ParamSpec& spec_;
  const YAML::Node& node_;
  const std::string& path_;
  const ScenarioDocument& doc_;
  const SchemaLookup& lookup_;
};

}  // namespace

Params validate_params(const ParamSchema& schema, const YAML::Node& block,
                       const std::string& path, const ScenarioDocument& doc,
                       const std::vector<std::string>& host_keys, const SchemaLookup& lookup) {
  const SourceLocation block_loc = doc.locate(block, path);
  if (block && !block.IsNull() && !block.IsMap())
    throw located_error(block_loc, path, "expected a map of parameters (got " + scalar_text(block) + ")");
  Params params(path, block_loc);
  if (block && block.IsMap()) {
    for (const auto& kv : block) {
      const std::string key = kv.first.as<std::string>();
      if (std::find(host_keys.begin(), host_keys.end(), key) != host_keys.end()) continue;
      const std::string key_path = child_path(path, key);
      const ParamSpec* spec = schema.find(key);
      if (!spec) {
        std::vector<std::string> known = host_keys;
        for (const auto& s : schema.specs()) known.push_back(s.name);
        throw located_error(doc.locate(kv.first, key_path), key_path,
                            "unknown key '" + key + "'; expected one of: " + join(known));
      }
      const YAML::Node value = kv.second;
      params.set(key, ValueReader(*spec, value, key_path, doc, lookup).read(),
                 doc.locate(value, key_path));
    }
  }
  for (const auto& spec : schema.specs()) {
    if (params.has(spec.name)) continue;
    if (spec.default_value) {
      params.set(spec.name, *spec.default_value, block_loc);
    } else if (spec.required) {
      throw located_error(block_loc, path,
                          "missing required key '" + spec.name + "' (" + spec.doc + "; " +
                              spec.expectation() + ")");
    }
  }
  return params;
}

}  // namespace strand
