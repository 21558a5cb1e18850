#include "core/linalg/umfpack_solver.hpp"

#include <string>

#include "core/api/error.hpp"

namespace strand {

namespace {

// Below this pivot ratio the factors are treated as singular (same rule as the other backends).
constexpr double kSingularPivotRatio = 1e-14;

}  // namespace

UmfpackSolver::UmfpackSolver() {
  umfpack_di_defaults(control_);
  // No iterative refinement: solve() only has the factors, not A (the caller may already have
  // reassembled A), and Newton iterations correct the residual anyway.
  control_[UMFPACK_IRSTEP] = 0;
  control_[UMFPACK_PRL] = 0;
}

UmfpackSolver::~UmfpackSolver() {
  free_numeric();
  free_symbolic();
}

void UmfpackSolver::free_numeric() {
  if (numeric_ != nullptr) umfpack_di_free_numeric(&numeric_);
}

void UmfpackSolver::free_symbolic() {
  if (symbolic_ != nullptr) umfpack_di_free_symbolic(&symbolic_);
}

void UmfpackSolver::analyze(const SparseMatrix& a) {
  if (a.rows() != a.cols() || !a.isCompressed())
    throw Error("umfpack: analyze needs a square compressed matrix");
  free_numeric();
  free_symbolic();
  size_ = static_cast<int>(a.rows());
  nonzeros_ = static_cast<int>(a.nonZeros());
  const int status = umfpack_di_symbolic(size_, size_, a.outerIndexPtr(), a.innerIndexPtr(),
                                         a.valuePtr(), &symbolic_, control_, info_);
  if (status != UMFPACK_OK) {
    free_symbolic();
    throw Error("umfpack: symbolic analysis failed (status " + std::to_string(status) + ")");
  }
  solve_int_workspace_.resize(static_cast<std::size_t>(size_));
  solve_workspace_.resize(static_cast<std::size_t>(size_));  // n doubles without refinement
}

bool UmfpackSolver::factorize(const SparseMatrix& a) {
  if (symbolic_ == nullptr) throw Error("umfpack: factorize called before analyze");
  if (a.rows() != size_ || a.cols() != size_ || a.nonZeros() != nonzeros_ || !a.isCompressed())
    throw Error("umfpack: factorize got a matrix whose pattern differs from the analyzed one");
  free_numeric();
  const int status = umfpack_di_numeric(a.outerIndexPtr(), a.innerIndexPtr(), a.valuePtr(),
                                        symbolic_, &numeric_, control_, info_);
  if (status != UMFPACK_OK && status != UMFPACK_WARNING_singular_matrix) {
    free_numeric();
    throw Error("umfpack: numeric factorization failed (status " + std::to_string(status) + ")");
  }
  // The negated test also catches a NaN ratio from non-finite entries.
  if (status == UMFPACK_WARNING_singular_matrix || !(info_[UMFPACK_RCOND] >= kSingularPivotRatio)) {
    free_numeric();
    return false;
  }
  return true;
}

void UmfpackSolver::solve(const Vector& b, Vector& x) {
  if (numeric_ == nullptr) throw Error("umfpack: solve called without a successful factorization");
  if (b.size() != size_) throw Error("umfpack: right-hand side has the wrong size");
  x.resize(size_);
  // A is not needed without iterative refinement, hence the null pattern/value pointers.
  const int status =
      umfpack_di_wsolve(UMFPACK_A, nullptr, nullptr, nullptr, x.data(), b.data(), numeric_,
                        control_, info_, solve_int_workspace_.data(), solve_workspace_.data());
  if (status != UMFPACK_OK)
    throw Error("umfpack: solve failed (status " + std::to_string(status) + ")");
}

}  // namespace strand
