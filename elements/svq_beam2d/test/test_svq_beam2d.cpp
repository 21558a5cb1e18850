// Tests of the Simo–Vu-Quoc plane beam elements (two-node SvqBeam2d, three-node SvqBeam2d3).
#include "elements/svq_beam2d/svq_beam2d.hpp"
#include "sdk/gtest.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

// Counts heap allocations so a test can check that evaluate() does not allocate: malloc is
// interposed (operator new and Eigen's aligned_malloc both go through it) and forwarded to
// glibc. Not under Address- or ThreadSanitizer, which own malloc themselves.
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define SVQ_COUNT_ALLOCATIONS 1
namespace {
std::atomic<long> g_allocations{0};
}  // namespace
extern "C" void* __libc_malloc(std::size_t size) noexcept;
extern "C" void* malloc(std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
#endif

namespace strand::svq {
namespace {

using std::numbers::pi;

// Steel-like slender section (EA/EI ≈ 1e3) and a unit-scale one (all terms comparable).
const SvqBeamSection kSteel{210e9, 80e9, 1e-2, 8.33e-6, 7850.0, 5.0 / 6.0};
const SvqBeamSection kUnitScale{100.0, 37.0, 2.0, 0.3, 3.0, 0.85};

template <int N>
using Vec = Eigen::Matrix<double, N, 1>;
template <int N>
using Mat = Eigen::Matrix<double, N, N>;

template <int N>
std::span<const double> as_span(const Vec<N>& v) {
  return {v.data(), static_cast<std::size_t>(N)};
}

template <class Beam>
struct Evaluated {
  Vec<Beam::num_dofs> p;
  Mat<Beam::num_dofs> k;
};

/// Evaluates P and K, with every output entry pre-set to NaN (so unwritten entries show).
template <class Beam>
Evaluated<Beam> evaluate(const Beam& beam, const Vec<Beam::num_dofs>& d) {
  constexpr int n = Beam::num_dofs;
  Evaluated<Beam> out;
  out.p.setConstant(std::numeric_limits<double>::quiet_NaN());
  out.k.setConstant(std::numeric_limits<double>::quiet_NaN());
  const Vec<n> v = Vec<n>::Zero();
  beam.evaluate({std::span<const double>(d.data(), n), std::span<const double>(v.data(), n),
                 std::span<double>(out.p.data(), n), std::span<double>(out.k.data(), n * n),
                 {}});
  return out;
}

template <class Beam>
Vec<Beam::num_dofs> internal_force(const Beam& beam, const Vec<Beam::num_dofs>& d) {
  constexpr int n = Beam::num_dofs;
  Vec<n> p;
  p.setConstant(std::numeric_limits<double>::quiet_NaN());
  const Vec<n> v = Vec<n>::Zero();
  beam.evaluate({std::span<const double>(d.data(), n), std::span<const double>(v.data(), n),
                 std::span<double>(p.data(), n), {}, {}});
  return p;
}

template <class Beam>
Mat<Beam::num_dofs> mass_matrix(const Beam& beam) {
  constexpr int n = Beam::num_dofs;
  Mat<n> m;
  m.setConstant(std::numeric_limits<double>::quiet_NaN());
  beam.mass(std::span<double>(m.data(), n * n));
  return m;
}

/// Reference node positions: ends X1, X2 and, for three nodes, the midpoint between them.
template <class Beam>
std::vector<Eigen::Vector2d> node_positions(const Eigen::Vector2d& X1, const Eigen::Vector2d& X2) {
  if constexpr (Beam::num_nodes == 2) {
    return {X1, X2};
  } else {
    return {X1, 0.5 * (X1 + X2), X2};
  }
}

/// Rigid motion x = c + R(ψ)(X − c) + translation, θ = θ_section at every node.
template <class Beam>
Vec<Beam::num_dofs> rigid_motion(const Eigen::Vector2d& X1, const Eigen::Vector2d& X2,
                                 const Eigen::Vector2d& center, double angle,
                                 double section_rotation, const Eigen::Vector2d& translation) {
  const Eigen::Rotation2Dd rotation(angle);
  const auto nodes = node_positions<Beam>(X1, X2);
  Vec<Beam::num_dofs> d;
  for (int a = 0; a < Beam::num_nodes; ++a) {
    const Eigen::Vector2d x = center + rotation * (nodes[a] - center) + translation;
    d.template segment<2>(3 * a) = x - nodes[a];
    d(3 * a + 2) = section_rotation;
  }
  return d;
}

/// T = blockdiag(R, 1, R, 1, ...): maps element-axis components to global ones.
template <int NumNodes>
Mat<3 * NumNodes> rotation_transform(double angle) {
  Mat<3 * NumNodes> t = Mat<3 * NumNodes>::Zero();
  for (int a = 0; a < NumNodes; ++a) {
    t.template block<2, 2>(3 * a, 3 * a) = Eigen::Rotation2Dd(angle).toRotationMatrix();
    t(3 * a + 2, 3 * a + 2) = 1.0;
  }
  return t;
}

double axial_stiffness(const SvqBeamSection& s) { return s.E * s.A; }

// --- 1. tangent vs finite differences -----------------------------------------------------------

/// The SDK's tangent check (sdk/testing.hpp) at random large motions of randomly placed
/// elements: central differences with step 1e-6·L0 for translations and 1e-6 rad for
/// rotations; returns the worst relative error (to the largest entry of K).
template <class Beam>
double worst_tangent_error(const SvqBeamSection& section, unsigned seed, int configurations) {
  constexpr int n = Beam::num_dofs;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> position(-5.0, 5.0);
  std::uniform_real_distribution<double> orientation(-pi, pi);
  std::uniform_real_distribution<double> length(0.5, 3.0);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;
  for (int c = 0; c < configurations; ++c) {
    const Eigen::Vector2d X1(position(rng), position(rng));
    const double L0 = length(rng);
    const double alpha0 = orientation(rng);
    const Eigen::Vector2d X2 = X1 + L0 * Eigen::Vector2d(std::cos(alpha0), std::sin(alpha0));
    const Beam beam(section, MassKind::consistent, X1, X2);
    const double L = beam.reference().length;
    sdk::ElementState state{std::vector<double>(n), std::vector<double>(n, 0.0)};
    sdk::TangentOptions options;
    options.step = 1e-6;
    for (int j = 0; j < n; ++j) {
      state.d[j] = (j % 3 == 2) ? 8.0 * unit(rng) : L * unit(rng);  // θ up to ±8 rad, |u| ≤ L0
      options.step_scale.push_back(j % 3 == 2 ? 1.0 : L);
    }
    // Entrywise, relative to the largest entry: a bound of 1e-6/(n + 1) implies the former
    // ||K − K_fd||_F / ||K||_F < 1e-6 (||E||_F <= n max|E_ij|, ||K||_F >= max|K_ij|).
    options.tolerance = 1e-6 / (n + 1);
    const sdk::TangentCheck check = sdk::check_element_tangent(beam, std::span(&state, 1), options);
    EXPECT_TRUE(sdk::passes(check)) << "configuration " << c;
    worst = std::max(worst, check.worst.relative_error);
  }
  return worst;
}

TEST(SvqBeam2dTangent, MatchesCentralFiniteDifferenceAtLargeMotions) {
  const double worst_steel = worst_tangent_error<SvqBeam2d>(kSteel, 20240601u, 25);
  const double worst_unit = worst_tangent_error<SvqBeam2d>(kUnitScale, 777u, 25);
  std::printf("[ info     ] SvqBeam2d worst max|K-K_fd|/max|K|: steel %.3e, unit-scale %.3e\n",
              worst_steel, worst_unit);
}

TEST(SvqBeam2dTangent, IsSymmetric) {
  std::mt19937 rng(3u);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const SvqBeam2d beam(kUnitScale, MassKind::consistent, {0.3, -0.2}, {1.1, 1.4});
  for (int c = 0; c < 10; ++c) {
    Vec<6> d;
    for (int j = 0; j < 6; ++j) d(j) = (j % 3 == 2) ? 8.0 * unit(rng) : 1.5 * unit(rng);
    const auto k = evaluate(beam, d).k;
    EXPECT_LT((k - k.transpose()).norm(), 1e-12 * k.norm());
  }
}

TEST(SvqBeam2d3Tangent, MatchesCentralFiniteDifferenceAtLargeMotions) {
  const double worst_steel = worst_tangent_error<SvqBeam2d3>(kSteel, 99u, 25);
  const double worst_unit = worst_tangent_error<SvqBeam2d3>(kUnitScale, 1234u, 25);
  std::printf("[ info     ] SvqBeam2d3 worst max|K-K_fd|/max|K|: steel %.3e, unit-scale %.3e\n",
              worst_steel, worst_unit);
}

// --- evaluate's output contract -----------------------------------------------------------------

TEST(SvqBeam2dEvaluate, WritesEveryEntryAndForceDoesNotDependOnTangentRequest) {
  const SvqBeam2d beam(kSteel, MassKind::consistent, {1.0, 2.0}, {2.5, 1.0});
  const Vec<6> d{0.1, -0.3, 2.0, 0.4, 0.2, -5.0};
  const auto with_tangent = evaluate(beam, d);
  EXPECT_TRUE(with_tangent.p.allFinite());
  EXPECT_TRUE(with_tangent.k.allFinite());
  const Vec<6> p_only = internal_force(beam, d);
  EXPECT_TRUE(p_only.allFinite());
  EXPECT_EQ(p_only, with_tangent.p);
  EXPECT_FALSE(beam.velocity_dependent());
}

TEST(SvqBeam2dEvaluate, OverwritesStaleOutput) {
  const SvqBeam2d beam(kUnitScale, MassKind::lumped, {0.0, 0.0}, {1.0, 0.0});
  const Vec<6> d = Vec<6>::Zero();
  Vec<6> p = Vec<6>::Constant(42.0);
  Mat<6> k = Mat<6>::Constant(42.0);
  const Vec<6> v = Vec<6>::Zero();
  beam.evaluate({std::span<const double>(d.data(), 6), std::span<const double>(v.data(), 6),
                 std::span<double>(p.data(), 6), std::span<double>(k.data(), 36), {}});
  EXPECT_EQ(p, Vec<6>::Zero());
  EXPECT_EQ(k, evaluate(beam, d).k);
}

TEST(SvqBeam2dEvaluate, DoesNotAllocate) {
#ifndef SVQ_COUNT_ALLOCATIONS
  GTEST_SKIP() << "allocation counting needs glibc and no AddressSanitizer";
#else
  const SvqBeam2d two(kSteel, MassKind::consistent, {1.0, 2.0}, {2.5, 1.0});
  const SvqBeam2d3 three(kSteel, MassKind::lumped, {1.0, 2.0}, {2.5, 1.0});
  Vec<9> d = Vec<9>::Constant(0.3);
  Vec<9> v = Vec<9>::Zero();
  Vec<9> p;
  Mat<9> k;
  const long before = g_allocations.load();
  two.evaluate({std::span<const double>(d.data(), 6), std::span<const double>(v.data(), 6),
                std::span<double>(p.data(), 6), std::span<double>(k.data(), 36), {}});
  two.evaluate({std::span<const double>(d.data(), 6), std::span<const double>(v.data(), 6),
                std::span<double>(p.data(), 6), {}, {}});
  three.evaluate({std::span<const double>(d.data(), 9), std::span<const double>(v.data(), 9),
                  std::span<double>(p.data(), 9), std::span<double>(k.data(), 81), {}});
  EXPECT_EQ(g_allocations.load(), before);
  // The counter does see allocations (guards against the interposition silently not working).
  const Eigen::VectorXd heap_vector = Eigen::VectorXd::Constant(100, 1.0);
  EXPECT_EQ(heap_vector.sum(), 100.0);
  EXPECT_GT(g_allocations.load(), before);
#endif
}

// --- 2. rigid-body motions ----------------------------------------------------------------------

template <class Beam>
void expect_no_force_under_rigid_motions(const SvqBeamSection& section) {
  const Eigen::Vector2d X1(0.7, -1.2);
  const Eigen::Vector2d X2(-0.4, 0.9);  // arbitrary orientation
  const Beam beam(section, MassKind::consistent, X1, X2);
  const double tolerance = 1e-9 * axial_stiffness(section);
  const std::vector<Eigen::Vector2d> translations = {{0.0, 0.0}, {3.0, -2.0}, {-1e3, 5e2}};
  for (const auto& translation : translations) {
    const auto d = rigid_motion<Beam>(X1, X2, {0.0, 0.0}, 0.0, 0.0, translation);
    EXPECT_LT(internal_force(beam, d).norm(), tolerance)
        << "translation " << translation.transpose();
  }
  const std::vector<Eigen::Vector2d> centers = {X1, 0.5 * (X1 + X2), {10.0, -7.0}};
  const std::vector<double> angles = {2.0 * pi, 4.0 * pi, -2.0 * pi, 1.3, -2.9, pi, 7.5};
  for (const auto& center : centers) {
    for (double angle : angles) {
      for (int turns = -2; turns <= 2; ++turns) {
        const double section_rotation = angle + 2.0 * pi * turns;  // θ = ψ + 2πk
        const auto d = rigid_motion<Beam>(X1, X2, center, angle, section_rotation, {0.4, -0.1});
        EXPECT_LT(internal_force(beam, d).norm(), tolerance)
            << "center " << center.transpose() << ", angle " << angle << ", turns " << turns;
      }
    }
  }
}

TEST(SvqBeam2dRigidBody, NoInternalForce) {
  expect_no_force_under_rigid_motions<SvqBeam2d>(kSteel);
  expect_no_force_under_rigid_motions<SvqBeam2d>(kUnitScale);
}

TEST(SvqBeam2d3RigidBody, NoInternalForce) {
  expect_no_force_under_rigid_motions<SvqBeam2d3>(kSteel);
  expect_no_force_under_rigid_motions<SvqBeam2d3>(kUnitScale);
}

TEST(SvqBeam2dRigidBody, TangentRotatesWithTheElement) {
  // Objectivity: after a rigid rotation ψ, K = T(ψ) K_reference T(ψ)ᵀ.
  const Eigen::Vector2d X1(0.2, 0.1);
  const Eigen::Vector2d X2(1.9, -0.6);
  const SvqBeam2d beam(kUnitScale, MassKind::consistent, X1, X2);
  const Mat<6> k_reference = evaluate(beam, Vec<6>::Zero()).k;
  for (double angle : {1.3, -2.2, 2.0 * pi + 0.4}) {
    const auto d = rigid_motion<SvqBeam2d>(X1, X2, {3.0, 1.0}, angle, angle, {0.5, 0.5});
    const Mat<6> t = rotation_transform<2>(angle);
    const Mat<6> expected = t * k_reference * t.transpose();
    EXPECT_LT((evaluate(beam, d).k - expected).norm(), 1e-12 * expected.norm()) << angle;
  }
}

// --- 3. mass ------------------------------------------------------------------------------------

/// Rigid-mode vector: unit value at the given DOF (0 ux, 1 uy, 2 rz) of every node.
template <int NumNodes>
Vec<3 * NumNodes> every_node(int dof) {
  Vec<3 * NumNodes> e = Vec<3 * NumNodes>::Zero();
  for (int a = 0; a < NumNodes; ++a) e(3 * a + dof) = 1.0;
  return e;
}

template <class Beam>
void expect_mass_totals(MassKind kind) {
  const SvqBeamSection s = kSteel;
  const Beam beam(s, kind, {1.0, 1.0}, {1.0 + 1.2, 1.0 + 1.6});  // L0 = 2
  const double L0 = 2.0;
  const auto m = mass_matrix(beam);
  ASSERT_TRUE(m.allFinite());
  EXPECT_EQ(m, m.transpose());
  constexpr int nodes = Beam::num_nodes;
  const auto ex = every_node<nodes>(0);
  const auto ey = every_node<nodes>(1);
  const auto er = every_node<nodes>(2);
  const double translational_mass = s.rho * s.A * L0;
  const double rotary_mass = s.rho * s.I * L0;
  EXPECT_NEAR(ex.dot(m * ex), translational_mass, 1e-13 * translational_mass);
  EXPECT_NEAR(ey.dot(m * ey), translational_mass, 1e-13 * translational_mass);
  EXPECT_NEAR(er.dot(m * er), rotary_mass, 1e-13 * rotary_mass);
  EXPECT_EQ(ex.dot(m * ey), 0.0);
  EXPECT_EQ(ex.dot(m * er), 0.0);
  EXPECT_EQ(ey.dot(m * er), 0.0);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat<Beam::num_dofs>>(m).eigenvalues().minCoeff(), 0.0);
  if (kind == MassKind::lumped) {
    EXPECT_EQ(Mat<Beam::num_dofs>(m.diagonal().asDiagonal()), m);
  }
}

TEST(SvqBeam2dMass, TotalsSymmetryAndDefiniteness) {
  expect_mass_totals<SvqBeam2d>(MassKind::consistent);
  expect_mass_totals<SvqBeam2d>(MassKind::lumped);
  expect_mass_totals<SvqBeam2d3>(MassKind::consistent);
  expect_mass_totals<SvqBeam2d3>(MassKind::lumped);
}

TEST(SvqBeam2dMass, ConsistentEqualsAnalyticMatrix) {
  const SvqBeamSection s = kUnitScale;
  const double L = 2.5;
  const SvqBeam2d beam(s, MassKind::consistent, {0.0, 0.0}, {0.0, L});
  const double a = s.rho * s.A * L / 6.0;
  const double r = s.rho * s.I * L / 6.0;
  Mat<6> expected;
  expected << 2 * a, 0,     0,     a,     0,     0,
              0,     2 * a, 0,     0,     a,     0,
              0,     0,     2 * r, 0,     0,     r,
              a,     0,     0,     2 * a, 0,     0,
              0,     a,     0,     0,     2 * a, 0,
              0,     0,     r,     0,     0,     2 * r;
  EXPECT_LT((mass_matrix(beam) - expected).norm(), 1e-14 * expected.norm());
}

TEST(SvqBeam2dMass, LumpedEqualsAnalyticMatrix) {
  const SvqBeamSection s = kUnitScale;
  const double L = 2.5;
  const SvqBeam2d beam(s, MassKind::lumped, {0.0, 0.0}, {L, 0.0});
  const double a = 0.5 * s.rho * s.A * L;
  const double r = 0.5 * s.rho * s.I * L;
  const Mat<6> expected = Vec<6>(a, a, r, a, a, r).asDiagonal();
  EXPECT_LT((mass_matrix(beam) - expected).norm(), 1e-14 * expected.norm());
}

TEST(SvqBeam2d3Mass, ConsistentEqualsAnalyticMatrix) {
  const SvqBeamSection s = kUnitScale;
  const double L = 1.5;
  const SvqBeam2d3 beam(s, MassKind::consistent, {0.0, 0.0}, {L, 0.0});
  const Eigen::Matrix3d weights =
      (Eigen::Matrix3d() << 4, 2, -1, 2, 16, 2, -1, 2, 4).finished() * (L / 30.0);
  Mat<9> expected = Mat<9>::Zero();
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      expected(3 * a, 3 * b) = expected(3 * a + 1, 3 * b + 1) = s.rho * s.A * weights(a, b);
      expected(3 * a + 2, 3 * b + 2) = s.rho * s.I * weights(a, b);
    }
  }
  EXPECT_LT((mass_matrix(beam) - expected).norm(), 1e-14 * expected.norm());
}

