#pragma once
// A load history that rises smoothly from 0 toward 1 with time constant τ:
//
//   f(t) = 1 − e^(−t/τ),   f′(t) = e^(−t/τ)/τ,   f″(t) = −e^(−t/τ)/τ²   for t ≥ 0,
//
// and f = f′ = f″ = 0 before t = 0 (the rate jumps from 0 to 1/τ there, like a load switched
// on through a first-order lag).
#include "core/api/time_function.hpp"
#include "core/plugin/registry.hpp"

namespace example {

class ExponentialRise final : public strand::TimeFunction {
 public:
  /// Throws std::invalid_argument unless tau is finite and > 0.
  explicit ExponentialRise(double tau);
  strand::TimeValue evaluate(double t) const override;

 private:
  double tau_;
};

/// The `exponential_rise` function type: name, parameter schema and factory.
strand::FunctionType exponential_rise_type();

}  // namespace example
