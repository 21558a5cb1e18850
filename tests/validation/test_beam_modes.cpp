// Natural modes of the slewing note's pinned-free beam (apps/scenarios/beam/pinned_free_modes.yaml)
// against independent values computed here:
//
//  Euler–Bernoulli   ω_k = (β_k L)² √(EI/ρAL⁴), β_k L the roots of tan βL = tanh βL
//                    (pinned-free; e.g. Blevins, Formulas for Natural Frequency and Mode Shape).
//  Timoshenko        the exact hinged-free solution with shear (κGA) and rotary inertia (ρI),
//                    frequency equation derived below from the governing equations (cf. Huang,
//                    J. Appl. Mech. 28 (1961) 579–584, for the simple end conditions).
//  axial (rod)       fixed-free: ω_k = (2k − 1)π/(2L) √(E/ρ).
//
// The Simo–Vu-Quoc element has shear and rotary inertia, so it must converge to Timoshenko, at
// second order in the element length for the two-node element.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/analysis/modal_analysis.hpp"
#include "test_support.hpp"

namespace strand {
namespace {

const std::string kScenario = STRAND_SOURCE_DIR "/apps/scenarios/beam/pinned_free_modes.yaml";

// The note's beam (Section 5).
constexpr double kL = 10.0, kE = 10000.0, kG = 12000.0, kA = 1.0, kI = 0.1, kRho = 1.0, kShearFactor = 1.0;

/// The period the note quotes: T_f = 2π/(3.926602)² (EI/ρAL⁴)^(−1/2) = 1.289.
const double kBendingScale = std::sqrt(kE * kI / (kRho * kA * std::pow(kL, 4)));  // √(EI/ρAL⁴)
const double kNotePeriod = 2.0 * std::numbers::pi / (3.926602 * 3.926602) / kBendingScale;

// --- independent solutions ------------------------------------------------------------------

/// The root of f in [lo, hi] (f(lo), f(hi) of opposite signs) by bisection to round-off.
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  double f_lo = f(lo);
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi), f_mid = f(mid);
    if ((f_mid < 0.0) == (f_lo < 0.0)) {
      lo = mid;
      f_lo = f_mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

/// The first `count` positive roots of f, bracketed by sign changes on a grid of step h.
std::vector<double> roots(const std::function<double(double)>& f, double from, double h, int count) {
  std::vector<double> found;
  for (double x = from; static_cast<int>(found.size()) < count; x += h)
    if ((f(x) < 0.0) != (f(x + h) < 0.0)) found.push_back(bisect(f, x, x + h));
  return found;
}

/// Euler–Bernoulli pinned-free: tan x = tanh x, written sin x − cos x tanh x = 0 (no poles);
/// x = βL > 0 (the rigid rotation is x = 0).
std::vector<double> euler_bernoulli_omegas(int count) {
  const auto f = [](double x) { return std::sin(x) - std::cos(x) * std::tanh(x); };
  std::vector<double> omegas;
  for (double x : roots(f, 1.0, 0.01, count)) omegas.push_back(x * x * kBendingScale);
  return omegas;
}

struct TimoshenkoBeam {
  double EI, kGA, rhoA, rhoI, L;
};

/// Exact hinged-free Timoshenko beam. With W(x), Ψ(x) the amplitudes of deflection and section
/// rotation at frequency ω, the equations of motion
///     κGA (W'' − Ψ') + ρA ω² W = 0,     EI Ψ'' + κGA (W' − Ψ) + ρI ω² Ψ = 0
/// have solutions e^{sx} with  κGA·EI s⁴ + ω²(κGA ρI + EI ρA) s² + ρA ω²(ρI ω² − κGA) = 0.
/// Below the cut-off ω² < κGA/ρI the roots are s² = α² > 0 and s² = −β² < 0, and
///     W = A₁ cosh αx + A₂ sinh αx + A₃ cos βx + A₄ sin βx
///     Ψ = r (A₁ sinh αx + A₂ cosh αx) + q (−A₃ sin βx + A₄ cos βx),
///     r = α + ρAω²/(κGA α),   q = β − ρAω²/(κGA β).
/// Hinge at x = 0 (W = 0, EIΨ' = 0) gives A₁ = A₃ = 0 (since rα + qβ = α² + β² > 0); the free
/// end (EIΨ' = 0, κGA(W' − Ψ) = 0, with α − r = −ρAω²/(κGA α) and β − q = ρAω²/(κGA β)) gives
///     rα sinh αL · A₂ − qβ sin βL · A₄ = 0,   −cosh αL/α · A₂ + cos βL/β · A₄ = 0,
/// whose determinant, times αβ / cosh αL, is
///     D(ω) = rα · α tanh αL cos βL − qβ · β sin βL.
/// For κGA → ∞, ρI → 0: α = β, rα = qβ = β², and D ∝ tanh βL cos βL − sin βL (Euler–Bernoulli).
double timoshenko_determinant(const TimoshenkoBeam& b, double omega) {
  const double w2 = omega * omega;
  const double qa = b.kGA * b.EI, qb = w2 * (b.kGA * b.rhoI + b.EI * b.rhoA), qc = b.rhoA * w2 * (b.rhoI * w2 - b.kGA);
  const double root = std::sqrt(qb * qb - 4.0 * qa * qc);
  const double alpha2 = -2.0 * qc / (qb + root);  // the positive root s², without cancellation
  const double beta2 = (qb + root) / (2.0 * qa);   // minus the negative root
  const double alpha = std::sqrt(alpha2), beta = std::sqrt(beta2);
  const double r_alpha = alpha2 + b.rhoA * w2 / b.kGA;  // r·α
  const double q_beta = beta2 - b.rhoA * w2 / b.kGA;    // q·β
  return r_alpha * alpha * std::tanh(alpha * b.L) * std::cos(beta * b.L) - q_beta * beta * std::sin(beta * b.L);
}

std::vector<double> timoshenko_omegas(const TimoshenkoBeam& b, int count) {
  const auto f = [&](double omega) { return timoshenko_determinant(b, omega); };
  const std::vector<double> omegas = roots(f, 0.5, 0.01, count);
  for (double w : omegas) EXPECT_LT(w * w, b.kGA / b.rhoI) << "the solution above assumes ω below the cut-off";
  return omegas;
}

const TimoshenkoBeam kBeam{kE * kI, kShearFactor * kG * kA, kRho * kA, kRho * kI, kL};

std::vector<double> axial_omegas(int count) {
  std::vector<double> omegas;
  for (int k = 1; k <= count; ++k) omegas.push_back((2 * k - 1) * std::numbers::pi / (2.0 * kL) * std::sqrt(kE / kRho));
  return omegas;
}

// --- the finite element model ---------------------------------------------------------------

/// The scenario with `elements` elements, and its system.
struct BeamModel {
  explicit BeamModel(int elements)
      : scenario(build_scenario(load(elements), test::builtin_registry())),
        system(scenario.model, scenario.run.solver) {}
  static ScenarioDocument load(int elements) {
    ScenarioDocument doc = ScenarioDocument::load_file(kScenario);
    doc.apply_override("model.element_sets[0].line.elements=" + std::to_string(elements));
    return doc;
  }
  /// Share of Σ φ² in the ux equations: 1 for an axial mode, 0 for a bending mode.
  double axial_share(const Mode& m) const {
    double axial = 0.0;
    for (int e = 0; e < system.size(); ++e)
      if (scenario.model.dof_name(system.dofs().dof(e)) == "ux") axial += m.shape[e] * m.shape[e];
    return axial / m.shape.squaredNorm();
  }
  Scenario scenario;
  System system;
};

struct MeshModes {
  std::vector<double> bending, axial;  // ω of the flexible modes, ascending
  int rigid = 0;
};

MeshModes flexible_modes(int elements, ModalMethod method = ModalMethod::automatic) {
  BeamModel model(elements);
  ModalOptions options;
  options.count = 12;
  options.method = method;
  const ModalResult r = modal_analysis(model.system, options);
  MeshModes out;
  for (const Mode& m : r.modes) {
    EXPECT_TRUE(m.is_real());
    if (m.rigid) ++out.rigid;
    else (model.axial_share(m) > 0.5 ? out.axial : out.bending).push_back(m.omega.real());
  }
  return out;
}

// --- tests ---------------------------------------------------------------------------------

TEST(BeamModesReference, TimoshenkoSolutionReducesToEulerBernoulli) {
  // Shear stiffness ×1e8 and rotary inertia /1e8: the Timoshenko roots approach the
  // Euler–Bernoulli ones (the differences scale with EI/(κGA L²) and ρI/(ρA L²)).
  const TimoshenkoBeam slender{kBeam.EI, kBeam.kGA * 1e8, kBeam.rhoA, kBeam.rhoI * 1e-8, kL};
  const std::vector<double> t = timoshenko_omegas(slender, 4), eb = euler_bernoulli_omegas(4);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(t[k] / eb[k], 1.0, 1e-6) << "mode " << k + 1;
  EXPECT_NEAR(kNotePeriod, 1.289, 5e-4);
  EXPECT_NEAR(2.0 * std::numbers::pi / eb[0], kNotePeriod, 1e-6);  // the note's 3.926602 is β₁L
}

TEST(BeamModes, TenElementFundamentalPeriodAgreesWithTheNote) {
  const MeshModes m = flexible_modes(10);
  const double period = 2.0 * std::numbers::pi / m.bending[0];
  const double timoshenko_period = 2.0 * std::numbers::pi / timoshenko_omegas(kBeam, 1)[0];
  std::printf("10 elements: T = %.7f, note (Euler–Bernoulli) %.7f (%+.3f%%), exact Timoshenko %.7f (%+.3f%%)\n",
              period, kNotePeriod, 100.0 * (period / kNotePeriod - 1.0), timoshenko_period,
              100.0 * (period / timoshenko_period - 1.0));
  EXPECT_NEAR(period / kNotePeriod, 1.0, 5e-3);
  // The mesh is stiffer than the exact Timoshenko beam, which is more flexible than the
  // Euler–Bernoulli one: the ten-element period lies between the two.
  EXPECT_GT(period, kNotePeriod);
  EXPECT_LT(period, timoshenko_period);
}

TEST(BeamModes, ConvergeToTimoshenkoAtSecondOrder) {
  constexpr int kModes = 4;
  const std::vector<double> timoshenko = timoshenko_omegas(kBeam, kModes), eb = euler_bernoulli_omegas(kModes);
  const std::vector<double> axial = axial_omegas(2);
  std::vector<std::vector<double>> errors(kModes);  // per mode, per mesh: ω_h/ω − 1
  for (int elements : {10, 20, 40, 80, 160}) {
    const MeshModes m = flexible_modes(elements);
    ASSERT_GE(m.bending.size(), static_cast<std::size_t>(kModes)) << elements << " elements";
    EXPECT_EQ(m.rigid, 1);
    for (int k = 0; k < kModes; ++k) {
      errors[k].push_back(m.bending[k] / timoshenko[k] - 1.0);
      std::printf("%4d elements  bending mode %d: ω = %.8f  vs Timoshenko %+.3e  vs Euler–Bernoulli %+.3e\n", elements,
                  k + 1, m.bending[k], m.bending[k] / timoshenko[k] - 1.0, m.bending[k] / eb[k] - 1.0);
    }
    for (std::size_t k = 0; k < 2; ++k)
      std::printf("%4d elements  axial mode %zu:   ω = %.8f  vs rod %+.3e\n", elements, k + 1, m.axial[k],
                  m.axial[k] / axial[k] - 1.0);
    if (elements == 160) {
      for (int k = 0; k < kModes; ++k) {
        // The fine mesh: close to Timoshenko, and visibly away from Euler–Bernoulli.
        EXPECT_LT(std::abs(m.bending[k] / timoshenko[k] - 1.0), 2e-4 * (k + 1) * (k + 1)) << "mode " << k + 1;
        EXPECT_GT(std::abs(m.bending[k] / eb[k] - 1.0), 0.015) << "mode " << k + 1;
        EXPECT_GT(std::abs(m.bending[k] / eb[k] - 1.0), 20.0 * std::abs(m.bending[k] / timoshenko[k] - 1.0));
      }
      for (std::size_t k = 0; k < 2; ++k) EXPECT_NEAR(m.axial[k] / axial[k], 1.0, 1e-4);
    }
  }
  for (int k = 0; k < kModes; ++k)
    for (std::size_t i = 0; i + 1 < errors[k].size(); ++i) {
      EXPECT_GT(errors[k][i], 0.0) << "convergence from above";
      const double rate = std::log2(errors[k][i] / errors[k][i + 1]);
      std::printf("bending mode %d rate %d→%d elements: %.4f\n", k + 1, 10 << i, 20 << i, rate);
      if (i >= 1) {
        EXPECT_NEAR(rate, 2.0, 0.05) << "mode " << k + 1 << ", " << (10 << i) << " → " << (20 << i);
      }
    }
}

TEST(BeamModes, DenseAndSpectraAgreeOnTwoHundredElements) {
  BeamModel model(200);  // 603 − 2 = 601 equations
  ModalOptions options;
  options.count = 10;
  options.method = ModalMethod::dense;
  const ModalResult dense = modal_analysis(model.system, options);
  options.method = ModalMethod::spectra;
  const ModalResult spectra = modal_analysis(model.system, options);
  ASSERT_EQ(dense.equations, 601);
  EXPECT_EQ(dense.method, ModalMethod::dense);
  EXPECT_EQ(spectra.method, ModalMethod::spectra);
  EXPECT_LT(spectra.shift, 0.0);
  ASSERT_EQ(dense.modes.size(), 10u);
  ASSERT_EQ(spectra.modes.size(), 10u);
  for (std::size_t k = 0; k < 10; ++k) {
    const Mode &a = dense.modes[k], &b = spectra.modes[k];
    EXPECT_EQ(a.rigid, b.rigid) << "mode " << k + 1;
    if (a.rigid) continue;
    EXPECT_NEAR(b.omega.real() / a.omega.real(), 1.0, 1e-9) << "mode " << k + 1;  // measured ≤ 2.3e-11
    // Up to the sign: the normalization makes the largest |component| positive, and where two
    // components of opposite sign tie to round-off (mode 9 here) the two paths may pick
    // different ones.
    const double apart = std::min((a.shape - b.shape).cwiseAbs().maxCoeff(), (a.shape + b.shape).cwiseAbs().maxCoeff());
    EXPECT_LT(apart, 1e-7 * a.shape.cwiseAbs().maxCoeff()) << "mode " << k + 1;
  }
}

TEST(BeamModes, RigidHingeRotationIsFoundAndFlagged) {
  for (ModalMethod method : {ModalMethod::dense, ModalMethod::spectra}) {
    BeamModel model(10);
    ModalOptions options;
    options.count = 6;
    options.method = method;
    const ModalResult r = modal_analysis(model.system, options);
    ASSERT_EQ(r.modes.size(), 6u);
    const Mode& hinge = r.modes[0];
    EXPECT_TRUE(hinge.rigid);
    for (std::size_t k = 1; k < 6; ++k) EXPECT_FALSE(r.modes[k].rigid) << "mode " << k + 1;
    // ω ≈ 0 up to round-off, √(ε λ_max) at most: far below the flexible modes.
    EXPECT_LT(std::abs(hinge.omega), 1e-6 * r.modes[5].omega.real()) << to_string(method);
    EXPECT_LE(std::abs(hinge.omega), r.rigid_threshold);
    EXPECT_DOUBLE_EQ(r.rigid_threshold, 1e-4 * r.modes[5].omega.real());
    // The shape is a rotation θ about the hinge at x = 0: ux = 0, uy = x θ, rz = θ at each node.
    const Model& m = model.scenario.model;
    double theta = 0.0;
    for (int e = 0; e < model.system.size(); ++e)
      if (m.dof_name(model.system.dofs().dof(e)) == "rz") theta = hinge.shape[e];  // same at every node
    ASSERT_GT(std::abs(theta), 0.0);
    for (int e = 0; e < model.system.size(); ++e) {
      const DofId dof = model.system.dofs().dof(e);
      const double x = m.nodes[m.dof_node(dof)].position.x();
      const std::string& name = m.dof_name(dof);
      const double expected = name == "ux" ? 0.0 : name == "uy" ? x * theta : theta;
      EXPECT_NEAR(hinge.shape[e], expected, 1e-9 * std::abs(theta)) << m.describe_dof(dof);
    }
  }
}

TEST(BeamModes, ShapesAreMassNormalizedAndOrthogonal) {
  BeamModel model(20);
  ModalOptions options;
  options.count = 8;
  const ModalResult r = modal_analysis(model.system, options);
  const SparseMatrix& mass = model.system.mass_matrix();
  for (std::size_t i = 0; i < r.modes.size(); ++i)
    for (std::size_t j = 0; j < r.modes.size(); ++j)
      EXPECT_NEAR(r.modes[i].shape.dot(mass * r.modes[j].shape), i == j ? 1.0 : 0.0, 1e-10) << i << "," << j;
}

TEST(BeamModes, NonSymmetricControllerStiffnessTakesTheGeneralPath) {
  // The closed-loop slewing controller's stiffness ∂F/∂d is not symmetric (the tip senses,
  // the root is actuated): dense M⁻¹K and Spectra's Arnoldi must agree.
  ScenarioDocument doc = ScenarioDocument::load_file(STRAND_SOURCE_DIR "/apps/scenarios/slewing/closed_loop.yaml");
  Scenario scenario = build_scenario(std::move(doc), test::builtin_registry());
  System system(scenario.model, scenario.run.solver);
  ModalOptions options;
  options.count = 6;
  options.method = ModalMethod::dense;
  const ModalResult dense = modal_analysis(system, options);
  options.method = ModalMethod::spectra;
  const ModalResult spectra = modal_analysis(system, options);
  EXPECT_FALSE(dense.symmetric);
  EXPECT_GT(dense.asymmetry, 1e-8);
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_NEAR(std::abs(spectra.modes[k].eigenvalue - dense.modes[k].eigenvalue), 0.0,
                1e-9 * std::abs(dense.modes[k].eigenvalue))
        << "mode " << k + 1;
    EXPECT_FALSE(dense.modes[k].rigid);  // the controller's artificial stiffness holds the hinge
  }
}

TEST(BeamModes, ComplexEigenvaluesAreReportedAsSuch) {
  // A strongly non-collocated, undamped controller (β_c = 1, α2 = 2, α1 = 0) makes the lowest
  // pair of λ complex conjugate (flutter of K φ = λ M φ): both paths report the same pair.
  ScenarioDocument doc = ScenarioDocument::load_file(STRAND_SOURCE_DIR "/apps/scenarios/slewing/closed_loop.yaml");
  for (const char* o : {"controllers.slew.beta_c=1", "controllers.slew.alpha2=2", "controllers.slew.alpha1=0"})
    doc.apply_override(o);
  Scenario scenario = build_scenario(std::move(doc), test::builtin_registry());
  System system(scenario.model, scenario.run.solver);
  ModalOptions options;
  options.count = 4;
  for (ModalMethod method : {ModalMethod::dense, ModalMethod::spectra}) {
    options.method = method;
    const ModalResult r = modal_analysis(system, options);
    const Mode &a = r.modes[0], &b = r.modes[1];
    ASSERT_FALSE(a.is_real()) << to_string(method);
    EXPECT_NEAR(std::abs(a.eigenvalue - std::conj(b.eigenvalue)), 0.0, 1e-9 * std::abs(a.eigenvalue));
    EXPECT_LT(a.omega.imag(), 0.0);  // the pair in the order −, +
    EXPECT_NEAR(a.omega.real(), 2.86821, 1e-5);
    EXPECT_NEAR(std::abs(a.omega.imag()), 1.05875, 1e-5);
    EXPECT_EQ(a.shape_imag.size(), a.shape.size());
    EXPECT_TRUE(r.modes[2].is_real());
    EXPECT_TRUE(r.modes[2].shape_imag.size() == 0);
  }
}

TEST(BeamModes, EquationWithoutMassIsAnError) {
  Scenario s = test::scenario_from_text(R"(
model:
  nodes: [{name: a, x: 0}, {name: b, x: 1}, {name: c, x: 2}]
  element_sets:
    - {name: s, type: linear_spring, k: 4, connectivity: [[a, b], [b, c]]}
    - {name: m, type: point_mass, m: 1, connectivity: [[c]]}
constraints: [{type: fixed, node: a}, {type: fixed, node: b, dofs: [uy]}, {type: fixed, node: c, dofs: [uy]}]
integrator: {type: newmark}
run: {t_end: 1, dt: 0.1}
)");
  System system(s.model, s.run.solver);
  try {
    modal_analysis(system, ModalOptions{});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the mass matrix is not positive definite"), std::string::npos) << e.what();
  }
}

// --- modal_checks: in the scenario file ----------------------------------------------------

const std::string kSpring = R"(
model:
  nodes: [{name: a, x: 0}, {name: b, x: 1}]
  element_sets:
    - {name: s, type: linear_spring, k: 4, connectivity: [[a, b]]}
    - {name: m, type: point_mass, m: 1, connectivity: [[b]]}
constraints: [{type: fixed, node: a}, {type: fixed, node: b, dofs: [uy]}]
integrator: {type: newmark}
run: {t_end: 1, dt: 0.1}
)";

