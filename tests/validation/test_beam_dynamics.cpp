// The classic flexible-beam dynamics benchmarks of Simo & Vu-Quoc (1986, Part II):
//  - spin-up of a cantilever on a hub to 6 rad/s in 15 s (apps/scenarios/beam_dynamics/
//    spin_up.yaml): the geometrically exact beam's tip deflection in the hub frame stays small
//    and bounded, while the linear rotating-frame model without centrifugal stiffening
//    diverges; the same linear model with the stiffening term follows the exact beam;
//  - the free-flying beam (flying_beam.yaml): after the load pulse, energy and linear and
//    angular momentum are constant with energy_momentum (to round-off) and not with newmark.
// docs/validation/beam_dynamics.md reports the figures these tests measure.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>

#include "core/run/run_driver.hpp"
#include "test_support.hpp"

namespace strand {
namespace {

const std::string kSpinUp = STRAND_SOURCE_DIR "/apps/scenarios/beam_dynamics/spin_up.yaml";
const std::string kFlyingBeam = STRAND_SOURCE_DIR "/apps/scenarios/beam_dynamics/flying_beam.yaml";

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
  return h;
}

double max_abs(const std::vector<double>& t, const std::vector<double>& x, double from, double to) {
  double m = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= from - 1e-9 && t[i] <= to + 1e-9) m = std::max(m, std::abs(x[i]));
  return m;
}

// --- the linear rotating-frame model ------------------------------------------------------------
//
// The beam as the rigid rotation ψ(t) of the hub frame plus a small transverse deflection w(x, t)
// in that frame, axially rigid, Euler–Bernoulli bending, kinetic energy exact in the rotating
// frame and strain energy linear (½ EI w''²): the "conventional" linear model. Its transverse
// equation is
//   ρA (ẅ − ψ̇² w + ψ̈ x) + EI w'''' = [N(x) w']'          N = 0 (no stiffening) or
//   N(x) = ρA ψ̇² (L² − x²)/2                              (the centrifugal tension)
// The −ψ̇² w term (the frame's centrifugal acceleration across the beam) softens every mode by
// ψ̇² ρA; only the tension term, which a linear strain energy does not have, stiffens it back.
// Without it the first mode (ω1 = 3.52 √(EI/ρA L⁴) = 3.80 rad/s at rest) turns unstable once
// ψ̇ > ω1. Cubic Hermite elements, clamped root, Newmark β = 1/4, γ = 1/2.
struct LinearRotatingBeam {
  double L = 10.0, EI = 1.4e4, rhoA = 1.2;
  int elements = 10;
  bool stiffening = false;
};

