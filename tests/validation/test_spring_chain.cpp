// The demo scenario (apps/scenarios/demo/spring_chain.yaml) against its closed-form modal
// solution: a fixed–free chain of N equal springs k and masses m under a step tip force F has
// ω_j = 2√(k/m) sin((2j−1)π / (2(2N+1))) and modes φ_j(n) = sin(n (2j−1)π/(2N+1)), so
// x_N(t) = Σ_j φ_j(N)² F / (m ω_j² ‖φ_j‖²) (1 − cos ω_j t).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/run/run_driver.hpp"
#include "test_support.hpp"

namespace strand {
namespace {

constexpr int kMasses = 4;
constexpr double kK = 100.0, kM = 1.0, kF = 1.0;

double exact_tip(double t) {
  double x = 0.0;
  for (int j = 1; j <= kMasses; ++j) {
    const double theta = (2 * j - 1) * std::numbers::pi / (2 * kMasses + 1);
    const double omega = 2.0 * std::sqrt(kK / kM) * std::sin(theta / 2.0);
    double norm2 = 0.0;
    for (int n = 1; n <= kMasses; ++n) norm2 += std::pow(std::sin(n * theta), 2);
    const double phi_tip = std::sin(kMasses * theta);
    x += phi_tip * phi_tip * kF / (kM * omega * omega * norm2) * (1.0 - std::cos(omega * t));
  }
  return x;
}

// Largest |x_tip − exact| over the run at time step dt.
double max_tip_error(double dt) {
  ScenarioDocument doc = ScenarioDocument::load_file(STRAND_SOURCE_DIR "/apps/scenarios/demo/spring_chain.yaml");
  doc.apply_override("run.dt=" + std::to_string(dt));
  Scenario scenario = build_scenario(std::move(doc), test::builtin_registry());
  System system(scenario.model, scenario.run.solver);
  double worst = 0.0;
  int rows = 0;
  const RunReport r = run_time_loop(scenario, system, [&](const std::vector<double>& row) {
    worst = std::max(worst, std::abs(row[1] - exact_tip(row[0])));  // column 1: the tip probe
    ++rows;
  });
  EXPECT_TRUE(r.completed) << r.message;
  EXPECT_EQ(rows, static_cast<int>(std::lround(5.0 / dt)) + 1);
  return worst;
}

TEST(SpringChainDemo, StaticLimitMatchesFlexibility) {
  // The mean of the exact response is the static deflection N F / k.
  double static_part = 0.0;
  for (int j = 1; j <= kMasses; ++j) {
    const double theta = (2 * j - 1) * std::numbers::pi / (2 * kMasses + 1);
    const double omega = 2.0 * std::sqrt(kK / kM) * std::sin(theta / 2.0);
    double norm2 = 0.0;
    for (int n = 1; n <= kMasses; ++n) norm2 += std::pow(std::sin(n * theta), 2);
    static_part += std::pow(std::sin(kMasses * theta), 2) * kF / (kM * omega * omega * norm2);
  }
  EXPECT_NEAR(static_part, kMasses * kF / kK, 1e-14);
}

TEST(SpringChainDemo, ScenarioCheckValueIsTheExactPeak) {
  // The demo file's `checks:` entry carries the exact peak; recompute it from the closed form.
  Scenario scenario = build_scenario(
      ScenarioDocument::load_file(STRAND_SOURCE_DIR "/apps/scenarios/demo/spring_chain.yaml"), test::builtin_registry());
  ASSERT_EQ(scenario.checks.size(), 1u);
  double peak = 0.0;
  for (int i = 0; i <= 500000; ++i) peak = std::max(peak, exact_tip(i * 1e-5));
  EXPECT_NEAR(scenario.checks[0].expected, peak, 1e-7);
}

TEST(SpringChainDemo, MatchesModalSolutionWithSecondOrderConvergence) {
  const double e1 = max_tip_error(0.02);
  const double e2 = max_tip_error(0.01);
  const double e3 = max_tip_error(0.005);
  // Peak tip displacement is about 2 N F / k = 0.08; at dt = 0.005 the error is far below.
  EXPECT_LT(e3, 2e-4);
  const double rate1 = std::log2(e1 / e2), rate2 = std::log2(e2 / e3);
  EXPECT_NEAR(rate1, 2.0, 0.15) << e1 << " " << e2;
  EXPECT_NEAR(rate2, 2.0, 0.15) << e2 << " " << e3;
}

}  // namespace
}  // namespace strand
