#pragma once
// Runs a piece of work in a forked child process and hands its result back as bytes, so that
// a library that crashes, hangs or exhausts memory on hostile input (assimp's readers, see
// docs/security.md) takes down only the child: the caller gets an exception it can report.
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>

namespace strand::geometry {

/// What the child may use before it is stopped.
struct ChildLimits {
  double seconds = 600.0;                          ///< wall time, then SIGKILL
  std::size_t memory_bytes = std::size_t{4} << 30;  ///< address space beyond what the parent had at fork
};

/// The child did not deliver: it was stopped by a signal, exited without a result, or ran
/// out of time. what() says which, in words ("stopped by signal SIGSEGV (Segmentation fault)").
class ChildFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs work() in a child process and returns the bytes it returned. An exception derived
/// from std::exception thrown by work() is rethrown here as std::runtime_error with the same
/// message (std::bad_alloc included: the memory limit makes allocations fail, not the
/// system's overcommit). Anything else — a crash, an abort, a hang — is a ChildFailure.
/// The child's stderr goes to /dev/null; it leaves with _exit, running no exit handlers.
std::string run_in_child(const std::function<std::string()>& work, const ChildLimits& limits = {});

}  // namespace strand::geometry
