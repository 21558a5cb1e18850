#pragma once
// Error-controlled step sizes for the Newmark family (newmark, hht, generalized_alpha):
// run_time_loop (core/run/run_driver.cpp) uses them when the scenario has run.step_control.
//
// Local error estimate (Zienkiewicz & Xie 1991): the difference between the integrator's
// displacement and the third-order Taylor step with a linearly varying acceleration,
//
//   e = d_{n+1} − [d_n + Δt v_n + Δt² (a_n/3 + a_{n+1}/6)],
//
// which for Newmark's update d_{n+1} = d_n + Δt v_n + Δt²[(1/2 − β) a_n + β a_{n+1}] is
// e = (β − 1/6) Δt² (a_{n+1} − a_n) ≈ (β − 1/6) Δt³ d''': asymptotically the true local
// displacement error of Newmark's method, of order Δt³; for hht and generalized_alpha it is
// of the same order, within a constant factor (measured in tests/validation/test_step_control.cpp).
// It needs only the two states, not the integrator's β.
//
// Control: η = RMS over the equations of e_i / (atol + rtol·max(|d_n,i|, |d_{n+1},i|));
// accept the step when η ≤ 1, and take the next Δt = Δt · clamp(safety · η^(−1/3),
// max_shrink, max_growth) (local error ~ Δt³). A rejected step is redone from the state
// before with the smaller Δt: hht and generalized_alpha recognise that state (they keep the
// last two converged states) and restart from what they kept for it.
//
// In run_time_loop: after a converged step, η from the state before (a copy kept for the
// purpose) and after; if η > 1 and Δt > dt_min, the copy is restored, the rejection recorded
// like a cut (reason "local error η = ... > 1", RunReport::error_rejections), and the step
// retried with next_step_size(); else the step is accepted (accept_step, probes) and the
// next is next_step_size(), kept within [run.dt_min, run.dt]. Newton failures keep their
// halving; the doubling back after grow_after good steps is the error control's to do.
#include <algorithm>
#include <cmath>

#include "core/api/integrator.hpp"

namespace strand {

struct ErrorControlSettings {
  double relative_tolerance = 1e-4;
  double absolute_tolerance = 1e-8;
  double safety = 0.9;
  double max_growth = 2.0;   ///< the next Δt at most this times the last
  double max_shrink = 0.2;   ///< and at least this times it
};

/// η: the scaled RMS of the local error estimate between two states Δt apart; `work` is a
/// vector of the state's size (no allocation when it is sized already).
inline double scaled_local_error(const State& before, const State& after, double dt, const ErrorControlSettings& s,
                                 Vector& work) {
  // e = d_{n+1} − d_n − Δt v_n − Δt² (a_n/3 + a_{n+1}/6)
  work = after.d - before.d - dt * before.v - (dt * dt / 3.0) * before.a - (dt * dt / 6.0) * after.a;
  const int n = static_cast<int>(work.size());
  if (n == 0) return 0.0;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double scale = s.absolute_tolerance + s.relative_tolerance * std::max(std::abs(before.d[i]), std::abs(after.d[i]));
    const double x = work[i] / scale;
    sum += x * x;
  }
  return std::sqrt(sum / n);
}

/// The next step size after a step of Δt with scaled error η (accepted or not).
inline double next_step_size(double dt, double eta, const ErrorControlSettings& s) {
  const double factor = eta > 0.0 ? s.safety * std::pow(eta, -1.0 / 3.0) : s.max_growth;
  return dt * std::clamp(factor, s.max_shrink, s.max_growth);
}

}  // namespace strand
