// The host's reserved keys: the scenario loader and the SDK's schema check use one list per
// kind of block (core/api/host_keys.hpp). For each reserved key, the loader reads it itself
// (it is never refused as unknown) and the SDK check skips it in a block and refuses a schema
// that declares it; a key off the list is unknown to both.
#include <gtest/gtest.h>

#include <string>

#include "core/api/host_keys.hpp"
#include "core/plugin/plugin_loader.hpp"
#include "core/scenario/scenario.hpp"
#include "sdk/testing.hpp"

namespace strand::sdk {
namespace {

constexpr const char* kOffTheList = "not_a_host_key";

/// The element set and the load entry of the scenario, before any key is added.
const std::string kElementSet =
    "name: beam, type: svq_beam2d, line: {from: [0, 0], to: [1, 0], elements: 2}, E: 100, G: 100, A: 1, I: 0.1, rho: 1";
const std::string kLoad = "type: nodal_force, node: beam.end, dof: uy, value: 1";

/// A beam on a line with a load, each with `element_extra` and `load_extra` added.
std::string scenario(const std::string& element_extra, const std::string& load_extra) {
  return "format_version: 1\n"
         "model:\n"
         "  element_sets:\n"
         "    - {" + kElementSet + element_extra + "}\n"
         "constraints:\n"
         "  - {type: fixed, node: beam.start}\n"
         "loads:\n"
         "  - {" + kLoad + load_extra + "}\n"
         "integrator: {type: newmark}\n"
         "run: {t_end: 1, dt: 0.5}\n";
}

/// `key` with the value `value`, unless `block` already has it (the scenario without extras
/// then shows the loader reads it).
std::string extra(const std::string& block, const std::string& key, const std::string& value) {
  return block.find(key + ":") == std::string::npos ? ", " + key + ": " + value : "";
}

/// The loader's error for the scenario, "" when it builds.
std::string load_error(const std::string& yaml) {
  Registry registry;
  load_plugin_directory(registry, builtin_plugin_directory());
  try {
    build_scenario(ScenarioDocument::load_string(yaml, "host_keys.yaml"), registry);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

bool unknown_key_error(const std::string& message, const std::string& key) {
  return message.find("unknown key '" + key + "'") != std::string::npos;
}

TEST(HostKeys, TheSdkUsesTheLoadersLists) {
  EXPECT_EQ(&element_host_keys, &host_keys::element_set);
  EXPECT_EQ(&controller_host_keys, &host_keys::controller);
  EXPECT_EQ(SchemaCheckOptions::for_element().host_keys, host_keys::element_set);
  EXPECT_EQ(SchemaCheckOptions::for_controller().host_keys, host_keys::controller);
}

TEST(HostKeys, TheLoaderReadsEveryElementSetKeyOnTheList) {
  ASSERT_EQ(load_error(scenario("", "")), "");
  for (const auto& key : host_keys::element_set) {
    const std::string error = load_error(scenario(extra(kElementSet, key, "x"), ""));
    EXPECT_FALSE(unknown_key_error(error, key)) << key << ": " << error;
  }
  EXPECT_TRUE(unknown_key_error(load_error(scenario(std::string(", ") + kOffTheList + ": x", "")), kOffTheList));
}

TEST(HostKeys, TheLoaderReadsEveryControllerKeyOnTheList) {
  for (const auto& key : host_keys::controller) {
    const std::string error = load_error(scenario("", extra(kLoad, key, "x")));
    EXPECT_FALSE(unknown_key_error(error, key)) << key << ": " << error;
  }
  EXPECT_TRUE(unknown_key_error(load_error(scenario("", std::string(", ") + kOffTheList + ": x")), kOffTheList));
}

TEST(HostKeys, TheSchemaCheckSkipsEveryReservedKeyAndRefusesSchemasDeclaringOne) {
  ParamSchema plain;
  plain.real("k", "stiffness").defaults_to(1.0);
  const std::pair<const std::vector<std::string>*, SchemaCheckOptions> kinds[] = {
      {&host_keys::element_set, SchemaCheckOptions::for_element()},
      {&host_keys::controller, SchemaCheckOptions::for_controller()}};
  for (const auto& [keys, options] : kinds) {
    for (const auto& key : *keys) {
      SCOPED_TRACE(key);
      EXPECT_NO_THROW(params_from_yaml(plain, "{" + key + ": x}", options));
      ParamSchema declares = plain;
      declares.text(key, "a key the loader reads itself").optional();
      const SchemaCheck check = check_schema_round_trip(declares, "{}", options);
      EXPECT_NE(check.report().find("'" + key + "' is one the scenario loader reads itself"), std::string::npos)
          << check.report();
    }
    EXPECT_THROW(params_from_yaml(plain, std::string("{") + kOffTheList + ": x}", options), Error);
  }
}

}  // namespace
}  // namespace strand::sdk
