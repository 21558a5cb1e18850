// Static validation of the Simo–Vu-Quoc beam (svq_beam2d) with the `static` Newton solver,
// against exact solutions; the measured figures are in docs/validation/beam_static.md.
//
//   BeamRollUp       apps/scenarios/beam/roll_up.yaml: a cantilever rolled into a circle by
//                    an end moment; exact arc of radius R = EI/M at every load level.
//   ElasticaExact    the elastica under a dead tip load by shooting (independent of the
//                    element), inextensible and extensible, checked against Mattiasson (1981).
//   BeamTipLoad      apps/scenarios/beam/tip_load.yaml against the elastica, as EA, GAs and
//                    the mesh grow.
//   BeamRigidMotion  a free beam moved rigidly (rotations ψ + 2πk) has zero internal force.
//   StaticNewton     residual histories of the static solver's load steps.
// The static solver's own tests (failure, line search, a linear problem) are in
// integrators/static/test.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>

#include "core/run/run_driver.hpp"
#include "core/assembly/system.hpp"
#include "test_support.hpp"

namespace strand {
namespace {

constexpr double kPi = std::numbers::pi;
const std::string kRollUp = STRAND_SOURCE_DIR "/apps/scenarios/beam/roll_up.yaml";
const std::string kTipLoad = STRAND_SOURCE_DIR "/apps/scenarios/beam/tip_load.yaml";

// ---------------------------------------------------------------------------------------
// Running a scenario file

Scenario load(const std::string& file, const std::vector<std::string>& overrides) {
  ScenarioDocument doc = ScenarioDocument::load_file(file);
  for (const auto& o : overrides) doc.apply_override(o);
  return build_scenario(std::move(doc), test::builtin_registry());
}

/// The recorded probes of a run (every accepted load step) and its report.
struct Recorded {
  std::shared_ptr<const Scenario> scenario;  // report.checks point to its check specs
  RunReport report;
  std::vector<std::string> names;  // probe names, column k + 1
  std::vector<std::vector<double>> rows;

