#include "controllers/paths/rest_to_rest_cycloidal.hpp"

#include <cmath>
#include <numbers>

#include "core/api/error.hpp"

namespace strand::paths {

RestToRestCycloidal::RestToRestCycloidal(double theta_start, double theta_end, double t_end,
                                         double t_start)
    : theta_start_(theta_start), theta_end_(theta_end), t_start_(t_start), t_end_(t_end) {
  if (!std::isfinite(theta_start) || !std::isfinite(theta_end))
    throw Error("RestToRestCycloidal: the start and end angles must be finite");
  if (!std::isfinite(t_start) || !std::isfinite(t_end) || !(t_start < t_end))
    throw Error("RestToRestCycloidal: need finite t_start < t_end");
}

TimeValue RestToRestCycloidal::evaluate(double t) const {
  if (t < t_start_) return {theta_start_, 0.0, 0.0};
  if (t > t_end_) return {theta_end_, 0.0, 0.0};
  constexpr double two_pi = 2.0 * std::numbers::pi;
  const double duration = t_end_ - t_start_;
  const double rise = theta_end_ - theta_start_;
  const double s = (t - t_start_) / duration;  // normalized time in [0, 1]
  TimeValue out;
  out.value = theta_start_ + rise * (s - std::sin(two_pi * s) / two_pi);
  out.rate = rise / duration * (1.0 - std::cos(two_pi * s));
  out.accel = two_pi * rise / (duration * duration) * std::sin(two_pi * s);
  return out;
}

}  // namespace strand::paths
