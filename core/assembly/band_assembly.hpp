#pragma once
// Band assembly: the Newton matrix assembled straight into the banded LU solver's band
// (core/linalg/banded_lu_solver.hpp), so that a chain's matrix is written once, in cache, and
// factored in place — no compressed matrix, no slot map, no copy. The System owns one when
// its solver is "banded" and every element's entries lie in the band (a controller's far
// entries, such as a root torque from the tip's motion, go to the solver's border).
//
// An evaluation *starts* each band column before anything is added to it: zero, then mass·M's
// entries (and, with the inertia asked for, r −= M(:, j) a_j). On one thread a column is
// started just before the first element that reaches it scatters (reach()); on threads each
// block of elements starts the columns it is the first to reach (plan_column_starts, a
// ColumnCursor per block), so the zeroing's memory traffic overlaps the element evaluation.
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "core/api/types.hpp"
#include "core/linalg/banded_lu_solver.hpp"

namespace strand {

class Assembler;
class DofMap;
struct Model;

class BandAssembly {
 public:
  /// solver: analysed, with band_assembly_possible(), for `size` equations; mass: the
  /// compressed mass matrix (its nonzero entries alone), which must outlive this object and is
  /// read at every column start.
  BandAssembly(BandedLuSolver& solver, const SparseMatrix& mass, int size);

  /// Whether every element's entries of the model lie in solver's band (M's too, so only
  /// controllers reach the far entries).
  static bool elements_fit(const BandedLuSolver& solver, const Model& model, const DofMap& dofs);

  /// Where a block of elements assembled on a thread stands in starting its own columns:
  /// ranges [range, end) not started yet, the first of them from column next.
  struct ColumnCursor {
    const std::pair<int, int>* range = nullptr;
    const std::pair<int, int>* end = nullptr;
    int next = 0;
    bool active() const { return range != end; }
  };

  /// Plans which block starts which columns when sets are assembled on threads (once, before
  /// the first such evaluation): sets of at least parallel_min_elements go by the assembler's
  /// blocks, color by color (Assembler::block_begin), the others in element order as one block.
  void plan_column_starts(const Model& model, const DofMap& dofs, const Assembler& assembler,
                          std::size_t parallel_min_elements);
  bool planned() const { return !column_ranges_.empty(); }

  /// Starts an evaluation with coefficients: columns are started with mass·M as elements
  /// reach them; with inertia (one thread only), starting column j also does
  /// force −= M(:, j) inertia_j. threaded: the blocks start their columns (plan_column_starts).
  void begin(double mass, const Vector* inertia, Vector* force, bool threaded);
  /// Starts every column now (an evaluation without elements to reach them first, or the mass
  /// matrix alone for solve_mass), on `threads` threads for a large band.
  void start_all(double mass, int threads);
  /// After the elements: starts the columns no element reached. threaded as in begin().
  void finish_elements(bool threaded);

  /// One thread: starts the columns up to `top` that no element reached yet.
  void reach(int top) {
    if (top >= started_) {
      start_columns(started_, top + 1);
      started_ = top + 1;
    }
  }
  /// Points x at block b's own column ranges of set s.
  void begin_block(std::size_t s, int block, ColumnCursor& x) const;
  /// Starts x's own columns up to `top` (all of them with top = size()).
  void start_own_columns(ColumnCursor& x, int top);

  /// Adds stiffness·k + damping·c (c may be null; k, c column-major n×n) at the equations eq
  /// (−1: eliminated), whose columns must be started.
  void add_element_matrix(std::span<const int> eq, const double* k, const double* c, double stiffness,
                          double damping);
  /// The entry J(row, column) of a coupling, in the band or among the solver's far entries;
  /// nullptr when the analysed pattern does not hold it.
  double* entry(int row, int column);
  /// J(:, j) += scale·M(:, j).
  void add_mass_column(int j, double scale);

  /// factorize() / factorize_and_solve() of the assembled band (with b and x).
  bool factorize(const Vector* b, Vector* x);
  /// Throws strand::Error unless the band holds the last factorization's factors.
  void require_factors() const;
  /// The Newton band in compressed form: every band entry within the matrix, and the far
  /// entries. Throws strand::Error once factorize() has overwritten the band with its factors.
  const SparseMatrix& compressed() const;

 private:
  /// Columns [first, last): zero, then mass·M's entries; with inertia_ also r −= M(:, j) a_j.
  /// prefetch_end: prefetching stays below this column.
  void start_columns(int first, int last, int prefetch_end = -1);
  /// r −= M(:, j) a_j (column j of the compressed mass matrix).
  void subtract_mass_column(int j, double aj, double* r) const;
  void zero_far_entries();
  /// Position of entry (i, j) in band_.
  std::ptrdiff_t offset(int i, int j) const { return static_cast<std::ptrdiff_t>(j) * (stride_ - 1) + diagonal_ + i; }
  void add_range(std::vector<std::pair<int, int>>& ranges, std::size_t block_ranges, int column) const;

  BandedLuSolver& solver_;
  const SparseMatrix& mass_;
  int size_ = 0;
  double* band_ = nullptr;
  std::ptrdiff_t stride_ = 0, diagonal_ = 0;
  bool prefetch_ = false;     // BandedLuSolver::band_streamed(): start_columns prefetches
  bool assembled_ = false;    // the band holds an assembled matrix not yet factored
  bool factored_ = false;     // the band holds the last factorization's factors
  mutable SparseMatrix copy_;  // compressed()'s
  // One thread: columns [0, started_) hold their start for the current evaluation.
  int started_ = 0;
  double start_mass_ = 0.0;
  const Vector* inertia_ = nullptr;
  Vector* force_ = nullptr;
  // Threads: per set, block b's column ranges are column_ranges_[s][range_begin_[s][b] ..
  // range_begin_[s][b + 1]) (a set on one thread: one block); a column's first block lies in
  // the earliest color that reaches it, so no two threads start one. The columns no element
  // reaches are started after the sets.
  std::vector<std::vector<int>> range_begin_;
  std::vector<std::vector<std::pair<int, int>>> column_ranges_;
  std::vector<std::pair<int, int>> unreached_columns_;
};

}  // namespace strand
