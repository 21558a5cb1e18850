#pragma once
// Cubic rest-to-rest desired path: value and rate prescribed at both ends (the acceleration
// jumps at the ends), held constant after the manoeuvre.
#include <array>

#include "core/api/time_function.hpp"

namespace strand::paths {

/// θ0(t) from θs at t_start to θe at t_end, with zero rate at both ends:
///   t < t_start            : θs, rate 0, accel 0
///   t_start ≤ t ≤ t_end    : Σ a_k τ^k, k = 0…3, τ = t − t_start
///   t > t_end              : θe, rate 0, accel 0
/// Value and rate are continuous; the acceleration jumps at t_start (0 → 6Δ/D²) and at
/// t_end (−6Δ/D² → 0), D = t_end − t_start, Δ = θe − θs. At exactly t_start and t_end the
/// polynomial's acceleration is returned.
class RestToRestCubic final : public TimeFunction {
 public:
  using Coefficients = std::array<double, 4>;  ///< a0 … a3

  /// Throws strand::Error unless t_start < t_end (both finite) and both angles are finite.
  RestToRestCubic(double theta_start, double theta_end, double t_end, double t_start = 0.0);

  TimeValue evaluate(double t) const override;

  /// a0 … a3 in τ = t − t_start.
  const Coefficients& coefficients() const { return coefficients_; }

  /// The cubic with the given value and rate at τ = 0 and τ = duration (accelerations are
  /// ignored). Closed form of the 4×4 end-condition system. Throws strand::Error unless
  /// duration > 0.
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
