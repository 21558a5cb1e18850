#pragma once
// Cycloidal rest-to-rest desired path: θ0 = θs + Δ (s − sin(2π s)/(2π)), s = (t − t_start)/D.
// Value, rate and acceleration are continuous (the acceleration is zero at both ends; the
// jerk jumps there).
#include "core/api/time_function.hpp"

namespace strand::paths {

/// θ0(t) from θs at t_start to θe at t_end, Δ = θe − θs, D = t_end − t_start:
///   t < t_start            : θs, rate 0, accel 0
///   t_start ≤ t ≤ t_end    : θs + Δ (s − sin(2πs)/(2π)),   s = (t − t_start)/D
///                            rate  = Δ/D (1 − cos 2πs)
///                            accel = 2π Δ/D² sin 2πs
///   t > t_end              : θe, rate 0, accel 0
class RestToRestCycloidal final : public TimeFunction {
 public:
  /// Throws strand::Error unless t_start < t_end (both finite) and both angles are finite.
  RestToRestCycloidal(double theta_start, double theta_end, double t_end, double t_start = 0.0);

  TimeValue evaluate(double t) const override;

  double theta_start() const { return theta_start_; }
  double theta_end() const { return theta_end_; }
  double t_start() const { return t_start_; }
  double t_end() const { return t_end_; }

 private:
  double theta_start_;
  double theta_end_;
  double t_start_;
  double t_end_;
};

}  // namespace strand::paths
