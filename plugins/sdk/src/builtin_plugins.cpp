// The built-in plugins of the strand this program runs with.
#include <link.h>

#include <string_view>

#include "core/api/error.hpp"
#include "core/plugin/plugin_loader.hpp"
#include "sdk/testing.hpp"

namespace strand::sdk {

namespace {

/// dl_iterate_phdr callback: the path of the loaded libstrand_core.so, if any.
int find_core_library(dl_phdr_info* info, std::size_t /*size*/, void* path) {
  const std::string_view name = info->dlpi_name ? info->dlpi_name : "";
  if (!name.ends_with("/libstrand_core.so")) return 0;
  *static_cast<std::string*>(path) = std::string(name);
  return 1;
}

}  // namespace

std::filesystem::path builtin_plugin_directory() {
  std::string core;
  dl_iterate_phdr(find_core_library, &core);
  if (core.empty()) throw Error("builtin_plugin_directory: libstrand_core.so is not loaded in this program");
  return (std::filesystem::path(core).parent_path() / "strand" / "plugins").lexically_normal();
}

const Registry& builtin_registry() {
  static const Registry registry = [] {
    Registry r;
    load_plugin_directory(r, builtin_plugin_directory());
    if (!r.load_problems.empty()) throw Error("built-in plugins failed to load: " + r.load_problems.front());
    return r;
  }();
  return registry;
}

}  // namespace strand::sdk
