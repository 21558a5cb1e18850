#pragma once
// Shadow-beam slewing control law of Eischen, Silverberg & Wang, "Slewing Motion Control of
// a Very Flexible Elastic Beam" (Eqs. 1–13 of the note): a root torque M = M0 + Mc made of
// the rigid-beam open-loop torque along a desired path θ0(t) and a closed-loop torque on the
// collocation angle θ_f between the root angle θ1 and the root-to-tip connecting angle θ.
//
// Conventions (see README.md):
//  * Angles are counterclockwise, measured from the direction of the undeformed beam
//    (ShadowBeamGains::reference_angle from the x axis; 0 in the note). θ1 is the root
//    rotation DOF, i.e. the rotation of the root cross-section from its reference
//    orientation; θ0 and θ are measured the same way.
//  * u1, u2 are the tip displacements from the tip's reference position, in the inertial
//    x, y axes; the hinge (root) is fixed.
//  * The torque M is a generalized force on the root rotation DOF, positive in the sense of
//    positive θ1.
//  * θ is the branch of the connecting angle within π of θ1 (Eqs. 3–4 made continuous).
#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/api/controller.hpp"
#include "core/api/time_function.hpp"
#include "core/api/types.hpp"

namespace strand::shadow_beam {

/// Designer parameters of the law and the beam data it uses.
struct ShadowBeamGains {
  double alpha1 = 0.0;           ///< α1: closed-loop damping rate (Eq. 12)
  double alpha2 = 0.0;           ///< α2: closed-loop frequency (Eq. 12)
  double beta_c = 0.0;           ///< β_c: collocation parameter; 0 = collocated (Eq. 13)
  double inertia = 0.0;          ///< I_m = m L²/3, rigid-beam inertia about the hinge (Eq. 11)
  double length = 0.0;           ///< L: unstretched beam length (Eqs. 1–4)
  double reference_angle = 0.0;  ///< direction of the undeformed beam from the x axis [rad]
};

/// Sensed root and tip state, inertial frame.
struct SensedRootTip {
  double theta1 = 0.0;       ///< θ1: root cross-section rotation
  double theta1_rate = 0.0;  ///< θ1'
  double u1 = 0.0;           ///< tip displacement along x from its reference position
  double u2 = 0.0;           ///< tip displacement along y
  double u1_rate = 0.0;      ///< u1'
  double u2_rate = 0.0;      ///< u2'
};

/// Everything the law computes at one state.
struct ShadowBeamOutput {
  double M = 0.0;             ///< total slewing torque, Eq. 10
  double M0 = 0.0;            ///< open-loop torque I_m θ0'', Eq. 11
  double Mc = 0.0;            ///< closed-loop torque, Eq. 12
  double u = 0.0;             ///< tip displacement along the shadow beam, Eq. 1
  double v = 0.0;             ///< tip displacement across the shadow beam, Eq. 2
  double theta = 0.0;         ///< connecting angle θ, Eqs. 3–4 (continuous branch)
  double theta_rate = 0.0;    ///< θ'
  double theta_f = 0.0;       ///< collocation angle θ_f, Eq. 13
  double theta_f_rate = 0.0;  ///< θ_f'
  std::array<double, 3> dM_dd{};  ///< ∂M/∂(θ1, u1, u2)
  std::array<double, 3> dM_dv{};  ///< ∂M/∂(θ1', u1', u2')
};

/// Where and when the desired path comes to rest: θ0(t) = angle with θ0' = θ0'' = 0 for
/// t ≥ time (a rest-to-rest path's theta_end and t_end).
struct PathEnd {
  double angle = 0.0;
  double time = 0.0;
};

/// The angle equal to `angle` modulo 2π in (−π, π].
double wrap_to_pi(double angle);

/// Eqs. 1–13 and the exact partial derivatives of M at one sensed state, for the desired
/// path value θ0, θ0', θ0'' at the same time. Pure; does not allocate. Undefined (non-finite
/// derivatives) when the tip coincides with the hinge, and θ jumps by 2π where the tip is
/// exactly opposite the shadow beam (θ − θ1 = ±π).
ShadowBeamOutput evaluate_shadow_beam(const ShadowBeamGains& gains, const SensedRootTip& state,
                                      const TimeValue& desired_path);

/// The law as a strand::Controller: a torque on the root rotation DOF computed from the root
/// rotation and the tip displacements, with the running fuel integral ∫|M| dt.
///
/// Fuel: trapezoidal rule over accepted steps, from the last accepted point
/// (t_last, |M(t_last)|). Before any accepted step this point is (0, I_m |θ0''(0)|), the
/// torque at t = 0 of a beam at rest on the path (exact for the note's set-up: undeformed,
/// at rest, on the path at t = 0). A driver that starts at another time, or from another
/// state, calls accept_step(initial_state, 0) once: a zero-length step adds no fuel and
/// re-anchors the last point at the given state. The "fuel" signal at time t includes the
/// partial trapezoid from t_last to t, so it is the same whether probes read it before or
/// after accept_step.
class ShadowBeamController final : public Controller {
 public:
  // Positions in Coupling::senses, i.e. in the d and v spans and the df_dd, df_dv columns.
  static constexpr std::size_t kRootRotation = 0;
  static constexpr std::size_t kTipUx = 1;
  static constexpr std::size_t kTipUy = 2;
  static constexpr std::size_t kNumSensed = 3;
  static constexpr std::size_t kNumSignals = 11;

