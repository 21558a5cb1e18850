// Tests of the rest-to-rest desired paths: end conditions, analytic derivatives against
// central finite differences of the value, Eq. 8 of the slewing note, continuity at T.
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "controllers/paths/rest_to_rest_cubic.hpp"
#include "controllers/paths/rest_to_rest_cycloidal.hpp"
#include "controllers/paths/rest_to_rest_quintic.hpp"
#include "core/api/error.hpp"

namespace strand::paths {
namespace {

constexpr double kPi = std::numbers::pi;

struct PathCase {
  std::string name;
  std::function<std::unique_ptr<TimeFunction>(double theta_s, double theta_e, double t_end,
                                              double t_start)>
      make;
  bool accel_continuous_at_ends;
};

std::vector<PathCase> all_paths() {
  return {
      {"quintic",
       [](double a, double b, double T, double t0) {
         return std::make_unique<RestToRestQuintic>(a, b, T, t0);
       },
       true},
      {"cubic",
       [](double a, double b, double T, double t0) {
         return std::make_unique<RestToRestCubic>(a, b, T, t0);
       },
       false},
      {"cycloidal",
       [](double a, double b, double T, double t0) {
         return std::make_unique<RestToRestCycloidal>(a, b, T, t0);
       },
       true},
  };
}

struct Manoeuvre {
  double theta_start, theta_end, t_end, t_start;
};

const Manoeuvre kManoeuvres[] = {
    {0.0, kPi / 2, 5.0, 0.0},   // the note's example
    {1.0, -2.5, 3.0, 0.5},      // clockwise, delayed start
    {-0.3, 7.0, 40.0, 10.0},    // long and large
};

TEST(Paths, EndConditions) {
  for (const PathCase& path_case : all_paths()) {
    for (const Manoeuvre& m : kManoeuvres) {
      SCOPED_TRACE(path_case.name);
      const auto path = path_case.make(m.theta_start, m.theta_end, m.t_end, m.t_start);
      const double tol = 1e-12 * (1.0 + std::abs(m.theta_start) + std::abs(m.theta_end));
      const TimeValue start = path->evaluate(m.t_start);
      const TimeValue end = path->evaluate(m.t_end);
      EXPECT_NEAR(start.value, m.theta_start, tol);
      EXPECT_NEAR(start.rate, 0.0, tol);
      EXPECT_NEAR(end.value, m.theta_end, tol);
      EXPECT_NEAR(end.rate, 0.0, tol);
      if (path_case.accel_continuous_at_ends) {
        EXPECT_NEAR(start.accel, 0.0, tol);
        EXPECT_NEAR(end.accel, 0.0, tol);
      }
      // Before the start: the start state. After the end: the end state (Eq. 9).
      for (double before : {m.t_start - 1e-9, m.t_start - 3.0, -1e6}) {
        const TimeValue early = path->evaluate(before);
        EXPECT_EQ(early.value, m.theta_start);
        EXPECT_EQ(early.rate, 0.0);
        EXPECT_EQ(early.accel, 0.0);
      }
      for (double after : {m.t_end + 1e-9, m.t_end + 3.0, 1e6}) {
        const TimeValue late = path->evaluate(after);
        EXPECT_EQ(late.value, m.theta_end);
        EXPECT_EQ(late.rate, 0.0);
        EXPECT_EQ(late.accel, 0.0);
      }
    }
  }
}

TEST(Paths, CubicAccelerationJumpsAtEnds) {
  const double rise = 2.0, D = 4.0;
  const RestToRestCubic path(1.0, 1.0 + rise, 5.0, 1.0);
  EXPECT_NEAR(path.evaluate(1.0).accel, 6.0 * rise / (D * D), 1e-12);
  EXPECT_NEAR(path.evaluate(5.0).accel, -6.0 * rise / (D * D), 1e-12);
  EXPECT_EQ(path.evaluate(5.0 + 1e-12).accel, 0.0);
}

TEST(Paths, DerivativesMatchCentralDifferencesOfValue) {
  for (const PathCase& path_case : all_paths()) {
    for (const Manoeuvre& m : kManoeuvres) {
      SCOPED_TRACE(path_case.name);
      const auto path = path_case.make(m.theta_start, m.theta_end, m.t_end, m.t_start);
      const double D = m.t_end - m.t_start;
      const double h = 1e-3 * D;
      const double rise = std::abs(m.theta_end - m.theta_start);
      for (int i = 1; i < 50; ++i) {
        const double t = m.t_start + D * i / 50.0;  // the stencil stays inside the manoeuvre
        auto value = [&](double offset) { return path->evaluate(t + offset).value; };
        auto rate = [&](double offset) { return path->evaluate(t + offset).rate; };
        const TimeValue exact = path->evaluate(t);
        // Fourth-order central differences.
        const double rate_fd =
            (-value(2 * h) + 8 * value(h) - 8 * value(-h) + value(-2 * h)) / (12 * h);
        const double accel_fd = (-value(2 * h) + 16 * value(h) - 30 * value(0.0) +
                                 16 * value(-h) - value(-2 * h)) /
                                (12 * h * h);
        const double accel_from_rate =
            (-rate(2 * h) + 8 * rate(h) - 8 * rate(-h) + rate(-2 * h)) / (12 * h);
        // Scales: peak rate ~ Δ/D, peak acceleration ~ Δ/D².
        EXPECT_NEAR(rate_fd, exact.rate, 1e-8 * rise / D) << "t = " << t;
        EXPECT_NEAR(accel_fd, exact.accel, 1e-7 * rise / (D * D)) << "t = " << t;
        EXPECT_NEAR(accel_from_rate, exact.accel, 1e-8 * rise / (D * D)) << "t = " << t;
      }
    }
  }
}

TEST(Paths, ContinuityAtStartAndEnd) {
  for (const PathCase& path_case : all_paths()) {
    for (const Manoeuvre& m : kManoeuvres) {
      SCOPED_TRACE(path_case.name);
      const auto path = path_case.make(m.theta_start, m.theta_end, m.t_end, m.t_start);
      const double D = m.t_end - m.t_start;
      const double rise = std::abs(m.theta_end - m.theta_start);
      const double eps = 1e-7 * D;
      for (double t_joint : {m.t_start, m.t_end}) {
        const TimeValue left = path->evaluate(t_joint - eps);
        const TimeValue right = path->evaluate(t_joint + eps);
        EXPECT_NEAR(left.value, right.value, 1e-6 * rise);
        EXPECT_NEAR(left.rate, right.rate, 1e-6 * rise / D);
        // The jerk may jump (cycloidal: (2π)² Δ/D³), so the acceleration changes by
        // O(jerk · eps) across the joint.
        if (path_case.accel_continuous_at_ends) {
          EXPECT_NEAR(left.accel, right.accel, 1e-4 * rise / (D * D));
        }
      }
    }
  }
}

TEST(Paths, QuinticMatchesEq8) {
  // 90° in T = 5 (Eqs. 6–7): a0 = a1 = a2 = 0, a3 = 0.12566371, a4 = −0.03769911,
  // a5 = 0.00301593 (Eq. 8, printed to 8 decimals).
  const RestToRestQuintic path(0.0, kPi / 2, 5.0);
  const auto& a = path.coefficients();
  const double half_last_digit = 0.5e-8;
  EXPECT_NEAR(a[0], 0.0, 1e-14);
  EXPECT_NEAR(a[1], 0.0, 1e-14);
  EXPECT_NEAR(a[2], 0.0, 1e-14);
  EXPECT_NEAR(a[3], 0.12566371, half_last_digit);
  EXPECT_NEAR(a[4], -0.03769911, half_last_digit);
  EXPECT_NEAR(a[5], 0.00301593, half_last_digit);
  // And the closed form a3 = 10Δ/T³, a4 = −15Δ/T⁴, a5 = 6Δ/T⁵.
  const double rise = kPi / 2;
  EXPECT_NEAR(a[3], 10.0 * rise / std::pow(5.0, 3), 1e-15);
  EXPECT_NEAR(a[4], -15.0 * rise / std::pow(5.0, 4), 1e-15);
  EXPECT_NEAR(a[5], 6.0 * rise / std::pow(5.0, 5), 1e-15);
}

TEST(Paths, QuinticGeneralEndStates) {
  // Non-rest end states: the solved polynomial must reproduce all six end conditions.
  const TimeValue start{0.4, -1.2, 3.0};
  const TimeValue end{-2.0, 0.7, -5.0};
  const double D = 2.5;
  const auto a = RestToRestQuintic::solve_coefficients(start, end, D);
  auto value = [&](double tau) {
    double sum = 0.0;
    for (int k = 5; k >= 0; --k) sum = sum * tau + a[k];
    return sum;
  };
  auto rate = [&](double tau) {
    double sum = 0.0;
    for (int k = 5; k >= 1; --k) sum = sum * tau + k * a[k];
    return sum;
  };
  auto accel = [&](double tau) {
    double sum = 0.0;
    for (int k = 5; k >= 2; --k) sum = sum * tau + k * (k - 1) * a[k];
    return sum;
  };
  EXPECT_NEAR(value(0.0), start.value, 1e-12);
  EXPECT_NEAR(rate(0.0), start.rate, 1e-12);
  EXPECT_NEAR(accel(0.0), start.accel, 1e-12);
  EXPECT_NEAR(value(D), end.value, 1e-12);
  EXPECT_NEAR(rate(D), end.rate, 1e-12);
  EXPECT_NEAR(accel(D), end.accel, 1e-11);
}

TEST(Paths, CubicGeneralEndStates) {
  const TimeValue start{0.4, -1.2, 0.0};
  const TimeValue end{-2.0, 0.7, 0.0};
  const double D = 2.5;
  const auto a = RestToRestCubic::solve_coefficients(start, end, D);
  EXPECT_NEAR(a[0] + D * (a[1] + D * (a[2] + D * a[3])), end.value, 1e-12);
  EXPECT_NEAR(a[1] + D * (2 * a[2] + D * 3 * a[3]), end.rate, 1e-12);
  EXPECT_EQ(a[0], start.value);
  EXPECT_EQ(a[1], start.rate);
}

TEST(Paths, CycloidalMidpoint) {
  // Half-way: half the rise, peak rate 2Δ/D, zero acceleration.
  const RestToRestCycloidal path(1.0, 3.0, 4.0, 2.0);
  const TimeValue mid = path.evaluate(3.0);
  EXPECT_NEAR(mid.value, 2.0, 1e-14);
  EXPECT_NEAR(mid.rate, 2.0 * 2.0 / 2.0, 1e-14);
  EXPECT_NEAR(mid.accel, 0.0, 1e-13);
}

TEST(Paths, RejectEmptyManoeuvre) {
  EXPECT_THROW(RestToRestQuintic(0.0, 1.0, 0.0), Error);
  EXPECT_THROW(RestToRestCubic(0.0, 1.0, 1.0, 2.0), Error);
  EXPECT_THROW(RestToRestCycloidal(0.0, 1.0, NAN), Error);
  EXPECT_THROW(RestToRestQuintic::solve_coefficients({}, {}, -1.0), Error);
}

}  // namespace
}  // namespace strand::paths
