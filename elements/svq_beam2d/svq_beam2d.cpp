// Simo–Vu-Quoc geometrically exact plane beam: internal force, exact tangent, mass.
// Notation (README.md): s arc length of the reference line, ' = d/ds, φ current centerline,
// θ rotation from the reference orientation, β = α0 + θ the total section rotation,
// a1 = (cos β, sin β) the section normal (beam axis direction if unsheared),
// a2 = (−sin β, cos β) the section direction.
#include "elements/svq_beam2d/svq_beam2d.hpp"

#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

namespace strand::svq {

namespace {

constexpr int kDofsPerNode = 3;  // (ux, uy, rz)

template <int NumNodes>
using LocalVector = Eigen::Matrix<double, kDofsPerNode * NumNodes, 1>;
template <int NumNodes>
using LocalMatrix = Eigen::Matrix<double, kDofsPerNode * NumNodes, kDofsPerNode * NumNodes>;

/// The interpolation at one Gauss point.
template <int NumNodes>
struct GaussPoint {
  std::array<double, NumNodes> shape;        ///< N_a
  std::array<double, NumNodes> shape_slope;  ///< N_a' = dN_a/ds
  double weight;                             ///< Gauss weight × Jacobian (ds = L0 dξ)
};

/// Two-node element, linear N1 = 1 − ξ, N2 = ξ, one Gauss point ξ = 1/2, weight 1.
GaussPoint<2> linear_gauss_point(const StraightReference& reference) {
  return {{0.5, 0.5}, {-reference.inverse_length, reference.inverse_length}, reference.length};
}

/// Three-node element (end, middle, end), quadratic N1 = (1 − ξ)(1 − 2ξ), N2 = 4ξ(1 − ξ),
/// N3 = ξ(2ξ − 1); two Gauss points ξ = 1/2 ∓ 1/(2√3), weight 1/2 each.
std::array<GaussPoint<3>, 2> quadratic_gauss_points(double length) {
  std::array<GaussPoint<3>, 2> points{};
  const double offset = 0.5 / std::sqrt(3.0);
  const double xis[2] = {0.5 - offset, 0.5 + offset};
  for (int g = 0; g < 2; ++g) {
    const double xi = xis[g];
    points[g].shape = {(1.0 - xi) * (1.0 - 2.0 * xi), 4.0 * xi * (1.0 - xi),
                       xi * (2.0 * xi - 1.0)};
    points[g].shape_slope = {(4.0 * xi - 3.0) / length, (4.0 - 8.0 * xi) / length,
                             (4.0 * xi - 1.0) / length};
    points[g].weight = 0.5 * length;
  }
  return points;
}

/// Section stiffnesses C = diag(EA, GAs, EI).
Eigen::Vector3d section_stiffness(const SvqBeamSection& section) {
  return {section.E * section.A, section.shear_factor * section.G * section.A,
          section.E * section.I};
}

/// The current configuration at a Gauss point. Scalars rather than Eigen 2-vectors: packing
/// the scalars sin β, cos β and the caller's d entries into vector registers through the
/// stack stalls on store forwarding, which cost more than this kernel's arithmetic.
struct Kinematics {
  double phi_x, phi_y;  ///< φ' = t0 + Σ N_a' u_a
  double cos_beta;      ///< a1 = (cos β, sin β), a2 = (−sin β, cos β)
  double sin_beta;
  double gamma1;  ///< Γ1 = φ'·a1 − 1
  double gamma2;  ///< Γ2 = φ'·a2
  double kappa;   ///< κ = θ'
};

template <int NumNodes>
Kinematics kinematics_at(const GaussPoint<NumNodes>& point, const StraightReference& reference,
                         const double* d) {  // the 3·NumNodes local DOFs
  double phi_x = reference.tangent.x(), phi_y = reference.tangent.y();  // X' = t0
  double theta = 0.0;                                                   // θ = Σ N_a θ_a
  double kappa = 0.0;                                                   // κ = θ' = Σ N_a' θ_a
  const double* node = d;
  for (int a = 0; a < NumNodes; ++a, node += kDofsPerNode) {
    phi_x += point.shape_slope[a] * node[0];
    phi_y += point.shape_slope[a] * node[1];
    theta += point.shape[a] * node[2];
    kappa += point.shape_slope[a] * node[2];
  }
  const double beta = reference.angle + theta;
  Kinematics kin;
  kin.phi_x = phi_x;
  kin.phi_y = phi_y;
  kin.cos_beta = std::cos(beta);
  kin.sin_beta = std::sin(beta);
  kin.gamma1 = phi_x * kin.cos_beta + phi_y * kin.sin_beta - 1.0;
  kin.gamma2 = phi_x * -kin.sin_beta + phi_y * kin.cos_beta;
  kin.kappa = kappa;
  return kin;
}

/// B, with δ(Γ1, Γ2, κ) = B δd, from δa1 = a2 δβ, δa2 = −a1 δβ, δβ = Σ N_a δθ_a:
///   δΓ1 = a1·δφ' + Γ2 δβ,   δΓ2 = a2·δφ' − (1 + Γ1) δβ,   δκ = δθ'.
/// Columns of node a:  [ N_a' a1ᵀ    N_a Γ2        ]
///                     [ N_a' a2ᵀ   −N_a (1 + Γ1)  ]
///                     [ 0   0       N_a'          ]
///
/// Geometric stiffness Δδ(Γ1, Γ2)·(N, V) at fixed resultants. From the second variations
///   Δδ Γ1 = a2·δφ' Δβ + a2·Δφ' δβ − (φ'·a1) δβ Δβ
///   Δδ Γ2 = −a1·δφ' Δβ − a1·Δφ' δβ − (φ'·a2) δβ Δβ
/// it is  g hᵀ + h gᵀ − c h hᵀ  with  w = N a2 − V a1,  c = φ'·(N a1 + V a2),
/// g = (N_a' w, 0) per node (translations) and h = (0, 0, N_a) per node (rotation).
///
/// Adds one Gauss point's  P += w Bᵀ σ  and, when k is given,
/// K += w (Bᵀ C B + K_geometric),  σ = (N, V, M) = C (Γ1, Γ2, κ).
/// Written out from the structure of B and K_geometric above rather than as dense 3 × 3n and
/// 3n × 3n products: B's κ row has only the rotation entries N_a', and K_geometric couples a
/// translation only to a rotation and a rotation to a rotation; K is symmetric, so the upper
/// triangle is summed and mirrored (k must be symmetric on entry: zero, or earlier points').
/// First: the element's first Gauss point, which writes p and k instead of adding to them (no
/// zeroing beforehand; the same values).
template <int NumNodes, bool First = false>
void add_gauss_point(const GaussPoint<NumNodes>& point, const Eigen::Vector3d& stiffness,
                     const StraightReference& reference, const double* d,
                     Eigen::Map<LocalVector<NumNodes>>& p,
                     Eigen::Map<LocalMatrix<NumNodes>>* k) {
  constexpr int n = kDofsPerNode * NumNodes;
  const Kinematics kin = kinematics_at(point, reference, d);
  const double normal = stiffness(0) * kin.gamma1, shear = stiffness(1) * kin.gamma2,
               moment = stiffness(2) * kin.kappa;  // σ = (N, V, M)
  const double w = point.weight;
  // The columns of B for node a: b0 = δΓ1, b1 = δΓ2 rows; δκ has N_a' at the rotation only.
  double b0[n] = {}, b1[n] = {};
  for (int a = 0; a < NumNodes; ++a) {
    const double dn = point.shape_slope[a], sh = point.shape[a];
    b0[3 * a] = dn * kin.cos_beta;
    b0[3 * a + 1] = dn * kin.sin_beta;
    b0[3 * a + 2] = sh * kin.gamma2;
    b1[3 * a] = dn * -kin.sin_beta;
    b1[3 * a + 1] = dn * kin.cos_beta;
    b1[3 * a + 2] = -sh * (1.0 + kin.gamma1);
  }
  for (int i = 0; i < n; ++i) {
    const double pi = w * (b0[i] * normal + b1[i] * shear);
    if constexpr (First)
      p(i) = pi;
    else
      p(i) += pi;
  }
  for (int a = 0; a < NumNodes; ++a) p(3 * a + 2) += w * point.shape_slope[a] * moment;
  if (k == nullptr) return;

  // Material part w (EA b0 b0ᵀ + GA b1 b1ᵀ + EI b2 b2ᵀ), symmetric: the upper triangle, then mirrored.
  const double ea = w * stiffness(0), ga = w * stiffness(1), ei = w * stiffness(2);
  double c0[n], c1[n];
  for (int i = 0; i < n; ++i) {
    c0[i] = ea * b0[i];
    c1[i] = ga * b1[i];
  }
  auto& K = *k;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i <= j; ++i) {
      const double kij = c0[i] * b0[j] + c1[i] * b1[j];
      if constexpr (First)
        K(i, j) = kij;  // every entry of the upper triangle; the mirror writes the lower
      else
        K(i, j) += kij;
    }
  for (int a = 0; a < NumNodes; ++a)
    for (int b = a; b < NumNodes; ++b) K(3 * a + 2, 3 * b + 2) += ei * point.shape_slope[a] * point.shape_slope[b];
  // Geometric part w (g hᵀ + h gᵀ − c h hᵀ): g = (N_a' ω, 0) per node, h = (0, 0, N_a), with
  // ω = N a2 − V a1 and c = φ'·(N a1 + V a2).
  const double omega_x = normal * -kin.sin_beta - shear * kin.cos_beta;
  const double omega_y = normal * kin.cos_beta - shear * kin.sin_beta;
  const double c = w * (kin.phi_x * (normal * kin.cos_beta + shear * -kin.sin_beta) +
                        kin.phi_y * (normal * kin.sin_beta + shear * kin.cos_beta));
  for (int a = 0; a < NumNodes; ++a) {
    const double ga_x = w * point.shape_slope[a] * omega_x, ga_y = w * point.shape_slope[a] * omega_y;
    for (int b = 0; b < NumNodes; ++b) {
      // translation of a with rotation of b: in the upper triangle when 3a + t < 3b + 2
      const double hb = point.shape[b];
      const int row_x = 3 * a, row_y = 3 * a + 1, col = 3 * b + 2;
      if (row_x <= col) K(row_x, col) += ga_x * hb;
      else K(col, row_x) += ga_x * hb;
      if (row_y <= col) K(row_y, col) += ga_y * hb;
      else K(col, row_y) += ga_y * hb;
    }
  }
  for (int a = 0; a < NumNodes; ++a)
    for (int b = a; b < NumNodes; ++b) K(3 * a + 2, 3 * b + 2) -= c * point.shape[a] * point.shape[b];
  // The lower triangle.
  for (int j = 0; j < n; ++j)
    for (int i = j + 1; i < n; ++i) K(i, j) = K(j, i);
}

template <int NumNodes>
SectionResultants resultants_at(const GaussPoint<NumNodes>& point, const SvqBeamSection& section,
                                const StraightReference& reference,
                                const double* d) {
  const Kinematics kin = kinematics_at(point, reference, d);
  const Eigen::Vector3d stiffness = section_stiffness(section);
  return {stiffness(0) * kin.gamma1, stiffness(1) * kin.gamma2, stiffness(2) * kin.kappa,
          kin.gamma1, kin.gamma2, kin.kappa};
}

/// Fills the column-major mass matrix from the nodal weights W (∫ N_a N_b ds, or its lumped
/// diagonal): M(3a+i, 3b+i) = W_ab ρA for the translations i = 0, 1 and W_ab ρI for i = 2.
template <int NumNodes>
void fill_mass(const Eigen::Matrix<double, NumNodes, NumNodes>& nodal_weights,
               const SvqBeamSection& section, std::span<double> m) {
  [[maybe_unused]] constexpr int n = kDofsPerNode * NumNodes;
  assert(m.size() == static_cast<std::size_t>(n * n));
  Eigen::Map<LocalMatrix<NumNodes>> mass(m.data());
  mass.setZero();
  const double line_density = section.rho * section.A;        // ρA
  const double rotary_density = section.rotary_inertia.value_or(section.rho * section.I);  // ρI
  for (int a = 0; a < NumNodes; ++a) {
    for (int b = 0; b < NumNodes; ++b) {
      mass(kDofsPerNode * a + 0, kDofsPerNode * b + 0) = nodal_weights(a, b) * line_density;
      mass(kDofsPerNode * a + 1, kDofsPerNode * b + 1) = nodal_weights(a, b) * line_density;
      mass(kDofsPerNode * a + 2, kDofsPerNode * b + 2) = nodal_weights(a, b) * rotary_density;
    }
  }
}

void require_positive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("svq beam: ") + name +
                                " must be positive and finite, got " + std::to_string(value));
  }
}

