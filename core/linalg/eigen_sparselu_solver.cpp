#include "core/linalg/eigen_sparselu_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "core/api/error.hpp"

namespace strand {

namespace {

// Below this pivot ratio the factors count as singular (same rule as the other backends).
constexpr double kSingularPivotRatio = 1e-14;

}  // namespace

void EigenSparseLuSolver::analyze(const SparseMatrix& a) {
  if (a.rows() != a.cols() || !a.isCompressed())
    throw Error("sparselu: analyze needs a square compressed matrix");
  factorized_ = false;
  size_ = static_cast<int>(a.rows());
  nonzeros_ = static_cast<int>(a.nonZeros());
  lu_.analyzePattern(a);
  analyzed_ = true;
}

bool EigenSparseLuSolver::factorize(const SparseMatrix& a) {
  if (!analyzed_) throw Error("sparselu: factorize called before analyze");
  if (a.rows() != size_ || a.cols() != size_ || a.nonZeros() != nonzeros_ || !a.isCompressed())
    throw Error("sparselu: factorize got a matrix whose pattern differs from the analyzed one");
  lu_.factorize(a);
  // Rounding can leave a tiny pivot instead of an exact zero on a singular A, which
  // info() does not report: check the pivot ratio too (NaN fails the comparison).
  factorized_ = lu_.info() == Eigen::Success && pivot_ratio() >= kSingularPivotRatio;
  return factorized_;
}

double EigenSparseLuSolver::pivot_ratio() const {
  // U's diagonal is stored in the supernodes of L, as in SparseLU::logAbsDeterminant().
  const auto& supernodes = lu_.matrixL().m_mapL;
  using Supernodes = std::remove_cvref_t<decltype(supernodes)>;
  double smallest = std::numeric_limits<double>::infinity();
  double largest = 0.0;
  for (int col = 0; col < size_; ++col)
    for (Supernodes::InnerIterator it(supernodes, col); it; ++it)
      if (it.row() == col) {
        const double pivot = std::abs(it.value());
        if (!std::isfinite(pivot)) return std::numeric_limits<double>::quiet_NaN();
        smallest = std::min(smallest, pivot);
        largest = std::max(largest, pivot);
        break;
      }
  return size_ == 0 ? 1.0 : smallest / largest;
}

void EigenSparseLuSolver::solve(const Vector& b, Vector& x) {
  if (!factorized_) throw Error("sparselu: solve called without a successful factorization");
  if (b.size() != size_) throw Error("sparselu: right-hand side has the wrong size");
  x = lu_.solve(b);
}

}  // namespace strand
