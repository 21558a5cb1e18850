// The static solver on scenarios (moved from tests/validation/test_beam_static.cpp): a
// failed load step leaves the state unchanged, the natural-monotonicity line search takes
// the whole tip load in one step, and a linear spring chain is solved by one update.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/assembly/system.hpp"
#include "core/run/run_driver.hpp"
#include "test_support.hpp"

namespace strand {
namespace {

const std::string kTipLoad = STRAND_SOURCE_DIR "/apps/scenarios/beam/tip_load.yaml";

Scenario load(const std::string& file, const std::vector<std::string>& overrides) {
  ScenarioDocument doc = ScenarioDocument::load_file(file);
  for (const auto& o : overrides) doc.apply_override(o);
  return build_scenario(std::move(doc), test::builtin_registry());
}

/// A run's report and its probes' rows.
struct Recorded {
  std::shared_ptr<const Scenario> scenario;  // report.checks point to its check specs
  RunReport report;
  std::vector<std::string> names;  // probe names, column k + 1
  std::vector<std::vector<double>> rows;

  /// Probe value at the recorded time t (a load level).
  double at(double t, const std::string& probe) const {
    std::size_t column = 0;
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == probe) column = k + 1;
    if (column == 0) ADD_FAILURE() << "no probe " << probe;
    for (const auto& row : rows)
      if (std::abs(row[0] - t) < 1e-9) return row[column];
    ADD_FAILURE() << "no record at t = " << t;
    return std::nan("");
  }
};

Recorded run(const std::string& file, const std::vector<std::string>& overrides) {
  auto scenario = std::make_shared<Scenario>(load(file, overrides));
  System system(scenario->model, scenario->run.solver);
  Recorded out;
  out.scenario = scenario;
  for (const auto& p : scenario->output.probes) out.names.push_back(p.name);
  out.report = run_time_loop(*scenario, system, [&](const std::vector<double>& row) { out.rows.push_back(row); });
  EXPECT_TRUE(out.report.completed) << file << ": " << out.report.message;
  return out;
}

TEST(StaticSolverScenario, FailedStepLeavesTheStateUnchanged) {
  // k = 10 at once without line search takes more than 3 iterations: the step fails.
  Scenario scenario = load(kTipLoad, {"integrator.max_iterations=3"});
  System system(scenario.model, scenario.run.solver);
  State state = system.initial_state();
  ASSERT_TRUE(scenario.integrator->start(system, state).converged);
  const StepReport report = scenario.integrator->step(system, state, 1.0);
  EXPECT_FALSE(report.converged);
  EXPECT_NE(report.message.find("did not converge in 3 iterations"), std::string::npos) << report.message;
  EXPECT_EQ(state.t, 0.0);
  EXPECT_EQ(state.d.norm(), 0.0);
}

TEST(StaticSolverScenario, LineSearchCanTakeTheWholeTipLoadInOneStep) {
  // EA L²/EI = 1e4, the single load step k = 0 → 10: without line search the driver has to
  // cut it (4 steps); with the natural-monotonicity line search Newton takes it whole
  // (measured: 20 iterations). Not a general gain: at 1e6 the same line search needs 20
  // steps where plain Newton needs 4, and it slows the roll-up (docs/validation/beam_static.md).
  const std::vector<std::string> base = {"run.dt=1", "model.element_sets.beam.A=1e4", "checks=[]"};
  std::vector<std::string> with_search = base;
  with_search.push_back("integrator.line_search=true");
  const Recorded plain = run(kTipLoad, base);
  const Recorded searched = run(kTipLoad, with_search);
  EXPECT_GT(plain.report.cuts.size(), 0u);
  EXPECT_EQ(searched.report.cuts.size(), 0u);
  EXPECT_EQ(searched.report.steps, 1);
  EXPECT_GT(searched.report.line_search_cuts, 0);
  EXPECT_NEAR(searched.at(1.0, "tip_ux"), plain.at(1.0, "tip_ux"), 1e-10);
  EXPECT_NEAR(searched.at(1.0, "tip_uy"), plain.at(1.0, "tip_uy"), 1e-10);
}

TEST(StaticSolverScenario, LinearSpringChainInOneUpdate) {
  // The spring-chain demo solved statically: tip deflection N F / k = 0.04 exactly; a linear
  // problem is solved by the first update.
  const Recorded r = run(STRAND_SOURCE_DIR "/apps/scenarios/demo/spring_chain.yaml",
                         {"integrator={type: static}", "run.dt=5.0", "checks=[]"});
  EXPECT_NEAR(r.at(5.0, "tip"), 0.04, 1e-15);
  EXPECT_EQ(r.report.newton_iterations, 1);
}

}  // namespace
}  // namespace strand
