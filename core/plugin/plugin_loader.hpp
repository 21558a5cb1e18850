#pragma once
// Loads plugin libraries with Boost.DLL: the ABI record is checked first, then the single
// registration entry point is called. Every failure names the library file.
#include <filesystem>
#include <string>
#include <vector>

#include "core/plugin/registry.hpp"

namespace strand {

/// File names the loader treats as plugins when it scans a directory.
bool is_plugin_file_name(const std::string& file_name);

/// The default plugin search path: the built-in plugins beside the executable
/// (<exe dir>/../lib/strand/plugins), then each entry of STRAND_PLUGIN_PATH.
std::vector<std::filesystem::path> default_plugin_directories();

/// Loads one library into the registry. Throws strand::Error naming the file when it is
/// missing, is not a strand plugin, has a mismatched ABI, or its registration fails.
void load_plugin(Registry& registry, const std::filesystem::path& file);

/// Loads every plugin file of a directory. A library that fails is recorded in
/// registry.load_problems and skipped; the others still load.
void load_plugin_directory(Registry& registry, const std::filesystem::path& directory);

/// Loads every directory of default_plugin_directories() (missing ones are skipped).
void load_default_plugins(Registry& registry);

}  // namespace strand
