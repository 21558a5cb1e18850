#include "controllers/shadow_beam/shadow_beam.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <utility>

#include "core/api/error.hpp"

namespace strand::shadow_beam {

namespace {

/// Tip displacements and velocities in the reference frame of the undeformed beam (x̄ along
/// the beam, ȳ 90° counterclockwise from it). For reference_angle = 0 they are u1, u2.
struct TipInReferenceFrame {
  double u1, u2, u1_rate, u2_rate;
};

/// ū = Rᵀ(φ_ref) u: ū1 = c u1 + s u2, ū2 = −s u1 + c u2 (and likewise for the rates).
TipInReferenceFrame to_reference_frame(const SensedRootTip& state, double reference_angle) {
  const double c = std::cos(reference_angle);
  const double s = std::sin(reference_angle);
  return {c * state.u1 + s * state.u2, -s * state.u1 + c * state.u2,
          c * state.u1_rate + s * state.u2_rate, -s * state.u1_rate + c * state.u2_rate};
}

/// Gradient with respect to ū back to u: ∂/∂u1 = c ∂/∂ū1 − s ∂/∂ū2, ∂/∂u2 = s ∂/∂ū1 + c ∂/∂ū2.
std::pair<double, double> gradient_to_inertial_frame(double d_du1_bar, double d_du2_bar,
                                                     double reference_angle) {
  const double c = std::cos(reference_angle);
  const double s = std::sin(reference_angle);
  return {c * d_du1_bar - s * d_du2_bar, s * d_du1_bar + c * d_du2_bar};
}

/// Tip displacements relative to the shadow beam, Eqs. 1–2 as printed.
struct ShadowBeamDisplacements {
  double u, v;
};

ShadowBeamDisplacements tip_relative_to_shadow_beam(double theta1, double u1, double u2,
                                                    double L) {
  const double c = std::cos(theta1);
  const double s = std::sin(theta1);
  const double a = -u1 - L * (1.0 - c);  // [−u1 − L(1 − cos θ1)]
  const double b = u2 - L * s;           // [u2 − L sin θ1]
  const double minus_u = a * c - b * s;  // Eq. 1: −u = a cos θ1 − b sin θ1
  const double v = a * s + b * c;        // Eq. 2:  v = a sin θ1 + b cos θ1
  return {-minus_u, v};
}

/// Connecting angle θ (Eqs. 3–4), its rate, and their partials with respect to the tip
/// displacements and velocities (reference frame). X = L + ū1, Y = ū2, r² = X² + Y².
struct ConnectingAngle {
  double value;             ///< θ
  double rate;              ///< θ'
  double dvalue_dX;         ///< ∂θ/∂ū1
  double dvalue_dY;         ///< ∂θ/∂ū2
  double drate_dX;          ///< ∂θ'/∂ū1
  double drate_dY;          ///< ∂θ'/∂ū2
  double drate_dX_rate;     ///< ∂θ'/∂ū1'
  double drate_dY_rate;     ///< ∂θ'/∂ū2'
};

ConnectingAngle connecting_angle(double theta1, const TipInReferenceFrame& tip, double L) {
  const double X = L + tip.u1;
  const double Y = tip.u2;
  const double X_rate = tip.u1_rate;
  const double Y_rate = tip.u2_rate;
  const double r2 = X * X + Y * Y;
  ConnectingAngle out{};
  // Eqs. 3–4 on the branch within π of θ1: θ = θ1 + wrap(atan2(Y, X) − θ1). Locally θ does
  // not depend on θ1 (the branch index is piecewise constant), so ∂θ/∂θ1 = 0.
  out.value = theta1 + wrap_to_pi(std::atan2(Y, X) - theta1);
  // θ' = (X Y' − Y X') / r².
  out.rate = (X * Y_rate - Y * X_rate) / r2;
  // ∂θ/∂X = −Y/r², ∂θ/∂Y = X/r².
  out.dvalue_dX = -Y / r2;
  out.dvalue_dY = X / r2;
  // ∂θ'/∂X = (Y' − 2 X θ')/r², ∂θ'/∂Y = (−X' − 2 Y θ')/r²   (quotient rule on θ').
  out.drate_dX = (Y_rate - 2.0 * X * out.rate) / r2;
  out.drate_dY = (-X_rate - 2.0 * Y * out.rate) / r2;
  // ∂θ'/∂X' = −Y/r², ∂θ'/∂Y' = X/r².
  out.drate_dX_rate = -Y / r2;
  out.drate_dY_rate = X / r2;
  return out;
}

void require(bool condition, const char* message) {
  if (!condition) throw Error(message);
}

}  // namespace

double wrap_to_pi(double angle) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double wrapped = std::remainder(angle, two_pi);  // in [−π, π]
  if (wrapped <= -std::numbers::pi) wrapped += two_pi;
  return wrapped;
}

