#pragma once
// Banded LU backend: for matrices whose nonzeros lie near the diagonal, as the natural node
// order of a chain of beam elements gives, save for a few "border" equations whose rows or
// columns reach far from it (a controller that applies a root torque from the tip's motion).
//
// Every equation keeps its own number. The band holds A's entries near the diagonal, those
// of the border rows and columns included; the entries outside it (the far entries, all in
// border rows or columns) have a slot of their own. Factoring moves the border's rows and
// columns out of the band into A21 (k×n), A12 (n×k) and A22 (k×k) and leaves a unit row and
// column in their place, so that the band holds Ã11, the interior block A11 with an identity
// on the border equations. Then, by blocks: Ã11 = P L U in the band (LAPACK's dgbtf2
// algorithm, partial pivoting inside the band, written out so that the short columns of a
// narrow band are not spent in BLAS calls), and in the same forward pass Z = L⁻¹ P A12 and
// Wᵀ = A21 U⁻¹ (column j of U is complete when step j starts), so that the Schur complement
// S = A22 − Wᵀ Z (dense LU) costs no band solve; a solve is then one forward and one back
// substitution: y = L⁻¹ P b1, x2 = S⁻¹ (b2 − Wᵀ y), x1 = U⁻¹ (y − Z x2).
// O(n·kl·(kl + ku) + k·n·(kl + ku)) work, (2kl + ku + 1)·n + 2·k·n storage, no fill outside
// the band, and no state carried from one factorization to the next.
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
/// bandwidths of the entries between the other equations (in the matrix's own numbering).
struct BandStructure {
  std::vector<int> border;
  Bandwidth band;
  /// Doubles the factorization stores: the band and the border's n×k blocks (three counted,
  /// A12, A21 and the fallback's copy).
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
  /// Chooses the border (band_structure_of), finds the far entries and allocates the storage.
  void analyze(const SparseMatrix& a) override;
  /// Copies A into the band and the far slots and factors it. False when a pivot is zero or
  /// not finite, or when min|u_jj| / max|u_jj| over U and the Schur complement's U is below
  /// 1e-14 (KLU's rcond estimate, so both backends call the same matrices singular). When A11
  /// alone is singular by that test but A has a border (A may still be regular: the border
  /// may be what holds a hinge), A is factored by UMFPACK instead.
  bool factorize(const SparseMatrix& a) override;
  void solve(const Vector& b, Vector& x) override;

  // --- band assembly: a caller that writes A straight into the band and the far slots -------
  /// True after analyze(): band_values() and far_value() may take A in place of the copy that
  /// factorize(A) makes.
  bool band_assembly_possible() const { return size_ >= 0; }
  /// Entry (i, j) with in_band(i, j) goes to band_values()[j·band_stride() + band_diagonal() + i − j];
  /// every other band value must be zero (the kl rows on top of each column, which take the
  /// fill, included). The border's rows and columns are in the band like any other.
  double* band_values() { return lu_; }
  std::size_t band_stride() const { return ld_; }
  int band_diagonal() const { return kv_; }
  bool in_band(int i, int j) const { return i - j <= band_.lower && j - i <= band_.upper; }
  /// True when the band is larger than a core's cache: streamed from memory, its passes
  /// prefetch it (the hardware prefetcher stops at every 4 KiB page, 32 columns of a beam's band).
  bool band_streamed() const;
  /// How many columns ahead the passes over a streamed band prefetch it (the band's
  /// assembly, System::start_band_columns, included).
  static constexpr std::ptrdiff_t kPrefetchColumns = 48;
  /// The slot of an analysed entry outside the band (a far entry), nullptr for any other.
  double* far_value(int i, int j);
  /// The far entries, in the analysed pattern's column order, and their values.
  int far_count() const { return static_cast<int>(far_row_.size()); }
  int far_row(int f) const { return far_row_[static_cast<std::size_t>(f)]; }
  int far_column(int f) const { return far_column_[static_cast<std::size_t>(f)]; }
  double* far_values() { return far_values_.data(); }
  /// Factors A as the caller assembled it, in place; as factorize() otherwise. With b, also
  /// solves A x = b: the forward substitution runs with the elimination, while each column is
  /// in cache (x as solve() gives it; unspecified when A is singular).
  bool factorize_assembled(const Vector* b = nullptr, Vector* x = nullptr);

