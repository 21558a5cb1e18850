#include "core/linalg/dense_lu_solver.hpp"

#include "core/api/error.hpp"

namespace strand {

namespace {

// Below this reciprocal condition estimate the factors count as singular.
constexpr double kSingularRcond = 1e-14;

}  // namespace

void DenseLuSolver::analyze(const SparseMatrix& a) {
  if (a.rows() != a.cols()) throw Error("dense: analyze needs a square matrix");
  factorized_ = false;
  size_ = static_cast<int>(a.rows());
  dense_.setZero(size_, size_);
  lu_ = Eigen::PartialPivLU<Matrix>(size_);  // preallocates, so compute() does not allocate
}

bool DenseLuSolver::factorize(const SparseMatrix& a) {
  if (size_ < 0) throw Error("dense: factorize called before analyze");
  if (a.rows() != size_ || a.cols() != size_)
    throw Error("dense: factorize got a matrix of another size than the analyzed one");
  dense_.setZero();
  for (int col = 0; col < size_; ++col)
    for (SparseMatrix::InnerIterator it(a, col); it; ++it) dense_(it.row(), col) = it.value();
  lu_.compute(dense_);
  const auto pivots = lu_.matrixLU().diagonal();
  // allFinite() rejects NaN/Inf; the zero test catches the pivots Eigen skips on singular A.
  factorized_ =
      pivots.allFinite() && (pivots.array() != 0.0).all() && lu_.rcond() >= kSingularRcond;
  return factorized_;
}

void DenseLuSolver::solve(const Vector& b, Vector& x) {
  if (!factorized_) throw Error("dense: solve called without a successful factorization");
  if (b.size() != size_) throw Error("dense: right-hand side has the wrong size");
  x = lu_.solve(b);
}

}  // namespace strand
