// An ABI record but no registration entry point.
#include "core/plugin/plugin_api.hpp"
extern "C" BOOST_SYMBOL_EXPORT const strand::PluginAbi strand_plugin_abi{STRAND_ABI_VERSION, STRAND_BUILD_SIGNATURE,
                                                                        "test_no_entry", "0"};
