// The energy_momentum integrator on a free flexible beam in large motion (no constraints, no
// loads): kinetic + strain energy, linear momentum and angular momentum about the origin stay
// constant to round-off at Newton tolerance 1e-12, Newton converges quadratically with the
// exact ∂P_alg/∂d1, and newmark (trapezoidal rule) on the same motion does not conserve.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/api/error.hpp"
#include "core/assembly/system.hpp"
#include "test_support.hpp"

namespace strand {
namespace {

// The flying-beam section (EA = GA = 1e4, EI = 100, ρA = 1, ρI = 10), L = 10 along (0.6, 0.8),
// started with a tumbling, bending velocity field: a spin about the middle plus kicks.
const std::string kFreeBeam = R"(
model:
  element_sets:
    - {name: beam, type: svq_beam2d, line: {from: [0, 0], to: [6, 8], elements: 10},
       E: 10000, G: 10000, A: 1, I: 0.01, rho: 1, rotary_inertia: 10}
initial_conditions:
  - {node: beam.start, dof: ux, v: 4}
  - {node: beam.start, dof: uy, v: -3}
  - {node: beam.end, dof: ux, v: -4}
  - {node: beam.end, dof: uy, v: 5}
  - {node: beam.5, dof: rz, v: 2}
  - {node: beam.3, dof: ux, v: 1.5}
integrator: {type: energy_momentum, tolerance: 1.0e-12, line_search: false}
run: {t_end: 20, dt: 0.05}
)";

struct Invariants {
  double energy;
  Eigen::Vector2d linear;
  double angular;
};

Invariants invariants(System& system, const State& s) {
  const System::Momenta m = system.momenta(s.t, s.d, s.v);
  return {system.kinetic_energy(s.t, s.v) + system.strain_energy(s.t, s.d), m.linear, m.angular};
}

struct Drift {
  double energy = 0.0, linear = 0.0, angular = 0.0;  // max relative deviation from t = 0
  double strain_energy_peak = 0.0;                   // largest stored energy met (large motion)
  std::vector<std::vector<double>> residuals;        // Newton history of every step
  bool completed = true;
};

Drift run(const std::vector<std::string>& overrides, int steps) {
  Scenario sc = test::scenario_from_text(kFreeBeam, overrides);
  System system(sc.model, sc.run.solver);
  State s = system.initial_state();
  EXPECT_TRUE(sc.integrator->start(system, s).converged);
  const Invariants first = invariants(system, s);
  Drift drift;
  for (int i = 0; i < steps; ++i) {
    const StepReport r = sc.integrator->step(system, s, sc.run.dt);
    drift.residuals.push_back(r.residual_norms);
    if (!r.converged) {
      drift.completed = false;
      break;
    }
    const Invariants now = invariants(system, s);
    drift.energy = std::max(drift.energy, std::abs(now.energy - first.energy) / first.energy);
    drift.linear = std::max(drift.linear, (now.linear - first.linear).norm() / first.linear.norm());
    drift.angular = std::max(drift.angular, std::abs(now.angular - first.angular) / std::abs(first.angular));
    drift.strain_energy_peak = std::max(drift.strain_energy_peak, system.strain_energy(s.t, s.d) / first.energy);
  }
  return drift;
}

TEST(EnergyMomentum, FreeBeamKeepsEnergyAndMomentaToRoundOff) {
  const Drift em = run({}, 400);  // 400 steps of 0.05: several tumbles
  ASSERT_TRUE(em.completed);
  std::printf("[ info     ] energy_momentum, 400 steps: max relative drift energy %.2e, linear momentum %.2e, "
              "angular momentum %.2e; peak strain energy %.1f %% of the total\n",
              em.energy, em.linear, em.angular, 100.0 * em.strain_energy_peak);
  EXPECT_LT(em.energy, 1e-10);
  EXPECT_LT(em.linear, 1e-10);
  EXPECT_LT(em.angular, 1e-10);
  EXPECT_GT(em.strain_energy_peak, 0.01);  // a flexible motion, not a rigid one
}

TEST(EnergyMomentum, NewmarkOnTheSameMotionDoesNotConserve) {
  const Drift nm = run({"integrator={type: newmark, tolerance: 1.0e-12, line_search: false}"}, 400);
  std::printf("[ info     ] newmark (β = 1/4, γ = 1/2), %s: max relative drift energy %.2e, linear momentum %.2e, "
              "angular momentum %.2e\n",
              nm.completed ? "400 steps" : "failed", nm.energy, nm.linear, nm.angular);
  // The trapezoidal rule keeps the linear momentum (internal forces have no resultant) but
  // neither the energy nor the angular momentum of a nonlinear motion.
  EXPECT_LT(nm.linear, 1e-10);
  EXPECT_GT(std::max(nm.energy, nm.angular), 1e-6);
}

TEST(EnergyMomentum, NewtonConvergesQuadratically) {
  // Newton on the step's residual R(d1) = F_m − P_alg(d0, d1) − (2/Δt²) M (Δq − Δt v0),
  // done here by hand from the integrator's predictor so that the corrections |Δd1| (the
  // errors of the iterates) are seen, over Δt = 0.1 steps (several iterations each).
  Scenario sc = test::scenario_from_text(kFreeBeam, {"run.dt=0.1"});
  System system(sc.model, sc.run.solver);
  State s = system.initial_state();
  ASSERT_TRUE(sc.integrator->start(system, s).converged);
  const double dt = 0.1;
  const MatrixCoefficients j{2.0 / (dt * dt), 1.0 / dt, 1.0};
  Vector f, r, dd, d1, dq;
  std::vector<double> orders;
  for (int step = 0; step < 40; ++step) {
    d1 = s.d + dt * s.v + (0.5 * dt * dt) * s.a;
    std::vector<double> corrections, residuals;
    for (int i = 0; i < 12; ++i) {
      system.evaluate_algorithmic(s.t, s.t + dt, s.d, d1, f, &j);
      system.algorithmic_increment(s.d, d1, dq);
      r = f - (2.0 / (dt * dt)) * (system.mass_matrix() * Vector(dq - dt * s.v));
      residuals.push_back(r.norm());
      ASSERT_TRUE(system.factorize());
      system.solve(r, dd);
      d1 += dd;
      corrections.push_back(dd.norm());
      if (dd.norm() < 1e-13 * (1.0 + d1.norm())) break;
    }
    // Observed order from the last three corrections above round-off.
    std::size_t n = corrections.size();
    while (n > 0 && corrections[n - 1] < 1e-11) --n;
    if (n >= 3) orders.push_back(std::log(corrections[n - 1] / corrections[n - 2]) /
                                 std::log(corrections[n - 2] / corrections[n - 3]));
    if (step == 10) {
      std::printf("[ info     ] step 11 (Δt = 0.1): |Δd1| =");
      for (const double c : corrections) std::printf(" %.2e", c);
      std::printf("\n[ info     ]                   ||R|| =");
      for (const double c : residuals) std::printf(" %.2e", c);
      std::printf("\n");
    }
    // Accept: v1 = 2 Δq/Δt − v0, a = (v1 − v0)/Δt.
    system.algorithmic_increment(s.d, d1, dq);
    const Vector v1 = (2.0 / dt) * dq - s.v;
    s.a = (v1 - s.v) / dt;
    s.v = v1;
    s.d = d1;
    s.t += dt;
  }
  std::sort(orders.begin(), orders.end());
  ASSERT_GE(orders.size(), 30u);
  std::printf("[ info     ] observed order from the corrections: median %.2f, lowest %.2f (%zu steps)\n",
              orders[orders.size() / 2], orders.front(), orders.size());
  EXPECT_GT(orders[orders.size() / 2], 1.8);
}

TEST(EnergyMomentum, RefusesElementsWithoutTheConservingInterface) {
  const std::string springs = R"(
model:
  nodes: [{name: a, x: 0, y: 0}, {name: b, x: 1, y: 0}]
  element_sets:
    - {name: springs, type: linear_spring, connectivity: [[a, b]], k: 10}
    - {name: masses, type: point_mass, connectivity: [[a], [b]], m: 1}
integrator: {type: energy_momentum}
run: {t_end: 1, dt: 0.1}
)";
  Scenario sc = test::scenario_from_text(springs);
  System system(sc.model, sc.run.solver);
  State s = system.initial_state();
  try {
    sc.integrator->start(system, s);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("energy_momentum"), std::string::npos) << message;
    EXPECT_NE(message.find("'springs'"), std::string::npos) << message;
    EXPECT_NE(message.find("'linear_spring'"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace strand
