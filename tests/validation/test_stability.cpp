// Closed-loop stability of the slewing beam (core/stability.*): the rigid-hinge limit against
// the law's own characteristic equation, the open loop against the modal analysis, the rest
// state as an equilibrium, the mesh mode above the cut-off, and the verdict against time
// simulations on both sides of the critical collocation gain.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <initializer_list>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <utility>

#include "core/analysis/modal_analysis.hpp"
#include "core/run/run_driver.hpp"
#include "core/analysis/stability.hpp"
#include "test_support.hpp"

namespace strand {
namespace {

const std::string kClosedLoop = STRAND_SOURCE_DIR "/apps/scenarios/slewing/closed_loop.yaml";

Scenario load(const std::vector<std::string>& overrides = {}) {
  ScenarioDocument doc = ScenarioDocument::load_file(kClosedLoop);
  for (const auto& o : overrides) doc.apply_override(o);
  return build_scenario(std::move(doc), test::builtin_registry());
}

StabilityResult analyze(const std::vector<std::string>& overrides, const StabilityOptions& options = {}) {
  Scenario sc = load(overrides);
  System system(sc.model, sc.run.solver);
  const State s = default_linearization_state(system);
  return stability_analysis(system, s.t, s.d, s.v, options);
}

std::string text(double x) {
  std::ostringstream o;
  o.precision(17);
  o << x;
  return o.str();
}

std::vector<std::string> gains(double alpha1, double alpha2, double beta_c) {
  return {"controllers.slew.alpha1=" + text(alpha1), "controllers.slew.alpha2=" + text(alpha2),
          "controllers.slew.beta_c=" + text(beta_c)};
}

// rᵀ M r for the unit rotation field about the hinge at the origin (ux = −y, uy = x, rz = 1).
double hinge_inertia(const System& system) {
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

TEST(Stability, RigidBeamLimitIsTheLawsSecondOrderLoop) {
  // A beam 10⁴ times stiffer than the note's (first flexible ω ≈ 486) with I_m equal to the
  // discrete hinge inertia rᵀMr = mL²/3 + ρIL: the hinge rotation θ obeys
  // I θ'' = −(α1² + α2²) I_m θ − 2 α1 I_m θ', i.e. λ² + 2α1 λ + α1² + α2² = 0 → λ = −α1 ± iα2,
  // whatever β_c (a rigid beam's tip angle is its root angle).
  const std::vector<std::string> stiff = {"model.element_sets.beam.E=1e8", "model.element_sets.beam.G=1.2e8"};
  Scenario probe = load(stiff);
  const double inertia = hinge_inertia(System(probe.model, probe.run.solver));
  EXPECT_NEAR(inertia, 1000.0 / 3.0 + 1.0, 1e-9);
  for (const auto& [alpha1, alpha2] : std::initializer_list<std::pair<double, double>>{{0.2, 0.2}, {0.3, 0.1}, {0.05, 0.4}})
    for (const double beta_c : {0.0, 0.5}) {
      std::vector<std::string> o = stiff;
      for (const auto& g : gains(alpha1, alpha2, beta_c)) o.push_back(g);
      o.push_back("controllers.slew.inertia=" + std::to_string(inertia));
      const StabilityResult r = analyze(o);
      const std::complex<double> hinge = r.eigenvalues[0];  // smallest |λ|
      const double tolerance = 2e-5 * std::hypot(alpha1, alpha2);  // flexibility: O((α/ω1)²)
      EXPECT_NEAR(hinge.real(), -alpha1, tolerance) << alpha1 << " " << alpha2 << " " << beta_c;
      EXPECT_NEAR(std::abs(hinge.imag()), alpha2, tolerance) << alpha1 << " " << alpha2 << " " << beta_c;
      EXPECT_EQ(std::conj(hinge), r.eigenvalues[1]);
      if (beta_c == 0.0) {
        EXPECT_TRUE(r.all.stable);  // collocated rate feedback is passive
      }
    }
}

TEST(Stability, OpenLoopHingeIsAZeroPairAndTheRestAreTheNaturalFrequencies) {
  // α1 = α2 = 0: no feedback, the hinge rotation is free (λ = 0 twice, split by round-off
  // into ±√ε·max|λ|), and every other λ is ±iω of the pinned–free beam.
  Scenario sc = load(gains(0, 0, 0));
  System system(sc.model, sc.run.solver);
  const State s = default_linearization_state(system);
  const StabilityResult r = stability_analysis(system, s.t, s.d, s.v, {});
  ASSERT_EQ(r.eigenvalues.size(), 2u * static_cast<std::size_t>(system.size()));
  EXPECT_EQ(r.growth[0], ModeGrowth::zero);
  EXPECT_EQ(r.growth[1], ModeGrowth::zero);
  for (std::size_t i = 2; i < r.eigenvalues.size(); ++i) EXPECT_EQ(r.growth[i], ModeGrowth::neutral) << i;
  EXPECT_TRUE(r.all.stable);

  ModalOptions modal;
  modal.count = system.size();
  const ModalResult modes = modal_analysis(system, s.t, s.d, s.v, modal);
  for (int k = 1; k < system.size(); ++k) {  // mode 0 is the rigid rotation
    const double omega = modes.modes[k].omega.real();
    EXPECT_NEAR(std::abs(r.eigenvalues[2 * k].imag()), omega, 1e-9 * omega) << k;
  }
  // The first flexible mode is the note's T_f = 1.289 (1.2939 for ten elements).
  EXPECT_NEAR(2 * std::numbers::pi / std::abs(r.eigenvalues[2].imag()), 1.2939, 1e-4);
}

TEST(Stability, RestStateIsAnEquilibriumAndRotatingItChangesNothing) {
  // The beam straight at θ0(T) = π/2, at rest, is an equilibrium of the closed loop; the
  // beam and the law are frame-indifferent, so the eigenvalues are those about the straight
  // beam at θ = 0 (the initial state, where θ0 = θ0' = θ0'' = 0 too).
  Scenario sc = load();
  System system(sc.model, sc.run.solver);
  const State rest = default_linearization_state(system);
  EXPECT_GT(rest.t, 5.0);
  const State start = system.initial_state();
  const StabilityResult at_rest = stability_analysis(system, rest.t, rest.d, rest.v, {});
  const StabilityResult at_start = stability_analysis(system, 0.0, start.d, start.v, {});
  EXPECT_LT(at_rest.equilibrium_residual, 1e-9);
  ASSERT_EQ(at_rest.eigenvalues.size(), at_start.eigenvalues.size());
  const double scale = std::abs(at_rest.eigenvalues.back());
  for (std::size_t i = 0; i < at_rest.eigenvalues.size(); ++i)
    EXPECT_LT(std::abs(at_rest.eigenvalues[i] - at_start.eigenvalues[i]), 1e-9 * scale) << i;
}

TEST(Stability, OnlyTheHighestMeshModeGrowsAtTheNominalGains) {
  // α1 = α2 = 0.2, β_c = 0.3 (Figs. 3–4): over all modes the verdict is "unstable" because
  // of one weakly growing pair, the highest mode of the mesh: its frequency follows the mesh
  // (460 with 10 elements, 789 with 20), far above what Δt = 0.3 resolves (π/Δt = 10.5).
  // Below the cut-off the loop is stable.
  StabilityOptions options;
  options.cutoff = parse_frequency_cutoff("nyquist", 0.3);
  double previous = 0.0;
  for (const int elements : {10, 20}) {
    const StabilityResult r = analyze({"model.element_sets.beam.line.elements=" + std::to_string(elements)}, options);
    EXPECT_FALSE(r.all.stable);
    EXPECT_EQ(r.all.growing, 2);
    const double omega = std::abs(r.eigenvalues[r.all.critical].imag());
    EXPECT_GT(omega, 1.5 * previous);
    EXPECT_LT(r.all.largest_real_part, 1e-4);
    EXPECT_TRUE(r.below_cutoff.stable);
    EXPECT_LT(r.below_cutoff.largest_real_part, -0.1);
    previous = omega;
  }
  EXPECT_GT(previous, 700.0);
}

// β* = θ1 / (θ1 − θ) of the first flexible mode of the open loop (pinned–free beam): the
// collocation gain at which θ_f = θ1 + β (θ − θ1) does not see that mode.
double first_mode_blind_gain() {
  Scenario sc = load(gains(0, 0, 0));
  System system(sc.model, sc.run.solver);
  ModalOptions modal;
  modal.count = 3;
  const ModalResult modes = modal_analysis(system, modal);
  const Model& m = system.model();
  const int root = system.dofs().equation(*m.find_dof(*m.find_node("beam.start"), "rz"));
  const int tip = system.dofs().equation(*m.find_dof(*m.find_node("beam.end"), "uy"));
  const Vector& phi = modes.modes[1].shape;  // modes[0] is the rigid rotation
  const double theta1 = phi[root], theta = phi[tip] / 10.0;  // θ ≈ v_tip / L to first order
  return theta1 / (theta1 - theta);
}

TEST(Stability, CriticalCollocationGainIsWhereTheCollocationAngleMissesTheFirstMode) {
  // At β_c = β* the torque does not see the first flexible mode: that mode of the free
  // (open-loop) beam is then an exact undamped mode of the closed loop, λ = ±iω1, whatever
  // α1 and α2. Below β* the rate feedback damps it, above β* it feeds it: the first mode is
  // the critical one and the boundary of Fig. 5 is the horizontal line β_c = β*.
  // Euler–Bernoulli pinned–free mode, kL = 3.9266: β* = w'(0)/(w'(0) − w(L)/L) = 0.7297.
  const double blind = first_mode_blind_gain();
  EXPECT_NEAR(blind, 0.7297, 0.003);
  StabilityOptions options;
  options.cutoff = parse_frequency_cutoff("nyquist", 0.3);
  for (const auto& [alpha1, alpha2] : std::initializer_list<std::pair<double, double>>{{0.05, 0}, {0.2, 0.2}, {0.4, 0.1}}) {
    EXPECT_TRUE(analyze(gains(alpha1, alpha2, blind - 1e-4), options).below_cutoff.stable) << alpha1 << " " << alpha2;
    EXPECT_FALSE(analyze(gains(alpha1, alpha2, blind + 1e-4), options).below_cutoff.stable) << alpha1 << " " << alpha2;
    const StabilityResult at = analyze(gains(alpha1, alpha2, blind), options);
    double closest = 1e300;
    for (const auto& lambda : at.eigenvalues) closest = std::min(closest, std::abs(lambda - std::complex<double>(0, 4.8561)));
    EXPECT_LT(closest, 2e-4) << alpha1 << " " << alpha2;  // ±iω1 of the open loop
  }
}

// The tip deflection v(t) of a time simulation with the given overrides.
struct TipHistory {
  std::vector<double> t, v;
  bool completed = false;
};

TipHistory simulate(const std::vector<std::string>& overrides) {
  Scenario sc = load(overrides);
  System system(sc.model, sc.run.solver);
  std::size_t v = 0;
  for (std::size_t i = 0; i < sc.output.probes.size(); ++i)
    if (sc.output.probes[i].name == "v") v = i + 1;
  TipHistory h;
  h.completed = run_time_loop(sc, system, [&](const std::vector<double>& row) {
                  h.t.push_back(row[0]);
                  h.v.push_back(row[v]);
                }).completed;
  return h;
}

// Least-squares slope of log|v| at the peaks of |v| with t in (from, to]: the growth rate of
// the envelope.
double envelope_rate(const TipHistory& h, double from, double to) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 1; i + 1 < h.t.size(); ++i) {
    const double a = std::abs(h.v[i]);
    if (h.t[i] <= from || h.t[i] > to || a < std::abs(h.v[i - 1]) || a < std::abs(h.v[i + 1])) continue;
    n += 1;
    sx += h.t[i];
    sy += std::log(a);
    sxx += h.t[i] * h.t[i];
    sxy += h.t[i] * std::log(a);
  }
  EXPECT_GE(n, 6);
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

TEST(Stability, VerdictFlipsWhereTheSimulationDoes) {
  // α1 = α2 = 0.2 (Fig. 4): below the cut-off the critical eigenvalue is the first flexible
  // pair; its real part changes sign between β_c = 0.7 and 0.8. The trapezoidal rule
  // (Δt = 0.3) maps λ = σ ± iω to a discrete decay rate σ / (1 + (ωΔt/2)²) (to first order
  // in σΔt); the simulated envelope of v decays at that rate at 0.6 and 0.7, and grows at 0.8.
  StabilityOptions options;
  options.cutoff = parse_frequency_cutoff("nyquist", 0.3);
  for (const double beta_c : {0.6, 0.7}) {
    const StabilityResult r = analyze(gains(0.2, 0.2, beta_c), options);
    EXPECT_TRUE(r.below_cutoff.stable) << beta_c;
    const std::complex<double> flexible = r.eigenvalues[2];  // after the hinge pair
    EXPECT_NEAR(std::abs(flexible.imag()), 4.9, 0.1);
    const double half_step = 0.5 * 0.3 * std::abs(flexible.imag());
    const double discrete_rate = flexible.real() / (1.0 + half_step * half_step);
    std::vector<std::string> o = gains(0.2, 0.2, beta_c);
    o.push_back("run.t_end=40");
    const TipHistory h = simulate(o);
    EXPECT_TRUE(h.completed);
    EXPECT_NEAR(envelope_rate(h, 20, 40), discrete_rate, 0.05 * std::abs(discrete_rate)) << beta_c;
  }
  const StabilityResult above = analyze(gains(0.2, 0.2, 0.8), options);
  EXPECT_FALSE(above.below_cutoff.stable);
  EXPECT_GT(above.below_cutoff.largest_real_part, 0.1);
  EXPECT_NEAR(std::abs(above.eigenvalues[above.below_cutoff.critical]), 4.83, 0.1);
  // At β_c = 0.8 the vibration the maneuver leaves (|v| ≈ 2, a fifth of L) grows, more slowly
  // than the linear rate (0.116) at that amplitude, until the beam whips round (Fig. 4b).
  std::vector<std::string> o = gains(0.2, 0.2, 0.8);
  o.push_back("run.t_end=16.5");
  EXPECT_GT(envelope_rate(simulate(o), 6, 16.5), 0.03);
}

// The rest state is the one a controller declares (Controller::rest_state): shadow_beam
// declares its path's end, the beam turned by θ0(T) about the root from T on.
TEST(Stability, TheControllersDeclaredRestStateIsTheLinearizationPoint) {
  Scenario sc = load();
  const Model& model = sc.model;
  const std::optional<RestState> declared = model.forces[0].controller->rest_state();
  ASSERT_TRUE(declared);
  const int hinge = *model.find_node("beam.start");
  EXPECT_EQ(declared->pivot, *model.find_dof(hinge, "rz"));
  EXPECT_EQ(declared->angle, 1.5707963267948966);
  EXPECT_EQ(declared->from, 5.0);
  const std::optional<ManeuverEnd> end = find_maneuver_end(model);
  ASSERT_TRUE(end);
  EXPECT_EQ(end->controller, "slew");
  EXPECT_EQ(end->root_node, hinge);
  EXPECT_EQ(end->root, model.nodes[hinge].name);

  // The linearization point is that rest state one time unit after T, bit for bit.
  System system(sc.model, sc.run.solver);
  const State rest = default_linearization_state(system);
  const State expected = rigidly_rotated_rest_state(system, hinge, 1.5707963267948966, 6.0);
  EXPECT_EQ(rest.t, 6.0);
  EXPECT_EQ(rest.d, expected.d);
  EXPECT_EQ(rest.v, Vector::Zero(system.size()));
  // The tip (10, 0) is at (0, 10): ux = −10, uy = 10.
  const int tip = *model.find_node("beam.end");
  EXPECT_NEAR(rest.d[system.dofs().equation(*model.find_dof(tip, "ux"))], -10.0, 1e-12);
  EXPECT_NEAR(rest.d[system.dofs().equation(*model.find_dof(tip, "uy"))], 10.0, 1e-12);
}

/// A controller that only declares a rest state (no force, nothing sensed).
class RestOnly final : public Controller {
 public:
  explicit RestOnly(RestState rest) : rest_(rest) {}
  const Coupling& coupling() const override { return coupling_; }
  const std::vector<std::string>& signal_names() const override { return names_; }
  void evaluate(const ControllerEvaluation&) const override {}
  std::optional<RestState> rest_state() const override { return rest_; }