  /// Probe value at the recorded time t (a load level).
  double at(double t, const std::string& probe) const {
    std::size_t column = 0;
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == probe) column = k + 1;
    if (column == 0) ADD_FAILURE() << "no probe " << probe;
    for (const auto& row : rows)
      if (std::abs(row[0] - t) < 1e-9) return row[column];
    ADD_FAILURE() << "no record at t = " << t;
    return std::nan("");
  }
};

Recorded run(const std::string& file, const std::vector<std::string>& overrides) {
  auto scenario = std::make_shared<Scenario>(load(file, overrides));
  System system(scenario->model, scenario->run.solver);
  Recorded out;
  out.scenario = scenario;
  for (const auto& p : scenario->output.probes) out.names.push_back(p.name);
  out.report = run_time_loop(*scenario, system, [&](const std::vector<double>& row) { out.rows.push_back(row); });
  EXPECT_TRUE(out.report.completed) << file << ": " << out.report.message;
  return out;
}

std::string elements(int n) { return "model.element_sets.beam.line.elements=" + std::to_string(n); }

double rate(double coarse_error, double fine_error) { return std::log2(coarse_error / fine_error); }

// ---------------------------------------------------------------------------------------
// Roll-up: L = 10, EI = 1, end moment M = λ 2π EI/L (λ = t). The exact centerline is an arc
// of radius R = EI/M = L/(2πλ); its tip is at ux = R sin(L/R) − L, uy = R (1 − cos(L/R)),
// rz = L/R = 2πλ.

constexpr double kRollUpLength = 10.0;

struct Tip {
  double ux, uy, rz;
};

Tip exact_arc_tip(double lambda) {
  const double radius = kRollUpLength / (2.0 * kPi * lambda);
  const double angle = kRollUpLength / radius;
  return {radius * std::sin(angle) - kRollUpLength, radius * (1.0 - std::cos(angle)), angle};
}

/// The discrete solution of n two-node elements of length h: with M = EI κ in every element
/// and N = V = 0, one-point integration gives Γ1 = Γ2 = 0 at each element's middle, so every
/// chord has length h and the direction of the mean nodal rotation, and the nodal rotations
/// are exact. The chords turn by h/R each: the nodes lie on a circle of radius
/// R_h = h / (2 sin(h/(2R))) = R (1 + (h/R)²/24 + ...), and the tip is at
/// ux = R_h sin(L/R) − L, uy = R_h (1 − cos(L/R)).
Tip polygon_tip(double lambda, int n) {
  const double radius = kRollUpLength / (2.0 * kPi * lambda);
  const double h = kRollUpLength / n;
  const double polygon_radius = h / (2.0 * std::sin(h / (2.0 * radius)));
  const double angle = kRollUpLength / radius;
  return {polygon_radius * std::sin(angle) - kRollUpLength, polygon_radius * (1.0 - std::cos(angle)), angle};
}

/// |tip position − exact| at load level λ of a recorded run.
double tip_position_error(const Recorded& r, double lambda) {
  const Tip exact = exact_arc_tip(lambda);
  return std::hypot(r.at(lambda, "tip_ux") - exact.ux, r.at(lambda, "tip_uy") - exact.uy);
}

TEST(BeamRollUp, ScenarioChecksAreTheExactCircleAndPass) {
  const Recorded r = run(kRollUp, {});
  ASSERT_EQ(r.report.checks.size(), 7u);
  for (const auto& c : r.report.checks) {
    EXPECT_TRUE(c.passed) << format_check(c);
    const double lambda = c.spec->at == CheckSpec::At::time ? c.spec->time : 1.0;
    const Tip exact = exact_arc_tip(lambda);
    const double expected = c.spec->probe == "tip_ux" ? exact.ux : c.spec->probe == "tip_uy" ? exact.uy : exact.rz;
    EXPECT_NEAR(c.spec->expected, expected, 1e-14) << c.spec->name;
  }
}

TEST(BeamRollUp, ClosesIntoTheExactCircleOnEveryMesh) {
  // At λ = 1 the polygon closes too (sin 2π = 0, 1 − cos 2π = 0): the tip is back at the
  // root with rz = 2π for any n, up to round-off (measured |error| <= 6e-15).
  for (int n : {4, 8, 16, 32, 64}) {
    const Recorded r = run(kRollUp, {elements(n)});
    const double position_error = tip_position_error(r, 1.0);
    const double rotation_error = std::abs(r.at(1.0, "tip_rz") - 2.0 * kPi);
    std::printf("roll-up n = %2d: lambda = 1 |tip - root| = %.2e, |rz - 2pi| = %.2e\n", n, position_error,
                rotation_error);
    EXPECT_LT(position_error, 1e-12) << n;
    EXPECT_LT(rotation_error, 1e-12) << n;
  }
}

TEST(BeamRollUp, IntermediateLoadsConvergeAtSecondOrderAndMatchThePolygon) {
  const std::array<double, 4> lambdas = {0.125, 0.25, 0.5, 0.75};
  const std::array<int, 5> meshes = {4, 8, 16, 32, 64};
  std::array<std::array<double, 5>, 4> error{};
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const Recorded r = run(kRollUp, {elements(meshes[m])});
    for (std::size_t l = 0; l < lambdas.size(); ++l) {
      error[l][m] = tip_position_error(r, lambdas[l]);
      // The rotations are nodally exact and the nodes on the polygon of radius R_h.
      const Tip polygon = polygon_tip(lambdas[l], meshes[m]);
      EXPECT_NEAR(r.at(lambdas[l], "tip_rz"), 2.0 * kPi * lambdas[l], 1e-11);
      EXPECT_NEAR(r.at(lambdas[l], "tip_ux"), polygon.ux, 1e-11) << meshes[m] << " " << lambdas[l];
      EXPECT_NEAR(r.at(lambdas[l], "tip_uy"), polygon.uy, 1e-11) << meshes[m] << " " << lambdas[l];
    }
  }
  for (std::size_t l = 0; l < lambdas.size(); ++l) {
    std::printf("roll-up lambda = %.3f |tip error|:", lambdas[l]);
    for (std::size_t m = 0; m < meshes.size(); ++m) std::printf(" n=%d %.4e", meshes[m], error[l][m]);
    std::printf("\n   rates:");
    for (std::size_t m = 0; m + 1 < meshes.size(); ++m) std::printf(" %.4f", rate(error[l][m], error[l][m + 1]));
    std::printf("\n");
    // R_h − R = R((h/2R)/sin(h/2R) − 1) = R (h/R)²/24 (1 + 7 (h/R)²/240 + ...): the rate
    // tends to 2 from above; measured 2.0012–2.0447 on 4→8 (λ = 0.75 is the coarsest in
    // h/R), 2.0003–2.0110 on 8→16 and within 0.0027 of 2 from 16→32 on.
    for (std::size_t m = 0; m + 1 < meshes.size(); ++m) {
      const double r = rate(error[l][m], error[l][m + 1]);
      EXPECT_GT(r, 2.0) << lambdas[l] << " " << meshes[m];
      EXPECT_LT(r, m == 0 ? 2.05 : 2.012) << lambdas[l] << " " << meshes[m];
    }
  }
}

