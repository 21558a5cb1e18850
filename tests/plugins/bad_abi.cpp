// Exports an ABI record with a version no host has.
#include "core/plugin/plugin_api.hpp"

namespace {
void register_bad_abi(strand::Registrar&) {}
}  // namespace
extern "C" BOOST_SYMBOL_EXPORT const strand::PluginAbi strand_plugin_abi{999u, STRAND_BUILD_SIGNATURE, "test_bad_abi", "0"};
BOOST_DLL_ALIAS(register_bad_abi, strand_plugin_register)
