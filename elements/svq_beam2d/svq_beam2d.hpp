#pragma once
// Simo–Vu-Quoc (1986) geometrically exact plane beam (Reissner beam): axial, shear and
// bending strains, no limit on the size of displacements or rotations. The unknowns are
// measured in the inertial frame, so the mass matrix is constant.
//
//   SvqBeam2d   two nodes, linear interpolation, one-point (reduced) Gauss integration
//   SvqBeam2d3  three nodes (end, middle, end), quadratic interpolation, two-point
//               (reduced) Gauss integration
//
// Node DOFs in order (ux, uy, rz): displacement from the reference position and rotation
// from the reference orientation. See README.md for the formulation.
#include <array>
#include <optional>
#include <span>

#include <Eigen/Dense>

#include "core/api/conserving_element.hpp"
#include "core/api/element.hpp"
#include "core/api/element_results.hpp"

namespace strand::svq {

/// Cross-section and material. All values must be positive.
struct SvqBeamSection {
  double E;                   ///< Young's modulus
  double G;                   ///< shear modulus
  double A;                   ///< cross-section area
  double I;                   ///< second moment of area (bending about the out-of-plane axis)
  double rho;                 ///< mass density (per unit volume)
  double shear_factor = 1.0;  ///< shear correction factor k_s: shear stiffness GAs = k_s G A
  /// Rotary inertia per unit length ρI of the rotation's mass, when it is not rho·I (a model
  /// whose rotary inertia is chosen independently, e.g. the flying-beam benchmark).
  std::optional<double> rotary_inertia = std::nullopt;
};

enum class MassKind {
  consistent,  ///< exactly integrated N_a N_b with ρA (translations) and ρI (rotation)
  lumped,      ///< diagonal, row-sum (nodal share) of ρA L0 and ρI L0
};

/// Strains and stress resultants at one Gauss point, in the convected (section) frame.
struct SectionResultants {
  double N;       ///< axial force            N = EA Γ1
  double V;       ///< shear force            V = GAs Γ2
  double M;       ///< bending moment         M = EI κ
  double Gamma1;  ///< axial strain           Γ1 = φ'·(cos β, sin β) − 1
  double Gamma2;  ///< shear strain           Γ2 = φ'·(−sin β, cos β)
  double kappa;   ///< curvature              κ = θ'
};

/// The straight reference configuration of an element, from its end nodes X1 → X2.
/// Throws std::invalid_argument for a zero-length (or non-finite) element.
struct StraightReference {
  StraightReference(const Eigen::Vector2d& X1, const Eigen::Vector2d& X2);
  Eigen::Vector2d X1;       ///< first end node
  Eigen::Vector2d tangent;  ///< unit vector t0 = (X2 − X1) / L0 = (cos α0, sin α0)
  double length;            ///< L0
  double inverse_length;    ///< 1 / L0, kept: a division costs an element evaluation's time
  double angle;             ///< α0 = atan2 of X2 − X1
};

/// Two-node Simo–Vu-Quoc beam. Local vector d = (u1x, u1y, θ1, u2x, u2y, θ2).
/// Output results (ElementResults): N, V, M at the Gauss point.
class SvqBeam2d final : public Element, public ElementResults, public ConservingElement {
 public:
  static constexpr int num_nodes = 2;
  static constexpr int num_dofs = 3 * num_nodes;

  /// Throws std::invalid_argument for a zero-length element or a non-positive E, G, A, I,
  /// rho or shear_factor.
  SvqBeam2d(const SvqBeamSection& section, MassKind mass_kind, const Eigen::Vector2d& X1,
            const Eigen::Vector2d& X2);

  void mass(std::span<double> m) const override;
  void evaluate(const ElementEvaluation& e) const override;
  bool velocity_dependent() const override { return false; }

  /// Strains and resultants at the (single) Gauss point for the local vector d (size 6).
  SectionResultants section_resultants(std::span<const double> d) const;

  /// ConservingElement: the energy–momentum algorithmic force (README, "Energy–momentum
  /// conserving force") and the stored energy Σ_g w_g ½ εᵀ C ε.
  void algorithmic_force(std::span<const double> d0, std::span<const double> d1, std::span<double> p,
                         std::span<double> k) const override;
  double strain_energy(std::span<const double> d) const override;

  std::vector<std::string> result_names() const override;
  void results(std::span<const double> d, std::span<double> out) const override;

  const SvqBeamSection& section() const { return section_; }
  MassKind mass_kind() const { return mass_kind_; }
  const StraightReference& reference() const { return reference_; }

 private:
  SvqBeamSection section_;
  MassKind mass_kind_;
  StraightReference reference_;
};

/// Three-node Simo–Vu-Quoc beam, nodes in order: end X1, middle (X1 + X2)/2, end X2.
/// Local vector d = (u1x, u1y, θ1, u2x, u2y, θ2, u3x, u3y, θ3), node 2 being the middle one.
/// Output results (ElementResults): N, V, M as the mean of the two Gauss points (the value at
/// the element's middle of the linear fit through them), then N, V, M at each Gauss point
/// (N_gauss1, V_gauss1, M_gauss1, N_gauss2, V_gauss2, M_gauss2; gauss1 is nearer X1).
class SvqBeam2d3 final : public Element, public ElementResults, public ConservingElement {
 public:
  static constexpr int num_nodes = 3;
  static constexpr int num_dofs = 3 * num_nodes;
  static constexpr int num_gauss_points = 2;

  /// X1, X2 are the end nodes; the middle node's reference position is their midpoint.
  /// Throws std::invalid_argument like SvqBeam2d.
  SvqBeam2d3(const SvqBeamSection& section, MassKind mass_kind, const Eigen::Vector2d& X1,
             const Eigen::Vector2d& X2);

  void mass(std::span<double> m) const override;
  void evaluate(const ElementEvaluation& e) const override;
  bool velocity_dependent() const override { return false; }

  /// Strains and resultants at the two Gauss points (from X1 towards X2) for d (size 9).
  std::array<SectionResultants, num_gauss_points> section_resultants(
      std::span<const double> d) const;

  /// ConservingElement: the energy–momentum algorithmic force (README, "Energy–momentum
  /// conserving force") and the stored energy Σ_g w_g ½ εᵀ C ε.
  void algorithmic_force(std::span<const double> d0, std::span<const double> d1, std::span<double> p,
                         std::span<double> k) const override;
  double strain_energy(std::span<const double> d) const override;

  std::vector<std::string> result_names() const override;
  void results(std::span<const double> d, std::span<double> out) const override;

  const SvqBeamSection& section() const { return section_; }
  MassKind mass_kind() const { return mass_kind_; }
  const StraightReference& reference() const { return reference_; }

 private:
  SvqBeamSection section_;
  MassKind mass_kind_;
  StraightReference reference_;
};

/// Strains and resultants at the Gauss point of a two-node element from X1 to X2 for the
/// local vector d = (u1x, u1y, θ1, u2x, u2y, θ2). Throws std::invalid_argument on bad
/// input (as the SvqBeam2d constructor, or d.size() != 6).
SectionResultants section_resultants(const SvqBeamSection& section, const Eigen::Vector2d& X1,
                                     const Eigen::Vector2d& X2, std::span<const double> d);

}  // namespace strand::svq
