#include "core/api/source_location.hpp"

namespace strand {

std::string SourceLocation::to_string() const {
  if (!override_text.empty()) return "--set " + override_text;
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  return s;
}

}  // namespace strand
