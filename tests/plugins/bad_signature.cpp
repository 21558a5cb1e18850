// Right ABI version, wrong build signature (as if built with another standard library).
#include "core/plugin/plugin_api.hpp"

namespace {
void register_bad_signature(strand::Registrar&) {}
}  // namespace
extern "C" BOOST_SYMBOL_EXPORT const strand::PluginAbi strand_plugin_abi{STRAND_ABI_VERSION, "cxx11abi=0;eigen=3.3.0",
                                                                        "test_bad_signature", "0"};
BOOST_DLL_ALIAS(register_bad_signature, strand_plugin_register)
