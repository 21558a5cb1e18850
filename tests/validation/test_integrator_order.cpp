// The dynamic integrators (newmark, hht, generalized_alpha in both forms) against what their
// papers say:
//  * second order in Δt on a nonlinear problem: the slewing beam under the closed-loop law
//    (a regulator, θ0 = 0) pushed by a smooth dead tip force, 0 ≤ t ≤ 3 (tip deflection up
//    to 0.39 L, 19 % of the response nonlinear in the load), errors in d and v over all DOFs
//    against the same scheme at Δt = 0.025/64;
//  * numerical dissipation on a linear 1-DOF oscillator: the amplification matrix measured
//    from step() equals the one built from the paper's equations (a dense 3×3 solve, not the
//    integrator's code), its spectral radius as ωΔt → ∞ is Chung & Hulbert's ρ∞ and HHT's
//    (1 + α)/(1 − α), and the amplitude decay of long runs through the driver is the
//    recursion of the paper's matrix;
//  * the open-loop slewing case at the note's Δt = 0.3: the period and the decay of the
//    residual vibration after T against the linear prediction for the first flexible mode;
//  * the unstable closed loop (β_c = 1) at Δt = 0.3 and 0.01: what numerical dissipation does
//    to a physical instability.
// Measured values are printed (docs/validation/integrators.md quotes them).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "core/run/run_driver.hpp"
#include "test_support.hpp"

namespace strand {
namespace {

const std::string kOpenLoop = STRAND_SOURCE_DIR "/apps/scenarios/slewing/open_loop.yaml";
const std::string kClosedLoop = STRAND_SOURCE_DIR "/apps/scenarios/slewing/closed_loop.yaml";

Scenario load(const std::string& file, const std::vector<std::string>& overrides) {
  ScenarioDocument doc = ScenarioDocument::load_file(file);
  for (const auto& o : overrides) doc.apply_override(o);
  return build_scenario(std::move(doc), test::builtin_registry());
}

// ---------------------------------------------------------------------------------------
// The schemes, and their linear model as the papers write it.

/// Linear equations of a scheme for ẍ + ω²x = 0 with Newmark's updates in (β, γ):
///   (1 − α_m) a_{n+1} + α_m a_n + ω² [(1 − α_f) d_{n+1} + α_f d_n] = 0.
/// HHT (1977) is α_m = 0, α_f = −α_HHT; Chung & Hulbert (1993) is their Eq. 25 in ρ∞.
struct LinearModel {
  double alpha_m = 0.0, alpha_f = 0.0, beta = 0.25, gamma = 0.5;
  double rho_inf = 1.0;  ///< the paper's limit of the spectral radius as ωΔt → ∞