// --- 4. small strains: axial stretch and uniform curvature --------------------------------------

TEST(SvqBeam2dSmallStrain, AxialStretchGivesEAStrain) {
  const SvqBeamSection s = kSteel;
  const Eigen::Vector2d X1(1.0, -2.0);
  const Eigen::Vector2d t0 = Eigen::Vector2d(-3.0, 4.0) / 5.0;
  const double L0 = 1.7;
  const Eigen::Vector2d X2 = X1 + L0 * t0;
  const SvqBeam2d beam(s, MassKind::consistent, X1, X2);
  const double strain = 1e-4;
  Vec<6> d = Vec<6>::Zero();
  d.segment<2>(0) = Eigen::Vector2d(0.3, 0.2);  // plus a translation
  d.segment<2>(3) = Eigen::Vector2d(0.3, 0.2) + strain * L0 * t0;
  const SectionResultants r = beam.section_resultants(as_span(d));
  const double EA = axial_stiffness(s);
  EXPECT_NEAR(r.Gamma1, strain, 1e-15);
  EXPECT_NEAR(r.N, EA * strain, 1e-9 * EA * strain);
  EXPECT_NEAR(r.V, 0.0, 1e-12 * EA * strain);
  EXPECT_EQ(r.M, 0.0);
  // Nodal forces: −N t0 at node 1, +N t0 at node 2, no moments.
  Vec<6> expected_p = Vec<6>::Zero();
  expected_p.segment<2>(0) = -r.N * t0;
  expected_p.segment<2>(3) = r.N * t0;
  EXPECT_LT((internal_force(beam, d) - expected_p).norm(), 1e-9 * std::abs(r.N));
}

