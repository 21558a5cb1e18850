#pragma once
// Closed-loop stability of the discrete system linearized about a state (t, d, v):
//
//   M ẍ + C ẋ + K x = 0,   C = ∂P/∂v − ∂F/∂v,   K = ∂P/∂d − ∂F/∂d,
//
// the exact tangents Newton uses (System::evaluate with coefficients {0, 1, 0} and
// {0, 0, 1}). Solutions x = e^{λt} φ solve the quadratic eigenvalue problem
// (λ² M + λ C + K) φ = 0, computed densely by its first-order companion form, scaled by
// γ = √(‖K‖/‖M‖) (λ = γμ, Fan, Lin & Van Dooren 2004):
//
//   [ 0         I       ] [φ ]     [φ ]
//   [ −M⁻¹K/γ²  −M⁻¹C/γ ] [μφ] = μ [μφ]   (Eigen's EigenSolver; 2n eigenvalues).
//
// The verdict (docs/validation/stability.md):
//  * eigenvalues with |λ| ≤ zero_tolerance · max|λ| are "zero" modes (a free rigid rotation
//    gives λ = 0 twice, a Jordan block that round-off splits by up to ~√ε): they are listed but
//    left out of the verdict;
//  * a mode grows when Re λ > growth_tolerance · max|λ|; modes within that band of the
//    imaginary axis are neutral (undamped modes the feedback cannot reach, such as the axial
//    modes, stay there for every gain, and round-off, of order ε‖A‖ ~ ε max|λ|², scatters
//    them on both sides);
//  * stable = no mode grows. With a frequency cut-off ω_c the verdict is also given for the
//    modes with |λ| ≤ ω_c alone.
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "core/scenario/scenario.hpp"
#include "core/assembly/system.hpp"

namespace strand {

struct StabilityOptions {
  double zero_tolerance = 1e-6;    ///< zero modes: |λ| ≤ zero_tolerance · max|λ|
  double growth_tolerance = 1e-10; ///< growing: Re λ > growth_tolerance · max|λ|
  std::optional<double> cutoff;    ///< ω_c: a second verdict for the modes with |λ| ≤ ω_c
};

enum class ModeGrowth { zero, decaying, neutral, growing };
const char* to_string(ModeGrowth growth);

/// The verdict over a set of modes.
struct StabilityVerdict {
  bool stable = true;  ///< no mode of the set grows
  /// Largest Re λ over the set (zero modes excluded); −inf when the set is empty.
  double largest_real_part = 0.0;
  int critical = -1;  ///< index in StabilityResult::eigenvalues of that λ (−1: empty set)
  int growing = 0;    ///< number of growing modes in the set
};

struct StabilityResult {
  int equations = 0;
  std::vector<std::complex<double>> eigenvalues;  ///< ascending |λ| (then Re λ, Im λ)
  std::vector<ModeGrowth> growth;                 ///< per eigenvalue
  double zero_threshold = 0.0;  ///< |λ| at or below which a mode is a zero mode
  double neutral_band = 0.0;    ///< |Re λ| at or below which a mode is neutral
  double equilibrium_residual = 0.0;  ///< ‖F − P‖ at the state (0 at an equilibrium)
  std::optional<double> cutoff;
  StabilityVerdict all;           ///< every mode but the zero modes
  StabilityVerdict below_cutoff;  ///< the same, limited to |λ| ≤ cutoff (= all without cut-off)
};

/// Eigenvalues and verdict about the state (t, d, v). Throws strand::Error when M is not
/// positive definite or a tangent is not finite.
StabilityResult stability_analysis(System& system, double t, const Vector& d, const Vector& v,
                                   const StabilityOptions& options);

/// A cut-off from text: a positive ω_c, "nyquist" (π/Δt, the highest frequency steps of Δt
/// can represent) or "none" / "" (no cut-off). Throws strand::Error otherwise.
std::optional<double> parse_frequency_cutoff(const std::string& text, double dt);

/// The end of a maneuver: the rest state the model's controllers declare
/// (Controller::rest_state, core/api/controller.hpp).
struct ManeuverEnd {
  std::string controller;  ///< the declaring controller's (or load's) name
  std::string root;        ///< the node turned about
  int root_node = -1;      ///< its index in Model::nodes
  double angle = 0.0;      ///< the rigid rotation of the rest state
  double time = 0.0;       ///< T: at rest from then on
};
/// None when no controller declares a rest state; throws strand::Error naming them when more
/// than one does (which rest would be meant?) or when the declared pivot is not a DOF.
std::optional<ManeuverEnd> find_maneuver_end(const Model& model);

/// The reference configuration rotated rigidly by `angle` about node `root` (an index in
/// Model::nodes), at rest: every node moved to R(angle)(x − x_root) + x_root (ux, uy), every
/// rotation DOF (rz) set to `angle`. Throws strand::Error for another DOF name or when a
/// fixed DOF would move.
State rigidly_rotated_rest_state(const System& system, int root, double angle, double t);

/// The state the stability analysis linearizes about by default: the maneuver's final rest
/// state (rigidly rotated, at rest) at t = T + 1, after the path has come to rest. Without a
/// declared rest state: the initial state at t = 0.
State default_linearization_state(const System& system);

}  // namespace strand
