#pragma once
// Native KLU backend: the default sparse LU for unsymmetric systems.
#include <klu.h>

#include "core/linalg/linear_solver.hpp"

namespace strand {

/// Sparse LU by KLU (BTF + AMD ordering, partial pivoting). The pivot order found by the first
/// factorization is reused by later ones (klu_refactor); when the reused pivots turn out poor,
/// the matrix is factored afresh with new pivoting. Reports singular when a pivot is zero or
/// min|u_ii| / max|u_ii| (after KLU's row scaling) is below 1e-14. Refactorizations depend on
/// the pivot order, so the state for checkpoints is the matrix that was last factored afresh
/// (klu_factor is deterministic): restore_state factors it afresh again.
class KluSolver final : public LinearSolver {
 public:
  KluSolver();
  ~KluSolver() override;
  KluSolver(const KluSolver&) = delete;
  KluSolver& operator=(const KluSolver&) = delete;

  std::string name() const override { return "klu"; }
  void analyze(const SparseMatrix& a) override;
  bool factorize(const SparseMatrix& a) override;
  void solve(const Vector& b, Vector& x) override;
  /// The values of the last fresh factorization whose pivots are in use (empty when none).
  std::vector<double> save_state() const override;
  void restore_state(const SparseMatrix& pattern, std::span<const double> state) override;

  /// Number of factorizations that chose new pivots (the first one, and every fallback from a
  /// refactorization whose reused pivots were poor).
  int fresh_factorization_count() const { return fresh_factorizations_; }

 private:
  bool factor_fresh(const SparseMatrix& a);
  bool refactor_with_reused_pivots(const SparseMatrix& a);
  double pivot_ratio();
  void free_numeric();

  klu_common common_{};
  klu_symbolic* symbolic_ = nullptr;
  klu_numeric* numeric_ = nullptr;
  int size_ = -1;
  int nonzeros_ = -1;
  bool factorized_ = false;
  int fresh_factorizations_ = 0;
  std::vector<double> fresh_values_;  // the matrix values the pivot order in numeric_ came from
};

}  // namespace strand