/// Nodes of a circular arc of curvature κ and length L0 starting at X1 along t0 (α0), with
/// section rotations θ(s) = κ s: the exact deformation of uniform bending.
template <class Beam>
Vec<Beam::num_dofs> uniform_bending(const Eigen::Vector2d& X1, double alpha0, double L0,
                                    double kappa) {
  const Eigen::Vector2d t0(std::cos(alpha0), std::sin(alpha0));
  const Eigen::Vector2d n0(-std::sin(alpha0), std::cos(alpha0));
  Vec<Beam::num_dofs> d;
  for (int a = 0; a < Beam::num_nodes; ++a) {
    const double s = L0 * a / (Beam::num_nodes - 1);
    const Eigen::Vector2d reference = X1 + s * t0;
    const Eigen::Vector2d current =
        X1 + (std::sin(kappa * s) * t0 + (1.0 - std::cos(kappa * s)) * n0) / kappa;
    d.template segment<2>(3 * a) = current - reference;
    d(3 * a + 2) = kappa * s;
  }
  return d;
}

TEST(SvqBeam2dSmallStrain, UniformCurvatureGivesEIKappa) {
  const SvqBeamSection s = kSteel;
  const Eigen::Vector2d X1(-0.5, 0.8);
  const double alpha0 = 2.4;
  const double L0 = 1.3;
  const SvqBeam2d beam(s, MassKind::consistent, X1,
                       X1 + L0 * Eigen::Vector2d(std::cos(alpha0), std::sin(alpha0)));
  for (double kappa : {1e-3, -0.02, 2.0 / L0}) {  // small and up to a 2 rad arc
    const auto d = uniform_bending<SvqBeam2d>(X1, alpha0, L0, kappa);
    const SectionResultants r = beam.section_resultants(as_span(d));
    const double EI = s.E * s.I;
    EXPECT_NEAR(r.kappa, kappa, 1e-14 * std::abs(kappa));
    EXPECT_NEAR(r.M, EI * kappa, 1e-12 * EI * std::abs(kappa));
    // The chord is parallel to the mid-point tangent: no shear; chord/arc − 1 is Γ1.
    const double half_angle = 0.5 * kappa * L0;
    EXPECT_NEAR(r.Gamma2, 0.0, 1e-12);  // round-off of the arc formula at small κ
    EXPECT_NEAR(r.Gamma1, std::sin(half_angle) / half_angle - 1.0, 1e-12);
    EXPECT_NEAR(r.N, axial_stiffness(s) * r.Gamma1, 1e-12 * axial_stiffness(s));
    // The free function agrees with the member.
    const SectionResultants free = section_resultants(
        s, X1, X1 + L0 * Eigen::Vector2d(std::cos(alpha0), std::sin(alpha0)), as_span(d));
    EXPECT_EQ(free.M, r.M);
    EXPECT_EQ(free.N, r.N);
    EXPECT_EQ(free.V, r.V);
  }
}

