// Scenario-level input errors: unknown types, nodes, DOFs, signals, sections; each names the
// file, line and key.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace strand {
namespace {

// A valid two-mass scenario; tests break one line of it at a time.
const std::string kBase = R"(format_version: 1
model:
  nodes:
    - {name: a, x: 0}
    - {name: b, x: 1}
  element_sets:
    - name: springs
      type: linear_spring
      k: 10
      connectivity: [[a, b]]
    - name: masses
      type: point_mass
      m: 2
      connectivity: [[b]]
constraints:
  - {type: fixed, node: a}
loads:
  - {type: nodal_force, name: push, node: b, dof: ux, value: 1}
integrator: {type: newmark}
run: {t_end: 1, dt: 0.1}
output:
  probes:
    - {name: x, node: b, dof: ux}
    - {signal: push.F}
)";

std::string replaced(const std::string& from, const std::string& to) {
  std::string s = kBase;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(ScenarioErrors, BaseScenarioIsValid) {
  EXPECT_EQ(test::scenario_error(kBase), "");
  Scenario s = test::scenario_from_text(kBase);
  EXPECT_EQ(s.model.nodes.size(), 2u);
  EXPECT_EQ(s.output.probes.size(), 2u);
  EXPECT_EQ(s.output.probes[1].name, "F");
}

TEST(ScenarioErrors, UnknownElementTypeListsKnownTypes) {
  const std::string msg = test::scenario_error(replaced("type: linear_spring", "type: linear_sprung"));
  EXPECT_NE(msg.find("test.yaml:8:13 model.element_sets[0].type: unknown element type 'linear_sprung'; known: "),
            std::string::npos) << msg;
  EXPECT_NE(msg.find("linear_spring"), std::string::npos) << msg;
  EXPECT_NE(msg.find("plugin directories searched"), std::string::npos) << msg;
}

TEST(ScenarioErrors, ElementParameterErrorsAreLocated) {
  EXPECT_EQ(test::scenario_error(replaced("k: 10", "k: -10")), "test.yaml:9:10 model.element_sets[0].k: must be > 0 (got -10)");
  EXPECT_EQ(test::scenario_error(replaced("k: 10", "kk: 10")),
            "test.yaml:9:7 model.element_sets[0].kk: unknown key 'kk'; expected one of: name, type, line, geometry, connectivity, k");
}

TEST(ScenarioErrors, UnknownNodeInConnectivity) {
  const std::string msg = test::scenario_error(replaced("[[a, b]]", "[[a, c]]"));
  EXPECT_EQ(msg, "test.yaml:10:26 model.element_sets[0].connectivity[0][1]: unknown node 'c'; known nodes: a, b");
}

TEST(ScenarioErrors, UnknownNodeAndDofInLoads) {
  EXPECT_EQ(test::scenario_error(replaced("node: b, dof: ux, value", "node: q, dof: ux, value")),
            "test.yaml:18:43 loads[0].node: unknown node 'q'; known nodes: a, b");
  EXPECT_EQ(test::scenario_error(replaced("dof: ux, value", "dof: rz, value")),
            "test.yaml:18:43 loads[0].node: node 'b' has no DOF 'rz'; its DOFs: ux, uy");
}

TEST(ScenarioErrors, UnknownSignalListsTheKnownOnes) {
  EXPECT_EQ(test::scenario_error(replaced("signal: push.F", "signal: push.G")),
            "test.yaml:24:16 output.probes[1].signal: unknown signal 'push.G'; known: push.F");
}

TEST(ScenarioErrors, DuplicateNamesAreRefused) {
  EXPECT_EQ(test::scenario_error(replaced("{name: b, x: 1}", "{name: a, x: 1}")),
            "test.yaml:5:14 model.nodes[1].name: duplicate node name 'a'");
  EXPECT_EQ(test::scenario_error(replaced("name: masses", "name: springs")),
            "test.yaml:11:13 model.element_sets[1].name: duplicate element set name 'springs'");
  EXPECT_EQ(test::scenario_error(replaced("{signal: push.F}", "{name: x, signal: push.F}")),
            "test.yaml:24:14 output.probes[1].name: duplicate probe name 'x'");
}

TEST(ScenarioErrors, RunSettingsAreChecked) {
  EXPECT_EQ(test::scenario_error(replaced("dt: 0.1", "dt: 0")), "test.yaml:20:21 run.dt: must be > 0 (got 0)");
  EXPECT_EQ(test::scenario_error(replaced("dt: 0.1", "dt: 2")), "test.yaml:20:21 run.dt: must be <= t_end");
  EXPECT_EQ(test::scenario_error(replaced("run: {t_end: 1, dt: 0.1}", "")),
            "test.yaml:1:1 missing required section 'run'");
}

TEST(ScenarioErrors, UnknownTopLevelKey) {
  EXPECT_EQ(test::scenario_error("modle: {}\n" + kBase),
            "test.yaml:1:1 modle: unknown top-level key 'modle'; expected one of: format_version, plugins, model, "
            "initial_conditions, constraints, loads, controllers, integrator, run, output, checks, modal_checks, "
            "sweep, description");
}

TEST(ScenarioErrors, FormatVersionMustBeKnown) {
  EXPECT_EQ(test::scenario_error(replaced("format_version: 1", "format_version: 2")),
            "test.yaml:1:17 format_version: must be >= 1 and <= 1 (got 2)");
}

TEST(ScenarioErrors, SetOverridesGoThroughTheSameValidation) {
  EXPECT_EQ(test::scenario_error(kBase, {"model.element_sets.springs.k=-1"}),
            "--set model.element_sets.springs.k=-1 model.element_sets[0].k: must be > 0 (got -1)");
  EXPECT_EQ(test::scenario_error(kBase, {"integrator.beta=0.3"}), "");
  Scenario s = test::scenario_from_text(kBase, {"run.dt=0.05"});
  EXPECT_EQ(s.run.dt, 0.05);
}

TEST(ScenarioErrors, ElementSetWithNoElements) {
  EXPECT_EQ(test::scenario_error(replaced("connectivity: [[a, b]]", "connectivity: []")),
            "test.yaml:10:21 model.element_sets[0].connectivity: expected a non-empty list of node-name lists");
}

}  // namespace
}  // namespace strand
