#include "core/plugin/plugin_loader.hpp"

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <cstdlib>
#include <cstring>

#include "core/plugin/plugin_api.hpp"

namespace strand {

namespace fs = std::filesystem;

bool is_plugin_file_name(const std::string& name) {
  return name.rfind("strand_plugin_", 0) == 0 && name.size() > 3 &&
         name.compare(name.size() - 3, 3, ".so") == 0;
}

std::vector<fs::path> default_plugin_directories() {
  std::vector<fs::path> dirs;
  boost::system::error_code ec;
  const auto exe = boost::dll::program_location(ec);
  if (!ec) dirs.push_back(fs::path(exe.parent_path().string()) / ".." / "lib" / "strand" / "plugins");
  if (const char* env = std::getenv("STRAND_PLUGIN_PATH")) {
    std::string list = env;
    std::size_t start = 0;
    while (start <= list.size()) {
      std::size_t end = list.find(':', start);
      if (end == std::string::npos) end = list.size();
      if (end > start) dirs.emplace_back(list.substr(start, end - start));
      start = end + 1;
    }
  }
  for (auto& d : dirs) d = d.lexically_normal();
  return dirs;
}

void load_plugin(Registry& registry, const fs::path& file) {
  const std::string name = file.string();
  if (!fs::exists(file)) throw Error(name + ": plugin library not found");
  auto library = std::make_shared<boost::dll::shared_library>();
  try {
    library->load(boost::dll::fs::path(name), boost::dll::load_mode::rtld_lazy |
                                                  boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    throw Error(name + ": cannot load the library: " + e.what());
  }
  if (!library->has("strand_plugin_abi"))
    throw Error(name + ": not a strand plugin (no 'strand_plugin_abi' symbol; build it with "
                       "STRAND_PLUGIN(...) from core/plugin/plugin_api.hpp)");
  const PluginAbi& abi = library->get<const PluginAbi>("strand_plugin_abi");
  if (abi.abi_version != STRAND_ABI_VERSION)
    throw Error(name + ": plugin ABI version mismatch: need " + std::to_string(STRAND_ABI_VERSION) +
                ", got " + std::to_string(abi.abi_version) + " (rebuild the plugin against this strand)");
  if (abi.build_signature == nullptr || std::strcmp(abi.build_signature, STRAND_BUILD_SIGNATURE) != 0)
    throw Error(name + ": plugin build signature mismatch: need '" STRAND_BUILD_SIGNATURE "', got '" +
                std::string(abi.build_signature ? abi.build_signature : "(null)") + "'");
  if (!library->has("strand_plugin_register"))
    throw Error(name + ": plugin '" + std::string(abi.plugin_name ? abi.plugin_name : "?") +
                "' has no registration entry point 'strand_plugin_register'");
  auto& entry = library->get_alias<PluginRegisterFn>("strand_plugin_register");
  TypeOrigin origin{name, abi.plugin_name ? abi.plugin_name : "", abi.plugin_version ? abi.plugin_version : ""};
  Registrar registrar(origin, library);
  try {
    entry(registrar);
  } catch (const std::exception& e) {
    throw Error(name + ": plugin '" + origin.plugin + "' failed during registration: " + e.what());
  } catch (...) {
    throw Error(name + ": plugin '" + origin.plugin + "' failed during registration (unknown exception)");
  }
  registrar.commit(registry);
}

void load_plugin_directory(Registry& registry, const fs::path& directory) {
  registry.searched_directories.push_back(directory.string());
  std::error_code ec;
  if (!fs::is_directory(directory, ec)) return;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(directory, ec))
    if (entry.is_regular_file() && is_plugin_file_name(entry.path().filename().string()))
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());  // deterministic order, hence deterministic messages
  for (const auto& f : files) {
    try {
      load_plugin(registry, f);
    } catch (const Error& e) {
      registry.load_problems.push_back(e.what());
    }
  }
}

void load_default_plugins(Registry& registry) {
  for (const auto& dir : default_plugin_directories()) load_plugin_directory(registry, dir);
}

}  // namespace strand