TEST(ModalChecks, AreParsedAndEvaluated) {
  // One spring k = 4 and mass m = 1: ω = 2, T = π.
  Scenario s = test::scenario_from_text(kSpring + R"yaml(
modal_checks:
  - {mode: 1, expected_period: 3.14159265, rel_tolerance: 1.0e-6, source: "√(k/m)"}
  - {name: omega_check, mode: 1, expected_omega: 2.1, abs_tolerance: 0.01}
  - {mode: 2, expected_frequency: 1, rel_tolerance: 0.1}
)yaml");
  ASSERT_EQ(s.modal_checks.size(), 3u);
  EXPECT_EQ(s.modal_checks[0].name, "mode_1_period");
  EXPECT_EQ(s.modal_checks[0].quantity, ModalCheckSpec::Quantity::period);
  EXPECT_EQ(s.modal_checks[1].name, "omega_check");
  System system(s.model, s.run.solver);
  ModalOptions options;
  options.count = 1;
  const ModalResult r = modal_analysis(system, options);
  ASSERT_EQ(r.modes.size(), 1u);
  EXPECT_NEAR(r.modes[0].omega.real(), 2.0, 1e-12);
  const auto checks = evaluate_modal_checks(s.modal_checks, r);
  EXPECT_TRUE(checks[0].passed) << format_modal_check(checks[0]);
  EXPECT_FALSE(checks[1].passed);
  EXPECT_FALSE(checks[2].passed);  // only one mode exists
  EXPECT_NE(format_modal_check(checks[2]).find("mode 2 frequency was not computed"), std::string::npos)
      << format_modal_check(checks[2]);
}