TEST(SvqBeam2d3SmallStrain, UniformCurvatureGivesEIKappaAtBothGaussPoints) {
  const SvqBeamSection s = kUnitScale;
  const Eigen::Vector2d X1(0.0, 0.0);
  const double L0 = 2.0;
  const SvqBeam2d3 beam(s, MassKind::consistent, X1, {L0, 0.0});
  const double kappa = 1e-3;
  const auto d = uniform_bending<SvqBeam2d3>(X1, 0.0, L0, kappa);
  for (const SectionResultants& r : beam.section_resultants(as_span(d))) {
    EXPECT_NEAR(r.M, s.E * s.I * kappa, 1e-12 * s.E * s.I * kappa);
    EXPECT_NEAR(r.Gamma1, 0.0, 1e-6);  // O((κL)²) interpolation error of the arc
    EXPECT_NEAR(r.Gamma2, 0.0, 1e-6);
  }
}

// --- 5. reference tangent = linear Timoshenko with one-point reduced integration ----------------

/// Linear two-node Timoshenko element along x, all terms integrated at the mid point:
/// axial EA/L [1 −1; −1 1] on (u1x, u2x); bending EI/L [1 −1; −1 1] on (θ1, θ2); shear
/// GAs L b bᵀ on (u1y, θ1, u2y, θ2) with γ = v' − θ, b = (−1/L, −1/2, 1/L, −1/2).
Mat<6> timoshenko_reduced_stiffness(const SvqBeamSection& s, double L) {
  const double ea = s.E * s.A / L;
  const double ei = s.E * s.I / L;
  const double gas = s.shear_factor * s.G * s.A / L;
  const double h = L / 2.0;
  Mat<6> k;
  k << ea,   0,         0,                  -ea, 0,         0,
       0,    gas,       gas * h,            0,   -gas,      gas * h,
       0,    gas * h,   gas * h * h + ei,   0,   -gas * h,  gas * h * h - ei,
       -ea,  0,         0,                  ea,  0,         0,
       0,    -gas,      -gas * h,           0,   gas,       -gas * h,
       0,    gas * h,   gas * h * h - ei,   0,   -gas * h,  gas * h * h + ei;
  return k;
}

