#include "core/linalg/banded_lu_solver.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace strand {

namespace {

// As KluSolver's kSingularPivotRatio: below it the factors count as singular.
constexpr double kSingularPivotRatio = 1e-14;

}  // namespace

Bandwidth bandwidth_of(const SparseMatrix& a) {
  Bandwidth b;
  for (int j = 0; j < a.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(a, j); it; ++it) {
      b.lower = std::max(b.lower, static_cast<int>(it.row()) - j);
      b.upper = std::max(b.upper, j - static_cast<int>(it.row()));
    }
  return b;
}

void BandedLuSolver::analyze(const SparseMatrix& a) {
  if (a.rows() != a.cols() || !a.isCompressed())
    throw Error("banded: analyze needs a square compressed matrix");
  factorized_ = false;
  size_ = static_cast<int>(a.rows());
  nonzeros_ = static_cast<int>(a.nonZeros());
  band_ = bandwidth_of(a);
  kv_ = band_.upper + band_.lower;
  ld_ = static_cast<std::size_t>(kv_ + band_.lower + 1);
  lu_.assign(ld_ * static_cast<std::size_t>(size_), 0.0);
  pivot_row_.assign(static_cast<std::size_t>(size_), 0);
  inverse_pivot_.assign(static_cast<std::size_t>(size_), 0.0);
}

void BandedLuSolver::load_column(const SparseMatrix& a, int j) {
  double* column = &lu_[static_cast<std::size_t>(j) * ld_];
  std::fill(column, column + ld_, 0.0);
  for (int k = a.outerIndexPtr()[j]; k < a.outerIndexPtr()[j + 1]; ++k) at(a.innerIndexPtr()[k], j) = a.valuePtr()[k];
}

bool BandedLuSolver::factorize(const SparseMatrix& a) {
  if (size_ < 0) throw Error("banded: factorize called before analyze");
  if (a.rows() != size_ || a.cols() != size_ || a.nonZeros() != nonzeros_ || !a.isCompressed())
    throw Error("banded: factorize got a matrix whose pattern differs from the analyzed one");
  factorized_ = false;
  const int n = size_, kl = band_.lower, ku = band_.upper;
  // Columns enter the band just before the first elimination step that can reach them
  // (step j updates columns up to j + kv), so each is copied while it is still in cache.
  for (int c = 0; c < std::min(kv_, n); ++c) load_column(a, c);

  double smallest = INFINITY, largest = 0.0;
  int farthest_pivot = 0;
  int last_column = 0;  // the last column the row interchanges so far reach (ju in dgbtf2)
  for (int j = 0; j < n; ++j) {
    if (j + kv_ < n) load_column(a, j + kv_);
    const int below = std::min(kl, n - 1 - j);  // subdiagonal entries of column j
    double* column = &at(j, j);                // column[r] = A(j + r, j)
    int pivot = 0;
    for (int r = 1; r <= below; ++r)
      if (std::abs(column[r]) > std::abs(column[pivot])) pivot = r;
    pivot_row_[static_cast<std::size_t>(j)] = j + pivot;
    farthest_pivot = std::max(farthest_pivot, pivot);
    const double u = column[pivot];
    if (!std::isfinite(u) || u == 0.0) return false;
    smallest = std::min(smallest, std::abs(u));
    largest = std::max(largest, std::abs(u));
    last_column = std::max(last_column, std::min(j + ku + pivot, n - 1));
    if (pivot != 0)  // swap rows j and j + pivot in columns j..last_column
      for (int c = j; c <= last_column; ++c) std::swap(at(j, c), at(j + pivot, c));
    const double inverse = 1.0 / u;
    inverse_pivot_[static_cast<std::size_t>(j)] = inverse;
    if (below == 0) continue;
    for (int r = 1; r <= below; ++r) column[r] *= inverse;  // the multipliers L(j + r, j)
    for (int c = j + 1; c <= last_column; ++c) {
      double* target = &at(j, c);  // target[r] = A(j + r, c)
      const double f = target[0];
      if (f == 0.0) continue;
      for (int r = 1; r <= below; ++r) target[r] -= column[r] * f;
    }
  }
  // Row interchanges reach U's columns up to ku + pivot beyond the diagonal: without them U
  // has A's upper bandwidth, and the solve skips the fill rows, which stay zero.
  u_upper_ = std::min(kv_, ku + farthest_pivot);
  factorized_ = smallest / largest >= kSingularPivotRatio;
  return factorized_;
}

void BandedLuSolver::solve(const Vector& b, Vector& x) {
  if (!factorized_) throw Error("banded: solve called without a successful factorization");
  if (b.size() != size_) throw Error("banded: right-hand side has the wrong size");
  const int n = size_, kl = band_.lower;
  x = b;
  double* y = x.data();
  for (int j = 0; j < n; ++j) {  // L y = P b, interchanges applied as they were made
    const int p = pivot_row_[static_cast<std::size_t>(j)];
    if (p != j) std::swap(y[p], y[j]);
    const int below = std::min(kl, n - 1 - j);
    const double* column = &at(j, j);
    for (int r = 1; r <= below; ++r) y[j + r] -= column[r] * y[j];
  }
  for (int j = n - 1; j >= 0; --j) {  // U x = y by columns; U has upper bandwidth u_upper ≤ kv
    const double* column = &at(j, j);  // column[-s] = U(j − s, j)
    const double xj = y[j] * inverse_pivot_[static_cast<std::size_t>(j)];
    y[j] = xj;
    const int above = std::min(u_upper_, j);
    for (int s = 1; s <= above; ++s) y[j - s] -= column[-s] * xj;
  }
}

}  // namespace strand