// Tip deflection w(L, t) at t = k·dt (k = 0 … steps).
std::vector<double> linear_tip_history(const LinearRotatingBeam& b, double dt, int steps, const TimeFunction& psi) {
  const int n = 2 * b.elements;  // (w, w') at nodes 1 … N; node 0 clamped
  const double l = b.L / b.elements;
  Matrix K = Matrix::Zero(n, n), M = Matrix::Zero(n, n), Kg = Matrix::Zero(n, n);
  Vector f = Vector::Zero(n);  // ∫ ρA x N_i dx: the load −ψ̈ f of the frame's angular acceleration
  // Hermite shape functions on ξ ∈ [0, 1]: N1 = 1 − 3ξ² + 2ξ³, N2 = l(ξ − 2ξ² + ξ³),
  // N3 = 3ξ² − 2ξ³, N4 = l(−ξ² + ξ³); four-point Gauss for M, f and the geometric stiffness.
  const double gx[4] = {0.0694318442029737, 0.3300094782075719, 0.6699905217924281, 0.9305681557970263};
  const double gw[4] = {0.1739274225687269, 0.3260725774312731, 0.3260725774312731, 0.1739274225687269};
  for (int e = 0; e < b.elements; ++e) {
    Eigen::Matrix4d ke, me = Eigen::Matrix4d::Zero(), kge = Eigen::Matrix4d::Zero();
    Eigen::Vector4d fe = Eigen::Vector4d::Zero();
    ke << 12, 6 * l, -12, 6 * l, 6 * l, 4 * l * l, -6 * l, 2 * l * l, -12, -6 * l, 12, -6 * l, 6 * l, 2 * l * l, -6 * l,
        4 * l * l;
    ke *= b.EI / (l * l * l);
    for (int g = 0; g < 4; ++g) {
      const double s = gx[g], x = (e + s) * l;
      const Eigen::Vector4d N(1 - 3 * s * s + 2 * s * s * s, l * (s - 2 * s * s + s * s * s), 3 * s * s - 2 * s * s * s,
                              l * (-s * s + s * s * s));
      const Eigen::Vector4d dN = Eigen::Vector4d(-6 * s + 6 * s * s, l * (1 - 4 * s + 3 * s * s), 6 * s - 6 * s * s,
                                                 l * (-2 * s + 3 * s * s)) / l;
      me += gw[g] * l * b.rhoA * N * N.transpose();
      fe += gw[g] * l * b.rhoA * x * N;
      kge += gw[g] * l * 0.5 * b.rhoA * (b.L * b.L - x * x) * dN * dN.transpose();  // N(x) per unit ψ̇²
    }
    for (int i = 0; i < 4; ++i) {
      const int gi = 2 * e + i - 2;  // global index (−1, −2: the clamped node)
      if (gi < 0) continue;
      f[gi] += fe[i];
      for (int j = 0; j < 4; ++j) {
        const int gj = 2 * e + j - 2;
        if (gj < 0) continue;
        K(gi, gj) += ke(i, j);
        M(gi, gj) += me(i, j);
        Kg(gi, gj) += kge(i, j);
      }
    }
  }
  const auto stiffness = [&](double rate) { return Matrix(K - rate * rate * M + (b.stiffening ? rate * rate : 0.0) * Kg); };
  Vector d = Vector::Zero(n), v = Vector::Zero(n), a = Vector::Zero(n);
  std::vector<double> tip{0.0};
  for (int k = 1; k <= steps; ++k) {
    const TimeValue p = psi.evaluate(k * dt);
    const Matrix K1 = stiffness(p.rate);
    const Vector predictor = d + dt * v + 0.25 * dt * dt * a;
    const Vector a1 = (M + 0.25 * dt * dt * K1).lu().solve(Vector(-p.accel * f - K1 * predictor));
    d = predictor + 0.25 * dt * dt * a1;
    v += 0.5 * dt * (a + a1);
    a = a1;
    tip.push_back(d[n - 2]);
  }
  return tip;
}

// ψ(t) of spin_up with ω = 6, T = 15 (the prescribed_motions plugin's SpinUp, restated here so
// the linear model does not depend on the plugin).
class SpinUpMotion final : public TimeFunction {
 public:
  TimeValue evaluate(double t) const override {
    const double w = 6.0, T = 15.0, k = 2.0 * std::numbers::pi / T;
    if (t > T) return {w * (t - 0.5 * T), w, 0.0};
    return {w / T * (0.5 * t * t + (std::cos(k * t) - 1.0) / (k * k)), w / T * (t - std::sin(k * t) / k),
            w / T * (1.0 - std::cos(k * t))};
  }
};

// With STRAND_BEAM_DYNAMICS_OUT set (scripts/beam-dynamics-figures), the linear models' tip
// histories are written there as CSV files (t, w) for `strand plot`.
void write_history(const std::string& name, const std::vector<double>& w, double dt, double t_end) {
  const char* dir = std::getenv("STRAND_BEAM_DYNAMICS_OUT");
  if (dir == nullptr) return;
  std::ofstream out(std::string(dir) + "/" + name + ".csv");
  out << "t,w\n";
  out.precision(12);
  for (std::size_t k = 0; k < w.size() && k * dt <= t_end + 1e-9; ++k) out << k * dt << "," << w[k] << "\n";
}

