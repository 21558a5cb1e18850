#include "core/linalg/cholmod_solver.hpp"

#include <string>

#include "core/api/error.hpp"

namespace strand {

namespace {

// Below this value of cholmod_rcond, (min l_ii / max l_ii)^2, the factors count as singular
// (comparable to the pivot-ratio rule of the LU backends).
constexpr double kSingularPivotRatio = 1e-14;

// Non-owning CHOLMOD view of A's CSC arrays; CHOLMOD reads only the upper triangle (stype 1),
// the layout its docs name fastest for fill-reducing orderings. CHOLMOD never writes through it.
cholmod_sparse upper_triangle_view(const SparseMatrix& a) {
  cholmod_sparse view{};
  view.nrow = static_cast<std::size_t>(a.rows());
  view.ncol = static_cast<std::size_t>(a.cols());
  view.nzmax = static_cast<std::size_t>(a.nonZeros());
  view.p = const_cast<int*>(a.outerIndexPtr());
  view.i = const_cast<int*>(a.innerIndexPtr());
  view.x = const_cast<double*>(a.valuePtr());
  view.stype = 1;
  view.itype = CHOLMOD_INT;
  view.xtype = CHOLMOD_REAL;
  view.dtype = CHOLMOD_DOUBLE;
  view.sorted = 1;  // Eigen keeps row indices sorted within each compressed column
  view.packed = 1;
  return view;
}

std::string status_text(const cholmod_common& common) { return std::to_string(common.status); }

}  // namespace

CholmodSolver::CholmodSolver() {
  cholmod_start(&common_);
  common_.final_ll = 1;  // simplicial LL' (not LDL') so an indefinite A is reported as such
  common_.quick_return_if_not_posdef = 1;
  common_.print = 0;  // failures are reported through return values and exceptions
}

CholmodSolver::~CholmodSolver() {
  free_factor_and_workspace();
  cholmod_finish(&common_);
}

void CholmodSolver::free_factor_and_workspace() {
  if (factor_ != nullptr) cholmod_free_factor(&factor_, &common_);
  if (solution_ != nullptr) cholmod_free_dense(&solution_, &common_);
  if (solve_work_y_ != nullptr) cholmod_free_dense(&solve_work_y_, &common_);
  if (solve_work_e_ != nullptr) cholmod_free_dense(&solve_work_e_, &common_);
  factorized_ = false;
}

void CholmodSolver::analyze(const SparseMatrix& a) {
  if (a.rows() != a.cols() || !a.isCompressed())
    throw Error("cholmod: analyze needs a square compressed matrix");
  free_factor_and_workspace();
  size_ = static_cast<int>(a.rows());
  nonzeros_ = static_cast<int>(a.nonZeros());
  cholmod_sparse view = upper_triangle_view(a);
  factor_ = cholmod_analyze(&view, &common_);
  if (factor_ == nullptr)
    throw Error("cholmod: symbolic analysis failed (status " + status_text(common_) + ")");
}

bool CholmodSolver::factorize(const SparseMatrix& a) {
  if (factor_ == nullptr) throw Error("cholmod: factorize called before analyze");
  if (a.rows() != size_ || a.cols() != size_ || a.nonZeros() != nonzeros_ || !a.isCompressed())
    throw Error("cholmod: factorize got a matrix whose pattern differs from the analyzed one");
  factorized_ = false;
  cholmod_sparse view = upper_triangle_view(a);
  // Refactoring into the same factor object reuses its storage and the workspace in common_.
  if (!cholmod_factorize(&view, factor_, &common_))
    throw Error("cholmod: factorization failed (status " + status_text(common_) + ")");
  if (common_.status == CHOLMOD_NOT_POSDEF || factor_->minor < factor_->n) return false;
  // A NaN estimate (non-finite entries) fails the comparison as well.
  factorized_ = cholmod_rcond(factor_, &common_) >= kSingularPivotRatio;
  return factorized_;
}

void CholmodSolver::solve(const Vector& b, Vector& x) {
  if (!factorized_) throw Error("cholmod: solve called without a successful factorization");
  if (b.size() != size_) throw Error("cholmod: right-hand side has the wrong size");
  cholmod_dense rhs{};
  rhs.nrow = static_cast<std::size_t>(size_);
  rhs.ncol = 1;
  rhs.nzmax = rhs.nrow;
  rhs.d = rhs.nrow;
  rhs.x = const_cast<double*>(b.data());  // read only
  rhs.xtype = CHOLMOD_REAL;
  rhs.dtype = CHOLMOD_DOUBLE;
  if (!cholmod_solve2(CHOLMOD_A, factor_, &rhs, nullptr, &solution_, nullptr, &solve_work_y_,
                      &solve_work_e_, &common_))
    throw Error("cholmod: solve failed (status " + status_text(common_) + ")");
  x = Eigen::Map<const Vector>(static_cast<const double*>(solution_->x), size_);
}

}  // namespace strand
