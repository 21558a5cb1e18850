// The built plugin library loads as strand loads it (ABI record, entry point) and registers
// both types under the plugin's name and version.
#include <gtest/gtest.h>

#include "core/plugin/plugin_loader.hpp"

namespace {

TEST(ExamplePlugin, LoadsAndRegistersItsTypes) {
  strand::Registry registry;
  strand::load_plugin(registry, EXAMPLE_PLUGIN_FILE);
  ASSERT_EQ(registry.elements().count("hinge_spring"), 1u);
  ASSERT_EQ(registry.controllers().count("hinge_pd"), 1u);
  const strand::TypeOrigin& origin = registry.elements().at("hinge_spring").origin;
  EXPECT_EQ(origin.plugin, "example");
  EXPECT_EQ(origin.version, "1.0.0");
  EXPECT_EQ(registry.elements().at("hinge_spring").type.node_dofs, std::vector<std::string>{"rz"});
}

}  // namespace