 private:
  RestState rest_;
  Coupling coupling_;
  std::vector<std::string> names_;
};

TEST(Stability, WithoutADeclarationTheInitialStateAndWithTwoAnError) {
  // A shadow_beam whose path gives no end declares no rest state, though it has a root and
  // a path: the default point is the initial state at t = 0.
  Scenario constant = load({"controllers.slew.path={type: constant, value: 0}"});
  EXPECT_FALSE(constant.model.forces[0].controller->rest_state());
  EXPECT_FALSE(find_maneuver_end(constant.model));
  {
    System system(constant.model, constant.run.solver);
    const State s = default_linearization_state(system);
    EXPECT_EQ(s.t, 0.0);
    EXPECT_EQ(s.d, system.initial_state().d);
  }

  // Another controller's declaration drives the analysis the same way: turned by π/4 about
  // the hinge, at t = 2 + 1.
  const int hinge = *constant.model.find_node("beam.start");
  const DofId pivot = *constant.model.find_dof(hinge, "rz");
  constant.model.forces.push_back(
      {"holder", "rest_only", false, PluginPtr<Controller>(std::make_unique<RestOnly>(RestState{pivot, 0.25 * std::numbers::pi, 2.0}), nullptr)});
  {
    System system(constant.model, constant.run.solver);
    const State s = default_linearization_state(system);
    EXPECT_EQ(s.t, 3.0);
    EXPECT_EQ(s.d, rigidly_rotated_rest_state(system, hinge, 0.25 * std::numbers::pi, 3.0).d);
    EXPECT_EQ(find_maneuver_end(constant.model)->controller, "holder");
  }

  // Two controllers declaring: which rest is meant? An error naming both.
  Scenario two = load();
  two.model.forces.push_back(
      {"holder", "rest_only", false, PluginPtr<Controller>(std::make_unique<RestOnly>(RestState{pivot, 1.0, 2.0}), nullptr)});
  System system(two.model, two.run.solver);
  try {
    default_linearization_state(system);
    ADD_FAILURE() << "two declared rest states were accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("slew and holder both declare a rest state"), std::string::npos) << e.what();
  }
}

TEST(Stability, CutoffText) {
  EXPECT_FALSE(parse_frequency_cutoff("", 0.3));
  EXPECT_FALSE(parse_frequency_cutoff("none", 0.3));
  EXPECT_NEAR(*parse_frequency_cutoff("nyquist", 0.3), std::numbers::pi / 0.3, 1e-12);
  EXPECT_EQ(*parse_frequency_cutoff("12.5", 0.3), 12.5);
  EXPECT_THROW(parse_frequency_cutoff("-1", 0.3), Error);
  EXPECT_THROW(parse_frequency_cutoff("12x", 0.3), Error);
}

}  // namespace
}  // namespace strand