TEST(SvqBeam2dReferenceTangent, EqualsReducedTimoshenkoStiffness) {
  for (const SvqBeamSection& s : {kSteel, kUnitScale}) {
    const double L = 1.8;
    const SvqBeam2d beam(s, MassKind::consistent, {0.5, 0.5}, {0.5 + L, 0.5});
    const auto result = evaluate(beam, Vec<6>::Zero());
    const Mat<6> expected = timoshenko_reduced_stiffness(s, L);
    EXPECT_LT((result.k - expected).norm(), 1e-14 * expected.norm()) << result.k;
    EXPECT_EQ(result.p, Vec<6>::Zero());
  }
}

TEST(SvqBeam2dReferenceTangent, RotatedElementEqualsTransformedTimoshenkoStiffness) {
  const SvqBeamSection s = kUnitScale;
  const double L = 0.9;
  const double alpha0 = -2.1;
  const Eigen::Vector2d X1(1.0, 3.0);
  const SvqBeam2d beam(s, MassKind::consistent, X1,
                       X1 + L * Eigen::Vector2d(std::cos(alpha0), std::sin(alpha0)));
  const Mat<6> t = rotation_transform<2>(alpha0);
  const Mat<6> expected = t * timoshenko_reduced_stiffness(s, L) * t.transpose();
  EXPECT_LT((evaluate(beam, Vec<6>::Zero()).k - expected).norm(), 1e-13 * expected.norm());
}

