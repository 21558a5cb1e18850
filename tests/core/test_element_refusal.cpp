// An element may refuse a state it cannot evaluate (core/api/element.hpp, Refusal): the Newton
// loop treats it as a state of infinite residual, so the time loop cuts the step; the forces
// never carry a NaN, and the run that cannot go on stops naming the element and its reason.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "core/api/element.hpp"
#include "core/assembly/system.hpp"
#include "core/plugin/registry.hpp"
#include "core/run/run_driver.hpp"
#include "core/scenario/scenario_document.hpp"
#include "test_support.hpp"

namespace strand {
namespace {

constexpr const char* kReason = "the spring is stretched beyond its limit";

// A linear spring along x between two nodes (ux) that refuses a stretch beyond `limit`.
class LimitedSpring final : public Element {
 public:
  LimitedSpring(double k, double limit) : k_(k), limit_(limit) {}
  void mass(std::span<double> m) const override { std::fill(m.begin(), m.end(), 0.0); }
  void evaluate(const ElementEvaluation& e) const override {
    const double stretch = e.d[1] - e.d[0];
    if (std::abs(stretch) > limit_) {
      e.refuse(kReason);
      return;
    }
    e.p[0] = -k_ * stretch;
    e.p[1] = k_ * stretch;
    if (!e.k.empty()) {
      e.k[0] = k_, e.k[1] = -k_, e.k[2] = -k_, e.k[3] = k_;
    }
  }

 private:
  double k_, limit_;
};

Registry registry_with_limited_spring() {
  Registry registry = test::builtin_registry();
  ElementType type;
  type.name = "limited_spring";
  type.doc = "linear spring along x that refuses a stretch beyond `limit`";
  type.schema.real("k", "stiffness").positive();
  type.schema.real("limit", "largest |stretch| it evaluates").positive();
  type.nodes_per_element = 2;
  type.node_dofs = {"ux"};
  type.make = [](const Params& p, std::span<const Eigen::Vector2d>) -> std::unique_ptr<Element> {
    return std::make_unique<LimitedSpring>(p.real("k"), p.real("limit"));
  };
  Registrar registrar(TypeOrigin{"", "test", "0"}, nullptr);
  registrar.add(std::move(type));
  registrar.commit(registry);
  return registry;
}

// A static load F(t) = t on a spring k = 1 of limit 2.5: equilibria d = t up to t = 2.5,
// none the element evaluates after.
const char* kScenario = R"(
format_version: 1
model:
  nodes: [{name: a, x: 0}, {name: b, x: 1}]
  element_sets:
    - {name: spring, type: limited_spring, k: 1, limit: 2.5, connectivity: [[a, b]]}
constraints:
  - {type: fixed, node: a}
loads:
  - {type: nodal_force, node: b, dof: ux, value: 10.0, history: {type: linear_ramp, t1: 10}}
integrator: {type: static}
run: {t_end: 4, dt: 1}
output:
  probes: [{name: d, node: b, dof: ux}]
)";

TEST(ElementRefusal, TheEquationsReportWhichElementRefusedAndWhy) {
  Registry registry = registry_with_limited_spring();
  Scenario scenario = build_scenario(ScenarioDocument::load_string(kScenario, "test.yaml"), registry);
  System system(scenario.model, "auto");
  Vector d = Vector::Constant(1, 3.0), v = Vector::Zero(1), force;
  system.evaluate(1.0, d, v, force);
  EXPECT_EQ(system.refusal(), std::string("element 0 of element set 'spring' (type 'limited_spring') cannot evaluate "
                                          "the state: ") + kReason);
  d[0] = 2.0;
  system.evaluate(1.0, d, v, force);
  EXPECT_TRUE(system.refusal().empty()) << system.refusal();
  EXPECT_DOUBLE_EQ(force[0], 1.0 - 2.0);  // F − P
}

TEST(ElementRefusal, TheStepIsCutAndTheRunStopsNamingTheElement) {
  Registry registry = registry_with_limited_spring();
  Scenario scenario = build_scenario(ScenarioDocument::load_string(kScenario, "test.yaml"), registry);
  System system(scenario.model, "auto");
  std::vector<std::vector<double>> rows;
  const RunReport report = run_time_loop(scenario, system, [&](const std::vector<double>& row) { rows.push_back(row); });
  EXPECT_FALSE(report.completed);
  EXPECT_NE(report.message.find(kReason), std::string::npos) << report.message;
  EXPECT_NE(report.message.find("element set 'spring'"), std::string::npos) << report.message;
  // The steps to t = 2 went at Δt = 1; the refused step to t = 3 was cut (more than once) and
  // the run got within the smallest step of the last state the spring evaluates.
  ASSERT_FALSE(report.cuts.empty());
  EXPECT_DOUBLE_EQ(report.cuts.front().t, 2.0);
  EXPECT_NE(report.cuts.front().reason.find(kReason), std::string::npos) << report.cuts.front().reason;
  EXPECT_GT(report.t_reached, 2.4);
  EXPECT_LE(report.t_reached, 2.5);
  for (const auto& row : rows)
    for (double x : row) EXPECT_TRUE(std::isfinite(x));
  EXPECT_NEAR(rows.back()[1], rows.back()[0], 1e-9);  // d = t at every recorded equilibrium
}

}  // namespace
}  // namespace strand