  /// Throws strand::Error for a null path, L ≤ 0, I_m ≤ 0, non-finite gains or repeated
  /// DOF ids. With path_end the controller declares the maneuver's rest state.
  ShadowBeamController(const ShadowBeamGains& gains, std::unique_ptr<TimeFunction> path,
                       DofId root_rotation, DofId tip_ux, DofId tip_uy,
                       std::optional<PathEnd> path_end = std::nullopt);

  /// acts_on = {root_rotation}; senses = {root_rotation, tip_ux, tip_uy}.
  const Coupling& coupling() const override { return coupling_; }
  /// theta1, theta, u1, u2, u, v, theta0, M, M0, Mc, fuel.
  const std::vector<std::string>& signal_names() const override;
  /// f[0] = M; df_dd, df_dv (1×3) and signals when non-empty. Does not allocate; throws
  /// strand::Error on wrongly sized spans.
  void evaluate(const ControllerEvaluation& e) const override;
  /// fuel += (|M(t_last)| + |M(t)|)/2 · dt; then (t_last, |M(t_last)|) = (t, |M(t)|).
  void accept_step(const ControllerEvaluation& at_new_state, double dt) override;
  /// {fuel, |M(t_last)|, t_last}.
  std::vector<double> save_state() const override;
  /// Inverse of save_state; throws strand::Error unless state.size() == 3.
  void restore_state(std::span<const double> state) override;
  /// With a path end: the beam at rest, turned rigidly by θ0(T) about the root (the hinge),
  /// from T on: where the law holds a beam that has stopped vibrating. Otherwise none.
  std::optional<RestState> rest_state() const override;

  double fuel() const { return fuel_; }  ///< ∫|M| dt up to the last accepted point
  const ShadowBeamGains& gains() const { return gains_; }
  const TimeFunction& path() const { return *path_; }

  /// The law at the sensed state in e (checks the d and v spans).
  ShadowBeamOutput evaluate_law(const ControllerEvaluation& e) const;

 private:
  static SensedRootTip sensed_state(const ControllerEvaluation& e);

  ShadowBeamGains gains_;
  std::unique_ptr<TimeFunction> path_;
  Coupling coupling_;
  std::optional<PathEnd> path_end_;
  double fuel_ = 0.0;             ///< ∫|M| dt from the start to last_time_
  double last_abs_torque_ = 0.0;  ///< |M| at last_time_
  double last_time_ = 0.0;        ///< time of the last accepted point
};

}  // namespace strand::shadow_beam
