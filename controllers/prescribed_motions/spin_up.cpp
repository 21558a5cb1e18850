#include "controllers/prescribed_motions/spin_up.hpp"

#include <cmath>
#include <numbers>

#include "core/api/error.hpp"

namespace strand::prescribed_motions {

SpinUp::SpinUp(double omega, double t_spin) : omega_(omega), t_spin_(t_spin) {
  if (!std::isfinite(omega) || !std::isfinite(t_spin) || !(t_spin > 0.0))
    throw Error("spin_up: omega must be finite and t_spin positive");
}

TimeValue SpinUp::evaluate(double t) const {
  if (t <= 0.0) return {0.0, 0.0, 0.0};
  if (t > t_spin_) return {omega_ * (t - 0.5 * t_spin_), omega_, 0.0};
  const double k = 2.0 * std::numbers::pi / t_spin_;  // 2π/T
  const double scale = omega_ / t_spin_;               // ω/T
  return {scale * (0.5 * t * t + (std::cos(k * t) - 1.0) / (k * k)),
          scale * (t - std::sin(k * t) / k),
          scale * (1.0 - std::cos(k * t))};
}

}  // namespace strand::prescribed_motions