void validate(const SvqBeamSection& section) {
  require_positive(section.E, "E");
  require_positive(section.G, "G");
  require_positive(section.A, "A");
  require_positive(section.I, "I");
  require_positive(section.rho, "rho");
  require_positive(section.shear_factor, "shear_factor");
  if (section.rotary_inertia) require_positive(*section.rotary_inertia, "rotary_inertia");
}

/// Validates before a member is built from the section.
const SvqBeamSection& validated(const SvqBeamSection& section) {
  validate(section);
  return section;
}

}  // namespace

// ------------------------------------------------------------------------------------------------

StraightReference::StraightReference(const Eigen::Vector2d& first, const Eigen::Vector2d& second)
    : X1(first) {
  const Eigen::Vector2d chord = second - first;
  length = chord.norm();
  if (!(length > 0.0) || !std::isfinite(length)) {
    throw std::invalid_argument("svq beam: element has zero (or non-finite) length");
  }
  inverse_length = 1.0 / length;
  tangent = chord / length;
  angle = std::atan2(chord.y(), chord.x());
}

// --- two nodes ----------------------------------------------------------------------------------

SvqBeam2d::SvqBeam2d(const SvqBeamSection& section, MassKind mass_kind, const Eigen::Vector2d& X1,
                     const Eigen::Vector2d& X2)
    : section_(validated(section)), mass_kind_(mass_kind), reference_(X1, X2) {}

