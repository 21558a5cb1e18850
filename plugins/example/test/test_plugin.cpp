// The built plugin library loads as strand loads it (ABI record, entry point) and registers
// one type of every kind under the plugin's name and version.
#include <gtest/gtest.h>

#include "core/plugin/plugin_loader.hpp"

namespace {

TEST(ExamplePlugin, LoadsAndRegistersItsTypes) {
  strand::Registry registry;
  strand::load_plugin(registry, EXAMPLE_PLUGIN_FILE);
  ASSERT_EQ(registry.elements().count("hinge_spring"), 1u);
  ASSERT_EQ(registry.controllers().count("hinge_pd"), 1u);
  ASSERT_EQ(registry.loads().count("nodal_load"), 1u);
  ASSERT_EQ(registry.constraints().count("roller"), 1u);
  ASSERT_EQ(registry.functions().count("exponential_rise"), 1u);
  ASSERT_EQ(registry.integrators().count("backward_euler"), 1u);
  const strand::TypeOrigin& origin = registry.elements().at("hinge_spring").origin;
  EXPECT_EQ(origin.plugin, "example");
  EXPECT_EQ(origin.version, "1.0.0");
  EXPECT_EQ(registry.integrators().at("backward_euler").origin.library, origin.library);
  EXPECT_EQ(registry.elements().at("hinge_spring").type.node_dofs, std::vector<std::string>{"rz"});
}

}  // namespace
