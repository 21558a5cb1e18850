// Unit tests of the loads plugin's kernel: the nodal force (value · history, no sensed DOFs,
// so no tangent) and the load histories against their closed forms and central differences.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "controllers/loads/nodal_force.hpp"
#include "controllers/loads/time_functions.hpp"

namespace strand::loads {
namespace {

double force_at(const NodalForce& load, double t, double* signal = nullptr) {
  double f[1] = {NAN};
  load.evaluate({t, {}, {}, f, {}, {}, signal ? std::span<double>(signal, 1) : std::span<double>()});
  return f[0];
}

TEST(NodalForce, ConstantWithoutAHistory) {
  const NodalForce load(4, -2.5, nullptr);
  EXPECT_EQ(load.coupling().acts_on, std::vector<DofId>{4});
  EXPECT_TRUE(load.coupling().senses.empty());  // ∂F/∂d and ∂F/∂v are 1 × 0: nothing in the Newton matrix
  EXPECT_EQ(load.signal_names(), std::vector<std::string>{"F"});
  double signal = NAN;
  for (double t : {-1.0, 0.0, 3.7}) {
    EXPECT_EQ(force_at(load, t, &signal), -2.5);
    EXPECT_EQ(signal, -2.5);
  }
}

TEST(NodalForce, ValueTimesItsHistory) {
  const NodalForce load(0, 3.0, std::make_unique<LinearRamp>(1.0, 3.0));
  EXPECT_EQ(force_at(load, 0.5), 0.0);
  EXPECT_EQ(force_at(load, 2.0), 1.5);
  EXPECT_EQ(force_at(load, 5.0), 3.0);
}

TEST(LoadHistories, ClosedForms) {
  const LinearRamp ramp(1.0, 3.0);
  EXPECT_EQ(ramp.evaluate(1.5).value, 0.25);
  EXPECT_EQ(ramp.evaluate(1.5).rate, 0.5);
  EXPECT_EQ(ramp.evaluate(0.0).rate, 0.0);
  EXPECT_EQ(ramp.evaluate(4.0).rate, 0.0);

  const HatPulse hat(2.0, 1.0, 3.0);
  EXPECT_EQ(hat.evaluate(0.5).value, 1.0);
  EXPECT_EQ(hat.evaluate(1.0).value, 2.0);
  EXPECT_EQ(hat.evaluate(2.0).value, 1.0);
  EXPECT_EQ(hat.evaluate(2.0).rate, -1.0);
  EXPECT_EQ(hat.evaluate(3.5).value, 0.0);
  EXPECT_EQ(hat.evaluate(-0.5).value, 0.0);

  const Harmonic wave(1.5, 0.25, 0.3);  // ω = π/2
  EXPECT_NEAR(wave.evaluate(1.0).value, 1.5 * std::sin(std::numbers::pi / 2 + 0.3), 1e-15);
  EXPECT_EQ(Constant(7.0).evaluate(9.0).value, 7.0);
  EXPECT_EQ(Constant(7.0).evaluate(9.0).rate, 0.0);
}

TEST(LoadHistories, HarmonicDerivativesMatchCentralDifferences) {
  const Harmonic wave(1.5, 0.8, -1.1);
  const double h = 1e-5;
  for (double t = 0.0; t < 3.0; t += 0.17) {
    const TimeValue x = wave.evaluate(t);
    EXPECT_NEAR(x.rate, (wave.evaluate(t + h).value - wave.evaluate(t - h).value) / (2 * h), 1e-8) << t;
    EXPECT_NEAR(x.accel, (wave.evaluate(t + h).rate - wave.evaluate(t - h).rate) / (2 * h), 1e-7) << t;
  }
}

}  // namespace
}  // namespace strand::loads
