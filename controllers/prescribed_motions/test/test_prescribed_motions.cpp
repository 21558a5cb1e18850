// Tests of the spin-up motion (values, derivatives against central differences, continuity
// at T) and of the hub_frame sensor (zero under rigid hub rotation, a known deflection).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <vector>

#include "controllers/prescribed_motions/hub_frame.hpp"
#include "controllers/prescribed_motions/spin_up.hpp"
#include "core/api/error.hpp"

namespace strand::prescribed_motions {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(SpinUp, ThePublishedManeuver) {
  const SpinUp psi(6.0, 15.0);
  // ψ = (6/15)[t²/2 + (15/2π)²(cos(2πt/15) − 1)] for t ≤ 15, 6t − 45 after.
  for (const double t : {0.5, 3.0, 7.5, 11.0, 14.9}) {
    const double k = 2.0 * kPi / 15.0;
    EXPECT_NEAR(psi.evaluate(t).value, 0.4 * (0.5 * t * t + (std::cos(k * t) - 1.0) / (k * k)), 1e-13);
  }
  EXPECT_NEAR(psi.evaluate(15.0).value, 45.0, 1e-12);  // ω T/2
  EXPECT_NEAR(psi.evaluate(15.0).rate, 6.0, 1e-12);
  EXPECT_NEAR(psi.evaluate(15.0).accel, 0.0, 1e-12);
  EXPECT_NEAR(psi.evaluate(7.5).accel, 0.8, 1e-12);  // (ω/T)(1 − cos π) = 2ω/T, the peak
  for (const double t : {20.0, 100.0}) {
    EXPECT_DOUBLE_EQ(psi.evaluate(t).value, 6.0 * t - 45.0);
    EXPECT_EQ(psi.evaluate(t).rate, 6.0);
    EXPECT_EQ(psi.evaluate(t).accel, 0.0);
  }
  const TimeValue rest = psi.evaluate(-1.0);
  EXPECT_EQ(rest.value, 0.0);
  EXPECT_EQ(rest.rate, 0.0);
  EXPECT_EQ(rest.accel, 0.0);
}

TEST(SpinUp, DerivativesMatchCentralDifferences) {
  const SpinUp psi(-2.5, 4.0);
  const double h = 1e-5;
  for (double t = 0.05; t < 6.0; t += 0.37) {
    const TimeValue x = psi.evaluate(t);
    EXPECT_NEAR(x.rate, (psi.evaluate(t + h).value - psi.evaluate(t - h).value) / (2 * h), 1e-8) << t;
    EXPECT_NEAR(x.accel, (psi.evaluate(t + h).rate - psi.evaluate(t - h).rate) / (2 * h), 1e-8) << t;
  }
}

TEST(SpinUp, ContinuousAtTheStartAndTheEndOfTheSpinUp) {
  const SpinUp psi(6.0, 15.0);
  for (const double t : {0.0, 15.0}) {
    const TimeValue before = psi.evaluate(t - 1e-9), after = psi.evaluate(t + 1e-9);
    EXPECT_NEAR(before.value, after.value, 1e-7);
    EXPECT_NEAR(before.rate, after.rate, 1e-7);
    EXPECT_NEAR(before.accel, after.accel, 1e-7);
  }
}

TEST(SpinUp, RejectsBadParameters) {
  EXPECT_THROW(SpinUp(1.0, 0.0), Error);
  EXPECT_THROW(SpinUp(std::nan(""), 1.0), Error);
}

// hub at X_h = (1, 2), node at X_n = (1, 2) + 10 (cos 0.3, sin 0.3).
struct HubCase {
  Eigen::Vector2d hub{1.0, 2.0};
  Eigen::Vector2d node = hub + 10.0 * Eigen::Vector2d(std::cos(0.3), std::sin(0.3));
  HubFrameSensor sensor{hub, node, 0, 3, 4, 1, 2};  // senses: hub rz, node ux, uy, hub ux, uy
  std::vector<double> signals(double psi, const Eigen::Vector2d& hub_u, const Eigen::Vector2d& node_u) const {
    const std::vector<double> d{psi, node_u.x(), node_u.y(), hub_u.x(), hub_u.y()}, v(5, 0.0);
    std::vector<double> out(2, 99.0);
    sensor.evaluate({0.0, d, v, {}, {}, {}, out});
    return out;
  }
};

TEST(HubFrame, RigidMotionOfHubAndNodeGivesNoDisplacement) {
  const HubCase c;
  for (const double psi : {0.0, 0.7, -2.0, 9.0}) {
    const Eigen::Vector2d move(0.3, -1.1);
    const Eigen::Vector2d node_u = move + Eigen::Rotation2Dd(psi) * (c.node - c.hub) - (c.node - c.hub);
    const auto s = c.signals(psi, move, node_u);
    EXPECT_NEAR(s[0], 0.0, 1e-13);
    EXPECT_NEAR(s[1], 0.0, 1e-13);
  }
}

TEST(HubFrame, DeflectionAcrossAndAlongTheRotatedSpan) {
  const HubCase c;
  const double psi = 1.2, along = -0.02, across = 0.35;
  const Eigen::Vector2d e = (c.node - c.hub).normalized(), n(-e.y(), e.x());
  // The node sits at the rotated span plus (along e + across n), turned with the hub.
  const Eigen::Vector2d x = c.hub + Eigen::Rotation2Dd(psi) * ((c.node - c.hub) + along * e + across * n);
  const auto s = c.signals(psi, Eigen::Vector2d::Zero(), x - c.node);
  EXPECT_NEAR(s[0], along, 1e-13);
  EXPECT_NEAR(s[1], across, 1e-13);
}

TEST(HubFrame, AppliesNoForceAndSensesTheHubRotation) {
  const HubCase c;
  EXPECT_TRUE(c.sensor.coupling().acts_on.empty());
  ASSERT_EQ(c.sensor.coupling().senses.size(), 5u);
  EXPECT_EQ(c.sensor.coupling().senses[0], 0);
  EXPECT_THROW(HubFrameSensor(c.hub, c.hub, 0, {}, {}, 1, 2), Error);
}

}  // namespace
}  // namespace strand::prescribed_motions
