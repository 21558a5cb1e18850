#include "exponential_rise.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>

namespace example {

ExponentialRise::ExponentialRise(double tau) : tau_(tau) {
  if (!(tau > 0.0 && std::isfinite(tau))) throw std::invalid_argument("exponential_rise: tau must be finite and > 0");
}

strand::TimeValue ExponentialRise::evaluate(double t) const {
  if (t < 0.0) return {};
  const double decay = std::exp(-t / tau_);
  // 1 − e^(−t/τ) as −expm1(−t/τ): exact to the last bit for t ≪ τ, where 1 − decay cancels.
  return {-std::expm1(-t / tau_), decay / tau_, -decay / (tau_ * tau_)};
}

strand::FunctionType exponential_rise_type() {
  strand::FunctionType type;
  type.name = "exponential_rise";
  type.doc = "f(t) = 1 − exp(−t/tau) from t = 0 (0 before): a load switched on through a first-order lag";
  type.schema.real("tau", "time constant (f reaches 1 − 1/e at t = tau)").positive();
  type.make = [](const strand::Params& p, strand::BuildContext&) -> std::unique_ptr<strand::TimeFunction> {
    return std::make_unique<ExponentialRise>(p.real("tau"));
  };
  return type;
}

}  // namespace example