template <class Beam>
int count_zero_eigenvalues(const Mat<Beam::num_dofs>& k) {
  const auto eigenvalues = Eigen::SelfAdjointEigenSolver<Mat<Beam::num_dofs>>(k).eigenvalues();
  const double scale = eigenvalues.cwiseAbs().maxCoeff();
  int zeros = 0;
  for (int i = 0; i < eigenvalues.size(); ++i) zeros += std::abs(eigenvalues(i)) < 1e-10 * scale;
  return zeros;
}

TEST(SvqBeam2dReferenceTangent, OnlyRigidBodyZeroEnergyModes) {
  // Reduced integration must not introduce spurious (hourglass) modes: 3 zero eigenvalues.
  const SvqBeam2d two(kUnitScale, MassKind::consistent, {0.0, 0.0}, {1.0, 0.5});
  EXPECT_EQ(count_zero_eigenvalues<SvqBeam2d>(evaluate(two, Vec<6>::Zero()).k), 3);
  const SvqBeam2d3 three(kUnitScale, MassKind::consistent, {0.0, 0.0}, {1.0, 0.5});
  EXPECT_EQ(count_zero_eigenvalues<SvqBeam2d3>(evaluate(three, Vec<9>::Zero()).k), 3);
}

TEST(SvqBeam2dReferenceTangent, ThinCantileverTipDeflectionDoesNotLock) {
  // Linear solve with the reference tangents of a slender cantilever (L/h = 1000) under a tip
  // load: reduced integration must give nearly the Euler–Bernoulli/Timoshenko deflection
  // F L³/(3EI) + F L/GAs, not a shear-locked one (two-point "full" integration of the same
  // mesh gives 8e-4 of it).
  const SvqBeamSection s{1.0e6, 0.4e6, 1e-3, 1e-3 * 1e-6 / 12.0, 1.0, 5.0 / 6.0};
  const double length = 1.0;
  const int elements = 16;
  const int n = 3 * (elements + 1);
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
  for (int e = 0; e < elements; ++e) {
    const SvqBeam2d beam(s, MassKind::consistent, {length * e / elements, 0.0},
                         {length * (e + 1) / elements, 0.0});
    k.block<6, 6>(3 * e, 3 * e) += evaluate(beam, Vec<6>::Zero()).k;
  }
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  const double force = 1e-6;
  f(n - 2) = force;
  const Eigen::MatrixXd k_free = k.bottomRightCorner(n - 3, n - 3);  // clamp node 0
  const Eigen::VectorXd u = k_free.ldlt().solve(f.tail(n - 3));
  const double exact = force * std::pow(length, 3) / (3.0 * s.E * s.I) +
                       force * length / (s.shear_factor * s.G * s.A);
  // One-point linear elements: (1 − 1/(4 ne²)) of it, 0.1 % low for 16 elements.
  EXPECT_NEAR(u(n - 5), exact, 0.005 * exact);
}

