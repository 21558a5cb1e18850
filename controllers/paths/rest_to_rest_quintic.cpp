#include "controllers/paths/rest_to_rest_quintic.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "core/api/error.hpp"

namespace strand::paths {

namespace {

constexpr int kNumCoefficients = 6;

/// d-th derivative of s^k at s (k!/(k−d)! s^(k−d), zero for d > k).
double monomial_derivative(int k, int d, double s) {
  if (d > k) return 0.0;
  double factor = 1.0;
  for (int i = 0; i < d; ++i) factor *= k - i;
  return factor * std::pow(s, k - d);
}

void check_path_arguments(double theta_start, double theta_end, double t_start, double t_end) {
  if (!std::isfinite(theta_start) || !std::isfinite(theta_end))
    throw Error("RestToRestQuintic: the start and end angles must be finite");
  if (!std::isfinite(t_start) || !std::isfinite(t_end) || !(t_start < t_end))
    throw Error("RestToRestQuintic: need finite t_start < t_end");
}

}  // namespace

RestToRestQuintic::Coefficients RestToRestQuintic::solve_coefficients(const TimeValue& start,
                                                                      const TimeValue& end,
                                                                      double duration) {
  if (!std::isfinite(duration) || !(duration > 0.0))
    throw Error("RestToRestQuintic::solve_coefficients: the duration must be positive");

  // Unknowns b_k of p(s) = Σ b_k s^k, s = τ/duration ∈ [0, 1]. Rows: p, p', p'' at s = 0
  // and at s = 1 (Eqs. 6–7); d/ds = duration · d/dτ scales the prescribed rates.
  Eigen::Matrix<double, kNumCoefficients, kNumCoefficients> conditions;
  Eigen::Matrix<double, kNumCoefficients, 1> prescribed;
  const double rate_scale = duration;
  const double accel_scale = duration * duration;
  const double start_values[3] = {start.value, start.rate * rate_scale, start.accel * accel_scale};
  const double end_values[3] = {end.value, end.rate * rate_scale, end.accel * accel_scale};
  for (int d = 0; d < 3; ++d) {
    for (int k = 0; k < kNumCoefficients; ++k) {
      conditions(d, k) = monomial_derivative(k, d, 0.0);
      conditions(3 + d, k) = monomial_derivative(k, d, 1.0);
    }
    prescribed(d) = start_values[d];
    prescribed(3 + d) = end_values[d];
  }
  const Eigen::Matrix<double, kNumCoefficients, 1> b = conditions.fullPivLu().solve(prescribed);

  // a_k = b_k / duration^k: coefficients in τ.
  Coefficients a{};
  double duration_power = 1.0;
  for (int k = 0; k < kNumCoefficients; ++k) {
    a[k] = b(k) / duration_power;
    duration_power *= duration;
  }
  return a;
}

RestToRestQuintic::RestToRestQuintic(double theta_start, double theta_end, double t_end,
                                     double t_start)
    : theta_start_(theta_start), theta_end_(theta_end), t_start_(t_start), t_end_(t_end) {
  check_path_arguments(theta_start, theta_end, t_start, t_end);
  // Rest-to-rest end states, Eqs. 6–7.
  coefficients_ = solve_coefficients({theta_start, 0.0, 0.0}, {theta_end, 0.0, 0.0},
                                     t_end - t_start);
}

TimeValue RestToRestQuintic::evaluate(double t) const {
  if (t < t_start_) return {theta_start_, 0.0, 0.0};
  if (t > t_end_) return {theta_end_, 0.0, 0.0};  // Eq. 9
  // Eq. 5 and its two derivatives by Horner's rule in τ.
  const double tau = t - t_start_;
  const Coefficients& a = coefficients_;
  TimeValue out;
  out.value = a[0] + tau * (a[1] + tau * (a[2] + tau * (a[3] + tau * (a[4] + tau * a[5]))));
  out.rate = a[1] + tau * (2.0 * a[2] + tau * (3.0 * a[3] + tau * (4.0 * a[4] + tau * 5.0 * a[5])));
  out.accel = 2.0 * a[2] + tau * (6.0 * a[3] + tau * (12.0 * a[4] + tau * 20.0 * a[5]));
  return out;
}

}  // namespace strand::paths