  static LinearModel hht(double alpha) {  // Hilber, Hughes & Taylor 1977
    return {0.0, -alpha, 0.25 * (1.0 - alpha) * (1.0 - alpha), 0.5 - alpha, (1.0 + alpha) / (1.0 - alpha)};
  }
  static LinearModel chung_hulbert(double rho) {  // Chung & Hulbert 1993, Eq. 25
    const double am = (2.0 * rho - 1.0) / (rho + 1.0), af = rho / (rho + 1.0);
    return {am, af, 0.25 * std::pow(1.0 - am + af, 2), 0.5 - am + af, rho};
  }
};

struct Scheme {
  std::string name;        ///< test-name suffix
  std::string integrator;  ///< the scenario's integrator block (YAML flow map)
  LinearModel linear;
  bool physical_acceleration = true;  ///< state.a is the acceleration at t_{n+1} (not CH's a)
};

std::string gen_alpha(double rho, const std::string& form) {
  return "{type: generalized_alpha, rho_inf: " + std::to_string(rho) + ", forces_at: " + form + "}";
}

std::vector<Scheme> all_schemes() {
  std::vector<Scheme> s;
  s.push_back({"newmark_trapezoidal", "{type: newmark, beta: 0.25, gamma: 0.5}", LinearModel::hht(0.0)});
  for (const auto& [name, a] : std::vector<std::pair<std::string, double>>{{"005", -0.05}, {"01", -0.1}, {"03", -0.3}})
    s.push_back({"hht_alpha_m" + name, "{type: hht, alpha: " + std::to_string(a) + "}", LinearModel::hht(a)});
  for (const auto& [name, rho] : std::vector<std::pair<std::string, double>>{{"0", 0.0}, {"05", 0.5}, {"08", 0.8}, {"1", 1.0}}) {
    s.push_back({"genalpha_rho" + name, gen_alpha(rho, "interpolated_state"), LinearModel::chung_hulbert(rho), false});
    s.push_back({"genalpha_end_rho" + name, gen_alpha(rho, "end_of_step"), LinearModel::chung_hulbert(rho)});
  }
  return s;
}

/// The scheme's integrator block with a different Newton tolerance.
std::string with_tolerance(const Scheme& s, double tolerance) {
  char text[32];
  std::snprintf(text, sizeof text, ", tolerance: %.1e", tolerance);
  std::string block = s.integrator;
  block.insert(block.size() - 1, text);
  return "integrator=" + block;
}

/// The amplification matrix of the paper's equations in X = (d, Δt v, Δt² a), from
/// L X_{n+1} = R X_n (ω = 1, Δt = Ω).
Eigen::Matrix3d paper_amplification(const LinearModel& m, double omega_dt) {
  const double w2 = omega_dt * omega_dt;  // ω²Δt² in the scaled variables
  Eigen::Matrix3d L, R;
  L << w2 * (1.0 - m.alpha_f), 0.0, 1.0 - m.alpha_m,  //
      1.0, 0.0, -m.beta,                               //
      0.0, 1.0, -m.gamma;
  R << -w2 * m.alpha_f, 0.0, -m.alpha_m,  //
      1.0, 1.0, 0.5 - m.beta,             //
      0.0, 1.0, 1.0 - m.gamma;
  return L.partialPivLu().solve(R);
}

Eigen::VectorXcd eigenvalues(const Eigen::Matrix3d& a) {
  return Eigen::EigenSolver<Matrix>(Matrix(a), false).eigenvalues();
}

double spectral_radius(const Eigen::Matrix3d& a) { return eigenvalues(a).cwiseAbs().maxCoeff(); }

/// The principal (oscillating) eigenvalue, Im > 0; zero when the roots are all real.
std::complex<double> principal_root(const Eigen::Matrix3d& a) {
  std::complex<double> best{0.0, 0.0};
  const Eigen::VectorXcd l = eigenvalues(a);
  for (int i = 0; i < l.size(); ++i)
    if (l[i].imag() > best.imag()) best = l[i];
  return best;
}

// ---------------------------------------------------------------------------------------
// Order of accuracy on the nonlinear closed-loop beam.
//
// The slewing beam under the closed-loop law (α1 = α2 = 0.2, β_c = 0.3) holding θ0 = 0,
// pushed at the tip by a dead transverse force F(t) = F0 (1 − cos 2πft) from rest: large
// rotation (the controller's stiffness is low) and large deflection, the controller's state
// feedback with its tangent in Newton, a dead load whose direction does not turn with the
// beam. F(0) = F′(0) = 0, so the start does not excite the stiff modes of the mesh (up to
// ω = 460, shear and axial). (With the slewing path the torque has a kink at t = 0; the tip
// rotation rate then carries a vibration at ω ≈ 460 whose phase error ~ ω³Δt²t is not
// small before Δt ≈ 1e-4, a pre-asymptotic range for the velocities, not an order.)

struct Trajectory {
  std::vector<Vector> d, v;  // at t = k · kOrderSample, k = 0, 1, ...
};

constexpr double kOrderEnd = 3.0;
constexpr double kOrderSample = 0.2;  // errors compared at every multiple of 0.2
const std::vector<double> kOrderSteps = {0.2, 0.1, 0.05, 0.025};
/// The overrides of closed_loop.yaml that make the order problem, with F0 = `push`.
std::vector<std::string> smooth_push(double push) {
  const std::string f0 = std::to_string(push);
  return {"controllers.slew.path.theta_end=0",  // θ0(t) = 0: the law is a regulator
          "loads=[{type: nodal_force, name: push, node: beam.end, dof: uy, value: " + f0 +
              "}, {type: nodal_force, name: push_cos, node: beam.end, dof: uy, value: " + f0 +
              ", history: {type: harmonic, amplitude: -1, frequency: 0.4, phase: 1.5707963267948966}}]"};
}
constexpr double kPush = 4.0;

/// tolerance: Newton's; the scenario's 1e-8 by default (at Δt/64, 1e-10·||R(0)|| is below the
/// round-off of the axial force, EA·ε ≈ 2e-12).
Trajectory integrate(const Scheme& scheme, double dt, std::vector<std::string> o, double tolerance = 1e-8) {
  o.push_back(with_tolerance(scheme, tolerance));
  Scenario sc = load(kClosedLoop, o);
  System system(sc.model, sc.run.solver);
  State s = system.initial_state();
  EXPECT_TRUE(sc.integrator->start(system, s).converged);
  const long steps = std::lround(kOrderEnd / dt), every = std::lround(kOrderSample / dt);
  Trajectory out;
  out.d.push_back(s.d);
  out.v.push_back(s.v);
  for (long i = 1; i <= steps; ++i) {
    const StepReport r = sc.integrator->step(system, s, dt);
    if (!r.converged) {
      ADD_FAILURE() << scheme.name << " dt " << dt << " step " << i << ": " << r.message;
      return out;
    }
    system.accept_step(s.t, s.d, s.v, dt);
    if (i % every == 0) {
      out.d.push_back(s.d);
      out.v.push_back(s.v);
    }
  }
  return out;
}

/// Largest ||x − x_ref|| over the sample times.
double max_error(const std::vector<Vector>& x, const std::vector<Vector>& ref) {
  EXPECT_EQ(x.size(), ref.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < std::min(x.size(), ref.size()); ++k) worst = std::max(worst, (x[k] - ref[k]).norm());
  return worst;
}

TEST(IntegratorOrderProblem, IsStronglyNonlinear) {
  // The response to F0 against 100 × the response to F0/100 (linear behaviour would make
  // them equal), with the trapezoidal rule at Δt = 0.025; and how far the beam goes.
  const Scheme trapezoidal = all_schemes().front();
  const Trajectory full = integrate(trapezoidal, 0.025, smooth_push(kPush));
  const Trajectory small = integrate(trapezoidal, 0.025, smooth_push(kPush / 100.0), 1e-6);
  Scenario sc = load(kClosedLoop, smooth_push(kPush));
  System system(sc.model, sc.run.solver);
  const Model& m = system.model();
  const int root_rz = system.dofs().equation(*m.find_dof(*m.find_node("beam.start"), "rz"));
  const int tip_ux = system.dofs().equation(*m.find_dof(*m.find_node("beam.end"), "ux"));
  const int tip_uy = system.dofs().equation(*m.find_dof(*m.find_node("beam.end"), "uy"));
  double worst = 0.0, largest = 0.0, rotation = 0.0, deflection = 0.0, shortening = 0.0;
  for (std::size_t k = 0; k < full.d.size(); ++k) {
    worst = std::max(worst, (full.d[k] - 100.0 * small.d[k]).norm());
    largest = std::max(largest, full.d[k].norm());
    rotation = std::max(rotation, std::abs(full.d[k][root_rz]));
    deflection = std::max(deflection, std::abs(full.d[k][tip_uy]));
    shortening = std::max(shortening, -full.d[k][tip_ux]);
  }
  std::printf("[ order ] problem: max root rotation %.3f rad, max tip uy %.3f, max tip ux %.3f (L = 10); "
              "max ||x(F0) - 100 x(F0/100)|| / max ||x(F0)|| = %.3f\n",
              rotation, deflection, -shortening, worst / largest);
  // Guards that the problem stays what it is meant to be (measured: 0.19, 3.9, 0.32).
  EXPECT_GT(worst / largest, 0.1);  // 10 % of the response is not linear in F0
  EXPECT_GT(deflection, 3.0);       // tip deflection 30 % of L
  EXPECT_GT(rotation, 0.25);
}

class IntegratorOrder : public testing::TestWithParam<Scheme> {};

struct Convergence {
  std::vector<double> ed, ev;  // max errors in d and v, one per kOrderSteps entry
  double rate_d(std::size_t i) const { return std::log2(ed[i - 1] / ed[i]); }
  double rate_v(std::size_t i) const { return std::log2(ev[i - 1] / ev[i]); }
};

/// Largest errors at each of kOrderSteps against the same scheme at Δt = 0.025/64, printed
/// with the rates log2(e(Δt)/e(Δt/2)).
Convergence convergence(const Scheme& scheme, const std::vector<std::string>& overrides, double tolerance,
                        const std::string& label) {
  const Trajectory ref = integrate(scheme, kOrderSteps.back() / 64.0, overrides, tolerance);
  Convergence c;
  for (const double dt : kOrderSteps) {
    const Trajectory t = integrate(scheme, dt, overrides, tolerance);
    c.ed.push_back(max_error(t.d, ref.d));
    c.ev.push_back(max_error(t.v, ref.v));
  }
  std::printf("[ %s ] %-22s", label.c_str(), scheme.name.c_str());
  for (std::size_t i = 0; i < kOrderSteps.size(); ++i) std::printf(" dt=%.3f: |e_d| %.3e |e_v| %.3e;", kOrderSteps[i], c.ed[i], c.ev[i]);
  std::printf("\n[ %s ] %-22s rates d:", label.c_str(), scheme.name.c_str());
  for (std::size_t i = 1; i < c.ed.size(); ++i) std::printf(" %.3f", c.rate_d(i));
  std::printf("  v:");
  for (std::size_t i = 1; i < c.ev.size(); ++i) std::printf(" %.3f", c.rate_v(i));
  std::printf("\n");
  return c;
}

TEST_P(IntegratorOrder, SecondOrderOnTheNonlinearClosedLoopBeam) {
  const Scheme& scheme = GetParam();
  const Convergence c = convergence(scheme, smooth_push(kPush), 1e-8, "order");
  // The two finest pairs (0.1 → 0.05 → 0.025) are in the asymptotic range.
  for (std::size_t i = 2; i < kOrderSteps.size(); ++i) {
    EXPECT_NEAR(c.rate_d(i), 2.0, 0.2) << "d, dt " << kOrderSteps[i - 1] << " → " << kOrderSteps[i];
    EXPECT_NEAR(c.rate_v(i), 2.0, 0.2) << "v, dt " << kOrderSteps[i - 1] << " → " << kOrderSteps[i];
  }
}

TEST(IntegratorOrderProblem, StartedByTheSlewingPathTheVelocitiesArePreAsymptotic) {
  // The same beam and law slewed by closed_loop.yaml's quintic path from rest: the torque
  // M0 = I_m θ0'' has a kink at t = 0 and the stiff modes carry the tip rotation rate, so at
  // these Δt the velocities converge at about first order while the displacements (where those
  // modes weigh 1/ω less) are second order. Tolerance 1e-10: the maneuver's R(0) is large.
  const Convergence c = convergence(all_schemes().front(), {}, 1e-10, "slewing start");
  const std::size_t last = kOrderSteps.size() - 1;
  EXPECT_NEAR(c.rate_d(last), 2.0, 0.2);
  EXPECT_LT(c.rate_v(last), 1.5);
}

INSTANTIATE_TEST_SUITE_P(Schemes, IntegratorOrder, testing::ValuesIn(all_schemes()),
                         [](const testing::TestParamInfo<Scheme>& i) { return i.param.name; });

// ---------------------------------------------------------------------------------------
// Numerical dissipation on a linear oscillator: one mass m = 1 on a spring k = 1 (ω = 1),
// released from x = 1 at rest; Δt = ωΔt.

std::string oscillator_yaml(const Scheme& scheme, double dt, double t_end) {
  return "format_version: 1\n"
         "model:\n"
         "  nodes: [{name: n0, x: 0}, {name: n1, x: 1}]\n"
         "  element_sets:\n"
         "    - {name: spring, type: linear_spring, k: 1, connectivity: [[n0, n1]]}\n"
         "    - {name: mass, type: point_mass, m: 1, connectivity: [[n1]]}\n"
         "constraints: [{type: fixed, node: n0}, {type: fixed, node: n1, dofs: [uy]}]\n"
         "initial_conditions: [{node: n1, dof: ux, d: 1, v: 0}]\n"
         "integrator: " + scheme.integrator + "\n"
         "run: {t_end: " + std::to_string(t_end) + ", dt: " + std::to_string(dt) + "}\n"
         "output:\n"
         "  probes:\n"
         "    - {name: x, node: n1, dof: ux}\n"
         "    - {name: xv, node: n1, dof: ux, quantity: velocity}\n"
         "    - {name: xa, node: n1, dof: ux, quantity: acceleration}\n";
}

/// The amplification matrix of the integrator itself in X = (d, Δt v, Δt² a): one step() from
/// each unit state (schemes whose state is (d, v, a): newmark, hht, Chung & Hulbert's form).
Eigen::Matrix3d measured_amplification(const Scheme& scheme, double omega_dt) {
  Scenario sc = test::scenario_from_text(oscillator_yaml(scheme, omega_dt, omega_dt), {with_tolerance(scheme, 1e-13)});
  System system(sc.model, sc.run.solver);
  EXPECT_EQ(system.size(), 1);
  State s = system.initial_state();
  EXPECT_TRUE(sc.integrator->start(system, s).converged);
  const double h = omega_dt;
  Eigen::Matrix3d a;
  for (int j = 0; j < 3; ++j) {
    State x;
    x.d = Vector::Constant(1, j == 0 ? 1.0 : 0.0);
    x.v = Vector::Constant(1, j == 1 ? 1.0 / h : 0.0);
    x.a = Vector::Constant(1, j == 2 ? 1.0 / (h * h) : 0.0);
    const StepReport r = sc.integrator->step(system, x, h);
    EXPECT_TRUE(r.converged) << r.message;
    a.col(j) << x.d[0], h * x.v[0], h * h * x.a[0];
  }
  return a;
}

std::vector<Scheme> state_complete_schemes() {
  std::vector<Scheme> out;
  for (const auto& s : all_schemes())
    if (s.integrator.find("end_of_step") == std::string::npos) out.push_back(s);
  return out;
}

TEST(IntegratorDissipation, MeasuredAmplificationMatrixIsThePapers) {
  for (const auto& scheme : state_complete_schemes())
    for (const double omega_dt : {0.1, 1.0, 1.457, 10.0, 1e3}) {
      const Eigen::Matrix3d measured = measured_amplification(scheme, omega_dt);
      const Eigen::Matrix3d paper = paper_amplification(scheme.linear, omega_dt);
      EXPECT_LT((measured - paper).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, paper.cwiseAbs().maxCoeff()))
          << scheme.name << " ωΔt " << omega_dt << "\nmeasured\n" << measured << "\npaper\n" << paper;
    }
}

TEST(IntegratorDissipation, SpectralRadiusAtLargeOmegaDtIsThePapersRhoInfinity) {
  std::printf("[ radius ] scheme                 analytic rho_inf | measured spectral radius at ωΔt = 1, 10, 100, 1e3, 1e6\n");
  for (const auto& scheme : state_complete_schemes()) {
    std::printf("[ radius ] %-22s %.4f          |", scheme.name.c_str(), scheme.linear.rho_inf);
    for (const double omega_dt : {1.0, 10.0, 100.0, 1e3, 1e6}) {
      const double rho = spectral_radius(measured_amplification(scheme, omega_dt));
      std::printf(" %.4f", rho);
      if (omega_dt == 1e6) {
        EXPECT_NEAR(rho, scheme.linear.rho_inf, 2e-3) << scheme.name;
      }
      // Unconditionally stable. (At ωΔt = 1e6 the roots are nearly a Jordan block, whose
      // computed eigenvalues carry errors of order sqrt(machine epsilon).)
      EXPECT_LE(rho, 1.0 + 1e-4) << scheme.name << " ωΔt " << omega_dt;
    }
    std::printf("\n");
  }
}

/// Runs the oscillator through the time loop: x, v at every step.
std::vector<std::array<double, 2>> oscillator_run(const Scheme& scheme, double omega_dt, int steps) {
  Scenario sc = test::scenario_from_text(oscillator_yaml(scheme, omega_dt, steps * omega_dt), {with_tolerance(scheme, 1e-13)});
  System system(sc.model, sc.run.solver);
  std::vector<std::array<double, 2>> out;
  const RunReport r = run_time_loop(sc, system, [&](const std::vector<double>& row) { out.push_back({row[1], row[2]}); });
  EXPECT_TRUE(r.completed) << r.message;
  EXPECT_TRUE(r.cuts.empty());
  EXPECT_EQ(static_cast<int>(out.size()), steps + 1);
  return out;
}

TEST(IntegratorDissipation, AmplitudeDecayOfLongRunsIsThePapersRecursion) {
  // Per-step decay (E_2N / E_N)^(1/N) of E = sqrt(x² + (v/ω)²) over N steps after N steps,
  // measured through run_time_loop, against the same quantity from the paper's recursion
  // X_{n+1} = A X_n (X_0 = (1, 0, −ω²Δt²): the consistent start) and against the spectral
  // radius, which it approaches up to the Jordan-block factor ≤ 4^(1/N).
  std::printf("[ decay ] scheme                 ωΔt   N    measured/step  recursion/step  spectral radius\n");
  for (const auto& scheme : all_schemes())
    for (const double omega_dt : {1.457, 10.0, 1e3}) {
      const Eigen::Matrix3d a = paper_amplification(scheme.linear, omega_dt);
      const double radius = spectral_radius(a);
      // N steps such that radius^(2N) >= 1e-60: the residual norms (sums of squares) stay far
      // above the underflow at 1e-154, where ||R|| would read 0 and Newton "converge".
      // (The minimum in double: for radius 1, 30 / 1e-9 does not fit an int.)
      const int n = static_cast<int>(std::min(200.0, 30.0 / std::max(1e-9, -std::log10(radius))));
      const auto run = oscillator_run(scheme, omega_dt, 2 * n);
      const auto energy = [&](double x, double v) { return std::hypot(x, v); };  // ω = 1
      const double measured = std::pow(energy(run[2 * n][0], run[2 * n][1]) / energy(run[n][0], run[n][1]), 1.0 / n);
      Eigen::Vector3d x(1.0, 0.0, -omega_dt * omega_dt);
      Eigen::Vector3d xn = x;
      for (int i = 0; i < 2 * n; ++i) {
        x = a * x;
        if (i + 1 == n) xn = x;
      }
      const double recursion = std::pow(energy(x[0], x[1] / omega_dt) / energy(xn[0], xn[1] / omega_dt), 1.0 / n);
      std::printf("[ decay ] %-22s %-6g %-4d %.6f       %.6f        %.6f\n", scheme.name.c_str(), omega_dt, n, measured,
                  recursion, radius);
      EXPECT_NEAR(measured, recursion, 1e-6 * std::max(recursion, 1e-3)) << scheme.name << " ωΔt " << omega_dt;
      EXPECT_NEAR(measured, radius, radius * (std::pow(4.0, 1.0 / n) - 1.0) + 1e-3) << scheme.name << " ωΔt " << omega_dt;
    }
}

// ---------------------------------------------------------------------------------------
// The open-loop slewing case: residual vibration after the maneuver.

// Lowest non-zero natural frequency of the linearized beam at the reference configuration.
double first_flexible_omega() {
  Scenario sc = load(kOpenLoop, {});
  System system(sc.model, sc.run.solver);
  const State s = system.initial_state();
  Vector f;
  const MatrixCoefficients stiffness{0.0, 0.0, 1.0};
  system.evaluate(0.0, s.d, s.v, f, &stiffness);
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> eig(Matrix(system.jacobian()), Matrix(system.mass_matrix()));
  for (int i = 0; i < eig.eigenvalues().size(); ++i)
    if (eig.eigenvalues()[i] > 1e-6) return std::sqrt(eig.eigenvalues()[i]);
  return 0.0;
}

struct Vibration {
  double period = 0.0;      ///< mean period of v from its zero crossings, t > 8
  double decay_rate = 0.0;  ///< σ in amplitude ∝ e^(−σt), least squares over whole periods
  int periods = 0;
};

// Zero crossings of v for t > 8 (linear interpolation); the amplitude of each whole period
// between crossings k and k + 2 is sqrt(2 · mean v²) (trapezoidal rule).
Vibration residual_vibration(const std::vector<double>& t, const std::vector<double>& v) {
  std::vector<double> crossings;
  std::vector<std::size_t> after;  // index of the first sample after each crossing
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i - 1] > 8.0 && (v[i - 1] < 0.0) != (v[i] < 0.0)) {
      crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * v[i - 1] / (v[i - 1] - v[i]));
      after.push_back(i);
    }
  Vibration out;
  if (crossings.size() < 5) return out;
  out.period = 2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k + 2 < crossings.size(); k += 2) {
    const double a = crossings[k], b = crossings[k + 2];
    double integral = 0.0, tp = a, vp = 0.0;
    for (std::size_t i = after[k]; i < after[k + 2]; ++i) {
      integral += 0.5 * (vp * vp + v[i] * v[i]) * (t[i] - tp);
      tp = t[i];
      vp = v[i];
    }
    integral += 0.5 * vp * vp * (b - tp);
    const double amplitude = std::sqrt(2.0 * integral / (b - a)), mid = 0.5 * (a + b);
    n += 1;
    sx += mid;
    sy += std::log(amplitude);
    sxx += mid * mid;
    sxy += mid * std::log(amplitude);
  }
  out.decay_rate = -(n * sxy - sx * sy) / (n * sxx - sx * sx);
  out.periods = static_cast<int>(n);
  return out;
}

