// The slewing note (Eischen, Silverberg & Wang) reproduced: apps/scenarios/slewing/*.yaml
// against the note's statements and against independent predictions (sampled impulse,
// trapezoidal-rule period), and Newton's quadratic convergence with the controller tangent.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/linalg/banded_lu_solver.hpp"
#include "core/run/run_driver.hpp"
#include "test_support.hpp"

namespace strand {
namespace {

const std::string kOpenLoop = STRAND_SOURCE_DIR "/apps/scenarios/slewing/open_loop.yaml";
const std::string kClosedLoop = STRAND_SOURCE_DIR "/apps/scenarios/slewing/closed_loop.yaml";

Scenario load(const std::string& file, const std::vector<std::string>& overrides = {}) {
  ScenarioDocument doc = ScenarioDocument::load_file(file);
  for (const auto& o : overrides) doc.apply_override(o);
  return build_scenario(std::move(doc), test::builtin_registry());
}

// A recorded run: column name → values.
struct History {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  RunReport report;
  std::vector<double> column(const std::string& name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name;
    std::vector<double> out;
    for (const auto& r : rows) out.push_back(r[it - names.begin()]);
    return out;
  }
};

History run(const std::string& file, const std::vector<std::string>& overrides = {}) {
  Scenario sc = load(file, overrides);
  System system(sc.model, sc.run.solver);
  History h;
  h.names.push_back("t");
  for (const auto& p : sc.output.probes) h.names.push_back(p.name);
  h.report = run_time_loop(sc, system, [&](const std::vector<double>& row) { h.rows.push_back(row); });
  EXPECT_TRUE(h.report.completed) << h.report.message;
  return h;
}

// Rigid-body moment of inertia of the discretized beam about the hinge: rᵀ M r with r the
// velocity field of a unit rotation about the origin (ux = −y, uy = x, rz = 1).
double hinge_inertia(System& system) {
  Vector r(system.size());
  const Model& m = system.model();
  for (int e = 0; e < system.size(); ++e) {
    const DofId d = system.dofs().dof(e);
    const auto& x = m.nodes[m.dof_node(d)].position;
    const std::string& name = m.dof_name(d);
    r[e] = name == "ux" ? -x.y() : name == "uy" ? x.x() : 1.0;
  }
  return r.dot(system.mass_matrix() * r);
}

// Lowest non-zero natural frequency of the linearized model at the reference configuration.
double first_flexible_omega(const std::string& file) {
  Scenario sc = load(file);
  System system(sc.model, sc.run.solver);
  const State s = system.initial_state();
  Vector f;
  const MatrixCoefficients stiffness{0.0, 0.0, 1.0};
  system.evaluate(0.0, s.d, s.v, f, &stiffness);
  // The open-loop controller has no feedback, so K is the beam's symmetric stiffness.
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> eig(Matrix(system.jacobian()), Matrix(system.mass_matrix()));
  for (int i = 0; i < eig.eigenvalues().size(); ++i)
    if (eig.eigenvalues()[i] > 1e-6) return std::sqrt(eig.eigenvalues()[i]);
  return 0.0;
}

// Mean period from the zero crossings of x(t) for t > t_from (linear interpolation).
double mean_period(const std::vector<double>& t, const std::vector<double>& x, double t_from) {
  std::vector<double> crossings;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i - 1] > t_from && (x[i - 1] < 0.0) != (x[i] < 0.0))
      crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * x[i - 1] / (x[i - 1] - x[i]));
  EXPECT_GE(crossings.size(), 6u);
  return 2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

TEST(SlewingOpenLoop, TipDeflectionReachesAboutFour) {
  // Note, Section 5: "very large transverse bending deflections of ±4 compared to L = 10".
  const History h = run(kOpenLoop);
  const auto t = h.column("t"), v = h.column("v");
  double peak = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] <= 5.0) peak = std::max(peak, std::abs(v[i]));
  EXPECT_GT(peak, 3.5);
  EXPECT_LT(peak, 4.5);
  EXPECT_EQ(h.report.steps, 100);  // every step at the note's Δt = 0.3
  EXPECT_TRUE(h.report.cuts.empty());
}

