#pragma once
// Quintic rest-to-rest desired path θ0(t) of the slewing note (Eischen, Silverberg & Wang,
// Eqs. 5–9): a fifth-degree polynomial whose value, rate and acceleration are prescribed at
// both ends of the manoeuvre, held constant after it.
#include <array>

#include "core/api/time_function.hpp"

namespace strand::paths {

/// θ0(t) from θs at t_start to θe at t_end, at rest (θ0' = θ0'' = 0) at both ends:
///   t < t_start            : θs, rate 0, accel 0
///   t_start ≤ t ≤ t_end    : Σ a_k τ^k, k = 0…5, τ = t − t_start           (Eq. 5)
///   t > t_end              : θe, rate 0, accel 0                            (Eq. 9)
/// Value, rate and acceleration are continuous everywhere.
class RestToRestQuintic final : public TimeFunction {
 public:
  using Coefficients = std::array<double, 6>;  ///< a0 … a5

  /// Throws strand::Error unless t_start < t_end (both finite) and both angles are finite.
  RestToRestQuintic(double theta_start, double theta_end, double t_end, double t_start = 0.0);

  TimeValue evaluate(double t) const override;

  /// a0 … a5 of Eq. 5 in τ = t − t_start (for t_start = 0 these are Eq. 5 literally; for
  /// π/2 in T = 5 they are Eq. 8).
  const Coefficients& coefficients() const { return coefficients_; }

  /// The quintic with the given value, rate and acceleration at τ = 0 (start) and at
  /// τ = duration (end), Eqs. 6–7 generalized. Solves the 6×6 end-condition system in the
  /// normalized time s = τ/duration (well conditioned for any duration) and rescales.
  /// Throws strand::Error unless duration > 0.
  static Coefficients solve_coefficients(const TimeValue& start, const TimeValue& end,
                                         double duration);

  double theta_start() const { return theta_start_; }
  double theta_end() const { return theta_end_; }
  double t_start() const { return t_start_; }
  double t_end() const { return t_end_; }

 private:
  double theta_start_;
  double theta_end_;
  double t_start_;
  double t_end_;
  Coefficients coefficients_;
};

}  // namespace strand::paths
