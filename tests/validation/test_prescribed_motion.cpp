// Prescribed motion by elimination: a two-node bar (svq_beam2d, consistent mass) whose root is
// driven axially, u_p(t) = A sin Ωt, with the tip free to move axially. With M = ρAL/6 [2 1; 1 2]
// and K = EA/L [1 −1; −1 1], the free tip obeys
//   (ρAL/3) x″ + (EA/L) x = (EA/L) u_p − (ρAL/6) a_p = A [EA/L + (ρAL/6) Ω²] sin Ωt,
// so from rest x(t) = F0/(k − mΩ²) (sin Ωt − (Ω/ω) sin ωt), ω² = k/m. Both the stiffness
// coupling to the prescribed DOF and its inertia coupling −M_fp a_p are exercised.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/run/run_driver.hpp"
#include "test_support.hpp"

namespace strand {
namespace {

constexpr double kL = 2.0, kE = 100.0, kA = 1.0, kRho = 1.0, kAmp = 1e-3, kHz = 1.0;

const std::string kBar = R"(
model:
  element_sets:
    - {name: bar, type: svq_beam2d, line: {from: [0, 0], to: [2, 0], elements: 1}, E: 100, G: 100, A: 1, I: 0.1, rho: 1}
constraints:
  - {type: fixed, node: bar.start, dofs: [uy, rz]}
  - {type: fixed, node: bar.end, dofs: [uy, rz]}
  - {type: prescribed, node: bar.start, dof: ux, motion: {type: harmonic, amplitude: 0.001, frequency: 1.0}}
integrator: {type: newmark, tolerance: 1.0e-12}
run: {t_end: 10, dt: 0.01}
output:
  probes:
    - {name: tip, node: bar.end, dof: ux}
    - {name: root, node: bar.start, dof: ux}
    - {name: root_v, node: bar.start, dof: ux, quantity: velocity}
)";

double exact_tip(double t) {
  const double m = kRho * kA * kL / 3.0, k = kE * kA / kL, big_omega = 2.0 * std::numbers::pi * kHz;
  const double omega = std::sqrt(k / m);
  const double f0 = kAmp * (k + kRho * kA * kL / 6.0 * big_omega * big_omega);
  return f0 / (k - m * big_omega * big_omega) * (std::sin(big_omega * t) - big_omega / omega * std::sin(omega * t));
}

double max_error(double dt) {
  Scenario sc = test::scenario_from_text(kBar, {"run.dt=" + std::to_string(dt)});
  System system(sc.model, sc.run.solver);
  EXPECT_EQ(system.size(), 1);  // only the tip's ux is free
  double worst = 0.0;
  const RunReport r = run_time_loop(sc, system, [&](const std::vector<double>& row) {
    worst = std::max(worst, std::abs(row[1] - exact_tip(row[0])));
    // The probes of the prescribed DOF read the prescribed motion and its rate.
    EXPECT_NEAR(row[2], kAmp * std::sin(2.0 * std::numbers::pi * kHz * row[0]), 1e-15);
    EXPECT_NEAR(row[3], kAmp * 2.0 * std::numbers::pi * kHz * std::cos(2.0 * std::numbers::pi * kHz * row[0]), 1e-15);
  });
  EXPECT_TRUE(r.completed) << r.message;
  return worst;
}

TEST(PrescribedMotion, DrivenBarMatchesTheExactResponseAtSecondOrder) {
  const double e1 = max_error(0.02), e2 = max_error(0.01), e3 = max_error(0.005);
  EXPECT_LT(e3, 5e-5);  // the response is about 3 A = 3e-3; the phase error of Δt = 0.005 over 10 s stays below 2 %
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.1) << e1 << " " << e2;
  EXPECT_NEAR(std::log2(e2 / e3), 2.0, 0.1) << e2 << " " << e3;
}

TEST(PrescribedMotion, WithoutTheInertiaCouplingTheAnswerWouldDiffer) {
  // At Ω = 2π rad/s the inertia term (ρAL/6) Ω² A is 26 % of the stiffness term EA/L·A: the
  // run must resolve it (its error far below the response that term alone causes).
  const double m = kRho * kA * kL / 3.0, k = kE * kA / kL, w = 2.0 * std::numbers::pi * kHz;
  const double inertia_part = kAmp * kRho * kA * kL / 6.0 * w * w / std::abs(k - m * w * w);
  EXPECT_LT(max_error(0.005), 0.05 * inertia_part);
}

TEST(PrescribedMotion, TwoMotionsOnOneDofAreRefused) {
  std::string yaml = kBar;
  yaml.replace(yaml.find("integrator:"), 0,
               "  - {type: prescribed, node: bar.start, dof: ux, motion: {type: constant, value: 0}}\n");
  EXPECT_NE(test::scenario_error(yaml).find("has two prescribed motions"), std::string::npos) << test::scenario_error(yaml);
}

}  // namespace
}  // namespace strand
