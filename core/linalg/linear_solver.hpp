#pragma once
// One interface over the sparse direct solvers: the pattern is analysed once,
// the values are refactored at every Newton iteration.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/api/error.hpp"
#include "core/api/types.hpp"

namespace strand {

/// Solves A x = b for a square sparse matrix whose sparsity pattern is fixed after analyze().
class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  /// Name as used in scenario files ("klu", "banded", "umfpack", "cholmod", "sparselu", "dense").
  virtual std::string name() const = 0;
  /// Symbolic analysis (ordering) of A's pattern. Called once per pattern. A must be compressed.
  virtual void analyze(const SparseMatrix& a) = 0;
  /// Numeric factorization of A (same pattern as analyze). Returns false when A is
  /// numerically singular (the caller reports it); throws strand::Error on misuse.
  virtual bool factorize(const SparseMatrix& a) = 0;
  /// x = A^{-1} b with the last successful factorization. x and b may not alias.
  virtual void solve(const Vector& b, Vector& x) = 0;
  /// What one factorization passes on to the next that changes its numbers (KLU's reused
  /// pivot order), for checkpoints; empty for solvers that factor every matrix afresh.
  virtual std::vector<double> save_state() const { return {}; }
  /// Inverse of save_state, after analyze(): `pattern` has the analysed pattern (its values
  /// are not used). Throws strand::Error when the state does not fit.
  virtual void restore_state(const SparseMatrix& /*pattern*/, std::span<const double> state) {
    if (!state.empty())
      throw Error(name() + ": this solver keeps no state between factorizations, but " +
                  std::to_string(state.size()) + " values were given to restore");
  }
};

/// Names accepted by make_linear_solver, "auto" included.
std::vector<std::string> linear_solver_names();

/// Creates a solver by name. "auto" picks from the system size (see docs/benchmarks.md).
/// symmetric_positive_definite is a hint that only "auto" uses. Throws strand::Error for an
/// unknown name, listing the valid ones.
std::unique_ptr<LinearSolver> make_linear_solver(const std::string& name, int size,
                                                 bool symmetric_positive_definite = false);

/// The same, with the matrix pattern known: "auto" then also picks "banded" when the band, with
/// its border (band_structure_of), holds few more entries than the pattern (linear_solver.cpp).
std::unique_ptr<LinearSolver> make_linear_solver(const std::string& name, const SparseMatrix& pattern,
                                                 bool symmetric_positive_definite = false);

/// The solver make_linear_solver(name, pattern, ...) makes, by name: `name` itself unless it is
/// "auto" (then "banded", "dense", "cholmod" or "klu"). Lets a caller that treats one solver
/// specially (band assembly) make that one itself.
std::string resolved_linear_solver_name(const std::string& name, const SparseMatrix& pattern,
                                        bool symmetric_positive_definite = false);

}  // namespace strand