TEST(SpinUp, GeometricallyExactTipDeflectionStaysSmallAndBounded) {
  const History h = run(kSpinUp);
  ASSERT_TRUE(h.report.completed) << h.report.message;
  EXPECT_TRUE(h.report.checks_passed());
  for (const auto& c : h.report.checks) EXPECT_TRUE(c.passed) << "value " << c.value << ", relative error " << c.rel_error;
  const auto t = h.column("t"), w = h.column("w"), u = h.column("u");
  const double during = max_abs(t, w, 0.0, 15.0), after = max_abs(t, w, 15.0, 30.0);
  const auto lowest = std::min_element(w.begin(), w.end());
  std::printf("[ info     ] exact beam, tip w in the hub frame: min w = %.4f at t = %.2f; max |w| %.4f (t ≤ 15), "
              "%.4f (15 ≤ t ≤ 30); u(30) = %.4e; %d steps, %d Newton iterations\n",
              *lowest, t[lowest - w.begin()], during, after, u.back(), h.report.steps, h.report.newton_iterations);
  EXPECT_LT(during, 1.0);  // L = 10: a small deflection, lagging behind the hub (w < 0)
  EXPECT_LT(*lowest, 0.0);
  EXPECT_LT(after, 0.01);  // after the spin-up: a residual vibration of a few millimetres
  // Bounded: the last third of the run is no larger than the middle third.
  EXPECT_LT(max_abs(t, w, 25.0, 30.0), 1.5 * max_abs(t, w, 15.0, 25.0) + 1e-3);
}

TEST(SpinUp, LinearRotatingFrameModelWithoutStiffeningDiverges) {
  const SpinUpMotion psi;
  LinearRotatingBeam b;
  const auto w = linear_tip_history(b, 0.01, 3000, psi);
  write_history("linear_unstiffened", w, 0.01, 11.0);  // past t = 11 it dwarfs everything else
  std::vector<double> t(w.size());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = 0.01 * k;
  const double at10 = max_abs(t, w, 0.0, 10.0), at15 = max_abs(t, w, 0.0, 15.0), at20 = max_abs(t, w, 0.0, 20.0),
               at30 = max_abs(t, w, 0.0, 30.0);
  std::printf("[ info     ] linear model, no stiffening: max |w| up to t = 10: %.3g, 15: %.3g, 20: %.3g, 30: %.3g\n", at10,
              at15, at20, at30);
  // Past ψ̇ = ω1 the first mode grows like exp(√(ψ̇² − ω1²) t) ≈ exp(4.6 t) at ψ̇ = 6.
  EXPECT_GT(at20, 1e3);
  EXPECT_GT(at30, 1e6 * at20);
  const double growth = std::log(max_abs(t, w, 29.0, 30.0) / max_abs(t, w, 24.0, 25.0)) / 5.0;
  const double omega1 = 1.8751040687 * 1.8751040687 * std::sqrt(b.EI / (b.rhoA * std::pow(b.L, 4)));
  std::printf("[ info     ] growth rate over t = 25 … 30: %.3f /s; √(ψ̇² − ω1²) = %.3f /s (ω1 = %.3f rad/s)\n", growth,
              std::sqrt(36.0 - omega1 * omega1), omega1);
  EXPECT_NEAR(growth, std::sqrt(36.0 - omega1 * omega1), 0.1);
}