struct SlewingRun {
  Vibration vibration;
  RunReport report;
};

SlewingRun open_loop_run(const Scheme& scheme, double dt) {
  Scenario sc = load(kOpenLoop, {"integrator=" + scheme.integrator, "run.dt=" + std::to_string(dt)});
  System system(sc.model, sc.run.solver);
  std::vector<double> t, v;
  std::size_t v_column = 0;
  for (std::size_t i = 0; i < sc.output.probes.size(); ++i)
    if (sc.output.probes[i].name == "v") v_column = i + 1;
  SlewingRun run;
  run.report = run_time_loop(sc, system, [&](const std::vector<double>& row) {
    t.push_back(row[0]);
    v.push_back(row[v_column]);
  });
  EXPECT_TRUE(run.report.completed) << scheme.name << ": " << run.report.message;
  run.vibration = residual_vibration(t, v);
  return run;
}

TEST(IntegratorSlewing, ResidualVibrationPeriodAndDampingFollowTheLinearPrediction) {
  // The first flexible mode (ω from the linearized beam) integrated at ωΔt = 0.3ω has the
  // numerical period 2πΔt/arg λ and the amplitude decay rate σ = −ln|λ|/Δt, λ the principal
  // root of the paper's amplification matrix. The beam's residual vibration after T is mostly
  // that mode, at a large amplitude (|v| ≈ 1 of L = 10). ζ = σ T/(2π) is the damping ratio.
  const double omega = first_flexible_omega();
  std::printf("[ slewing ] first flexible mode: omega %.4f, period %.4f\n", omega, 2.0 * std::numbers::pi / omega);
  std::printf("[ slewing ] scheme | dt=0.3: period (linear) | period error vs dt=0.01 | decay rate 1/s (linear) | zeta "
              "| steps, Newton its, line-search cuts, step cuts | dt=0.01: period, decay rate\n");
  for (const auto& scheme : all_schemes()) {
    const SlewingRun coarse = open_loop_run(scheme, 0.3), fine = open_loop_run(scheme, 0.01);
    const Vibration &c = coarse.vibration, &f = fine.vibration;
    const std::complex<double> root = principal_root(paper_amplification(scheme.linear, omega * 0.3));
    const double period = 2.0 * std::numbers::pi * 0.3 / std::arg(root);
    const double decay = -std::log(std::abs(root)) / 0.3;
    std::printf("[ slewing ] %s | %.3f (%.3f) | %+.1f %% | %.4f (%.4f) | %.4f | %d, %d, %d, %zu | %.3f, %.4f\n",
                scheme.name.c_str(), c.period, period, 100.0 * (c.period / f.period - 1.0), c.decay_rate, decay,
                c.decay_rate * c.period / (2.0 * std::numbers::pi), coarse.report.steps, coarse.report.newton_iterations,
                coarse.report.line_search_cuts, coarse.report.cuts.size(), f.period, f.decay_rate);
    EXPECT_NEAR(f.period, 2.0 * std::numbers::pi / omega, 0.02 * f.period) << scheme.name;
    EXPECT_LT(std::abs(f.decay_rate), 0.01) << scheme.name;
    if (scheme.name == "genalpha_rho1") {
      // Chung & Hulbert's form at ρ∞ = 1 is the generalized midpoint rule: the forces at the
      // average of two configurations of a rotating element, whose chord is shorter than the
      // element (spurious axial strain ~ Δφ²/8, times EA). Newton stalls at Δt = 0.3 and the
      // driver cuts the step, so Δt is not 0.3 throughout and the prediction does not apply.
      EXPECT_FALSE(coarse.report.cuts.empty());
      continue;
    }
    EXPECT_TRUE(coarse.report.cuts.empty()) << scheme.name;
    EXPECT_NEAR(c.period, period, 0.03 * period) << scheme.name;
    EXPECT_NEAR(c.decay_rate, decay, 0.25 * decay + 0.01) << scheme.name;
  }
}