TEST(BeamRollUp, ThreeNodeElementConvergesFaster) {
  // svq_beam2d3 (quadratic, two-point integration) on the same problem, n elements of 2n
  // nodes. Its error at λ = 1/2 and its rate are measured here, not derived.
  const std::array<int, 4> meshes = {2, 4, 8, 16};
  std::array<double, 4> error{};
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const Recorded r = run(kRollUp, {elements(meshes[m]), "model.element_sets.beam.type=svq_beam2d3"});
    error[m] = tip_position_error(r, 0.5);
    EXPECT_NEAR(r.at(0.5, "tip_rz"), kPi, 1e-11);
    EXPECT_LT(tip_position_error(r, 1.0), 1e-9);
  }
  std::printf("roll-up svq_beam2d3 lambda = 0.5 |tip error|:");
  for (std::size_t m = 0; m < meshes.size(); ++m) std::printf(" n=%d %.4e", meshes[m], error[m]);
  std::printf("\n   rates:");
  for (std::size_t m = 0; m + 1 < meshes.size(); ++m) std::printf(" %.4f", rate(error[m], error[m + 1]));
  std::printf("\n");
  for (std::size_t m = 1; m + 1 < meshes.size(); ++m) EXPECT_NEAR(rate(error[m], error[m + 1]), 4.0, 0.1) << meshes[m];
}

// ---------------------------------------------------------------------------------------
// The elastica: a cantilever of length L = 1 (EI = 1) under a dead tip force P = k in +y.
// The resultant force in every section is n = (0, P), so N = n·a1 = P sin θ, V = n·a2 =
// P cos θ (a1 = (cos θ, sin θ), a2 = (−sin θ, cos θ)), and the moment balance
// EI θ'' = −(φ' × n) with φ' = (1 + Γ1) a1 + Γ2 a2, Γ1 = N/EA, Γ2 = V/GAs gives
//     θ'' = −k x',   x' = (1 + Γ1) cos θ − Γ2 sin θ,   y' = (1 + Γ1) sin θ + Γ2 cos θ,
//     θ(0) = 0,  θ'(1) = 0:
// the exact solution of the Reissner (Simo–Vu-Quoc) continuum, and with the compliances
// 1/EA = 1/GAs = 0 the inextensible elastica θ'' = −k cos θ. Solved by shooting on θ'(0)
// with RK4. For the inextensible case the first integral θ'² = 2k (sin θ(1) − sin θ) gives
// the closed-form check x(1) = √(2 sin θ(1) / k).

struct Compliance {
  double axial = 0.0;  ///< EI/(EA L²)
  double shear = 0.0;  ///< EI/(GAs L²)
};

struct Elastica {
  double shortening;    ///< 1 − x(1)/L
  double deflection;    ///< y(1)/L
  double tip_rotation;  ///< θ(1)
  double root_slope;    ///< θ'(0) = M(0)/EI
};

using ElasticaState = std::array<double, 4>;  // (θ, θ', x, y)

ElasticaState elastica_rhs(double k, const Compliance& c, const ElasticaState& z) {
  const double cos_t = std::cos(z[0]), sin_t = std::sin(z[0]);
  const double stretch = 1.0 + c.axial * k * sin_t;  // 1 + Γ1
  const double shear = c.shear * k * cos_t;          // Γ2
  const double dx = stretch * cos_t - shear * sin_t;
  return {z[1], -k * dx, dx, stretch * sin_t + shear * cos_t};
}

