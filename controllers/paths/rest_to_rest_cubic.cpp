#include "controllers/paths/rest_to_rest_cubic.hpp"

#include <cmath>

#include "core/api/error.hpp"

namespace strand::paths {

RestToRestCubic::Coefficients RestToRestCubic::solve_coefficients(const TimeValue& start,
                                                                  const TimeValue& end,
                                                                  double duration) {
  if (!std::isfinite(duration) || !(duration > 0.0))
    throw Error("RestToRestCubic::solve_coefficients: the duration must be positive");
  // p(τ) = a0 + a1 τ + a2 τ² + a3 τ³ with p(0) = θs, p'(0) = ωs, p(D) = θe, p'(D) = ωe:
  //   a0 = θs, a1 = ωs,
  //   a2 = (3(θe − θs) − (2ωs + ωe) D) / D²,
  //   a3 = (−2(θe − θs) + (ωs + ωe) D) / D³.
  const double D = duration;
  const double rise = end.value - start.value;
  return {start.value, start.rate, (3.0 * rise - (2.0 * start.rate + end.rate) * D) / (D * D),
          (-2.0 * rise + (start.rate + end.rate) * D) / (D * D * D)};
}

RestToRestCubic::RestToRestCubic(double theta_start, double theta_end, double t_end,
                                 double t_start)
    : theta_start_(theta_start), theta_end_(theta_end), t_start_(t_start), t_end_(t_end) {
  if (!std::isfinite(theta_start) || !std::isfinite(theta_end))
    throw Error("RestToRestCubic: the start and end angles must be finite");
  if (!std::isfinite(t_start) || !std::isfinite(t_end) || !(t_start < t_end))
    throw Error("RestToRestCubic: need finite t_start < t_end");
  coefficients_ = solve_coefficients({theta_start, 0.0, 0.0}, {theta_end, 0.0, 0.0},
                                     t_end - t_start);
}

TimeValue RestToRestCubic::evaluate(double t) const {
  if (t < t_start_) return {theta_start_, 0.0, 0.0};
  if (t > t_end_) return {theta_end_, 0.0, 0.0};
  const double tau = t - t_start_;
  const Coefficients& a = coefficients_;
  TimeValue out;
  out.value = a[0] + tau * (a[1] + tau * (a[2] + tau * a[3]));
  out.rate = a[1] + tau * (2.0 * a[2] + tau * 3.0 * a[3]);
  out.accel = 2.0 * a[2] + tau * 6.0 * a[3];
  return out;
}

}  // namespace strand::paths