ShadowBeamOutput evaluate_shadow_beam(const ShadowBeamGains& gains, const SensedRootTip& state,
                                      const TimeValue& desired_path) {
  const double L = gains.length;
  const double beta = gains.beta_c;
  const TipInReferenceFrame tip = to_reference_frame(state, gains.reference_angle);
  const ConnectingAngle connecting = connecting_angle(state.theta1, tip, L);
  const ShadowBeamDisplacements relative =
      tip_relative_to_shadow_beam(state.theta1, tip.u1, tip.u2, L);

  ShadowBeamOutput out;
  out.u = relative.u;
  out.v = relative.v;
  out.theta = connecting.value;
  out.theta_rate = connecting.rate;

  // Eq. 13: θ_f = θ1 + β_c (θ − θ1), and its time derivative.
  out.theta_f = state.theta1 + beta * (connecting.value - state.theta1);
  out.theta_f_rate = state.theta1_rate + beta * (connecting.rate - state.theta1_rate);

  // Eq. 11: M0 = I_m θ0''.
  out.M0 = gains.inertia * desired_path.accel;
  // Eq. 12: Mc = −K (θ_f − θ0) − C (θ_f' − θ0'), K = (α1² + α2²) I_m, C = 2 α1 I_m.
  const double stiffness = (gains.alpha1 * gains.alpha1 + gains.alpha2 * gains.alpha2) *
                           gains.inertia;
  const double damping = 2.0 * gains.alpha1 * gains.inertia;
  out.Mc = -stiffness * (out.theta_f - desired_path.value) -
           damping * (out.theta_f_rate - desired_path.rate);
  // Eq. 10.
  out.M = out.M0 + out.Mc;

  // Partials. ∂M/∂θ_f = −K, ∂M/∂θ_f' = −C; θ_f = (1 − β)θ1 + βθ, θ_f' = (1 − β)θ1' + βθ'.
  // θ depends on ū (not on θ1, nor on rates); θ' depends on ū and ū'.
  //   ∂M/∂θ1  = −K (1 − β)
  //   ∂M/∂ūi  = −K β ∂θ/∂ūi − C β ∂θ'/∂ūi
  //   ∂M/∂θ1' = −C (1 − β)
  //   ∂M/∂ūi' = −C β ∂θ'/∂ūi'
  const double dM_dtheta1 = -stiffness * (1.0 - beta);
  const double dM_du1_bar = -stiffness * beta * connecting.dvalue_dX -
                            damping * beta * connecting.drate_dX;
  const double dM_du2_bar = -stiffness * beta * connecting.dvalue_dY -
                            damping * beta * connecting.drate_dY;
  const double dM_dtheta1_rate = -damping * (1.0 - beta);
  const double dM_du1_rate_bar = -damping * beta * connecting.drate_dX_rate;
  const double dM_du2_rate_bar = -damping * beta * connecting.drate_dY_rate;

  // ū = Rᵀ u, so ∂M/∂u = R ∂M/∂ū.
  const auto [dM_du1, dM_du2] =
      gradient_to_inertial_frame(dM_du1_bar, dM_du2_bar, gains.reference_angle);
  const auto [dM_du1_rate, dM_du2_rate] =
      gradient_to_inertial_frame(dM_du1_rate_bar, dM_du2_rate_bar, gains.reference_angle);
  out.dM_dd = {dM_dtheta1, dM_du1, dM_du2};
  out.dM_dv = {dM_dtheta1_rate, dM_du1_rate, dM_du2_rate};
  return out;
}

// ---------------------------------------------------------------------------------------
// ShadowBeamController

ShadowBeamController::ShadowBeamController(const ShadowBeamGains& gains,
                                           std::unique_ptr<TimeFunction> path,
                                           DofId root_rotation, DofId tip_ux, DofId tip_uy,
                                           std::optional<PathEnd> path_end)
    : gains_(gains), path_(std::move(path)), path_end_(path_end) {
  require(path_ != nullptr, "ShadowBeamController: the desired path is null");
  require(std::isfinite(gains.length) && gains.length > 0.0,
          "ShadowBeamController: the beam length L must be positive");
  require(std::isfinite(gains.inertia) && gains.inertia > 0.0,
          "ShadowBeamController: the inertia I_m must be positive");
  require(std::isfinite(gains.alpha1) && std::isfinite(gains.alpha2) &&
              std::isfinite(gains.beta_c) && std::isfinite(gains.reference_angle),
          "ShadowBeamController: the gains must be finite");
  require(root_rotation != tip_ux && root_rotation != tip_uy && tip_ux != tip_uy,
          "ShadowBeamController: the root rotation and tip DOFs must be distinct");
  require(!path_end || (std::isfinite(path_end->angle) && std::isfinite(path_end->time)),
          "ShadowBeamController: the path's end angle and time must be finite");
  coupling_.acts_on = {root_rotation};
  coupling_.senses = {root_rotation, tip_ux, tip_uy};
  // Default start of the fuel integral: a beam at rest on the path at t = 0 (Mc = 0).
  last_time_ = 0.0;
  last_abs_torque_ = std::abs(gains_.inertia * path_->evaluate(last_time_).accel);
}

