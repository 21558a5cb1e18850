// Registers one type, then throws: nothing may enter the registry.
#include <stdexcept>

#include "core/plugin/plugin_api.hpp"

namespace {
void register_throwing(strand::Registrar& r) {
  r.add(strand::FunctionType{"test_half_registered", "never committed", {}, nullptr});
  throw std::runtime_error("license server unreachable");
}
}  // namespace
STRAND_PLUGIN("test_throwing", "0.1.0", register_throwing)