TEST(ModalChecks, BadEntriesAreLocatedErrors) {
  EXPECT_NE(test::scenario_error(kSpring + "modal_checks: [{mode: 1, expected_period: 3, expected_omega: 2, "
                                           "rel_tolerance: 0.1}]\n")
                .find("modal_checks[0]: give exactly one of expected_period, expected_frequency and expected_omega"),
            std::string::npos);
  EXPECT_NE(test::scenario_error(kSpring + "modal_checks: [{mode: 1, expected_period: 3}]\n")
                .find("modal_checks[0]: give abs_tolerance or rel_tolerance"),
            std::string::npos);
  EXPECT_NE(test::scenario_error(kSpring + "modal_checks: [{mode: 0, expected_period: 3, rel_tolerance: 1}]\n")
                .find("modal_checks[0].mode"),
            std::string::npos);
}

// --- strand modes ----------------------------------------------------------------------------

struct Result {
  int code;
  std::string output;
};

Result strand_cmd(const std::string& args, bool merge_stderr = true) {
  const std::string cmd = std::string(STRAND_EXECUTABLE) + " " + args + (merge_stderr ? " 2>&1" : " 2>/dev/null");
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(ModesCommand, JsonHasTheModesAndTheChecks) {
  const Result r = strand_cmd("modes " + kScenario + " --count 6 --json", false);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["equations"], 31);
  EXPECT_EQ(j["method"], "dense");
  EXPECT_TRUE(j["symmetric"].get<bool>());
  ASSERT_EQ(j["modes"].size(), 6u);
  EXPECT_TRUE(j["modes"][0]["rigid"].get<bool>());
  // The rigid mode's ω is round-off (it may even be imaginary): a huge or absent period.
  EXPECT_TRUE(j["modes"][0]["period"].is_null() || j["modes"][0]["period"].get<double>() > 1e5);
  EXPECT_FALSE(j["modes"][1]["rigid"].get<bool>());
  const double omega = j["modes"][1]["omega"].get<double>();
  EXPECT_NEAR(j["modes"][1]["period"].get<double>(), 2.0 * std::numbers::pi / omega, 1e-12);
  EXPECT_NEAR(j["modes"][1]["frequency"].get<double>(), omega / (2.0 * std::numbers::pi), 1e-12);
  EXPECT_NEAR(j["modes"][1]["period"].get<double>(), kNotePeriod, 5e-3 * kNotePeriod);
  for (std::size_t k = 1; k < 6; ++k)
    EXPECT_LT(j["modes"][k - 1]["omega"].get<double>(), j["modes"][k]["omega"].get<double>());
  ASSERT_EQ(j["modal_checks"].size(), 2u);
  for (const auto& c : j["modal_checks"]) EXPECT_TRUE(c["passed"].get<bool>()) << c.dump();
  EXPECT_EQ(j["modal_checks"][1]["name"], "fundamental_bending_period");
}