std::optional<RestState> ShadowBeamController::rest_state() const {
  if (!path_end_) return std::nullopt;
  return RestState{coupling_.acts_on[0], path_end_->angle, path_end_->time};
}

const std::vector<std::string>& ShadowBeamController::signal_names() const {
  static const std::vector<std::string> names = {"theta1", "theta", "u1", "u2", "u",   "v",
                                                 "theta0", "M",     "M0", "Mc", "fuel"};
  return names;
}

SensedRootTip ShadowBeamController::sensed_state(const ControllerEvaluation& e) {
  require(e.d.size() == kNumSensed && e.v.size() == kNumSensed,
          "ShadowBeamController: d and v must hold the 3 sensed DOFs");
  return {e.d[kRootRotation], e.v[kRootRotation], e.d[kTipUx],
          e.d[kTipUy],        e.v[kTipUx],        e.v[kTipUy]};
}

ShadowBeamOutput ShadowBeamController::evaluate_law(const ControllerEvaluation& e) const {
  return evaluate_shadow_beam(gains_, sensed_state(e), path_->evaluate(e.t));
}

void ShadowBeamController::evaluate(const ControllerEvaluation& e) const {
  require(e.f.size() == 1, "ShadowBeamController: f must hold 1 force");
  require(e.df_dd.empty() || e.df_dd.size() == kNumSensed,
          "ShadowBeamController: df_dd must be empty or 1x3");
  require(e.df_dv.empty() || e.df_dv.size() == kNumSensed,
          "ShadowBeamController: df_dv must be empty or 1x3");
  require(e.signals.empty() || e.signals.size() == kNumSignals,
          "ShadowBeamController: signals must be empty or hold 11 values");

  const SensedRootTip state = sensed_state(e);
  const TimeValue desired_path = path_->evaluate(e.t);
  const ShadowBeamOutput law = evaluate_shadow_beam(gains_, state, desired_path);
  e.f[0] = law.M;
  // One acts_on row: column-major 1×3 is just the three partials in senses order.
  if (!e.df_dd.empty()) std::copy(law.dM_dd.begin(), law.dM_dd.end(), e.df_dd.begin());
  if (!e.df_dv.empty()) std::copy(law.dM_dv.begin(), law.dM_dv.end(), e.df_dv.begin());

  if (!e.signals.empty()) {
    // Fuel up to t: the accepted integral plus the trapezoid from the last accepted point.
    const double elapsed = e.t - last_time_;
    const double fuel_now =
        elapsed > 0.0 ? fuel_ + 0.5 * (last_abs_torque_ + std::abs(law.M)) * elapsed : fuel_;
    // In signal_names() order.
    const double values[kNumSignals] = {state.theta1, law.theta, state.u1,
                                        state.u2,     law.u,     law.v,
                                        desired_path.value,
                                        law.M,        law.M0,    law.Mc,
                                        fuel_now};
    std::copy(std::begin(values), std::end(values), e.signals.begin());
  }
}

void ShadowBeamController::accept_step(const ControllerEvaluation& at_new_state, double dt) {
  require(std::isfinite(dt) && dt >= 0.0, "ShadowBeamController: dt must be non-negative");
  const double abs_torque = std::abs(evaluate_law(at_new_state).M);
  fuel_ += 0.5 * (last_abs_torque_ + abs_torque) * dt;  // trapezoidal rule for ∫|M| dt
  last_abs_torque_ = abs_torque;
  last_time_ = at_new_state.t;
}

std::vector<double> ShadowBeamController::save_state() const {
  return {fuel_, last_abs_torque_, last_time_};
}

void ShadowBeamController::restore_state(std::span<const double> state) {
  require(state.size() == 3,
          "ShadowBeamController: the saved state must be {fuel, |M(t_last)|, t_last}");
  fuel_ = state[0];
  last_abs_torque_ = state[1];
  last_time_ = state[2];
}

}  // namespace strand::shadow_beam