/// The amplification matrix of a scheme for the linear system M ẍ + C ẋ + K x = 0 in
/// (d, v, a), from the paper's equations (Chung & Hulbert's form; HHT as α_m = 0):
///   (1−α_m) M a1 + α_m M a0 + (1−α_f)(C v1 + K d1) + α_f (C v0 + K d0) = 0, Newmark's updates.
Matrix linear_system_amplification(const LinearModel& m, const Matrix& M, const Matrix& C, const Matrix& K, double h) {
  const Eigen::Index n = M.rows();
  const Matrix I = Matrix::Identity(n, n);
  Matrix L = Matrix::Zero(3 * n, 3 * n), R = Matrix::Zero(3 * n, 3 * n);
  L.block(0, 0, n, n) = (1.0 - m.alpha_f) * K;
  L.block(0, n, n, n) = (1.0 - m.alpha_f) * C;
  L.block(0, 2 * n, n, n) = (1.0 - m.alpha_m) * M;
  R.block(0, 0, n, n) = -m.alpha_f * K;
  R.block(0, n, n, n) = -m.alpha_f * C;
  R.block(0, 2 * n, n, n) = -m.alpha_m * M;
  L.block(n, 0, n, n) = I;  // d1 − βh² a1 = d0 + h v0 + (1/2 − β)h² a0
  L.block(n, 2 * n, n, n) = -m.beta * h * h * I;
  R.block(n, 0, n, n) = I;
  R.block(n, n, n, n) = h * I;
  R.block(n, 2 * n, n, n) = (0.5 - m.beta) * h * h * I;
  L.block(2 * n, n, n, n) = I;  // v1 − γh a1 = v0 + (1 − γ)h a0
  L.block(2 * n, 2 * n, n, n) = -m.gamma * h * I;
  R.block(2 * n, n, n, n) = I;
  R.block(2 * n, 2 * n, n, n) = (1.0 - m.gamma) * h * I;
  return L.partialPivLu().solve(R);
}