TEST(ModesCommand, SpectraAndOverridesFromTheCommandLine) {
  // 40 elements: the period converges towards Timoshenko's 1.3121, 1.7 % away from the note's
  // Euler–Bernoulli 1.289, so the scenario's check (made for 10 elements) fails: exit code 4,
  // the JSON printed all the same.
  const Result r = strand_cmd("modes " + kScenario + " --set model.element_sets.beam.line.elements=40 "
                              "--count 4 --method spectra --json", false);
  ASSERT_EQ(r.code, 4) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["equations"], 121);
  EXPECT_EQ(j["method"], "spectra");
  EXPECT_LT(j["shift"].get<double>(), 0.0);
  EXPECT_TRUE(j["modes"][0]["rigid"].get<bool>());
  EXPECT_NEAR(j["modes"][1]["period"].get<double>(), 1.3109, 1e-4);
  EXPECT_TRUE(j["modal_checks"][0]["passed"].get<bool>());
  EXPECT_FALSE(j["modal_checks"][1]["passed"].get<bool>());
}

TEST(ModesCommand, TableAndCsvFiles) {
  const auto dir = std::filesystem::temp_directory_path() / ("strand_modes_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const Result r = strand_cmd("modes " + kScenario + " --count 5 --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("31 equations, K symmetric"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rigid"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("modal check fundamental_bending_period: mode 2 period = 1.29"), std::string::npos) << r.output;
  const std::string modes = test::read_file((dir / "modes.csv").string());
  EXPECT_EQ(modes.substr(0, modes.find('\n')), "mode,omega,omega_imag,frequency,period,rigid");
  EXPECT_EQ(std::count(modes.begin(), modes.end(), '\n'), 1 + 5);
  const std::string shapes = test::read_file((dir / "mode_shapes.csv").string());
  EXPECT_EQ(shapes.substr(0, shapes.find('\n')), "equation,node,dof,mode_1,mode_2,mode_3,mode_4,mode_5");
  EXPECT_EQ(std::count(shapes.begin(), shapes.end(), '\n'), 1 + 31);
  EXPECT_NE(shapes.find("\n0,beam.0,rz,"), std::string::npos);  // the hinge keeps its rotation
  EXPECT_NE(shapes.find("\n30,beam.10,rz,"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(ModesCommand, FailedModalCheckExitsWithCodeFour) {
  const Result r = strand_cmd("modes " + kScenario + " --set modal_checks[1].expected_period=1.0");
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("error: " + kScenario + ": modal check fundamental_bending_period"), std::string::npos)
      << r.output;
  EXPECT_EQ(strand_cmd("modes " + kScenario + " --method lanczos").code, 2);
}

}  // namespace
}  // namespace strand