// --- construction -------------------------------------------------------------------------------

TEST(SvqBeam2dConstruction, RejectsBadInput) {
  const Eigen::Vector2d X1(1.0, 2.0);
  const Eigen::Vector2d X2(2.0, 2.0);
  EXPECT_THROW(SvqBeam2d(kSteel, MassKind::consistent, X1, X1), std::invalid_argument);
  EXPECT_THROW(SvqBeam2d3(kSteel, MassKind::consistent, X2, X2), std::invalid_argument);
  const auto with = [](double SvqBeamSection::*field, double value) {
    SvqBeamSection s = kSteel;
    s.*field = value;
    return s;
  };
  for (double SvqBeamSection::*field :
       {&SvqBeamSection::E, &SvqBeamSection::G, &SvqBeamSection::A, &SvqBeamSection::I,
        &SvqBeamSection::rho, &SvqBeamSection::shear_factor}) {
    for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
      EXPECT_THROW(SvqBeam2d(with(field, bad), MassKind::lumped, X1, X2), std::invalid_argument);
      EXPECT_THROW(SvqBeam2d3(with(field, bad), MassKind::lumped, X1, X2),
                   std::invalid_argument);
    }
  }
  EXPECT_NO_THROW(SvqBeam2d(kSteel, MassKind::lumped, X1, X2));
  const Vec<5> too_short = Vec<5>::Zero();
  EXPECT_THROW(section_resultants(kSteel, X1, X2, std::span<const double>(too_short.data(), 5)),
               std::invalid_argument);
}