TEST(SpinUp, LinearModelWithTheCentrifugalStiffeningFollowsTheExactBeam) {
  const History h = run(kSpinUp);
  ASSERT_TRUE(h.report.completed) << h.report.message;
  const auto t = h.column("t"), w = h.column("w");
  const SpinUpMotion psi;
  LinearRotatingBeam b;
  b.stiffening = true;
  const auto lin = linear_tip_history(b, 0.01, 3000, psi);  // every 0.01; the run records every 0.05
  write_history("linear_stiffened", lin, 0.01, 30.0);
  double worst_during = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] <= 15.0) worst_during = std::max(worst_during, std::abs(w[i] - lin[static_cast<std::size_t>(std::lround(t[i] / 0.01))]));
  std::vector<double> tl(lin.size());
  for (std::size_t k = 0; k < tl.size(); ++k) tl[k] = 0.01 * k;
  const double exact_peak = max_abs(t, w, 0.0, 15.0), linear_peak = max_abs(tl, lin, 0.0, 15.0);
  const double exact_after = max_abs(t, w, 15.0, 30.0), linear_after = max_abs(tl, lin, 15.0, 30.0);
  std::printf("[ info     ] stiffened linear model: max |w| %.4f (t ≤ 15), %.4f (t > 15); exact beam %.4f, %.4f; "
              "largest difference for t ≤ 15: %.2e\n",
              linear_peak, linear_after, exact_peak, exact_after, worst_during);
  EXPECT_LT(worst_during, 0.05 * exact_peak);
  EXPECT_NEAR(linear_after, exact_after, 0.2 * exact_after);
}

// --- the flying beam ----------------------------------------------------------------------------

struct Spread {
  double start = 0.0, relative = 0.0;  // value at t = 5 (end of the pulse), (max − min)/|start| after
};

Spread after_pulse(const History& h, const std::string& name) {
  const auto t = h.column("t"), x = h.column(name);
  Spread s;
  double lo = 0.0, hi = 0.0;
  bool first = true;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 5.0 - 1e-9) continue;
    if (first) s.start = lo = hi = x[i];
    first = false;
    lo = std::min(lo, x[i]);
    hi = std::max(hi, x[i]);
  }
  s.relative = (hi - lo) / std::abs(s.start);
  return s;
}

TEST(FlyingBeam, EnergyMomentumKeepsEnergyAndMomentaAfterThePulse) {
  const History h = run(kFlyingBeam);
  ASSERT_TRUE(h.report.completed) << h.report.message;
  for (const auto& c : h.report.checks) EXPECT_TRUE(c.passed) << "value " << c.value << ", relative error " << c.rel_error;
  const Spread e = after_pulse(h, "E"), px = after_pulse(h, "px"), l = after_pulse(h, "L");
  std::printf("[ info     ] energy_momentum, Δt = 0.1, %d steps (%d Newton iterations, %zu step cuts): after t = 5 "
              "E = %.6f (spread %.1e), px = %.6f (%.1e), L = %.6f (%.1e)\n",
              h.report.steps, h.report.newton_iterations, h.report.cuts.size(), e.start, e.relative, px.start,
              px.relative, l.start, l.relative);
  EXPECT_LT(e.relative, 1e-10);
  EXPECT_LT(px.relative, 1e-10);
  EXPECT_LT(l.relative, 1e-10);
  EXPECT_TRUE(h.report.cuts.empty());
}

TEST(FlyingBeam, NewmarkDoesNotKeepTheEnergyOrTheAngularMomentum) {
  const History h = run(kFlyingBeam, {"integrator={type: newmark, beta: 0.25, gamma: 0.5, tolerance: 1.0e-10}"});
  const Spread e = after_pulse(h, "E"), px = after_pulse(h, "px"), l = after_pulse(h, "L");
  std::printf("[ info     ] newmark, Δt = 0.1: %s at t = %.2f after %d steps (%zu step cuts): after t = 5 E = %.6f "
              "(spread %.1e), px = %.6f (%.1e), L = %.6f (%.1e)\n",
              h.report.completed ? "completed" : "stopped", h.report.t_reached, h.report.steps, h.report.cuts.size(),
              e.start, e.relative, px.start, px.relative, l.start, l.relative);
  EXPECT_LT(px.relative, 1e-9);  // the trapezoidal rule keeps the linear momentum
  EXPECT_GT(std::max(e.relative, l.relative), 1e-4);
}

}  // namespace
}  // namespace strand