TEST(SlewingOpenLoop, DriftAfterTheManeuverIsTheSampledTorqueImpulse) {
  // With Δt = 0.3 the step [4.8, 5.1] straddles T = 5: the trapezoidal impulse of the sampled
  // torque is not zero, so the beam keeps the angular momentum H = Σ (M_n + M_n+1)/2 Δt and
  // drifts at H / I_hinge. With Δt = 0.25 (T a multiple of Δt) the impulse vanishes.
  for (const double dt : {0.3, 0.25}) {
    const History h = run(kOpenLoop, {"run.dt=" + std::to_string(dt)});
    const auto t = h.column("t"), m = h.column("M"), theta = h.column("theta");
    double impulse = 0.0;
    for (std::size_t i = 1; i < t.size(); ++i) impulse += 0.5 * (m[i] + m[i - 1]) * (t[i] - t[i - 1]);
    // Least-squares slope of θ(t) for t > 8.
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] > 8.0) {
        n += 1;
        sx += t[i];
        sy += theta[i];
        sxx += t[i] * t[i];
        sxy += t[i] * theta[i];
      }
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    Scenario sc = load(kOpenLoop);
    System system(sc.model, sc.run.solver);
    const double drift = impulse / hinge_inertia(system);
    if (dt == 0.3) {
      EXPECT_LT(impulse, -1.0);  // a visible impulse (the note's figure shows none)
      EXPECT_NEAR(slope, drift, 0.05 * std::abs(drift)) << "impulse " << impulse;
    } else {
      EXPECT_NEAR(impulse, 0.0, 1e-9);
      EXPECT_LT(std::abs(slope), 1e-4);
    }
  }
}

TEST(SlewingOpenLoop, FineStepOscillatesAboutTheTargetAngle) {
  // Note: "after the maneuver period (T = 5), the connecting angle oscillates about the desired
  // value θ0 = π/2". True once the time step resolves the motion.
  const History h = run(kOpenLoop, {"run.dt=0.01"});
  const auto t = h.column("t"), theta = h.column("theta");
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] > 8.0) {
      sum += theta[i];
      ++n;
    }
  EXPECT_NEAR(sum / n, std::numbers::pi / 2.0, 0.01);
}

TEST(SlewingOpenLoop, PeriodIsTheTrapezoidalRulesElongatedPeriod) {
  // The trapezoidal rule advances a linear oscillator of frequency ω with the numerical
  // frequency ω̄ = (2/Δt) atan(ωΔt/2): at Δt = 0.3 the period 2π/ω ≈ 1.29 becomes ≈ 1.49.
  const double omega = first_flexible_omega(kOpenLoop);
  EXPECT_NEAR(2.0 * std::numbers::pi / omega, 1.289, 0.02);  // the note's T_f (Euler–Bernoulli)
  for (const double dt : {0.3, 0.05}) {
    const History h = run(kOpenLoop, {"run.dt=" + std::to_string(dt)});
    const double measured = mean_period(h.column("t"), h.column("v"), 8.0);
    const double predicted = 2.0 * std::numbers::pi * dt / (2.0 * std::atan(omega * dt / 2.0));
    EXPECT_NEAR(measured, predicted, 0.03 * predicted) << "dt " << dt;
  }
}

TEST(SlewingClosedLoop, DampingRisesWithAlpha1) {
  // Note, Fig. 3: stable for 0 <= α1 <= 0.3, "as α1 increases, the damping rate increases".
  double previous = std::numeric_limits<double>::infinity();
  for (const double a1 : {0.0, 0.1, 0.2, 0.3}) {
    const History h = run(kClosedLoop, {"controllers.slew.alpha1=" + std::to_string(a1)});
    const auto t = h.column("t"), v = h.column("v");
    double late = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] > 15.0) late = std::max(late, std::abs(v[i]));
    EXPECT_LT(late, previous) << "alpha1 " << a1;
    previous = late;
  }
  EXPECT_LT(previous, 1e-2);  // α1 = 0.3: suppressed after a few oscillations (open loop: ±1.3)
}

TEST(SlewingClosedLoop, LargeCollocationGainIsUnstable) {
  // Note, Fig. 5: "Instability arises as the collocation parameter increases beyond critical
  // levels". At β_c = 0.3 the motion decays; at β_c = 1 it grows until the beam whips round.
  const History stable = run(kClosedLoop);
  const auto v = stable.column("v");
  EXPECT_LT(std::abs(v.back()), 1e-2);
  Scenario sc = load(kClosedLoop, {"controllers.slew.beta_c=1.0"});
  System system(sc.model, sc.run.solver);
  double late_peak = 0.0;
  const RunReport r = run_time_loop(sc, system, [&](const std::vector<double>& row) {
    if (row[0] > 8.0) late_peak = std::max(late_peak, std::abs(row[7]));  // column 7: v
  });
  EXPECT_GT(late_peak, 10.0);  // larger than the maneuver's own ±4
  (void)r;
}

// Residual histories of the first steps of the closed-loop case.
// A step that fails stops the sequence (its history is the last one).
std::vector<std::vector<double>> residual_histories(Scenario& sc, int steps) {
  System system(sc.model, sc.run.solver);
  State s = system.initial_state();
  EXPECT_TRUE(sc.integrator->start(system, s).converged);
  std::vector<std::vector<double>> out;
  for (int i = 0; i < steps; ++i) {
    const StepReport r = sc.integrator->step(system, s, sc.run.dt);
    out.push_back(r.residual_norms);
    if (!r.converged) break;
    system.accept_step(s.t, s.d, s.v, sc.run.dt);
  }
  return out;
}