TEST(SvqBeam2dConstruction, ReferenceGeometry) {
  const SvqBeam2d beam(kSteel, MassKind::consistent, {1.0, 1.0}, {-2.0, -3.0});
  EXPECT_DOUBLE_EQ(beam.reference().length, 5.0);
  EXPECT_DOUBLE_EQ(beam.reference().angle, std::atan2(-4.0, -3.0));
  EXPECT_EQ(beam.mass_kind(), MassKind::consistent);
  EXPECT_EQ(beam.section().E, kSteel.E);
}

// --- output results (ElementResults) -------------------------------------------------------

TEST(SvqBeam2dResults, AreTheSectionResultantsAtTheGaussPoint) {
  const SvqBeam2d beam(kUnitScale, MassKind::consistent, {0.0, 0.0}, {2.0, 0.5});
  const ElementResults* results = element_results(beam);
  ASSERT_NE(results, nullptr);
  EXPECT_EQ(results->result_names(), (std::vector<std::string>{"N", "V", "M"}));
  const Vec<6> d = (Vec<6>() << 0.01, -0.02, 0.1, 0.05, 0.2, -0.3).finished();
  std::array<double, 3> out{};
  results->results(as_span(d), out);
  const SectionResultants r = beam.section_resultants(as_span(d));
  EXPECT_EQ(out, (std::array<double, 3>{r.N, r.V, r.M}));
}

TEST(SvqBeam2d3Results, AreTheMeanAndEachGaussPoint) {
  const SvqBeam2d3 beam(kUnitScale, MassKind::consistent, {0.0, 0.0}, {2.0, 0.5});
  const ElementResults* results = element_results(beam);
  ASSERT_NE(results, nullptr);
  EXPECT_EQ(results->result_names(), (std::vector<std::string>{"N", "V", "M", "N_gauss1", "V_gauss1", "M_gauss1",
                                                               "N_gauss2", "V_gauss2", "M_gauss2"}));
  const Vec<9> d = (Vec<9>() << 0.01, -0.02, 0.1, 0.03, 0.05, -0.1, 0.05, 0.2, -0.3).finished();
  std::array<double, 9> out{};
  results->results(as_span(d), out);
  const auto r = beam.section_resultants(as_span(d));
  EXPECT_NE(r[0].M, r[1].M);  // a curvature that varies: the two points differ
  EXPECT_EQ(out, (std::array<double, 9>{0.5 * (r[0].N + r[1].N), 0.5 * (r[0].V + r[1].V), 0.5 * (r[0].M + r[1].M),
                                        r[0].N, r[0].V, r[0].M, r[1].N, r[1].V, r[1].M}));
}

}  // namespace
}  // namespace strand::svq
