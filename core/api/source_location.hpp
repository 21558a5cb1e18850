#pragma once
// Where a scenario value came from, so that every error names the file, line and key.
#include <string>

namespace strand {

struct SourceLocation {
  std::string file;     ///< scenario file, or "--set" for command-line overrides
  int line = -1;        ///< 1-based; -1 when unknown
  int column = -1;      ///< 1-based; -1 when unknown
  std::string override_text;  ///< "KEY=VALUE" when the value came from --set

  /// "file:line:col" or "--set KEY=VALUE".
  std::string to_string() const;
};

}  // namespace strand
