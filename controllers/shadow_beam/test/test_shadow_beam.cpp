// Tests of the shadow-beam slewing law (note Eqs. 1–13) and of its Controller wrapper.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <new>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "controllers/paths/rest_to_rest_quintic.hpp"
#include "controllers/shadow_beam/shadow_beam.hpp"
#include "core/api/error.hpp"
#include "sdk/gtest.hpp"

// Counting global allocator, to check that evaluate() does not allocate. Kept out of line
// so that the compiler does not pair the inlined malloc/free with the standard new/delete.
namespace {
std::atomic<long> g_allocation_count{0};
}
__attribute__((noinline)) void* operator new(std::size_t size) {
  ++g_allocation_count;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
__attribute__((noinline)) void operator delete(void* p) noexcept { std::free(p); }
__attribute__((noinline)) void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace strand::shadow_beam {
namespace {

constexpr double kPi = std::numbers::pi;

/// A random state with the tip at a chosen chord angle relative to the shadow beam.
struct RandomCase {
  ShadowBeamGains gains;
  SensedRootTip state;
  TimeValue path;
};

/// Tip displacement (inertial) that puts the tip at distance r and angle chord (measured
/// from the reference direction) from the hinge.
std::array<double, 2> tip_displacement(const ShadowBeamGains& g, double r, double chord) {
  const double absolute = g.reference_angle + chord;
  return {r * std::cos(absolute) - g.length * std::cos(g.reference_angle),
          r * std::sin(absolute) - g.length * std::sin(g.reference_angle)};
}

RandomCase random_case(std::mt19937& rng, int index) {
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  RandomCase c;
  c.gains.alpha1 = uniform(0.05, 1.0);
  c.gains.alpha2 = uniform(0.0, 1.0);
  c.gains.beta_c = uniform(0.05, 1.2);
  c.gains.inertia = uniform(1.0, 500.0);
  c.gains.length = uniform(1.0, 20.0);
  c.gains.reference_angle = index % 2 == 0 ? 0.0 : uniform(-kPi, kPi);
  const double L = c.gains.length;

  // Chord angle in the reference frame: for a third of the cases behind the root
  // (L + ū1 < 0), otherwise anywhere; θ1 within 2.8 rad of it (away from the ±π cut),
  // shifted by several turns for some cases.
  const double chord = index % 3 == 0
                           ? uniform(kPi / 2 + 0.3, 3 * kPi / 2 - 0.3) + 2 * kPi * (index % 4 - 1)
                           : uniform(-8.0, 8.0);
  c.state.theta1 = chord - uniform(-2.8, 2.8);
  const auto [u1, u2] = tip_displacement(c.gains, uniform(0.3, 1.3) * L, chord);
  c.state.u1 = u1;
  c.state.u2 = u2;
  c.state.theta1_rate = uniform(-2.0, 2.0);
  c.state.u1_rate = uniform(-2.0, 2.0) * L;
  c.state.u2_rate = uniform(-2.0, 2.0) * L;
  c.path = {uniform(-5.0, 5.0), uniform(-2.0, 2.0), uniform(-2.0, 2.0)};
  return c;
}

double torque(const RandomCase& c, const SensedRootTip& s) {
  return evaluate_shadow_beam(c.gains, s, c.path).M;
}

/// Fourth-order central difference of M with respect to the member `member` of the state.
double central_difference(const RandomCase& c, double SensedRootTip::*member, double h) {
  auto at = [&](double offset) {
    SensedRootTip s = c.state;
    s.*member += offset;
    return torque(c, s);
  };
  return (-at(2 * h) + 8 * at(h) - 8 * at(-h) + at(-2 * h)) / (12 * h);
}

// (a) The six partial derivatives against central finite differences of M.
TEST(ShadowBeamLaw, PartialDerivativesMatchFiniteDifferences) {
  std::mt19937 rng(20240611);
  double worst = 0.0;
  int behind_root = 0;
  constexpr int kNumCases = 30;
  for (int i = 0; i < kNumCases; ++i) {
    const RandomCase c = random_case(rng, i);
    const double L = c.gains.length;
    const ShadowBeamOutput out = evaluate_shadow_beam(c.gains, c.state, c.path);
    const double along_reference = std::cos(c.gains.reference_angle) * c.state.u1 +
                                   std::sin(c.gains.reference_angle) * c.state.u2;
    if (L + along_reference < 0.0) ++behind_root;  // L + ū1 < 0

    const std::array<double SensedRootTip::*, 3> displacements = {
        &SensedRootTip::theta1, &SensedRootTip::u1, &SensedRootTip::u2};
    const std::array<double SensedRootTip::*, 3> velocities = {
        &SensedRootTip::theta1_rate, &SensedRootTip::u1_rate, &SensedRootTip::u2_rate};
    const std::array<double, 3> d_steps = {1e-3, 1e-3 * L, 1e-3 * L};
    const std::array<double, 3> v_steps = {1e-3, 1e-3 * L, 1e-3 * L};

    auto check_group = [&](const std::array<double SensedRootTip::*, 3>& members,
                           const std::array<double, 3>& steps, const std::array<double, 3>& exact,
                           const char* group) {
      const double group_scale =
          std::max({std::abs(exact[0]), std::abs(exact[1]), std::abs(exact[2])});
      for (int k = 0; k < 3; ++k) {
        const double fd = central_difference(c, members[k], steps[k]);
        const double rel =
            std::abs(fd - exact[k]) / std::max(std::abs(exact[k]), 1e-3 * group_scale);
        worst = std::max(worst, rel);
        EXPECT_LT(rel, 1e-7) << "case " << i << ", " << group << "[" << k << "]: analytic "
                             << exact[k] << ", finite difference " << fd;
      }
    };
    check_group(displacements, d_steps, out.dM_dd, "dM_dd");
    check_group(velocities, v_steps, out.dM_dv, "dM_dv");

    // θ' is the time derivative of θ along the sensed motion.
    const double h = 1e-4;
    auto theta_at = [&](double dt) {
      SensedRootTip s = c.state;
      s.u1 += dt * s.u1_rate;
      s.u2 += dt * s.u2_rate;
      return evaluate_shadow_beam(c.gains, s, c.path).theta;
    };
    const double theta_rate_fd =
        (-theta_at(2 * h) + 8 * theta_at(h) - 8 * theta_at(-h) + theta_at(-2 * h)) / (12 * h);
    EXPECT_NEAR(out.theta_rate, theta_rate_fd, 1e-7 * std::max(1.0, std::abs(out.theta_rate)));
  }
  EXPECT_GE(behind_root, 5) << "too few states with the tip behind the root";
  std::printf("[ shadow beam ] worst relative FD error of the 6 partials: %.3e\n", worst);
  RecordProperty("worst_relative_fd_error", std::to_string(worst));
}

// (b) Eqs. 1–2 against the rotation of the tip position into the shadow-beam frame.
TEST(ShadowBeamLaw, ShadowBeamDisplacementsAreTheRotatedTipPosition) {
  std::mt19937 rng(7);
  for (int i = 0; i < 40; ++i) {
    const RandomCase c = random_case(rng, i);
    const ShadowBeamGains& g = c.gains;
    const ShadowBeamOutput out = evaluate_shadow_beam(g, c.state, c.path);
    // Tip relative to the hinge, inertial frame; rotate by −(φ_ref + θ1).
    const double x = g.length * std::cos(g.reference_angle) + c.state.u1;
    const double y = g.length * std::sin(g.reference_angle) + c.state.u2;
    const double angle = -(g.reference_angle + c.state.theta1);
    const double x_shadow = std::cos(angle) * x - std::sin(angle) * y;
    const double y_shadow = std::sin(angle) * x + std::cos(angle) * y;
    EXPECT_NEAR(out.u, x_shadow - g.length, 1e-12 * g.length) << "case " << i;
    EXPECT_NEAR(out.v, y_shadow, 1e-12 * g.length) << "case " << i;
  }
  // Signs: a tip ahead of a shadow beam turned by +0.3 (counterclockwise) has v > 0.
  const ShadowBeamGains g{
      .alpha1 = 0.2, .alpha2 = 0.2, .beta_c = 0.3, .inertia = 1.0, .length = 10.0};
  const auto [u1, u2] = tip_displacement(g, 10.5, 0.5);
  const ShadowBeamOutput out = evaluate_shadow_beam(g, {0.3, 0.0, u1, u2, 0.0, 0.0}, {});
  EXPECT_NEAR(out.u, 10.5 * std::cos(0.2) - 10.0, 1e-12);
  EXPECT_NEAR(out.v, 10.5 * std::sin(0.2), 1e-12);
  EXPECT_NEAR(out.theta, 0.5, 1e-15);
}

// (c) θ is continuous across ±π, and equals Eqs. 3–4 on their branches.
TEST(ShadowBeamLaw, ConnectingAngleIsContinuousBehindTheRoot) {
  const ShadowBeamGains g{
      .alpha1 = 0.2, .alpha2 = 0.2, .beta_c = 0.3, .inertia = 1.0, .length = 10.0};
  for (double theta1 : {kPi, kPi - 0.2, kPi + 4 * kPi, -kPi - 0.1}) {
    const int kSteps = 4000;
    double previous = NAN;
    for (int i = 0; i <= kSteps; ++i) {
      // The tip sweeps from θ1 − 1.5 to θ1 + 1.5 around the hinge, crossing the −x axis.
      const double chord = theta1 - 1.5 + 3.0 * i / kSteps;
      const auto [u1, u2] = tip_displacement(g, 9.0, chord);
      const double theta = evaluate_shadow_beam(g, {theta1, 0.0, u1, u2, 0.0, 0.0}, {}).theta;
      EXPECT_NEAR(theta, chord, 1e-12) << "theta1 " << theta1 << ", step " << i;
      if (i > 0) {
        EXPECT_LT(std::abs(theta - previous), 2.0 * 3.0 / kSteps);
      }
      previous = theta;
    }
  }
  // Eq. 3 (L + u1 ≥ 0) with θ1 near 0; Eq. 4 (L + u1 < 0) with θ1 near π.
  const double L = g.length;
  for (auto [u1, u2] : {std::array{2.0, 3.0}, std::array{-4.0, -6.0}, std::array{-9.0, 9.0}}) {
    const double eq3 = std::atan(u2 / (L + u1));
    EXPECT_NEAR(evaluate_shadow_beam(g, {0.1, 0, u1, u2, 0, 0}, {}).theta, eq3, 1e-15);
  }
  for (auto [u1, u2] : {std::array{-12.0, 3.0}, std::array{-15.0, -6.0}, std::array{-19.0, 0.0}}) {
    const double eq4 = kPi + std::atan(u2 / (L + u1));
    EXPECT_NEAR(evaluate_shadow_beam(g, {kPi - 0.1, 0, u1, u2, 0, 0}, {}).theta, eq4, 1e-14);
  }
}

// (d) A rigid beam on the path: Mc = 0 and M = I_m θ0''.
TEST(ShadowBeamLaw, RigidBeamOnThePathNeedsOnlyTheOpenLoopTorque) {
  const ShadowBeamGains g{.alpha1 = 0.7, .alpha2 = 0.4, .beta_c = 0.6, .inertia = 333.3,
                          .length = 10.0, .reference_angle = 0.4};
  const paths::RestToRestQuintic path(0.2, 0.2 + 2.5, 5.0);
  for (int i = 0; i <= 60; ++i) {
    const double t = 0.1 * i;
    const TimeValue p = path.evaluate(t);
    const auto [u1, u2] = tip_displacement(g, g.length, p.value);
    // Rigid rotation about the hinge: tip velocity ω × r.
    const double absolute = g.reference_angle + p.value;
    const SensedRootTip s{p.value, p.rate, u1, u2, -g.length * std::sin(absolute) * p.rate,
                          g.length * std::cos(absolute) * p.rate};
    const ShadowBeamOutput out = evaluate_shadow_beam(g, s, p);
    EXPECT_NEAR(out.theta, p.value, 1e-13);
    EXPECT_NEAR(out.theta_rate, p.rate, 1e-13);
    EXPECT_NEAR(out.u, 0.0, 1e-12);
    EXPECT_NEAR(out.v, 0.0, 1e-12);
    EXPECT_NEAR(out.Mc, 0.0, 1e-10);
    EXPECT_NEAR(out.M, g.inertia * p.accel, 1e-10);
    EXPECT_DOUBLE_EQ(out.M0, g.inertia * p.accel);
  }
}

// (e) β_c = 0: collocated law, M does not depend on the tip.
TEST(ShadowBeamLaw, ZeroCollocationParameterIgnoresTheTip) {
  std::mt19937 rng(99);
  for (int i = 0; i < 20; ++i) {
    RandomCase c = random_case(rng, i);
    c.gains.beta_c = 0.0;
    const ShadowBeamOutput out = evaluate_shadow_beam(c.gains, c.state, c.path);
    EXPECT_EQ(out.dM_dd[1], 0.0);
    EXPECT_EQ(out.dM_dd[2], 0.0);
    EXPECT_EQ(out.dM_dv[1], 0.0);
    EXPECT_EQ(out.dM_dv[2], 0.0);
    EXPECT_EQ(out.theta_f, c.state.theta1);
    SensedRootTip moved = c.state;
    moved.u1 += 0.37 * c.gains.length;
    moved.u2 -= 0.21 * c.gains.length;
    moved.u1_rate += 3.0;
    EXPECT_EQ(evaluate_shadow_beam(c.gains, moved, c.path).M, out.M);
  }
}

TEST(ShadowBeamLaw, WrapToPi) {
  EXPECT_DOUBLE_EQ(wrap_to_pi(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_to_pi(-kPi), kPi);
  EXPECT_NEAR(wrap_to_pi(3 * kPi + 0.1), -kPi + 0.1, 1e-14);
  EXPECT_NEAR(wrap_to_pi(-7.0), -7.0 + 2 * kPi, 1e-14);
  EXPECT_DOUBLE_EQ(wrap_to_pi(0.5), 0.5);
}

// ---------------------------------------------------------------------------------------
// Controller

constexpr int kRoot = 12, kTipX = 30, kTipY = 31;

struct ControllerBuffers {
  std::array<double, 3> d{}, v{};
  std::array<double, 1> f{};
  std::array<double, 3> df_dd{}, df_dv{};
  std::array<double, 11> signals{};
  ControllerEvaluation evaluation(double t, bool with_extras = true) {
    ControllerEvaluation e;
    e.t = t;
    e.d = d;
    e.v = v;
    e.f = f;
    if (with_extras) {
      e.df_dd = df_dd;
      e.df_dv = df_dv;
      e.signals = signals;
    }
    return e;
  }
};

ShadowBeamController make_controller(const ShadowBeamGains& g, double rise = kPi / 2,
                                     double T = 5.0) {
  return ShadowBeamController(g, std::make_unique<paths::RestToRestQuintic>(0.0, rise, T),
                              kRoot, kTipX, kTipY);
}

TEST(ShadowBeamController, CouplingAndSignalNames) {
  const auto controller = make_controller({.alpha1 = 0.2, .alpha2 = 0.2, .beta_c = 0.3,
                                           .inertia = 333.3, .length = 10.0});
  EXPECT_EQ(controller.coupling().acts_on, std::vector<DofId>({kRoot}));
  EXPECT_EQ(controller.coupling().senses, std::vector<DofId>({kRoot, kTipX, kTipY}));
  EXPECT_EQ(controller.signal_names(),
            std::vector<std::string>({"theta1", "theta", "u1", "u2", "u", "v", "theta0", "M",
                                      "M0", "Mc", "fuel"}));
}

// With its path's end the controller declares the maneuver's rest state: turned by θ0(T)
// about the root (the node of its root rotation DOF) from T on; without, none.
TEST(ShadowBeamController, DeclaresTheRestStateAtItsPathsEnd) {
  const ShadowBeamGains g{.alpha1 = 0.2, .alpha2 = 0.2, .beta_c = 0.3, .inertia = 333.3, .length = 10.0};
  EXPECT_FALSE(make_controller(g).rest_state());
  const ShadowBeamController declaring(g, std::make_unique<paths::RestToRestQuintic>(0.0, 1.25, 4.0), kRoot, kTipX,
                                       kTipY, PathEnd{1.25, 4.0});
  const std::optional<RestState> rest = declaring.rest_state();
  ASSERT_TRUE(rest);
  EXPECT_EQ(rest->pivot, kRoot);
  EXPECT_EQ(rest->angle, 1.25);
  EXPECT_EQ(rest->from, 4.0);
  EXPECT_THROW(ShadowBeamController(g, std::make_unique<paths::RestToRestQuintic>(0.0, 1.25, 4.0), kRoot, kTipX, kTipY,
                                    PathEnd{std::nan(""), 4.0}),
               Error);
}

TEST(ShadowBeamController, EvaluateWritesTheLawWithoutAllocating) {
  const ShadowBeamGains g{.alpha1 = 0.2, .alpha2 = 0.3, .beta_c = 0.4, .inertia = 333.3,
                          .length = 10.0};
  const auto controller = make_controller(g);
  ControllerBuffers b;
  b.d = {0.4, -1.5, 4.0};
  b.v = {0.1, -0.2, 0.9};
  const double t = 2.1;

  const long before = g_allocation_count.load();
  controller.evaluate(b.evaluation(t));
  controller.evaluate(b.evaluation(t, false));
  const long after = g_allocation_count.load();
  EXPECT_EQ(after, before) << "evaluate() allocated";

  const TimeValue p = controller.path().evaluate(t);
  const ShadowBeamOutput law = evaluate_shadow_beam(g, {0.4, 0.1, -1.5, 4.0, -0.2, 0.9}, p);
  EXPECT_EQ(b.f[0], law.M);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(b.df_dd[k], law.dM_dd[k]);
    EXPECT_EQ(b.df_dv[k], law.dM_dv[k]);
  }
  const std::array<double, 11> expected = {0.4,   law.theta, -1.5, 4.0,    law.u, law.v,
                                           p.value, law.M,   law.M0, law.Mc, 0.0};
  for (int k = 0; k < 10; ++k) EXPECT_EQ(b.signals[k], expected[k]) << k;
  // Fuel signal before any accepted step: trapezoid from (0, I_m|θ0''(0)|) = (0, 0) to t.
  EXPECT_NEAR(b.signals[10], 0.5 * std::abs(law.M) * t, 1e-12 * std::abs(law.M) * t);
}

TEST(ShadowBeamController, TangentPassesTheSdkCheck) {
  // The wrapper as strand assembles it: the SDK's check (second-order central differences of
  // F, every output written, F unchanged by the tangent request) at the law test's random
  // states, on a quintic slew. The law's six partials are checked more tightly above, with a
  // fourth-order stencil the SDK check does not use.
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> time(0.0, 6.0);
  for (int i = 0; i < 30; ++i) {
    const RandomCase c = random_case(rng, i);
    const auto controller = make_controller(c.gains);
    const sdk::ControllerState state{time(rng),
                                     {c.state.theta1, c.state.u1, c.state.u2},
                                     {c.state.theta1_rate, c.state.u1_rate, c.state.u2_rate}};
    sdk::TangentOptions options;
    options.step_scale = {1.0, c.gains.length, c.gains.length};  // 1e-6 rad, 1e-6 L
    EXPECT_CHECK_PASSES(sdk::check_controller_tangent(controller, std::span(&state, 1), options)) << "case " << i;
  }
}

TEST(ShadowBeamController, RejectsBadInput) {
  const ShadowBeamGains g{
      .alpha1 = 0.2, .alpha2 = 0.3, .beta_c = 0.4, .inertia = 1.0, .length = 10.0};
  EXPECT_THROW(ShadowBeamController(g, nullptr, 0, 1, 2), Error);
  auto path = std::make_unique<paths::RestToRestQuintic>(0.0, 1.0, 1.0);
  EXPECT_THROW(ShadowBeamController(g, std::move(path), 0, 1, 1), Error);  // repeated DOF
  ShadowBeamGains no_inertia = g;
  no_inertia.inertia = 0.0;
  EXPECT_THROW(make_controller(no_inertia), Error);
  ShadowBeamGains no_length = g;
  no_length.length = 0.0;
  EXPECT_THROW(make_controller(no_length), Error);
  auto controller = make_controller(g);
  ControllerBuffers b;
  ControllerEvaluation e = b.evaluation(0.0);
  e.d = std::span<const double>(b.d).first(2);
  EXPECT_THROW(controller.evaluate(e), Error);
  EXPECT_THROW(controller.restore_state(std::vector<double>{1.0, 2.0}), Error);
}

// (f) Fuel integrates |M| for a known M(t) history.
TEST(ShadowBeamController, FuelOfTheOpenLoopManoeuvre) {
  // α1 = α2 = 0: M = I_m θ0''(t), so ∫|M| dt = I_m · 2 max θ0' = I_m · 2 · 15Δ/(8T).
  const double Im = 3.0, rise = kPi / 2, T = 5.0;
  auto controller = make_controller({.alpha1 = 0.0, .alpha2 = 0.0, .beta_c = 0.3, .inertia = Im,
                                     .length = 10.0}, rise, T);
  const paths::RestToRestQuintic path(0.0, rise, T);
  ControllerBuffers b;
  const double dt = 0.005;
  double expected_trapezoid = 0.0;
  for (int n = 1; n <= 1400; ++n) {
    const double t = n * dt;
    b.d = {0.01 * n, 0.0, 0.0};  // the state does not matter with zero gains
    controller.accept_step(b.evaluation(t), dt);
    expected_trapezoid += 0.5 * dt *
                          (std::abs(Im * path.evaluate(t - dt).accel) +
                           std::abs(Im * path.evaluate(t).accel));
  }
  EXPECT_NEAR(controller.fuel(), expected_trapezoid, 1e-12 * expected_trapezoid);
  const double exact = Im * 2.0 * 15.0 * rise / (8.0 * T);
  EXPECT_NEAR(controller.fuel(), exact, 1e-5 * exact);
}

TEST(ShadowBeamController, FuelOfAClosedLoopOscillation) {
  // Constant path θ0 = 0 and a collocated root motion θ1 = sin t (β_c = 0):
  // M = −K sin t − C cos t, whose |M| integrates to 4 √(K² + C²) over one period.
  const ShadowBeamGains g{.alpha1 = 0.3, .alpha2 = 0.5, .beta_c = 0.0, .inertia = 7.0,
                          .length = 10.0};
  auto controller = make_controller(g, 0.0, 1.0);
  const double K = (0.3 * 0.3 + 0.5 * 0.5) * 7.0, C = 2 * 0.3 * 7.0;
  ControllerBuffers b;
  auto set_state = [&](double t) {
    b.d = {std::sin(t), 0.0, 0.0};
    b.v = {std::cos(t), 0.0, 0.0};
  };
  // M(0) = −C ≠ I_m θ0''(0) = 0: anchor the integral at the true initial state.
  set_state(0.0);
  controller.accept_step(b.evaluation(0.0), 0.0);
  EXPECT_EQ(controller.fuel(), 0.0);
  EXPECT_NEAR(controller.save_state()[1], C, 1e-12);

  const int kSteps = 4000;
  const double dt = 2 * kPi / kSteps;
  std::vector<double> saved;
  for (int n = 1; n <= kSteps; ++n) {
    const double t = n * dt;
    set_state(t);
    // The fuel signal is the same before and after accept_step.
    controller.evaluate(b.evaluation(t));
    const double signal_before = b.signals[10];
    controller.accept_step(b.evaluation(t), dt);
    controller.evaluate(b.evaluation(t));
    EXPECT_NEAR(b.signals[10], signal_before, 1e-12 * (1.0 + signal_before));
    EXPECT_DOUBLE_EQ(b.signals[10], controller.fuel());
    if (n == kSteps / 2) saved = controller.save_state();
  }
  const double exact = 4.0 * std::hypot(K, C);
  EXPECT_NEAR(controller.fuel(), exact, 1e-5 * exact);

  // Restore the half-way checkpoint and redo the second half: same result.
  const double final_fuel = controller.fuel();
  controller.restore_state(saved);
  EXPECT_EQ(controller.save_state(), saved);
  for (int n = kSteps / 2 + 1; n <= kSteps; ++n) {
    set_state(n * dt);
    controller.accept_step(b.evaluation(n * dt), dt);
  }
  EXPECT_DOUBLE_EQ(controller.fuel(), final_fuel);
}

}  // namespace
}  // namespace strand::shadow_beam
