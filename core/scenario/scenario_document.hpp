#pragma once
// A scenario file as a YAML tree, with command-line overrides applied and the means to say
// where any value came from.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/api/params.hpp"

namespace strand {

class ScenarioDocument {
 public:
  /// Parses a file; a syntax error names the file, line and column.
  static ScenarioDocument load_file(const std::filesystem::path& path);
  static ScenarioDocument load_string(const std::string& text, const std::string& name);

  /// Applies "KEY=VALUE" (KEY like integrator.dt, controllers[0].alpha1 or
  /// controllers.slew.alpha1, where "slew" is a list entry's name). VALUE is parsed as YAML.
  void apply_override(const std::string& assignment);

  /// A deep copy whose overrides leave this document alone; fast (no parsing). yaml-cpp's
  /// Clone does not copy line numbers, so the copy's messages name the file and the key but
  /// no line.
  ScenarioDocument unlocated_copy() const;

  const YAML::Node& root() const { return root_; }
  const std::string& file() const { return file_; }
  std::filesystem::path directory() const;
  const std::vector<std::string>& overrides() const { return override_texts_; }

  /// Where the node at `path` came from: its line and column, or the --set that wrote it.
  SourceLocation locate(const YAML::Node& node, const std::string& path) const;

 private:
  ScenarioDocument(YAML::Node root, std::string file) : root_(std::move(root)), file_(std::move(file)) {}
  YAML::Node root_;
  std::string file_;
  std::vector<std::string> override_paths_;  // canonical: a.b[2].c
  std::vector<std::string> override_texts_;
  bool has_lines_ = true;  ///< false for an unlocated_copy()
};

/// Validates the map `block` against `schema`. Keys in `host_keys` belong to the caller and
/// are skipped; any other key the schema does not declare is an error, as are missing
/// required keys, wrong types, non-finite numbers and out-of-range values.
Params validate_params(const ParamSchema& schema, const YAML::Node& block,
                       const std::string& path, const ScenarioDocument& doc,
                       const std::vector<std::string>& host_keys = {},
                       const SchemaLookup& lookup = {});

}  // namespace strand