double max_abs_eigenvalue(const Matrix& a) { return Eigen::EigenSolver<Matrix>(a, false).eigenvalues().cwiseAbs().maxCoeff(); }

/// Largest |v| for 8 < t <= 14 and for t > 20 of a closed-loop run (until it stops).
std::pair<double, double> peaks_of_v(const Scheme& scheme, const std::vector<std::string>& overrides) {
  std::vector<std::string> o = overrides;
  o.push_back("integrator=" + scheme.integrator);
  Scenario sc = load(kClosedLoop, o);
  System system(sc.model, sc.run.solver);
  std::size_t v_column = 0;
  for (std::size_t i = 0; i < sc.output.probes.size(); ++i)
    if (sc.output.probes[i].name == "v") v_column = i + 1;
  double middle = 0.0, late = 0.0;
  run_time_loop(sc, system, [&](const std::vector<double>& row) {
    const double v = std::abs(row[v_column]);
    if (row[0] > 8.0 && row[0] <= 14.0) middle = std::max(middle, v);
    if (row[0] > 20.0) late = std::max(late, v);
  });
  return {middle, late};
}

TEST(IntegratorSlewing, NumericalDissipationAtTheNotesStepHidesTheUnstableClosedLoop) {
  // β_c = 1 is past the critical collocation gain: the closed loop linearized at rest has an
  // eigenvalue with Re λ > 0, at a high frequency (ω ≈ 91, ωΔt ≈ 27 at Δt = 0.3). At
  // Δt = 0.01 every scheme's discrete map is unstable and the run grows until the beam whips
  // round; at Δt = 0.3 the trapezoidal rule shows it too, but generalized-α with ρ∞ = 0 damps
  // that mode faster than it grows: a stable discrete map and a run that decays. (The others
  // are printed: unstable linearized maps, yet bounded runs for HHT α ≤ −0.1 and ρ∞ = 0.5.)
  const std::vector<std::string> unstable = {"controllers.slew.beta_c=1"};
  Scenario sc = load(kClosedLoop, unstable);
  System system(sc.model, sc.run.solver);
  const State rest = system.initial_state();
  Vector f;
  const MatrixCoefficients stiffness{0.0, 0.0, 1.0}, damping{0.0, 1.0, 0.0};
  system.evaluate(0.0, rest.d, rest.v, f, &stiffness);
  const Matrix K(system.jacobian());
  system.evaluate(0.0, rest.d, rest.v, f, &damping);
  const Matrix C(system.jacobian());
  const Matrix M(system.mass_matrix());
  const Eigen::Index n = M.rows();
  Matrix A = Matrix::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -M.lu().solve(K);
  A.bottomRightCorner(n, n) = -M.lu().solve(C);
  const Eigen::VectorXcd lambda = Eigen::EigenSolver<Matrix>(A, false).eigenvalues();
  Eigen::Index worst = 0;
  lambda.real().maxCoeff(&worst);
  std::printf("[ unstable ] closed loop, beta_c = 1, linearized at rest: max Re(lambda) = %.4f at Im = %.4f\n",
              lambda[worst].real(), std::abs(lambda[worst].imag()));
  ASSERT_GT(lambda[worst].real(), 0.0);

  std::printf("[ unstable ] scheme | spectral radius of the linearized discrete map, dt = 0.3, dt = 0.01 | max |v| "
              "for 8 < t <= 14, dt = 0.3, dt = 0.01 | max |v|, t > 20, dt = 0.3\n");
  for (const auto& scheme : all_schemes()) {
    if (scheme.name.find("genalpha_rho") == 0) continue;  // the end_of_step forms stand for both (same linear map)
    const double r_coarse = max_abs_eigenvalue(linear_system_amplification(scheme.linear, M, C, K, 0.3));
    const double r_fine = max_abs_eigenvalue(linear_system_amplification(scheme.linear, M, C, K, 0.01));
    const auto [coarse, late] = peaks_of_v(scheme, unstable);
    std::vector<std::string> fine_run = unstable;
    fine_run.push_back("run.dt=0.01");
    fine_run.push_back("run.t_end=14");
    const double fine = peaks_of_v(scheme, fine_run).first;
    std::printf("[ unstable ] %s | %.5f, %.5f | %.3g, %.3g | %.3g\n", scheme.name.c_str(), r_coarse, r_fine, coarse, fine, late);
    EXPECT_GT(r_fine, 1.0) << scheme.name;  // Δt = 0.01 resolves the instability
    EXPECT_GT(fine, 5.0) << scheme.name;    // and the run grows past the maneuver's ±4
    if (scheme.name == "newmark_trapezoidal") {
      EXPECT_GT(r_coarse, 1.0);
      EXPECT_GT(coarse, 10.0);  // the trapezoidal rule shows the instability at Δt = 0.3 too
    }
    if (scheme.name == "genalpha_end_rho0") {
      EXPECT_LT(r_coarse, 1.0);  // ρ∞ = 0 at Δt = 0.3: a stable discrete map,
      EXPECT_LT(late, 0.01);     // and the nonlinear run decays
    }
  }
}

}  // namespace
}  // namespace strand