// Terminal observed order of each step, log(r_n/r_n−1) / log(r_n−1/r_n−2) from its last three
// residuals, where the last one is still above round-off (1e-12 of the first) and they fall.
std::vector<double> observed_orders(const std::vector<std::vector<double>>& histories) {
  std::vector<double> orders;
  for (const auto& r : histories) {
    const std::size_t n = r.size();
    if (n < 4 || r[n - 1] < 1e-12 * r[0] || !(r[n - 1] < r[n - 2] && r[n - 2] < r[n - 3])) continue;
    orders.push_back(std::log(r[n - 1] / r[n - 2]) / std::log(r[n - 2] / r[n - 3]));
  }
  std::sort(orders.begin(), orders.end());
  return orders;
}

// A controller around the scenario's, which a test changes or watches.
class WrappedController : public Controller {
 public:
  explicit WrappedController(PluginPtr<Controller> inner) : inner_(std::move(inner)) {}
  const Coupling& coupling() const override { return inner_->coupling(); }
  const std::vector<std::string>& signal_names() const override { return inner_->signal_names(); }

 protected:
  PluginPtr<Controller> inner_;
};

// The shadow_beam controller with its tangent withheld from Newton.
class WithoutTangent final : public WrappedController {
 public:
  using WrappedController::WrappedController;
  void evaluate(const ControllerEvaluation& e) const override {
    inner_->evaluate(ControllerEvaluation{e.t, e.d, e.v, e.f, {}, {}, e.signals});
    std::fill(e.df_dd.begin(), e.df_dd.end(), 0.0);
    std::fill(e.df_dv.begin(), e.df_dv.end(), 0.0);
  }
};

TEST(SlewingClosedLoop, NewtonConvergesQuadraticallyWithTheControllerTangent) {
  // Plain Newton (no line search) with the note's tolerance and predictor a(0) = 0, through
  // the maneuver: from the two-step predictor's closer start, fewer iterations are left in
  // the asymptotic range to estimate an order from.
  Scenario exact = load(kClosedLoop, {"integrator.line_search=false", "integrator.predictor=zero"});
  const auto histories = residual_histories(exact, 17);  // through T = 5
  ASSERT_EQ(histories.size(), 17u);
  std::size_t iterations = 0;
  for (const auto& h : histories) iterations += h.size() - 1;
  const auto orders = observed_orders(histories);
  ASSERT_GE(orders.size(), 10u);
  EXPECT_GT(orders[orders.size() / 2], 1.8) << "median observed order";

  // Control: the same steps without ∂M/∂d and ∂M/∂v in the Newton matrix converge linearly.
  Scenario crippled =
      load(kClosedLoop, {"integrator.line_search=false", "integrator.predictor=zero", "integrator.max_iterations=200"});
  auto& f = crippled.model.forces[0];
  f.controller = PluginPtr<Controller>(std::make_unique<WithoutTangent>(std::move(f.controller)), nullptr);
  const auto slow = residual_histories(crippled, 17);
  std::size_t slow_iterations = 0;
  for (const auto& h : slow) slow_iterations += h.size() - 1;
  // Either a step fails outright or it takes far more iterations: no quadratic convergence.
  EXPECT_TRUE(slow.size() < 17u || slow_iterations > 3 * iterations)
      << slow.size() << " steps, " << slow_iterations << " vs " << iterations << " iterations";
  const auto slow_orders = observed_orders(slow);
  if (!slow_orders.empty()) {
    EXPECT_LT(slow_orders[slow_orders.size() / 2], 1.3);
  }
}

// Counts the controller's evaluations with and without its tangent: an evaluation that
// assembles the Newton matrix asks for ∂F/∂d, one of the residual alone does not.
class CountingEvaluations final : public WrappedController {
 public:
  using WrappedController::WrappedController;
  void evaluate(const ControllerEvaluation& e) const override {
    ++(e.df_dd.empty() ? force_only : with_tangent);
    inner_->evaluate(e);
  }
  mutable int with_tangent = 0, force_only = 0;
};

