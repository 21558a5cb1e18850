#pragma once
// Natural frequencies and mode shapes of the discrete system linearized about a state:
//
//   K φ = λ M φ,   λ = ω²,   K = ∂P/∂d − ∂F/∂d  (System::evaluate with coefficients {0, 0, 1}),
//
// so the stiffness of loads and controllers is included; M is the constant mass matrix.
// Two paths:
//   dense    all n modes. K symmetric to round-off: Eigen's GeneralizedSelfAdjointEigenSolver
//            (real λ, M-orthonormal φ). Otherwise the general eigenproblem of M⁻¹K (Eigen's
//            EigenSolver): λ and φ may be complex and are reported as such.
//   spectra  the `count` modes of smallest |λ| by shift-invert Lanczos/Arnoldi (Spectra)
//            about a shift σ: the operator (K − σM)⁻¹M has eigenvalues ν = 1/(λ − σ), the
//            largest |ν| being the λ nearest σ. K − σM is factored by a strand LinearSolver.
// Modes come sorted by ascending |ω| (= √|λ|), rigid-body modes first.
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "core/scenario/scenario.hpp"
#include "core/assembly/system.hpp"

namespace strand {

enum class ModalMethod { automatic, dense, spectra };

/// "auto", "dense", "spectra"; parse throws strand::Error for anything else.
std::string to_string(ModalMethod method);
ModalMethod parse_modal_method(const std::string& name);

struct ModalOptions {
  int count = 10;  ///< modes wanted (smallest |ω|); the dense path clamps it to n
  ModalMethod method = ModalMethod::automatic;
  /// automatic: dense up to this many equations, Spectra above (docs/validation/beam_modes.md
  /// has the timings behind the number).
  int dense_limit = 600;
  /// σ for Spectra, in units of λ = ω². Default: −1e-6 · max_i K_ii/M_ii, a little below zero
  /// on the scale of the stiffest equation, so that K − σM is regular with rigid-body modes.
  std::optional<double> shift;
  /// A mode is rigid when |ω| ≤ rigid_tolerance · max |ω| over the retained modes.
  double rigid_tolerance = 1e-4;
  /// K is symmetric when max|K − Kᵀ| ≤ symmetry_tolerance · max|K|.
  double symmetry_tolerance = 1e-12;
  std::string solver = "auto";  ///< linear solver for K − σM (Spectra path)
};

struct Mode {
  std::complex<double> eigenvalue;  ///< λ = ω²
  std::complex<double> omega;       ///< ω = √λ, principal root (Re ω ≥ 0)
  bool rigid = false;
  Vector shape;       ///< Re φ in equation space, φᴴ M φ = 1, largest component real > 0
  Vector shape_imag;  ///< Im φ; empty for a real mode

  bool is_real() const { return eigenvalue.imag() == 0.0; }
  double frequency() const;  ///< f = Re ω / 2π
  double period() const;     ///< T = 2π / Re ω (infinity when Re ω = 0)
};

struct ModalResult {
  std::vector<Mode> modes;  ///< ascending |ω|
  ModalMethod method = ModalMethod::dense;  ///< the path taken
  int equations = 0;
  bool symmetric = true;
  double asymmetry = 0.0;        ///< max|K − Kᵀ| / max|K|
  double rigid_tolerance = 0.0;  ///< ModalOptions::rigid_tolerance used
  double rigid_threshold = 0.0;  ///< |ω| at or below which a mode is flagged rigid
  double shift = 0.0;            ///< σ (Spectra path)
  int iterations = 0;            ///< restarts of the Spectra iteration
};

/// Modal analysis about the state (t, d, v).
ModalResult modal_analysis(System& system, double t, const Vector& d, const Vector& v,
                           const ModalOptions& options);
/// About the system's initial state at t = 0 (the reference configuration unless the
/// scenario's initial_conditions displace it).
ModalResult modal_analysis(System& system, const ModalOptions& options);

/// The comparison of one modal_checks: entry with the computed modes.
struct ModalCheckResult {
  const ModalCheckSpec* spec = nullptr;
  double value = 0.0;  ///< NaN when the mode was not computed
  double abs_error = 0.0;
  double rel_error = 0.0;
  bool passed = false;
};

std::vector<ModalCheckResult> evaluate_modal_checks(const std::vector<ModalCheckSpec>& specs,
                                                    const ModalResult& result);
/// "modal check NAME: mode 2 period = v, expected e (abs err, rel err) PASS [source]".
std::string format_modal_check(const ModalCheckResult& r);

}  // namespace strand