void SvqBeam2d::mass(std::span<double> m) const {
  const double length = reference_.length;
  Eigen::Matrix2d nodal_weights;
  if (mass_kind_ == MassKind::consistent) {
    nodal_weights << 2.0, 1.0,  // ∫ N_a N_b ds = L0/6 [2 1; 1 2]
                     1.0, 2.0;
    nodal_weights *= length / 6.0;
  } else {
    nodal_weights = Eigen::Matrix2d::Identity() * (0.5 * length);
  }
  fill_mass<num_nodes>(nodal_weights, section_, m);
}

void SvqBeam2d::evaluate(const ElementEvaluation& e) const {
  assert(e.d.size() == static_cast<std::size_t>(num_dofs));
  assert(e.p.size() == static_cast<std::size_t>(num_dofs));
  assert(e.k.empty() || e.k.size() == static_cast<std::size_t>(num_dofs * num_dofs));
  const Eigen::Map<const LocalVector<num_nodes>> d(e.d.data());
  Eigen::Map<LocalVector<num_nodes>> p(e.p.data());
  const Eigen::Vector3d stiffness = section_stiffness(section_);
  const GaussPoint<num_nodes> point = linear_gauss_point(reference_);
  if (e.k.empty()) {
    add_gauss_point<num_nodes, true>(point, stiffness, reference_, d.data(), p, nullptr);
  } else {
    Eigen::Map<LocalMatrix<num_nodes>> k(e.k.data());
    add_gauss_point<num_nodes, true>(point, stiffness, reference_, d.data(), p, &k);
  }
}

