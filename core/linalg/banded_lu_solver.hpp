#pragma once
// Banded LU backend: for matrices whose nonzeros lie near the diagonal, as the natural node
// order of a chain of beam elements gives. The factorization is LAPACK's dgbtf2 algorithm
// (partial pivoting inside the band), written out so that the short columns of a narrow band
// are not spent in BLAS calls: O(n·kl·(kl + ku)) work, (2kl + ku + 1)·n storage, no fill
// outside the band, and no state carried from one factorization to the next.
#include <vector>

#include "core/linalg/linear_solver.hpp"

namespace strand {

/// Lower and upper bandwidths of a square matrix's pattern: A(i, j) = 0 for i − j > lower or
/// j − i > upper.
struct Bandwidth {
  int lower = 0;
  int upper = 0;
};
Bandwidth bandwidth_of(const SparseMatrix& a);

class BandedLuSolver final : public LinearSolver {
 public:
  std::string name() const override { return "banded"; }
  /// Measures the bandwidths of A's pattern and allocates the band storage.
  void analyze(const SparseMatrix& a) override;
  /// Copies A into the band and factors it. False when a pivot is zero or not finite, or when
  /// min|u_jj| / max|u_jj| < 1e-14 (KLU's rcond estimate, so both backends call the same
  /// matrices singular).
  bool factorize(const SparseMatrix& a) override;
  void solve(const Vector& b, Vector& x) override;

  Bandwidth bandwidth() const { return band_; }

 private:
  // Column j of the band holds A(i, j) for j − ku − kl <= i <= j + kl at
  // lu_[j·ld + kv + i − j], kv = ku + kl (the top kl rows of each column take the fill-in
  // that row interchanges bring into U).
  double& at(int i, int j) { return lu_[static_cast<std::size_t>(j) * ld_ + kv_ + i - j]; }
  /// Zeroes column j of the band and copies A's column j into it.
  void load_column(const SparseMatrix& a, int j);

  Bandwidth band_;
  int size_ = -1;
  int nonzeros_ = -1;
  int kv_ = 0;
  int u_upper_ = 0;  ///< U's upper bandwidth after the last factorization: ku plus the farthest row interchange
  std::size_t ld_ = 0;
  std::vector<double> lu_;
  std::vector<int> pivot_row_;  ///< row interchanged with row j at step j
  std::vector<double> inverse_pivot_;  ///< 1 / U(j, j)
  bool factorized_ = false;
};

}  // namespace strand
