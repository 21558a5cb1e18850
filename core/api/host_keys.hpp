#pragma once
// The keys of a scenario block that the host (the scenario loader) reads itself; the plugin
// never sees them, so its schema must not declare them. One list per kind of block, read by
// the loader (core/scenario), which skips these keys when it validates a block against the
// plugin's schema, and by the SDK's schema check (plugins/sdk), which refuses a schema that
// declares one. The order is the order an "unknown key" message lists them in.
#include <string>
#include <vector>

namespace strand::host_keys {

/// An element set (model.element_sets[i]): its name and type, and where its nodes come from
/// (exactly one of line, geometry, connectivity).
inline const std::vector<std::string> element_set{"name", "type", "line", "geometry", "connectivity"};
/// A controller or load entry: its type and the name probes call it by.
inline const std::vector<std::string> controller{"type", "name"};
/// A constraint entry.
inline const std::vector<std::string> constraint{"type"};
/// The integrator block.
inline const std::vector<std::string> integrator{"type"};
/// A nested object (a `function` parameter).
inline const std::vector<std::string> nested_object{"type"};

}  // namespace strand::host_keys