SectionResultants SvqBeam2d::section_resultants(std::span<const double> d) const {
  if (d.size() != static_cast<std::size_t>(num_dofs)) {
    throw std::invalid_argument("svq beam: section_resultants needs 6 local DOFs");
  }
  return resultants_at<num_nodes>(linear_gauss_point(reference_), section_, reference_, d.data());
}

std::vector<std::string> SvqBeam2d::result_names() const { return {"N", "V", "M"}; }

void SvqBeam2d::results(std::span<const double> d, std::span<double> out) const {
  const SectionResultants r = section_resultants(d);
  out[0] = r.N;
  out[1] = r.V;
  out[2] = r.M;
}

SectionResultants section_resultants(const SvqBeamSection& section, const Eigen::Vector2d& X1,
                                     const Eigen::Vector2d& X2, std::span<const double> d) {
  return SvqBeam2d(section, MassKind::consistent, X1, X2).section_resultants(d);
}

// --- three nodes --------------------------------------------------------------------------------

SvqBeam2d3::SvqBeam2d3(const SvqBeamSection& section, MassKind mass_kind,
                       const Eigen::Vector2d& X1, const Eigen::Vector2d& X2)
    : section_(validated(section)), mass_kind_(mass_kind), reference_(X1, X2) {}

void SvqBeam2d3::mass(std::span<double> m) const {
  const double length = reference_.length;
  Eigen::Matrix3d nodal_weights;
  if (mass_kind_ == MassKind::consistent) {
    nodal_weights << 4.0, 2.0, -1.0,  // ∫ N_a N_b ds = L0/30 [4 2 −1; 2 16 2; −1 2 4]
                     2.0, 16.0, 2.0,
                     -1.0, 2.0, 4.0;
    nodal_weights *= length / 30.0;
  } else {
    // L0 (1/6, 2/3, 1/6): the row sums of the consistent matrix (= Simpson weights, = HRZ).
    nodal_weights = Eigen::Vector3d(1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0).asDiagonal();
    nodal_weights *= length;
  }
  fill_mass<num_nodes>(nodal_weights, section_, m);
}

void SvqBeam2d3::evaluate(const ElementEvaluation& e) const {
  assert(e.d.size() == static_cast<std::size_t>(num_dofs));
  assert(e.p.size() == static_cast<std::size_t>(num_dofs));
  assert(e.k.empty() || e.k.size() == static_cast<std::size_t>(num_dofs * num_dofs));
  const Eigen::Map<const LocalVector<num_nodes>> d(e.d.data());
  Eigen::Map<LocalVector<num_nodes>> p(e.p.data());
  p.setZero();
  const Eigen::Vector3d stiffness = section_stiffness(section_);
  const auto points = quadratic_gauss_points(reference_.length);
  if (e.k.empty()) {
    for (const auto& point : points) {
      add_gauss_point<num_nodes>(point, stiffness, reference_, d.data(), p, nullptr);
    }
  } else {
    Eigen::Map<LocalMatrix<num_nodes>> k(e.k.data());
    k.setZero();
    for (const auto& point : points) {
      add_gauss_point<num_nodes>(point, stiffness, reference_, d.data(), p, &k);
    }
  }
}

std::array<SectionResultants, SvqBeam2d3::num_gauss_points> SvqBeam2d3::section_resultants(
    std::span<const double> d) const {
  if (d.size() != static_cast<std::size_t>(num_dofs)) {
    throw std::invalid_argument("svq beam: section_resultants needs 9 local DOFs");
  }
  const Eigen::Map<const LocalVector<num_nodes>> local(d.data());
  const auto points = quadratic_gauss_points(reference_.length);
  return {resultants_at<num_nodes>(points[0], section_, reference_, local.data()),
          resultants_at<num_nodes>(points[1], section_, reference_, local.data())};
}

std::vector<std::string> SvqBeam2d3::result_names() const {
  return {"N", "V", "M", "N_gauss1", "V_gauss1", "M_gauss1", "N_gauss2", "V_gauss2", "M_gauss2"};
}

void SvqBeam2d3::results(std::span<const double> d, std::span<double> out) const {
  const auto r = section_resultants(d);
  out[0] = 0.5 * (r[0].N + r[1].N);
  out[1] = 0.5 * (r[0].V + r[1].V);
  out[2] = 0.5 * (r[0].M + r[1].M);
  for (std::size_t g = 0; g < r.size(); ++g) {
    out[3 + 3 * g] = r[g].N;
    out[4 + 3 * g] = r[g].V;
    out[5 + 3 * g] = r[g].M;
  }
}


// --- energy–momentum: stored energy and algorithmic internal force ------------------------------
// README.md, "Energy–momentum conserving force". Per Gauss point the strains depend on the
// element DOFs through the section configuration s = (φ', β, κ) = s_ref + G d; the
// algorithmic force is work-conjugate to the step increment Δq, whose rotation entries are the
// half-angle increments τ_a = τ(Δθ_a) = 2 tan(Δθ_a/2).

