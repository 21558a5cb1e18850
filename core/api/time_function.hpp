#pragma once
// A scalar function of time with its first two derivatives: desired paths θ0(t), load
// histories, prescribed motions.
namespace strand {

struct TimeValue {
  double value = 0.0;  ///< f(t)
  double rate = 0.0;   ///< f'(t)
  double accel = 0.0;  ///< f''(t)
};

class TimeFunction {
 public:
  virtual ~TimeFunction() = default;
  virtual TimeValue evaluate(double t) const = 0;
};

}  // namespace strand
