#pragma once
// Simple load histories: constant, linear ramp, harmonic, and a rectangular/triangular pulse.
#include "core/api/time_function.hpp"

namespace strand::loads {

class Constant final : public TimeFunction {
 public:
  explicit Constant(double value) : value_(value) {}
  TimeValue evaluate(double) const override { return {value_, 0.0, 0.0}; }

 private:
  double value_;
};

/// 0 before t0, rising linearly to 1 at t1, 1 after.
class LinearRamp final : public TimeFunction {
 public:
  LinearRamp(double t0, double t1) : t0_(t0), t1_(t1) {}
  TimeValue evaluate(double t) const override;

 private:
  double t0_, t1_;
};

/// amplitude · sin(2π frequency t + phase).
class Harmonic final : public TimeFunction {
 public:
  Harmonic(double amplitude, double frequency, double phase)
      : amplitude_(amplitude), frequency_(frequency), phase_(phase) {}
  TimeValue evaluate(double t) const override;

 private:
  double amplitude_, frequency_, phase_;
};

/// The "hat" pulse of the flying-beam benchmark: rises linearly from 0 at t=0 to `peak` at
/// t_peak, falls to 0 at t_end, zero after.
class HatPulse final : public TimeFunction {
 public:
  HatPulse(double peak, double t_peak, double t_end) : peak_(peak), t_peak_(t_peak), t_end_(t_end) {}
  TimeValue evaluate(double t) const override;

 private:
  double peak_, t_peak_, t_end_;
};

}  // namespace strand::loads
