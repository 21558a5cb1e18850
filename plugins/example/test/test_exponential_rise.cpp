// The exponential-rise load history: the closed form, its derivatives against central
// differences of the value, zero before t = 0, and its schema.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "exponential_rise.hpp"
#include "sdk/gtest.hpp"

namespace {

TEST(ExponentialRise, IsTheClosedForm) {
  const example::ExponentialRise rise(0.5);
  // t = τ ln 2: f = 1/2, f′ = 1/(2τ) = 1, f″ = −1/(2τ²) = −2.
  const strand::TimeValue half = rise.evaluate(0.5 * std::log(2.0));
  EXPECT_NEAR(half.value, 0.5, 1e-15);
  EXPECT_NEAR(half.rate, 1.0, 1e-15);
  EXPECT_NEAR(half.accel, -2.0, 1e-14);
  EXPECT_EQ(rise.evaluate(0.0).value, 0.0);
  EXPECT_EQ(rise.evaluate(0.0).rate, 2.0);  // the rate jumps to 1/τ at t = 0
  // No cancellation for t ≪ τ: 1 − e^(−x) = x − x²/2 + ... with x = 2e-12, to a few ulps.
  EXPECT_NEAR(rise.evaluate(1e-12).value, 2e-12 - 2e-24, 1e-26);
  EXPECT_EQ(rise.evaluate(40.0).value, 1.0);
}

TEST(ExponentialRise, IsZeroBeforeTheStart) {
  const example::ExponentialRise rise(2.0);
  for (double t : {-1e-12, -1.0, -1e6}) {
    const strand::TimeValue before = rise.evaluate(t);
    EXPECT_EQ(before.value, 0.0);
    EXPECT_EQ(before.rate, 0.0);
    EXPECT_EQ(before.accel, 0.0);
  }
}

TEST(ExponentialRise, DerivativesMatchCentralDifferences) {
  const double tau = 0.7, h = 1e-4;
  const example::ExponentialRise rise(tau);
  for (double t = 0.05; t < 5.0; t += 0.25) {
    const strand::TimeValue exact = rise.evaluate(t);
    const double rate_fd = (rise.evaluate(t + h).value - rise.evaluate(t - h).value) / (2 * h);
    const double accel_fd = (rise.evaluate(t + h).rate - rise.evaluate(t - h).rate) / (2 * h);
    // Second-order differences: errors ~ h²/6 · e^(−t/τ)/τ³ (rate) and h²/6 · e^(−t/τ)/τ⁴ (accel).
    EXPECT_NEAR(rate_fd, exact.rate, 1e-8) << "t = " << t;
    EXPECT_NEAR(accel_fd, exact.accel, 1e-7) << "t = " << t;
  }
}

TEST(ExponentialRise, RefusesANonPositiveTimeConstant) {
  EXPECT_THROW(example::ExponentialRise{0.0}, std::invalid_argument);
  EXPECT_THROW(example::ExponentialRise{-1.0}, std::invalid_argument);
  EXPECT_THROW(example::ExponentialRise{INFINITY}, std::invalid_argument);
}

TEST(ExponentialRise, SchemaRoundTrip) {
  EXPECT_CHECK_PASSES(strand::sdk::check_schema_round_trip(example::exponential_rise_type().schema, "{tau: 0.5}"));
}

}  // namespace