namespace {

/// The section configuration at a Gauss point.
struct SectionConfiguration {
  Eigen::Vector2d phi_slope;  ///< φ' = t0 + Σ N_a' u_a
  double beta;                ///< β = α0 + Σ N_a θ_a
  double kappa;               ///< κ = Σ N_a' θ_a
};

/// The section's turn over the step in terms of the τ_a.
struct SectionTurn {
  double turn;  ///< T = Σ N_a τ_a
  double rest;  ///< ρ = τ(Δβ) − T, zero when every Δθ_a is the same
};

/// x = (φ1'x, φ1'y, β1, κ1, T, ρ): what the algorithmic section force depends on (s0 fixed).
constexpr int kSectionVariables = 6;
template <int NumNodes>
using SectionMap = Eigen::Matrix<double, 4, kDofsPerNode * NumNodes>;  // G in s = s_ref + G d
template <int NumNodes>
using VariableMap = Eigen::Matrix<double, kSectionVariables, kDofsPerNode * NumNodes>;  // ∂x/∂d1

using Vector4 = Eigen::Vector4d;
using Row6 = Eigen::Matrix<double, 1, kSectionVariables>;
using Matrix26 = Eigen::Matrix<double, 2, kSectionVariables>;
using Matrix36 = Eigen::Matrix<double, 3, kSectionVariables>;
using Matrix46 = Eigen::Matrix<double, 4, kSectionVariables>;

/// J = [0 −1; 1 0], the plane rotation by +90°: J a = e3 × a.
Eigen::Matrix2d quarter_turn() { return (Eigen::Matrix2d() << 0.0, -1.0, 1.0, 0.0).finished(); }

/// R(β) = [a1 a2] = [cos β  −sin β; sin β  cos β].
Eigen::Matrix2d rotation(double beta) {
  const double c = std::cos(beta), s = std::sin(beta);
  return (Eigen::Matrix2d() << c, -s, s, c).finished();
}

/// e(x) = τ(x) − x = 2 tan(x/2) − x = x³/12 + x⁵/120 + 17x⁷/20160 + 31x⁹/362880 + …, the
/// series below |x| = 0.1 where the difference would cancel.
double half_angle_excess(double x) {
  if (std::abs(x) < 0.1) {
    const double x2 = x * x;
    return x * x2 * (1.0 / 12.0 + x2 * (1.0 / 120.0 + x2 * (17.0 / 20160.0 + x2 * (31.0 / 362880.0))));
  }
  return 2.0 * std::tan(0.5 * x) - x;
}

/// g(h) = h / sin h and g'(h) = (sin h − h cos h)/sin² h, by their series below |h| = 0.05:
/// g = 1 + h²/6 + 7h⁴/360 + 31h⁶/15120 + …,  g' = h/3 + 7h³/90 + 31h⁵/2520 + 127h⁷/75600 + ….
struct InverseSinc {
  double value, slope;
};
InverseSinc inverse_sinc(double h) {
  const double h2 = h * h;
  if (std::abs(h) < 0.05) {
    return {1.0 + h2 * (1.0 / 6.0 + h2 * (7.0 / 360.0 + h2 * (31.0 / 15120.0))),
            h * (1.0 / 3.0 + h2 * (7.0 / 90.0 + h2 * (31.0 / 2520.0 + h2 * (127.0 / 75600.0))))};
  }
  const double s = std::sin(h);
  return {h / s, (s - h * std::cos(h)) / (s * s)};
}

template <int NumNodes>
SectionMap<NumNodes> section_map(const GaussPoint<NumNodes>& point) {
  SectionMap<NumNodes> g = SectionMap<NumNodes>::Zero();
  for (int a = 0; a < NumNodes; ++a) {
    g(0, kDofsPerNode * a + 0) = point.shape_slope[a];
    g(1, kDofsPerNode * a + 1) = point.shape_slope[a];
    g(2, kDofsPerNode * a + 2) = point.shape[a];
    g(3, kDofsPerNode * a + 2) = point.shape_slope[a];
  }
  return g;
}

template <int NumNodes>
SectionConfiguration section_configuration(const GaussPoint<NumNodes>& point,
                                           const StraightReference& reference,
                                           const LocalVector<NumNodes>& d) {
  SectionConfiguration s{reference.tangent, reference.angle, 0.0};
  for (int a = 0; a < NumNodes; ++a) {
    s.phi_slope += point.shape_slope[a] * d.template segment<2>(kDofsPerNode * a);
    s.beta += point.shape[a] * d(kDofsPerNode * a + 2);
    s.kappa += point.shape_slope[a] * d(kDofsPerNode * a + 2);
  }
  return s;
}

/// T and ρ at a Gauss point and, when wanted, their rows of ∂x/∂d1 (rows 4, 5 of map):
///   ∂T/∂θ_a = N_a τ'(Δθ_a),   ∂ρ/∂θ_a = N_a (e'(Δβ) − e'(Δθ_a)),   τ' = 1 + tan², e' = tan² (of x/2).
template <int NumNodes>
SectionTurn section_turn(const GaussPoint<NumNodes>& point, const LocalVector<NumNodes>& d0,
                         const LocalVector<NumNodes>& d1, VariableMap<NumNodes>* map) {
  SectionTurn r{0.0, 0.0};
  double dbeta = 0.0;
  for (int a = 0; a < NumNodes; ++a) {
    const double dtheta = d1(kDofsPerNode * a + 2) - d0(kDofsPerNode * a + 2);
    const double excess = half_angle_excess(dtheta);
    dbeta += point.shape[a] * dtheta;
    r.turn += point.shape[a] * (dtheta + excess);
    r.rest -= point.shape[a] * excess;
  }
  r.rest += half_angle_excess(dbeta);
  if (map == nullptr) return r;
  const double t_beta = std::tan(0.5 * dbeta);
  for (int a = 0; a < NumNodes; ++a) {
    const int j = kDofsPerNode * a + 2;
    const double t = std::tan(0.5 * (d1(j) - d0(j)));
    (*map)(4, j) = point.shape[a] * (1.0 + t * t);
    (*map)(5, j) = point.shape[a] * (t_beta * t_beta - t * t);
  }
  return r;
}

/// The bending weights c_a with Σ c_a τ_a = Δκ = Σ N_a' Δθ_a exactly and Σ c_a = 0, from the
/// divided differences q_ab = (Δθ_a − Δθ_b)/(τ_a − τ_b) = cos(Δθ_a/2) cos(Δθ_b/2) g((Δθ_b − Δθ_a)/2)
/// about the node r = NumNodes/2 (the second of two, the middle of three):
///   c_a = N_a' q_ar (a ≠ r),   c_r = −Σ_{a≠r} c_a.
/// dc (when wanted): ∂c_a/∂Δθ_b, row a, column b.
template <int NumNodes>
std::array<double, NumNodes> bending_weights(const GaussPoint<NumNodes>& point, const LocalVector<NumNodes>& d0,
                                             const LocalVector<NumNodes>& d1,
                                             Eigen::Matrix<double, NumNodes, NumNodes>* dc) {
  constexpr int r = NumNodes / 2;
  std::array<double, NumNodes> c{};
  if (dc != nullptr) dc->setZero();
  const auto dtheta = [&](int a) { return d1(kDofsPerNode * a + 2) - d0(kDofsPerNode * a + 2); };
  const double xr = dtheta(r);
  for (int a = 0; a < NumNodes; ++a) {
    if (a == r) continue;
    const double xa = dtheta(a);
    const double ca = std::cos(0.5 * xa), cr = std::cos(0.5 * xr);
    const InverseSinc g = inverse_sinc(0.5 * (xr - xa));
    c[a] = point.shape_slope[a] * ca * cr * g.value;
    c[r] -= c[a];
    if (dc == nullptr) continue;
    const double dq_dxa = -0.5 * std::sin(0.5 * xa) * cr * g.value - 0.5 * ca * cr * g.slope;
    const double dq_dxr = -0.5 * ca * std::sin(0.5 * xr) * g.value + 0.5 * ca * cr * g.slope;
    (*dc)(a, a) = point.shape_slope[a] * dq_dxa;
    (*dc)(a, r) = point.shape_slope[a] * dq_dxr;
    (*dc)(r, a) -= (*dc)(a, a);
    (*dc)(r, r) -= (*dc)(a, r);
  }
  return c;
}

/// ε = (Γ1, Γ2, κ) with (1 + Γ1, Γ2) = y = R(β)ᵀ φ'.
Eigen::Vector3d strains_of(const SectionConfiguration& s) {
  const Eigen::Vector2d y = rotation(s.beta).transpose() * s.phi_slope;
  return {y.x() - 1.0, y.y(), s.kappa};
}

/// ∂ε/∂s: ∂y/∂φ' = Rᵀ, ∂y/∂β = −J y, ∂κ/∂κ = 1.
Eigen::Matrix<double, 3, 4> strain_gradient(const SectionConfiguration& s) {
  const Eigen::Matrix2d rt = rotation(s.beta).transpose();
  const Eigen::Vector2d y = rt * s.phi_slope;
  Eigen::Matrix<double, 3, 4> b = Eigen::Matrix<double, 3, 4>::Zero();
  b.block<2, 2>(0, 0) = rt;
  b.block<2, 1>(0, 2) = -quarter_turn() * y;
  b(2, 3) = 1.0;
  return b;
}

/// The algorithmic section force p̂ = (n, p_T, M) over s0 → s1, work-conjugate to
/// (Δφ', T, Δκ), and when k is given its derivative with respect to x = (φ1', β1, κ1, T, ρ).
///
/// With φm' = (φ0' + φ1')/2, Δ(·) = (·)1 − (·)0 and Λ̄ = ½ (R(β0) + R(β1)), the exact strain
/// increment is, since ½ (R(β1) − R(β0)) = tan(Δβ/2) J Λ̄,
///   Δy = Λ̄ᵀ (Δφ' − τ(Δβ) J φm')
/// and it splits into Δε = Δε_alg + r with
///   Δε_alg = (Λ̄ᵀ (Δφ' − T J φm'), Δκ),   r = (−ρ Λ̄ᵀ J φm', 0).
/// Δε_alg vanishes for the midpoint's infinitesimal rotation (Δφ' = J φm' ε, every τ_a = ε, with
/// Δκ = Σ c_a τ_a and Σ c_a = 0), so a force p̂ = Hᵀσ with Δε_alg = H (Δφ', T, Δκ) has no
/// moment about the midpoint configuration, whatever σ (momenta); r vanishes when all nodes
/// turn alike (a rigid step). The stress resultants are the mean ones plus the correction
/// along C Δε_alg that makes the energy balance exact (Simo, Tarnow & Doblaré 1995):
///   σ = C ε̄ + λ C Δε_alg,   λ = ε̄ᵀ C r / (Δε_algᵀ C Δε_alg)
/// so that σ·Δε_alg = ε̄ᵀ C Δε = W1 − W0 (W = ½ εᵀ C ε per unit length). With n = Λ̄ σ_Γ,
///   p̂ = (n, −(J φm')·n, M).
void algorithmic_section_force(const SectionConfiguration& s0, const SectionConfiguration& s1, const SectionTurn& turn,
                               const Eigen::Vector3d& stiffness, Vector4& p, Matrix46* k) {
  const Eigen::Matrix2d J = quarter_turn();
  const Eigen::Vector2d phi_mid = 0.5 * (s0.phi_slope + s1.phi_slope);
  const Eigen::Vector2d dphi = s1.phi_slope - s0.phi_slope;
  const Eigen::Matrix2d mean_rotation = 0.5 * (rotation(s0.beta) + rotation(s1.beta));  // Λ̄
  const Eigen::Vector2d j_phi_mid = J * phi_mid;
  const Eigen::Vector2d lt_j_phi_mid = mean_rotation.transpose() * j_phi_mid;  // Λ̄ᵀ J φm'

  const Eigen::Vector3d mean_strain = 0.5 * (strains_of(s0) + strains_of(s1));  // ε̄
  const Eigen::Vector2d z = dphi - turn.turn * j_phi_mid;                         // Δφ' − T J φm'
  Eigen::Vector3d increment(0.0, 0.0, s1.kappa - s0.kappa);                       // Δε_alg
  increment.head<2>() = mean_rotation.transpose() * z;
  const Eigen::Vector3d rest(-turn.rest * lt_j_phi_mid.x(), -turn.rest * lt_j_phi_mid.y(), 0.0);  // r
  const double numerator = mean_strain.dot(stiffness.cwiseProduct(rest));
  const double denominator = increment.dot(stiffness.cwiseProduct(increment));
  const double lambda = denominator > 0.0 ? numerator / denominator : 0.0;
  const Eigen::Vector3d sigma = stiffness.cwiseProduct(mean_strain + lambda * increment);
  const Eigen::Vector2d force = mean_rotation * sigma.head<2>();  // n = Λ̄ σ_Γ

  p << force, -j_phi_mid.dot(force), sigma(2);
  if (k == nullptr) return;

  // Derivatives with respect to x = (φ1'x, φ1'y, β1, κ1, T, ρ).
  Matrix26 d_phi_mid = Matrix26::Zero();  // ∂φm'/∂x = [½ I, 0 …]
  d_phi_mid.block<2, 2>(0, 0) = 0.5 * Eigen::Matrix2d::Identity();
  Matrix36 d_mean_strain = Matrix36::Zero();
  d_mean_strain.leftCols<4>() = 0.5 * strain_gradient(s1);
  const Eigen::Matrix2d d_rotation = 0.5 * J * rotation(s1.beta);  // ∂Λ̄/∂β1 = ½ J R(β1)

  Matrix36 d_increment = Matrix36::Zero();  // ∂Δε_alg/∂x
  d_increment.block<2, 2>(0, 0) = mean_rotation.transpose() * (Eigen::Matrix2d::Identity() - 0.5 * turn.turn * J);
  d_increment.block<2, 1>(0, 2) = d_rotation.transpose() * z;
  d_increment(2, 3) = 1.0;
  d_increment.block<2, 1>(0, 4) = -lt_j_phi_mid;

  Matrix36 d_rest = Matrix36::Zero();  // ∂r/∂x
  d_rest.block<2, 2>(0, 0) = -0.5 * turn.rest * mean_rotation.transpose() * J;
  d_rest.block<2, 1>(0, 2) = -turn.rest * (d_rotation.transpose() * j_phi_mid);
  d_rest.block<2, 1>(0, 5) = -lt_j_phi_mid;

  Row6 d_lambda = Row6::Zero();
  if (denominator > 0.0) {
    const Row6 d_numerator = stiffness.cwiseProduct(rest).transpose() * d_mean_strain +
                             stiffness.cwiseProduct(mean_strain).transpose() * d_rest;
    const Row6 d_denominator = 2.0 * stiffness.cwiseProduct(increment).transpose() * d_increment;
    d_lambda = (d_numerator - lambda * d_denominator) / denominator;
  }
  const Matrix36 d_sigma = stiffness.asDiagonal() * (d_mean_strain + increment * d_lambda + lambda * d_increment);
  Matrix26 d_force = mean_rotation * d_sigma.topRows<2>();
  d_force.col(2) += d_rotation * sigma.head<2>();

  k->topRows<2>() = d_force;  // ∂n/∂x
  // ∂(−(J φm')·n)/∂x = −(Jᵀ n)ᵀ ∂φm'/∂x − (J φm')ᵀ ∂n/∂x
  k->row(2) = -(J.transpose() * force).transpose() * d_phi_mid - j_phi_mid.transpose() * d_force;
  k->row(3) = d_sigma.row(2);
}

// P_alg = Σ_g w_g [translations: N_a' n;  rotation a: N_a p_T + c_a M], i.e. Σ_g w_g Ĝᵀ p̂ with
// Ĝ = G except the κ row, c_a instead of N_a'. ∂P_alg/∂d1 = Σ_g w_g [Ĝᵀ (∂p̂/∂x)(∂x/∂d1) + M ∂c/∂d1].
template <int NumNodes, std::size_t NumPoints>
void add_algorithmic_force(const std::array<GaussPoint<NumNodes>, NumPoints>& points,
                           const SvqBeamSection& section, const StraightReference& reference,
                           std::span<const double> d0_values, std::span<const double> d1_values,
                           std::span<double> p_values, std::span<double> k_values) {
  [[maybe_unused]] constexpr int n = kDofsPerNode * NumNodes;
  assert(d0_values.size() == static_cast<std::size_t>(n) && d1_values.size() == static_cast<std::size_t>(n));
  assert(p_values.size() == static_cast<std::size_t>(n));
  assert(k_values.empty() || k_values.size() == static_cast<std::size_t>(n * n));
  const LocalVector<NumNodes> d0 = Eigen::Map<const LocalVector<NumNodes>>(d0_values.data());
  const LocalVector<NumNodes> d1 = Eigen::Map<const LocalVector<NumNodes>>(d1_values.data());
  Eigen::Map<LocalVector<NumNodes>> p(p_values.data());
  p.setZero();
  const bool with_tangent = !k_values.empty();
  if (with_tangent) Eigen::Map<LocalMatrix<NumNodes>>(k_values.data()).setZero();
  const Eigen::Vector3d stiffness = section_stiffness(section);
  Vector4 section_force;
  Matrix46 section_tangent;
  Eigen::Matrix<double, NumNodes, NumNodes> d_weights;
  for (const auto& point : points) {
    const SectionMap<NumNodes> g = section_map(point);
    VariableMap<NumNodes> map = VariableMap<NumNodes>::Zero();  // ∂x/∂d1 = [G; ∂T/∂d1; ∂ρ/∂d1]
    map.template topRows<4>() = g;
    const SectionTurn turn = section_turn(point, d0, d1, with_tangent ? &map : nullptr);
    const auto weights = bending_weights(point, d0, d1, with_tangent ? &d_weights : nullptr);
    SectionMap<NumNodes> g_hat = g;  // Ĝ
    for (int a = 0; a < NumNodes; ++a) g_hat(3, kDofsPerNode * a + 2) = weights[a];
    algorithmic_section_force(section_configuration(point, reference, d0), section_configuration(point, reference, d1),
                              turn, stiffness, section_force, with_tangent ? &section_tangent : nullptr);
    p.noalias() += point.weight * (g_hat.transpose() * section_force);
    if (!with_tangent) continue;
    Eigen::Map<LocalMatrix<NumNodes>> k(k_values.data());
    k.noalias() += point.weight * (g_hat.transpose() * (section_tangent * map));
    for (int a = 0; a < NumNodes; ++a)
      for (int b = 0; b < NumNodes; ++b)
        k(kDofsPerNode * a + 2, kDofsPerNode * b + 2) += point.weight * section_force(3) * d_weights(a, b);
  }
}

/// W = Σ_g w_g ½ εᵀ C ε.
template <int NumNodes, std::size_t NumPoints>
double stored_energy(const std::array<GaussPoint<NumNodes>, NumPoints>& points,
                     const SvqBeamSection& section, const StraightReference& reference,
                     std::span<const double> d_values) {
  assert(d_values.size() == static_cast<std::size_t>(kDofsPerNode * NumNodes));
  const Eigen::Map<const LocalVector<NumNodes>> d(d_values.data());
  const Eigen::Vector3d stiffness = section_stiffness(section);
  double energy = 0.0;
  for (const auto& point : points) {
    const Eigen::Vector3d strain = strains_of(section_configuration(point, reference, d));
    energy += point.weight * 0.5 * strain.dot(stiffness.cwiseProduct(strain));
  }
  return energy;
}

}  // namespace

void SvqBeam2d::algorithmic_force(std::span<const double> d0, std::span<const double> d1,
                                  std::span<double> p, std::span<double> k) const {
  const std::array<GaussPoint<num_nodes>, 1> points{linear_gauss_point(reference_)};
  add_algorithmic_force<num_nodes>(points, section_, reference_, d0, d1, p, k);
}

double SvqBeam2d::strain_energy(std::span<const double> d) const {
  const std::array<GaussPoint<num_nodes>, 1> points{linear_gauss_point(reference_)};
  return stored_energy<num_nodes>(points, section_, reference_, d);
}

void SvqBeam2d3::algorithmic_force(std::span<const double> d0, std::span<const double> d1,
                                   std::span<double> p, std::span<double> k) const {
  add_algorithmic_force<num_nodes>(quadratic_gauss_points(reference_.length), section_, reference_, d0, d1, p, k);
}

double SvqBeam2d3::strain_energy(std::span<const double> d) const {
  return stored_energy<num_nodes>(quadratic_gauss_points(reference_.length), section_, reference_, d);
}

}  // namespace strand::svq
