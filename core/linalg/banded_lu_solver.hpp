#pragma once
// Banded LU backend: for matrices whose nonzeros lie near the diagonal, as the natural node
// order of a chain of beam elements gives, save for a few "border" equations whose rows or
// columns reach far from it (a controller that applies a root torque from the tip's motion).
// The border equations are ordered last, so that A = [A11 A12; A21 A22] with A11 banded, and
// A is factored by blocks: A11 = P L U in the band (LAPACK's dgbtf2 algorithm, partial
// pivoting inside the band, written out so that the short columns of a narrow band are not
// spent in BLAS calls), W = A11⁻¹ A12, and the k×k Schur complement S = A22 − A21 W by dense
// LU. O(n·kl·(kl + ku) + k·n·(2 kl + ku)) work, (2kl + ku + 1)·n + 3·k·n storage, no fill
// outside the band, and no state carried from one factorization to the next.
#include <memory>
#include <vector>

#include <Eigen/LU>

#include "core/linalg/linear_solver.hpp"

namespace strand {

/// Lower and upper bandwidths of a square matrix's pattern: A(i, j) = 0 for i − j > lower or
/// j − i > upper.
struct Bandwidth {
  int lower = 0;
  int upper = 0;
};
Bandwidth bandwidth_of(const SparseMatrix& a);

/// How a pattern is split for the banded LU: the border equations (ascending) and the
/// bandwidths of the pattern of the other equations, kept in their order.
struct BandStructure {
  std::vector<int> border;
  Bandwidth band;
  /// Doubles the factorization stores: the band and the border's three n×k blocks.
  double storage(int size) const;
};
/// At most this many border equations.
constexpr int kMaxBorderEquations = 8;
/// The border that minimizes BandStructure::storage, chosen greedily: while the interior has an
/// entry far from the diagonal, one of its two equations (the one leaving the narrower band)
/// joins the border; the best of these nested borders wins (none when the band is already
/// narrow: at most 3 band entries per nonzero).
BandStructure band_structure_of(const SparseMatrix& a);

class BandedLuSolver final : public LinearSolver {
 public:
  BandedLuSolver();
  ~BandedLuSolver() override;
  std::string name() const override { return "banded"; }
  /// Chooses the border (band_structure_of) and allocates the storage.
  void analyze(const SparseMatrix& a) override;
  /// Copies A into the band and the border blocks and factors it. False when a pivot is zero
  /// or not finite, or when min|u_jj| / max|u_jj| over U and the Schur complement's U is below
  /// 1e-14 (KLU's rcond estimate, so both backends call the same matrices singular). When A11
  /// alone is singular by that test but A has a border (A may still be regular: the border
  /// may be what holds a hinge), A is factored by KLU instead.
  bool factorize(const SparseMatrix& a) override;
  void solve(const Vector& b, Vector& x) override;

  // --- band assembly: a caller that writes A straight into the band, without a border --------
  /// True after analyze() found no border: band_values() may then take A in place of the copy
  /// that factorize(A) makes.
  bool band_assembly_possible() const { return size_ >= 0 && border_.empty(); }
  /// Entry (i, j) of A goes to band_values()[j·band_stride() + band_diagonal() + i − j]; every
  /// other value must be zero (the kl rows on top of each column, which take the fill, included).
  double* band_values() { return lu_.data(); }
  std::size_t band_stride() const { return ld_; }
  int band_diagonal() const { return kv_; }
  /// Factors the band as the caller assembled it, in place; as factorize() otherwise. With b,
  /// also solves A x = b: the forward substitution runs with the elimination, while each
  /// column is in cache (x as solve() gives it; unspecified when A is singular).
  bool factorize_assembled(const Vector* b = nullptr, Vector* x = nullptr);

  /// The interior's bandwidths and the border equations (original numbering).
  Bandwidth bandwidth() const { return band_; }
  const std::vector<int>& border() const { return border_; }
  /// True when the last factorization fell back to KLU.
  bool used_fallback() const { return use_fallback_; }

 private:
  // Column r of the band (interior position r) holds A11(i, r) for r − ku − kl <= i <= r + kl
  // at lu_[r·ld + kv + i − r], kv = ku + kl (the top kl rows of each column take the fill-in
  // that row interchanges bring into U).
  double& at(int i, int j) { return lu_[static_cast<std::size_t>(j) * ld_ + kv_ + i - j]; }
  const double& at(int i, int j) const { return lu_[static_cast<std::size_t>(j) * ld_ + kv_ + i - j]; }
  /// Zeroes interior column r of the band and copies A's entries of that column into it (and
  /// the border rows' entries into A21).
  void load_column(const SparseMatrix& a, int r);
  /// Copies A's border columns into A12 and A22.
  void load_border_columns(const SparseMatrix& a);
  /// Factors A11 in the band, loading A's columns into it as it goes (none: the band holds A11
  /// already); false on a zero or non-finite pivot. Updates the pivot extremes.
  /// With y, applies each step's row interchange and elimination to y as well (L y = P y).
  bool factor_band(const SparseMatrix* a, double* y = nullptr);
  /// y = A11⁻¹ y with the band factors (y in interior positions): L y = P y, then U y = y.
  void band_solve(double* y) const;
  void back_substitute(double* y) const;
  bool factor_with_fallback(const SparseMatrix& a);

  Bandwidth band_;
  int size_ = -1;
  int interior_ = 0;  ///< m = n − k
  int nonzeros_ = -1;
  int kv_ = 0;
  int u_upper_ = 0;  ///< U's upper bandwidth after the last factorization: ku plus the farthest row interchange
  std::size_t ld_ = 0;
  std::vector<double> lu_;
  std::vector<int> pivot_row_;  ///< row interchanged with row j at step j
  std::vector<double> inverse_pivot_;  ///< 1 / U(j, j)
  double smallest_pivot_ = 0.0, largest_pivot_ = 0.0;
  // The border (empty for a plain band): its equations, every equation's position (interior
  // 0..m−1 in order, then the border), the interior's equations, A12 overwritten by W
  // (column-major m×k), A21 (row-major k×m), S (A22 first) and its LU.
  std::vector<int> border_;
  std::vector<int> position_;
  std::vector<int> interior_equation_;
  std::vector<double> w_;
  std::vector<double> a21_;
  Matrix schur_;
  Eigen::PartialPivLU<Matrix> schur_lu_;
  std::vector<double> y_;  ///< solve's interior work vector
  Vector z_, x2_;          ///< solve's border work vectors
  std::unique_ptr<LinearSolver> fallback_;  ///< KLU, created when A11 first proves singular
  bool use_fallback_ = false;
  bool factorized_ = false;
};

}  // namespace strand