// Where quadratic convergence predicts that an iterate ends the step, Newton evaluates its
// residual without assembling the matrix: through the maneuver most steps end on such an
// evaluation, and every factorization still has a matrix of its own iterate (the run converges
// quadratically, the test above).
TEST(SlewingClosedLoop, AStepsConfirmingEvaluationAssemblesNoMatrix) {
  Scenario sc = load(kClosedLoop);
  auto& f = sc.model.forces[0];
  auto counting = std::make_unique<CountingEvaluations>(std::move(f.controller));
  const CountingEvaluations& count = *counting;
  f.controller = PluginPtr<Controller>(std::move(counting), nullptr);
  System system(sc.model, sc.run.solver);
  State s = system.initial_state();
  ASSERT_TRUE(sc.integrator->start(system, s).converged);
  const int steps = 30;
  int force_only = 0, assemblies = 0, evaluations_before = 0;
  for (int i = 0; i < steps; ++i) {
    const int tangent0 = count.with_tangent, force0 = count.force_only;
    const StepReport r = sc.integrator->step(system, s, sc.run.dt);
    ASSERT_TRUE(r.converged) << r.message;
    system.accept_step(s.t, s.d, s.v, sc.run.dt);
    const int tangent = count.with_tangent - tangent0, alone = count.force_only - force0;
    EXPECT_GE(tangent, r.iterations) << "step " << i << ": a factorization without a matrix of its own";
    EXPECT_LE(alone, 2) << "step " << i;
    force_only += alone;
    assemblies += tangent;
    evaluations_before += 1 + r.iterations + r.line_search_cuts;  // every evaluation assembled a matrix before
  }
  EXPECT_GE(force_only, steps / 2);
  EXPECT_LT(assemblies, evaluations_before - steps / 2);
}

// After the maneuver the modes far above 1/Δt ring on undamped under the trapezoidal rule,
// their accelerations flipping sign every step. The two-step predictor a(0) = a_{n−1} starts
// Newton on that flip: the same run (to the Newton tolerance) in under half the iterations
// of the note's a(0) = 0, and without line-search cuts.
TEST(SlewingClosedLoop, TwoStepPredictorGivesTheSameRunInUnderHalfTheIterations) {
  const std::vector<std::string> fig6 = {"controllers.slew.alpha2=0", "run.t_end=60"};
  auto with = [&](const std::string& predictor) {
    std::vector<std::string> o = fig6;
    o.push_back("integrator.predictor=" + predictor);
    return run(kClosedLoop, o);
  };
  const History zero = with("zero"), constant = with("constant"), two_step = with("two_step");
  for (const History* h : {&constant, &two_step}) {
    ASSERT_EQ(h->rows.size(), zero.rows.size());
    for (const char* name : {"theta", "u", "v", "M", "fuel"}) {
      const auto a = zero.column(name), b = h->column(name);
      double scale = 0.0, diff = 0.0;
      for (std::size_t i = 0; i < a.size(); ++i) {
        scale = std::max(scale, std::abs(a[i]));
        diff = std::max(diff, std::abs(a[i] - b[i]));
      }
      EXPECT_LT(diff, 1e-6 * scale) << name << ": the predictors' runs differ by " << diff << " of " << scale;
    }
  }
  EXPECT_LT(2 * two_step.report.newton_iterations, zero.report.newton_iterations)
      << two_step.report.newton_iterations << " vs " << zero.report.newton_iterations;
  EXPECT_EQ(two_step.report.line_search_cuts, 0);
  EXPECT_GT(zero.report.line_search_cuts, 100);
}

}  // namespace
}  // namespace strand

namespace strand {
namespace {

// The controller couples the root rotation to the tip: "auto" factors the Newton matrix by the
// banded LU with that one equation as its border (block LU through the Schur complement), and
// the System assembles it in the band, the controller's far entries in the border's slots. The
// run is KLU's (a compressed matrix) to round-off, through the maneuver and the vibration after it.
TEST(SlewingClosedLoop, BorderedBandedSolverGivesKlusRun) {
  Scenario sc = load(kClosedLoop);
  System probe_system(sc.model, sc.run.solver);
  const auto& banded = dynamic_cast<const BandedLuSolver&>(probe_system.solver());
  ASSERT_EQ(banded.border().size(), 1u);
  EXPECT_EQ(probe_system.dofs().dof(banded.border()[0]), sc.model.dof(0, "rz")) << "the root rotation";
  EXPECT_TRUE(probe_system.assembles_in_band());

  const History klu = run(kClosedLoop, {"run.solver=klu"}), bordered = run(kClosedLoop);
  ASSERT_EQ(klu.rows.size(), bordered.rows.size());
  EXPECT_EQ(klu.report.newton_iterations, bordered.report.newton_iterations);
  for (const char* name : {"theta", "u", "v", "M", "fuel"}) {
    const auto a = klu.column(name), b = bordered.column(name);
    double scale = 0.0, diff = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      scale = std::max(scale, std::abs(a[i]));
      diff = std::max(diff, std::abs(a[i] - b[i]));
    }
    EXPECT_LT(diff, 1e-9 * scale) << name << ": KLU's and the bordered banded LU's runs differ by " << diff;
  }
}

}  // namespace
}  // namespace strand
