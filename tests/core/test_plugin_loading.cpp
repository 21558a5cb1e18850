// The plugin loader: good plugins register, every broken one is refused with a message
// naming its file, and nothing half-registers.
#include <gtest/gtest.h>

#include "core/plugin/plugin_api.hpp"
#include "core/plugin/plugin_loader.hpp"
#include "core/plugin/plugin_ptr.hpp"
#include "test_support.hpp"

namespace strand {
namespace {

std::string plugin(const std::string& name) { return std::string(STRAND_TEST_PLUGIN_DIR) + "/strand_plugin_" + name + ".so"; }

std::string load_error(Registry& r, const std::string& file) {
  try {
    load_plugin(r, file);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(PluginLoading, GoodPluginRegistersItsTypes) {
  Registry r;
  load_plugin(r, plugin("good"));
  ASSERT_EQ(r.functions().count("test_two"), 1u);
  EXPECT_EQ(r.functions().at("test_two").origin.plugin, "test_good");
  EXPECT_EQ(r.functions().at("test_two").origin.version, "0.1.0");
  EXPECT_EQ(r.functions().at("test_two").origin.library, plugin("good"));
}

TEST(PluginLoading, MissingLibraryNamesTheFile) {
  Registry r;
  const std::string msg = load_error(r, "/nonexistent/strand_plugin_x.so");
  EXPECT_NE(msg.find("/nonexistent/strand_plugin_x.so"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not found"), std::string::npos) << msg;
}

TEST(PluginLoading, LibraryWithoutAbiRecordIsNotAPlugin) {
  Registry r;
  const std::string msg = load_error(r, plugin("no_abi"));
  EXPECT_NE(msg.find(plugin("no_abi")), std::string::npos) << msg;
  EXPECT_NE(msg.find("not a strand plugin"), std::string::npos) << msg;
}

TEST(PluginLoading, AbiVersionMismatchSaysNeedAndGot) {
  Registry r;
  const std::string msg = load_error(r, plugin("bad_abi"));
  EXPECT_NE(msg.find(plugin("bad_abi")), std::string::npos) << msg;
  EXPECT_NE(msg.find("ABI version mismatch: need " + std::to_string(STRAND_ABI_VERSION) + ", got 999"),
            std::string::npos) << msg;
}

TEST(PluginLoading, BuildSignatureMismatchIsRefused) {
  Registry r;
  const std::string msg = load_error(r, plugin("bad_signature"));
  EXPECT_NE(msg.find("build signature mismatch"), std::string::npos) << msg;
  EXPECT_NE(msg.find("got 'cxx11abi=0;eigen=3.3.0'"), std::string::npos) << msg;
}

TEST(PluginLoading, MissingEntryPointIsNamed) {
  Registry r;
  const std::string msg = load_error(r, plugin("no_entry"));
  EXPECT_NE(msg.find(plugin("no_entry")), std::string::npos) << msg;
  EXPECT_NE(msg.find("no registration entry point 'strand_plugin_register'"), std::string::npos) << msg;
}

TEST(PluginLoading, ThrowingRegistrationRegistersNothing) {
  Registry r;
  const std::string msg = load_error(r, plugin("throwing"));
  EXPECT_NE(msg.find("failed during registration: license server unreachable"), std::string::npos) << msg;
  EXPECT_EQ(r.functions().count("test_half_registered"), 0u);
}

TEST(PluginLoading, DuplicateTypeNamesBothLibraries) {
  Registry r;
  load_plugin(r, plugin("good"));
  const std::string msg = load_error(r, plugin("duplicate"));
  EXPECT_NE(msg.find(plugin("duplicate")), std::string::npos) << msg;
  EXPECT_NE(msg.find("'test_two' is already registered by " + plugin("good")), std::string::npos) << msg;
}

TEST(PluginLoading, DirectoryScanKeepsGoingPastBrokenPlugins) {
  Registry r;
  load_plugin_directory(r, STRAND_TEST_PLUGIN_DIR);
  EXPECT_EQ(r.functions().count("test_two"), 1u);  // from exactly one of good/duplicate
  EXPECT_EQ(r.load_problems.size(), 6u);           // bad_abi, bad_signature, no_abi, no_entry, throwing, one duplicate
  const std::string unknown = r.unknown_type_message(kind::function, "nope");
  EXPECT_NE(unknown.find("known: test_two"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find(STRAND_TEST_PLUGIN_DIR), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("note: "), std::string::npos) << unknown;
}

TEST(PluginLoading, BuiltinPluginsLoadCleanly) {
  Registry& r = test::builtin_registry();
  EXPECT_TRUE(r.load_problems.empty());
  EXPECT_EQ(r.integrators().count("newmark"), 1u);
  EXPECT_EQ(r.elements().count("linear_spring"), 1u);
  EXPECT_EQ(r.constraints().count("fixed"), 1u);
  EXPECT_EQ(r.loads().count("nodal_force"), 1u);
}

TEST(PluginLoading, ObjectsKeepTheirLibraryLoaded) {
  PluginPtr<TimeFunction> two;
  {
    Registry r;
    load_plugin(r, plugin("good"));
    const auto& entry = r.functions().at("test_two");
    struct NoContext final : BuildContext {
      DofId dof(const Params&, const std::string&, const std::string&) override { return -1; }
      std::vector<std::string> dof_names(const Params&, const std::string&) override { return {}; }
      Eigen::Vector2d position(const Params&, const std::string&) override { return {}; }
      double element_set_mass(const Params&, const std::string&) override { return 0; }
      std::unique_ptr<TimeFunction> function(const Params&, const std::string&) override { return {}; }
      void fix(DofId) override {}
      void prescribe(DofId, std::unique_ptr<TimeFunction>) override {}
    } ctx;
    two = PluginPtr<TimeFunction>(entry.type.make(Params(), ctx), entry.library);
  }  // the registry, and its handle on the library, are gone
  EXPECT_EQ(two->evaluate(0.0).value, 2.0);
}

}  // namespace
}  // namespace strand
