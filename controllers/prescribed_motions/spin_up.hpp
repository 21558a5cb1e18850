#pragma once
// The spin-up maneuver of Simo & Vu-Quoc (1986, Part II) and Kane, Ryan & Banerjee (1987):
// a hub accelerated smoothly from rest to the rate ω in the time T, then spinning at ω.
//
//   t ≤ T:  ψ(t)   = (ω/T) [t²/2 + (T/2π)² (cos(2πt/T) − 1)]
//           ψ'(t)  = (ω/T) [t − (T/2π) sin(2πt/T)]
//           ψ''(t) = (ω/T) [1 − cos(2πt/T)]
//   t > T:  ψ(t)   = ω (t − T/2),  ψ' = ω,  ψ'' = 0
//
// Value, rate and acceleration are continuous (ψ'' = 0 at t = 0 and t = T). With ω = 6 rad/s
// and T = 15 s: ψ = (6/15)[t²/2 + (15/2π)² (cos(2πt/15) − 1)], then 6t − 45.
#include "core/api/time_function.hpp"

namespace strand::prescribed_motions {

class SpinUp final : public TimeFunction {
 public:
  /// Throws strand::Error unless omega is finite and t_spin positive and finite.
  SpinUp(double omega, double t_spin);
  TimeValue evaluate(double t) const override;

 private:
  double omega_;   // ω, the final rate
  double t_spin_;  // T, the spin-up time
};

}  // namespace strand::prescribed_motions
