// The nodal load: F = value · history(t) on its one DOF, no sensed DOFs (so no tangent), the
// published signal, and its schema.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "exponential_rise.hpp"
#include "nodal_load.hpp"
#include "sdk/gtest.hpp"

namespace {

constexpr strand::DofId kTip = 3;

example::NodalLoad make_load() { return example::NodalLoad(2.0, std::make_unique<example::ExponentialRise>(0.5), kTip); }

TEST(NodalLoad, ActsOnItsDofAndSensesNothing) {
  const example::NodalLoad load = make_load();
  EXPECT_EQ(load.coupling().acts_on, std::vector<strand::DofId>{kTip});
  EXPECT_TRUE(load.coupling().senses.empty());
  EXPECT_EQ(load.signal_names(), std::vector<std::string>{"F"});
}

TEST(NodalLoad, ForceIsValueTimesHistory) {
  const example::NodalLoad load = make_load();
  for (double t : {-1.0, 0.0, 0.3, 1.0, 40.0}) {
    double f[1] = {NAN}, signal[1] = {NAN};
    // 1 × 0 tangents: empty spans, nothing to write.
    load.evaluate({t, {}, {}, f, {}, {}, signal});
    const double expected = t < 0.0 ? 0.0 : 2.0 * (1.0 - std::exp(-t / 0.5));
    EXPECT_NEAR(f[0], expected, 1e-15) << "t = " << t;
    EXPECT_EQ(signal[0], f[0]);
    EXPECT_EQ(load.force(t), f[0]);
  }
}

TEST(NodalLoad, RefusesANullHistoryOrANonFiniteValue) {
  EXPECT_THROW(example::NodalLoad(1.0, nullptr, kTip), std::invalid_argument);
  EXPECT_THROW(example::NodalLoad(NAN, std::make_unique<example::ExponentialRise>(1.0), kTip), std::invalid_argument);
}

TEST(NodalLoad, SchemaRoundTrip) {
  // The nested history is checked against a built-in function type's schema.
  const auto options = strand::sdk::SchemaCheckOptions::for_controller(
      strand::sdk::schema_lookup(strand::sdk::builtin_registry()));
  EXPECT_CHECK_PASSES(strand::sdk::check_schema_round_trip(
      example::nodal_load_type().schema, "{node: tip, dof: ux, value: 2, history: {type: constant, value: 1}}", options));
}

}  // namespace
