#pragma once
// Error types. Misuse and bad input are exceptions; expected numerical failure is a status.
#include <stdexcept>
#include <string>

namespace strand {

/// Any error the framework reports to the user (bad input, plugin loading, misuse).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  // Defined in core/api/error.cpp: the key function puts the vtable in the core library, so an
  // Error thrown by plugin code stays valid after that plugin is unloaded during unwinding.
  ~Error() override;
};

}  // namespace strand