ElasticaState integrate_elastica(double k, const Compliance& c, double root_slope, int steps) {
  ElasticaState z = {0.0, root_slope, 0.0, 0.0};
  const double h = 1.0 / steps;
  auto shifted = [](const ElasticaState& a, double f, const ElasticaState& b) {
    return ElasticaState{a[0] + f * b[0], a[1] + f * b[1], a[2] + f * b[2], a[3] + f * b[3]};
  };
  for (int i = 0; i < steps; ++i) {
    const auto k1 = elastica_rhs(k, c, z);
    const auto k2 = elastica_rhs(k, c, shifted(z, 0.5 * h, k1));
    const auto k3 = elastica_rhs(k, c, shifted(z, 0.5 * h, k2));
    const auto k4 = elastica_rhs(k, c, shifted(z, h, k3));
    for (int j = 0; j < 4; ++j) z[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
  }
  return z;
}

/// θ'(1) < 0 when θ'(0) is too small (the beam turns back before the tip), > 0 when too
/// large (beyond the separatrix θ'(0) = √(2k) θ passes π/2 and keeps turning): bisection.
Elastica solve_elastica(double k, const Compliance& c = {}, int steps = 4000) {
  double low = 0.0, high = 1.5 * std::sqrt(2.0 * k);
  for (int i = 0; i < 200 && high - low > 1e-15; ++i) {
    const double mid = 0.5 * (low + high);
    (integrate_elastica(k, c, mid, steps)[1] < 0.0 ? low : high) = mid;
  }
  const double root_slope = 0.5 * (low + high);
  const auto z = integrate_elastica(k, c, root_slope, steps);
  return {1.0 - z[2], z[3], z[0], root_slope};
}

// Mattiasson (1981), Int. J. Numer. Meth. Eng. 17, 145–153, as quoted in the issue:
// k = PL²/EI, horizontal shortening 1 − x/L and vertical deflection w/L.
struct MattiassonRow {
  double k, shortening, deflection;
};
constexpr std::array<MattiassonRow, 4> kMattiasson = {{{1.0, 0.05643, 0.30172},
                                                        {2.0, 0.16064, 0.49346},
                                                        {5.0, 0.38763, 0.71379},
                                                        {10.0, 0.55500, 0.81061}}};

TEST(ElasticaExact, ShootingIsConvergedAndSatisfiesTheFirstIntegral) {
  for (const auto& row : kMattiasson) {
    const Elastica fine = solve_elastica(row.k, {}, 4000), coarse = solve_elastica(row.k, {}, 1000);
    std::printf("elastica k = %4.1f: 1 - x/L = %.10f, w/L = %.10f, theta(L) = %.10f, theta'(0) = %.10f\n", row.k,
                fine.shortening, fine.deflection, fine.tip_rotation, fine.root_slope);
    // RK4 with 1000 and 4000 steps agree to 1e-13 (measured): the fine values are exact to
    // far more digits than any comparison below needs.
    EXPECT_NEAR(fine.shortening, coarse.shortening, 1e-12);
    EXPECT_NEAR(fine.deflection, coarse.deflection, 1e-12);
    EXPECT_NEAR(1.0 - fine.shortening, std::sqrt(2.0 * std::sin(fine.tip_rotation) / row.k), 1e-12);
    EXPECT_NEAR(fine.root_slope, row.k * (1.0 - fine.shortening), 1e-12);  // EI θ'(0) = P x(L)
  }
}

TEST(ElasticaExact, AgreesWithMattiassonToTheTabulatedDigits) {
  // The table has five decimals: agreement means |difference| <= 5e-6 (measured <= 4.4e-6).
  for (const auto& row : kMattiasson) {
    const Elastica e = solve_elastica(row.k);
    std::printf("elastica k = %4.1f: shooting %.6f %.6f, Mattiasson %.5f %.5f, difference %+.1e %+.1e\n", row.k,
                e.shortening, e.deflection, row.shortening, row.deflection, e.shortening - row.shortening,
                e.deflection - row.deflection);
    EXPECT_NEAR(e.shortening, row.shortening, 5e-6) << row.k;
    EXPECT_NEAR(e.deflection, row.deflection, 5e-6) << row.k;
  }
}

TEST(ElasticaExact, ExtensibleSolutionApproachesTheInextensibleOneAsEAGrows) {
  // The axial and shear compliance move the tip by O(EI/(EA L²)): a hundredfold stiffer
  // section, a hundredfold smaller difference (measured ratios 100.00–100.02: the
  // difference is linear in the compliances to 2e-4).
  for (const auto& row : kMattiasson) {
    const Elastica rigid = solve_elastica(row.k);
    const Elastica soft = solve_elastica(row.k, {1e-4, 2e-4}), stiff = solve_elastica(row.k, {1e-6, 2e-6});
    const double ratio_shortening = (soft.shortening - rigid.shortening) / (stiff.shortening - rigid.shortening);
    const double ratio_deflection = (soft.deflection - rigid.deflection) / (stiff.deflection - rigid.deflection);
    std::printf("extensible elastica k = %4.1f: EA L^2/EI = 1e4: %+.4e %+.4e, 1e6: %+.4e %+.4e, ratios %.2f %.2f\n",
                row.k, soft.shortening - rigid.shortening, soft.deflection - rigid.deflection,
                stiff.shortening - rigid.shortening, stiff.deflection - rigid.deflection, ratio_shortening,
                ratio_deflection);
    EXPECT_NEAR(ratio_shortening, 100.0, 0.1);
    EXPECT_NEAR(ratio_deflection, 100.0, 0.1);
  }
}

// ---------------------------------------------------------------------------------------
// Tip load: tip_load.yaml ramps P to 10 EI/L² over t ∈ [0, 1] in steps of 0.1, so the load
// levels k = 1, 2, 5, 10 are the records at t = k/10. With E = I = L = 1, G = E/2, k_s = 1:
// EA L²/EI = A and GAs L²/EI = A/2.

constexpr std::array<double, 4> kLoadLevels = {1.0, 2.0, 5.0, 10.0};

Compliance section_compliance(double ea) { return {1.0 / ea, 2.0 / ea}; }

/// FE tip (1 − x/L, w/L) at the four load levels.
struct TipValues {
  std::array<double, 4> shortening, deflection;
};

TipValues tip_load_values(int n, double ea) {
  std::ostringstream a;
  a << "model.element_sets.beam.A=" << ea;
  const Recorded r = run(kTipLoad, {elements(n), a.str()});
  TipValues v{};
  for (std::size_t i = 0; i < kLoadLevels.size(); ++i) {
    v.shortening[i] = -r.at(kLoadLevels[i] / 10.0, "tip_ux");
    v.deflection[i] = r.at(kLoadLevels[i] / 10.0, "tip_uy");
  }
  return v;
}

TEST(BeamTipLoad, ScenarioChecksAreTheInextensibleElasticaAndPass) {
  const Recorded r = run(kTipLoad, {});
  ASSERT_EQ(r.report.checks.size(), 8u);
  for (const auto& c : r.report.checks) {
    EXPECT_TRUE(c.passed) << format_check(c);
    const Elastica exact = solve_elastica(10.0 * c.spec->time);
    EXPECT_NEAR(c.spec->expected, c.spec->probe == "tip_ux" ? -exact.shortening : exact.deflection, 5e-10)
        << c.spec->name;
  }
}

TEST(BeamTipLoad, ConvergesAtSecondOrderToTheExtensibleElastica) {
  // Against the exact solution of the same (extensible, shearable) continuum, the error is
  // the mesh's alone, the same for every EA: rates >= 1.946 from 8 → 16 (k = 10), >= 1.987
  // from 16 → 32, 1.997–2.000 from 32 → 64, and Richardson's (4 e64 − e32)/3 leaves
  // <= 4.0e-8 (measured; the h⁴ term). A wrong axial or shear term would show here.
  const std::array<int, 4> meshes = {8, 16, 32, 64};
  for (double ea : {1e4, 1e6, 1e8}) {
    std::array<TipValues, 4> fe{};
    for (std::size_t m = 0; m < meshes.size(); ++m) fe[m] = tip_load_values(meshes[m], ea);
    for (std::size_t i = 0; i < kLoadLevels.size(); ++i) {
      const Elastica exact = solve_elastica(kLoadLevels[i], section_compliance(ea));
      std::array<double, 4> es{}, ew{};
      for (std::size_t m = 0; m < meshes.size(); ++m) {
        es[m] = fe[m].shortening[i] - exact.shortening;
        ew[m] = fe[m].deflection[i] - exact.deflection;
      }
      std::printf("tip load EA L^2/EI = %.0e k = %4.1f: exact %.10f %.10f; errors", ea, kLoadLevels[i],
                  exact.shortening, exact.deflection);
      for (std::size_t m = 0; m < meshes.size(); ++m) std::printf(" n=%d %+.3e %+.3e", meshes[m], es[m], ew[m]);
      std::printf("; rates");
      for (std::size_t m = 0; m + 1 < meshes.size(); ++m)
        std::printf(" %.3f %.3f", rate(std::abs(es[m]), std::abs(es[m + 1])), rate(std::abs(ew[m]), std::abs(ew[m + 1])));
      std::printf("; Richardson %+.1e %+.1e\n", (4.0 * es[3] - es[2]) / 3.0, (4.0 * ew[3] - ew[2]) / 3.0);
      for (std::size_t m = 0; m + 1 < meshes.size(); ++m) {
        const double tolerance = std::array<double, 3>{0.06, 0.015, 0.005}[m];
        EXPECT_NEAR(rate(std::abs(es[m]), std::abs(es[m + 1])), 2.0, tolerance) << ea << " " << kLoadLevels[i];
        EXPECT_NEAR(rate(std::abs(ew[m]), std::abs(ew[m + 1])), 2.0, tolerance) << ea << " " << kLoadLevels[i];
      }
      EXPECT_LT(std::abs(4.0 * es[3] - es[2]) / 3.0, 5e-8) << ea << " " << kLoadLevels[i];
      EXPECT_LT(std::abs(4.0 * ew[3] - ew[2]) / 3.0, 5e-8) << ea << " " << kLoadLevels[i];
    }
  }
}

TEST(BeamTipLoad, ApproachesTheInextensibleElasticaAsEAandGAGrowAndTheMeshIsRefined) {
  // |FE − inextensible| at n = 16, 64 for EA L²/EI = 1e4, 1e6, 1e8: at 1e4 the
  // extensibility (up to 1.2e-3 in w at k = 10) dominates; from 1e6 on the mesh does, and
  // n = 64 is within 2.5e-5 of the inextensible values (measured).
  for (double ea : {1e4, 1e6, 1e8}) {
    for (int n : {16, 64}) {
      const TipValues fe = tip_load_values(n, ea);
      std::printf("tip load EA L^2/EI = %.0e n = %2d: FE - inextensible (1 - x/L, w/L):", ea, n);
      for (std::size_t i = 0; i < kLoadLevels.size(); ++i) {
        const Elastica exact = solve_elastica(kLoadLevels[i]);
        const double es = fe.shortening[i] - exact.shortening, ew = fe.deflection[i] - exact.deflection;
        std::printf(" k=%g %+.3e %+.3e", kLoadLevels[i], es, ew);
        if (ea >= 1e6 && n == 64) {
          EXPECT_LT(std::abs(es), 2.5e-5) << ea << " " << kLoadLevels[i];
          EXPECT_LT(std::abs(ew), 2.5e-5) << ea << " " << kLoadLevels[i];
        }
      }
      std::printf("\n");
    }
  }
}

// ---------------------------------------------------------------------------------------
// Rigid motion at model level: a free beam (no constraints, no loads), its nodes moved by a
// rigid rotation Q(ψ) about c and a translation b, the rotations set to ψ + 2πk:
//     u = (Q(ψ) − I)(X − c) + b,   θ = ψ + 2πk.

std::string free_beam_yaml(const std::string& type, int n, double psi, int turns) {
  const Eigen::Vector2d from(1.0, 2.0), to(4.0, 6.0), centre(-1.0, 0.5), shift(0.3, -0.7);
  const int nodes = type == "svq_beam2d3" ? 2 * n + 1 : n + 1;
  std::ostringstream y;
  y.precision(17);
  y << "model:\n  element_sets:\n    - {name: beam, type: " << type << ", line: {from: [1, 2], to: [4, 6], elements: "
    << n << "}, E: 1.0, G: 0.5, A: 1.0e4, I: 1.0, rho: 1.0}\n"
    << "integrator: {type: static}\nrun: {t_end: 1, dt: 1}\ninitial_conditions:\n";
  const Eigen::Matrix2d q = Eigen::Rotation2Dd(psi).toRotationMatrix();
  for (int i = 0; i < nodes; ++i) {
    const Eigen::Vector2d x = from + (to - from) * (static_cast<double>(i) / (nodes - 1));
    const Eigen::Vector2d u = (q - Eigen::Matrix2d::Identity()) * (x - centre) + shift;
    y << "  - {node: beam." << i << ", dof: ux, d: " << u.x() << "}\n"
      << "  - {node: beam." << i << ", dof: uy, d: " << u.y() << "}\n"
      << "  - {node: beam." << i << ", dof: rz, d: " << psi + 2.0 * kPi * turns << "}\n";
  }
  return y.str();
}

double internal_force_norm(const std::string& yaml, double extra_rotation) {
  Scenario scenario = test::scenario_from_text(yaml);
  System system(scenario.model, scenario.run.solver);
  State state = system.initial_state();
  for (int node = 0; node < static_cast<int>(scenario.model.nodes.size()); ++node)
    if (const auto rz = scenario.model.find_dof(node, "rz")) state.d[system.dofs().equation(*rz)] += extra_rotation;
  Vector force;
  system.evaluate(0.0, state.d, state.v, force);
  return force.norm();
}

TEST(BeamRigidMotion, FreeBeamMovedRigidlyHasZeroInternalForce) {
  // Round-off yardstick: β = α0 + ψ + 2πk is known to ε|β| ≈ 2e-16 · 34 ≈ 7e-15, which
  // GAs = 5e3 turns into a shear force of ~4e-11 per node; measured ||P|| <= 8e-11 (two
  // nodes) and 2.7e-10 (three nodes, larger shape-function slopes). The counter-check
  // (rotations off by 1e-3, a shear strain of 1e-3) gives ||P|| > 1, so it has teeth.
  for (const std::string type : {"svq_beam2d", "svq_beam2d3"}) {
    double worst = 0.0;
    for (double psi : {0.0, 0.9, -2.4}) {
      for (int turns : {-1, 1, 2, 5}) {
        const std::string yaml = free_beam_yaml(type, 8, psi, turns);
        const double norm = internal_force_norm(yaml, 0.0);
        worst = std::max(worst, norm);
        EXPECT_LT(norm, 1e-9) << type << " psi " << psi << " k " << turns;
        EXPECT_GT(internal_force_norm(yaml, 1e-3), 1.0) << type;
      }
    }
    std::printf("rigid motion %s: max ||P|| = %.2e\n", type.c_str(), worst);
  }
}

// ---------------------------------------------------------------------------------------
// Newton's convergence, from the StepReports of the static solver driven directly.

std::vector<StepReport> step_reports(Scenario& scenario, double dt) {
  System system(scenario.model, scenario.run.solver);
  State state = system.initial_state();
  EXPECT_TRUE(scenario.integrator->start(system, state).converged);
  std::vector<StepReport> reports;
  while (state.t < scenario.run.t_end - 1e-12) {
    reports.push_back(scenario.integrator->step(system, state, dt));
    if (!reports.back().converged) {
      ADD_FAILURE() << reports.back().message;
      break;
    }
  }
  return reports;
}

std::string history(const std::vector<double>& norms) {
  std::ostringstream s;
  s.precision(3);
  s << std::scientific;
  for (double r : norms) s << " " << r;
  return s.str();
}

TEST(StaticNewton, RollUpReachesRoundOffAfterTwoUpdates) {
  // Every roll-up load step, from an eighth of the turn to the whole 2π at once, goes
  // ||R0|| → ||R1|| (the axial forces of the first update's stretched chords, 3.9e4–1.9e5
  // ||R0||) → round-off (EA·ε level, 5.9e-12–3.2e-9, growing with n): the second update
  // cuts the residual by more than 1e12 (measured 3.7e-16–2.9e-13 of ||R1||); at most two
  // more updates of ||Δd|| <= ~1e-12 ||d|| follow before the negligible-update test stops
  // it. No asymptotic phase is left to show an order: two updates solve it.
  for (double dt : {0.125, 0.25, 1.0}) {
    for (int n : {4, 16, 64}) {
      Scenario scenario = load(kRollUp, {elements(n)});
      double growth[2] = {1e300, 0.0}, floor[2] = {1e300, 0.0}, drop[2] = {1e300, 0.0};
      int most_iterations = 0;
      for (const StepReport& report : step_reports(scenario, dt)) {
        const auto& r = report.residual_norms;
        ASSERT_GE(r.size(), 3u);
        EXPECT_LE(report.iterations, 4) << "dt " << dt << " n " << n << ":" << history(r);
        EXPECT_LT(r[2], 1e-12 * r[1]) << "dt " << dt << " n " << n << ":" << history(r);
        if (n == 16) std::printf("roll-up dt = %.3f n = 16 ||R||:%s\n", dt, history(r).c_str());
        for (auto [range, value] : {std::pair{growth, r[1] / r[0]}, std::pair{floor, r[2]}, std::pair{drop, r[2] / r[1]}}) {
          range[0] = std::min(range[0], value);
          range[1] = std::max(range[1], value);
        }
        most_iterations = std::max(most_iterations, report.iterations);
      }
      std::printf("roll-up dt = %.3f n = %2d: R1/R0 %.1e..%.1e, R2 %.1e..%.1e, R2/R1 %.1e..%.1e, at most %d iterations\n",
                  dt, n, growth[0], growth[1], floor[0], floor[1], drop[0], drop[1], most_iterations);
    }
  }
}

TEST(StaticNewton, TipLoadConvergesQuadratically) {
  // With ρ_k = ||R_k||/||R_0||, Newton's ρ_{k+1} ≈ C ρ_k² keeps q_k = ρ_{k+1}/ρ_k² bounded
  // as ρ_k → 0, where a linear rate c gives q_k = c/ρ_k → ∞. On the last two updates above
  // round-off (ρ > 1e-9) of every load step, EA L²/EI = 100: measured q <= 6.2, and the last
  // of them cuts ρ by a factor 6.4e-3 or smaller. A linear rate c (q = c/ρ_k) would pass
  // only with c < 1e-2 and c < 10 ρ_k in every step, ρ_k being 3e-4–1.4e-2 there. Printed too: the order estimate p = log(ρ_{k+1}/ρ_k)/log(ρ_k/ρ_{k−1}), 2 for a
  // constant C. At EA L²/EI = 1e4 and 1e6 the 2-norm is dominated by the axial forces each
  // bending update leaves (up to 1e5·||R0||) and zigzags until the last drop; those
  // histories are printed, not asserted.
  for (double ea : {1e2, 1e4, 1e6}) {
    std::ostringstream a;
    a << "model.element_sets.beam.A=" << ea;
    Scenario scenario = load(kTipLoad, {a.str()});
    for (const StepReport& report : step_reports(scenario, 0.1)) {
      std::vector<double> rho;
      for (double x : report.residual_norms)
        if (x > 1e-9 * report.residual_norms[0]) rho.push_back(x / report.residual_norms[0]);
      ASSERT_GE(rho.size(), 4u) << history(report.residual_norms);
      const std::size_t k = rho.size() - 2;
      const double q_last = rho[k + 1] / (rho[k] * rho[k]), q_before = rho[k] / (rho[k - 1] * rho[k - 1]);
      const double order = std::log(rho[k + 1] / rho[k]) / std::log(rho[k] / rho[k - 1]);
      std::printf("tip load EA L^2/EI = %.0e iterations %2d ||R||:%s  q %.2e %.2e  p %.2f\n", ea, report.iterations,
                  history(report.residual_norms).c_str(), q_before, q_last, order);
      if (ea > 1e2) continue;
      EXPECT_LT(q_before, 10.0) << history(report.residual_norms);
      EXPECT_LT(q_last, 10.0) << history(report.residual_norms);
      EXPECT_LT(rho[k + 1] / rho[k], 1e-2) << history(report.residual_norms);
    }
  }
}

}  // namespace
}  // namespace strand
