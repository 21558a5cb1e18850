#include "core/linalg/klu_solver.hpp"

#include <string>

#include "core/api/error.hpp"

namespace strand {

namespace {

// Below this pivot ratio min|u_ii|/max|u_ii| the reused pivot order has lost too much
// accuracy (a tiny pivot eps gives ratio ~eps^2 and element growth ~1/eps, so 1e-12 allows a
// growth of ~1e6): factor again with fresh pivoting.
constexpr double kRefactorMinPivotRatio = 1e-12;
// Below this pivot ratio even freshly pivoted factors are treated as singular.
constexpr double kSingularPivotRatio = 1e-14;

// KLU's prototypes take non-const pointers but never write through Ap, Ai, Ax.
int* mutable_ptr(const int* p) { return const_cast<int*>(p); }
double* mutable_ptr(const double* p) { return const_cast<double*>(p); }

}  // namespace

KluSolver::KluSolver() { klu_defaults(&common_); }

KluSolver::~KluSolver() {
  free_numeric();
  if (symbolic_ != nullptr) klu_free_symbolic(&symbolic_, &common_);
}

void KluSolver::free_numeric() {
  if (numeric_ != nullptr) klu_free_numeric(&numeric_, &common_);
  factorized_ = false;
}

void KluSolver::analyze(const SparseMatrix& a) {
  if (a.rows() != a.cols() || !a.isCompressed())
    throw Error("klu: analyze needs a square compressed matrix");
  free_numeric();
  if (symbolic_ != nullptr) klu_free_symbolic(&symbolic_, &common_);
  size_ = static_cast<int>(a.rows());
  nonzeros_ = static_cast<int>(a.nonZeros());
  symbolic_ =
      klu_analyze(size_, mutable_ptr(a.outerIndexPtr()), mutable_ptr(a.innerIndexPtr()), &common_);
  if (symbolic_ == nullptr)
    throw Error("klu: symbolic analysis failed (status " + std::to_string(common_.status) + ")");
}

bool KluSolver::factorize(const SparseMatrix& a) {
  if (symbolic_ == nullptr) throw Error("klu: factorize called before analyze");
  if (a.rows() != size_ || a.cols() != size_ || a.nonZeros() != nonzeros_ || !a.isCompressed())
    throw Error("klu: factorize got a matrix whose pattern differs from the analyzed one");
  factorized_ = (numeric_ != nullptr && refactor_with_reused_pivots(a)) || factor_fresh(a);
  return factorized_;
}

bool KluSolver::refactor_with_reused_pivots(const SparseMatrix& a) {
  const int ok = klu_refactor(mutable_ptr(a.outerIndexPtr()), mutable_ptr(a.innerIndexPtr()),
                              mutable_ptr(a.valuePtr()), symbolic_, numeric_, &common_);
  if (!ok) {
    // A zero pivot in the old order does not mean A is singular: let fresh pivoting decide.
    if (common_.status == KLU_SINGULAR) return false;
    throw Error("klu: refactorization failed (status " + std::to_string(common_.status) + ")");
  }
  return pivot_ratio() >= kRefactorMinPivotRatio;
}

bool KluSolver::factor_fresh(const SparseMatrix& a) {
  free_numeric();
  numeric_ = klu_factor(mutable_ptr(a.outerIndexPtr()), mutable_ptr(a.innerIndexPtr()),
                        mutable_ptr(a.valuePtr()), symbolic_, &common_);
  ++fresh_factorizations_;
  if (numeric_ == nullptr) {
    if (common_.status == KLU_SINGULAR) return false;
    throw Error("klu: factorization failed (status " + std::to_string(common_.status) + ")");
  }
  if (!(pivot_ratio() >= kSingularPivotRatio)) {  // also catches NaN from non-finite entries
    // Pivots chosen on a (near-)singular matrix make a poor order to reuse.
    free_numeric();
    return false;
  }
  fresh_values_.assign(a.valuePtr(), a.valuePtr() + a.nonZeros());
  return true;
}

std::vector<double> KluSolver::save_state() const {
  if (numeric_ == nullptr) return {};
  return fresh_values_;
}

void KluSolver::restore_state(const SparseMatrix& pattern, std::span<const double> state) {
  if (symbolic_ == nullptr) throw Error("klu: restore_state called before analyze");
  if (pattern.nonZeros() != nonzeros_ || !pattern.isCompressed())
    throw Error("klu: restore_state got a matrix whose pattern differs from the analyzed one");
  free_numeric();
  if (state.empty()) return;  // no pivot order was in use
  if (state.size() != static_cast<std::size_t>(nonzeros_))
    throw Error("klu: the saved solver state holds " + std::to_string(state.size()) + " values, expected " +
                std::to_string(nonzeros_) + " (a checkpoint of another model?)");
  fresh_values_.assign(state.begin(), state.end());
  numeric_ = klu_factor(mutable_ptr(pattern.outerIndexPtr()), mutable_ptr(pattern.innerIndexPtr()),
                        fresh_values_.data(), symbolic_, &common_);
  if (numeric_ == nullptr || !(pivot_ratio() >= kSingularPivotRatio)) {
    free_numeric();
    throw Error("klu: the saved matrix no longer factors (a checkpoint of another model?)");
  }
  factorized_ = true;
}

double KluSolver::pivot_ratio() {
  if (!klu_rcond(symbolic_, numeric_, &common_))
    throw Error("klu: pivot ratio failed (status " + std::to_string(common_.status) + ")");
  return common_.rcond;
}

void KluSolver::solve(const Vector& b, Vector& x) {
  if (!factorized_) throw Error("klu: solve called without a successful factorization");
  if (b.size() != size_) throw Error("klu: right-hand side has the wrong size");
  x = b;
  if (!klu_solve(symbolic_, numeric_, size_, 1, x.data(), &common_))
    throw Error("klu: solve failed (status " + std::to_string(common_.status) + ")");
}

}  // namespace strand