  /// The bandwidths of the entries between non-border equations and the border equations.
  Bandwidth bandwidth() const { return band_; }
  const std::vector<int>& border() const { return border_; }
  /// True when the last factorization fell back to UMFPACK.
  bool used_fallback() const { return use_fallback_; }

 private:
  // Column j of the band holds A(i, j) for j − ku − kl <= i <= j + kl at lu_[j·ld + kv + i − j],
  // kv = ku + kl (the top kl rows of each column take the fill-in that row interchanges bring
  // into U). Factored, it holds U's column above the diagonal, 1 / U(j, j) on it, and L's below.
  double& at(int i, int j) { return lu_[static_cast<std::size_t>(j) * ld_ + kv_ + i - j]; }
  const double& at(int i, int j) const { return lu_[static_cast<std::size_t>(j) * ld_ + kv_ + i - j]; }
  bool bordered() const { return !border_.empty(); }
  /// Band and far slots from a compressed matrix of the analysed pattern.
  void load(const SparseMatrix& a);
  /// Moves the border's rows and columns out of the band and the far slots into A12 (z_),
  /// A21 (w_) and A22 (schur_), leaving unit rows and columns; with y, moves y's border
  /// entries into border_rhs_.
  void extract_border(double* y);
  /// Factors Ã11 in the band; false on a zero or non-finite pivot. Updates the pivot extremes.
  /// With y, applies each step's row interchange and elimination to y as well (L y = P y);
  /// with a border, to Z and W too.
  /// With source (no border only), y's entries are taken from source as the elimination first
  /// reaches them: y need not hold them on entry (and may be source itself).
  bool factor_band(double* y, const double* source = nullptr);
  /// factor_band with the bandwidths of `band` (compile-time constants where they are common).
  template <class Band>
  bool factor_band_in(Band band, double* y, const double* source);
  /// Factors the loaded band and the border; `original` is A for the fallback (nullptr: built
  /// from the saved copy of the assembled values).
  bool factor_loaded(const SparseMatrix* original, double* y, const double* source = nullptr);
  bool factor_with_fallback(const SparseMatrix* original);
  /// L y = P y with the band factors.
  void forward_substitute(double* y) const;
  /// From y = L⁻¹ P b (border entries zero, b's border entries in border_rhs_): x = A⁻¹ b in y.
  void finish_solve(double* y);
  void back_substitute(double* y) const;

  Bandwidth band_;
  int size_ = -1;
  int nonzeros_ = -1;
  int kv_ = 0;
  int u_upper_ = 0;  ///< U's upper bandwidth after the last factorization: ku plus the farthest row interchange
  std::size_t ld_ = 0;
  std::vector<double> lu_storage_;  ///< the band, and a cache line's room to place it in (lu_)
  double* lu_ = nullptr;
  std::size_t lu_size_ = 0;
  std::vector<int> pivot_row_;  ///< row interchanged with row j at step j
  double smallest_pivot_ = 0.0, largest_pivot_ = 0.0;
  // The far entries (outside the band), in column order of the analysed pattern.
  std::vector<int> far_row_, far_column_;
  std::vector<double> far_values_;
  // The border (empty for a plain band): its equations, every equation's border index (−1 off
  // it), A12 overwritten by Z (column-major n×k), A21 overwritten by W (row-major k×n),
  // S (A22 first) and its LU.
  std::vector<int> border_;
  std::vector<int> border_index_;
  std::vector<double> z_;
  std::vector<double> w_;
  Matrix schur_;
  Eigen::PartialPivLU<Matrix> schur_lu_;
  Vector border_rhs_, x2_;
  // The fallback: the analysed pattern and, for an assembled matrix, its values as assembled.
  SparseMatrix pattern_;
  std::vector<double> saved_band_, saved_far_;
  std::unique_ptr<LinearSolver> fallback_;  ///< UMFPACK, created when A11 first proves singular
  bool use_fallback_ = false;
  bool factorized_ = false;
};

}  // namespace strand
