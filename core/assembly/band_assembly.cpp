#include "core/assembly/band_assembly.hpp"

#include <algorithm>
#include <string>
#include <type_traits>

#include "core/api/error.hpp"
#include "core/assembly/assembler.hpp"
#include "core/model/model.hpp"

namespace strand {

BandAssembly::BandAssembly(BandedLuSolver& solver, const SparseMatrix& mass, int size)
    : solver_(solver),
      mass_(mass),
      size_(size),
      band_(solver.band_values()),
      stride_(static_cast<std::ptrdiff_t>(solver.band_stride())),
      diagonal_(solver.band_diagonal()),
      prefetch_(solver.band_streamed()) {}

bool BandAssembly::elements_fit(const BandedLuSolver& solver, const Model& model, const DofMap& dofs) {
  for (const auto& set : model.element_sets)
    for (std::size_t e = 0; e < set.elements.size(); ++e) {
      const auto element_dofs = set.element_dofs(e);
      for (DofId row : element_dofs)
        for (DofId column : element_dofs) {
          const int i = dofs.equation(row), j = dofs.equation(column);
          if (i >= 0 && j >= 0 && !solver.in_band(i, j)) return false;
        }
    }
  return true;
}

void BandAssembly::begin(double mass, const Vector* inertia, Vector* force, bool threaded) {
  start_mass_ = mass;
  started_ = threaded ? size_ : 0;
  inertia_ = threaded ? nullptr : inertia;
  force_ = force;
  assembled_ = true;
  factored_ = false;
  zero_far_entries();
}

void BandAssembly::start_all(double mass, int threads) {
  const int columns = size_;
  start_mass_ = mass;
  inertia_ = nullptr;
  if (threads > 1 && columns > 16384) {
    const int chunks = 4 * threads;
#pragma omp parallel for num_threads(threads) schedule(static)
    for (int c = 0; c < chunks; ++c)
      start_columns(static_cast<int>(static_cast<long long>(columns) * c / chunks),
                    static_cast<int>(static_cast<long long>(columns) * (c + 1) / chunks));
  } else {
    start_columns(0, columns);
  }
  started_ = columns;
  assembled_ = true;
  factored_ = false;
  zero_far_entries();
}

void BandAssembly::finish_elements(bool threaded) {
  if (started_ < size_) {
    start_columns(started_, size_);  // columns no element reaches
    started_ = size_;
  }
  if (threaded)
    for (const auto& [first, last] : unreached_columns_) start_columns(first, last);
  inertia_ = nullptr;
}

// Each band column: zero, then mass·M's entries of column j; with inertia_ also
// r −= M(:, j) a_j, as System::subtract_mass_times does it.
void BandAssembly::start_columns(int first, int last, int prefetch_end) {
  const double mass = start_mass_;
  if (prefetch_end < 0) prefetch_end = size_;
  const int* start = mass_.outerIndexPtr();
  const int* row = mass_.innerIndexPtr();
  const double* value = mass_.valuePtr();
  for (int j = first; j < last; ++j) {
    double* column = band_ + static_cast<std::ptrdiff_t>(j) * stride_;
    // A streamed band's column kPrefetchColumns on, for writing: without it the zeroing stores
    // wait in the store buffer for their lines, and the element evaluation's stores behind
    // them (at 10^6 elements: 101 -> 91 ns/DOF-it).
    constexpr std::ptrdiff_t ahead_columns = BandedLuSolver::kPrefetchColumns;
    if (prefetch_ && j + ahead_columns < prefetch_end) {
      const double* ahead = column + ahead_columns * stride_;
      __builtin_prefetch(ahead, 1);
      __builtin_prefetch(ahead + 8, 1);
    }
    // A constant length compiles to plain 16-byte stores: the element scatter's loads that
    // follow are forwarded from them, where a memset call's wide stores stall them.
    if (stride_ == 16)
      std::fill_n(column, 16, 0.0);
    else
      std::fill(column, column + stride_, 0.0);
    double* diagonal = column + diagonal_ - j;  // diagonal[i] = J(i, j)
    for (int k = start[j]; k < start[j + 1]; ++k) diagonal[row[k]] = mass * value[k];
    if (inertia_ != nullptr) subtract_mass_column(j, (*inertia_)[j], force_->data());
  }
}

void BandAssembly::subtract_mass_column(int j, double aj, double* r) const {
  const int* row = mass_.innerIndexPtr();
  const double* value = mass_.valuePtr();
  for (int k = mass_.outerIndexPtr()[j]; k < mass_.outerIndexPtr()[j + 1]; ++k) r[row[k]] -= value[k] * aj;
}

// Extends the last range only when it is the block's own: a range the block before ends with
// may lie in the same color, on another thread.
void BandAssembly::add_range(std::vector<std::pair<int, int>>& ranges, std::size_t block_ranges, int column) const {
  if (ranges.size() > block_ranges && ranges.back().second == column)
    ++ranges.back().second;
  else
    ranges.emplace_back(column, column + 1);
}

void BandAssembly::plan_column_starts(const Model& model, const DofMap& dofs, const Assembler& assembler,
                                      std::size_t parallel_min_elements) {
  std::vector<char> started(static_cast<std::size_t>(size_), 0);
  range_begin_.assign(model.element_sets.size(), {});
  column_ranges_.assign(model.element_sets.size(), {});
  for (std::size_t s = 0; s < model.element_sets.size(); ++s) {
    const auto& set = model.element_sets[s];
    const auto order = assembler.element_order(s);
    const auto block_begin = assembler.block_begin(s);
    const bool parallel = order.size() >= parallel_min_elements;
    // The assembly order: blocks are numbered color by color (Assembler::block_begin); a set
    // assembled on one thread goes in element order, as one block.
    const int blocks = parallel ? static_cast<int>(block_begin.size()) - 1 : 1;
    auto& ranges = column_ranges_[s];
    range_begin_[s].push_back(0);
    for (int b = 0; b < blocks; ++b) {
      const int first = parallel ? block_begin[b] : 0;
      const int last = parallel ? block_begin[b + 1] : static_cast<int>(order.size());
      const std::size_t block_ranges = ranges.size();
      for (int i = first; i < last; ++i)
        for (DofId dof : set.element_dofs(static_cast<std::size_t>(parallel ? order[i] : i))) {
          const int eq = dofs.equation(dof);
          if (eq < 0 || started[static_cast<std::size_t>(eq)]) continue;
          started[static_cast<std::size_t>(eq)] = 1;
          add_range(ranges, block_ranges, eq);
        }
      range_begin_[s].push_back(static_cast<int>(ranges.size()));
    }
  }
  for (int eq = 0; eq < size_; ++eq)
    if (!started[static_cast<std::size_t>(eq)]) add_range(unreached_columns_, 0, eq);
}

void BandAssembly::begin_block(std::size_t s, int block, ColumnCursor& x) const {
  const auto& ranges = column_ranges_[s];
  x.range = ranges.data() + range_begin_[s][static_cast<std::size_t>(block)];
  x.end = ranges.data() + range_begin_[s][static_cast<std::size_t>(block) + 1];
  x.next = x.range != x.end ? x.range->first : 0;
}

// A thread starts its block's columns as its elements first reach them, so the zeroing's
// memory traffic overlaps the element evaluation, as on one thread.
void BandAssembly::start_own_columns(ColumnCursor& x, int top) {
  while (x.range != x.end) {
    const int last = std::min(x.range->second, top + 1);
    if (x.next < last) {
      // Prefetching stays within the block's range: beyond it lie other blocks' columns.
      start_columns(x.next, last, x.range->second);
      x.next = last;
    }
    if (x.next < x.range->second) return;  // the rest of this range lies above top
    if (++x.range != x.end) x.next = x.range->first;
  }
}

void BandAssembly::add_element_matrix(std::span<const int> eq, const double* k, const double* c, double stiffness,
                                      double damping) {
  const std::size_t n = eq.size();
  bool contiguous = eq[0] >= 0;  // equations eq[0], eq[0] + 1, ...: a dense block of the band
  int top = eq[0];
  for (std::size_t a = 1; a < n; ++a) {
    contiguous = contiguous && eq[a] == eq[0] + static_cast<int>(a);
    top = std::max(top, eq[a]);
  }
  reach(top);  // columns this element is the first to reach
  if (contiguous) {
    const auto add_block = [&](auto size) {  // size: n, a compile-time constant where common
      double* entry = band_ + offset(eq[0], eq[0]);  // entry[a] = J(eq[0] + a, eq[0] + b)
      for (std::size_t b = 0; b < size; ++b, entry += stride_ - 1) {
        const double* kb = k + b * size;
        if (c != nullptr) {
          const double* cb = c + b * size;
          for (std::size_t a = 0; a < size; ++a) entry[a] += stiffness * kb[a] + damping * cb[a];
        } else {
          for (std::size_t a = 0; a < size; ++a) entry[a] += stiffness * kb[a];
        }
      }
    };
    if (n == 6)  // a plane beam of two nodes
      add_block(std::integral_constant<std::size_t, 6>{});
    else
      add_block(n);
    return;
  }
  for (std::size_t b = 0; b < n; ++b) {
    if (eq[b] < 0) continue;
    double* entry = band_ + offset(0, eq[b]);  // entry[i] = J(i, eq[b])
    const double* kb = k + b * n;
    if (c != nullptr) {
      const double* cb = c + b * n;
      for (std::size_t a = 0; a < n; ++a)
        if (eq[a] >= 0) entry[eq[a]] += stiffness * kb[a] + damping * cb[a];
    } else {
      for (std::size_t a = 0; a < n; ++a)
        if (eq[a] >= 0) entry[eq[a]] += stiffness * kb[a];
    }
  }
}

double* BandAssembly::entry(int row, int column) {
  return solver_.in_band(row, column) ? band_ + offset(row, column) : solver_.far_value(row, column);
}

void BandAssembly::add_mass_column(int j, double scale) {
  for (int k = mass_.outerIndexPtr()[j]; k < mass_.outerIndexPtr()[j + 1]; ++k)
    band_[offset(mass_.innerIndexPtr()[k], j)] += scale * mass_.valuePtr()[k];
}

void BandAssembly::zero_far_entries() {
  double* far = solver_.far_values();
  std::fill(far, far + solver_.far_count(), 0.0);
}

bool BandAssembly::factorize(const Vector* b, Vector* x) {
  if (!assembled_)
    throw Error("System::factorize(): no Newton matrix was assembled in the band since the last factorization "
                "(evaluate() with coefficients first)");
  assembled_ = false;
  factored_ = solver_.factorize_assembled(b, x);
  return factored_;
}

void BandAssembly::require_factors() const {
  if (!factored_)
    throw Error("System::solve(): the band holds no factorization: an evaluate() with coefficients has overwritten it "
                "since the last successful factorize() (with band assembly the Newton matrix and its factors share "
                "the band; see System::assembles_in_band)");
}

const SparseMatrix& BandAssembly::compressed() const {
  if (!assembled_)
    throw Error("System::jacobian(): the band holds no assembled Newton matrix (none was assembled yet, or "
                "factorize() has overwritten it with its factors)");
  const int n = size_;
  const Bandwidth width = solver_.bandwidth();
  const int far = solver_.far_count();
  Eigen::VectorXi per_column = Eigen::VectorXi::Constant(n, width.lower + width.upper + 1);
  for (int f = 0; f < far; ++f) ++per_column[solver_.far_column(f)];
  copy_ = SparseMatrix(n, n);
  copy_.reserve(per_column);
  for (int j = 0; j < n; ++j)
    for (int i = std::max(0, j - width.upper); i <= std::min(n - 1, j + width.lower); ++i)
      copy_.insert(i, j) = band_[offset(i, j)];
  for (int f = 0; f < far; ++f) copy_.insert(solver_.far_row(f), solver_.far_column(f)) = solver_.far_values()[f];
  copy_.makeCompressed();
  return copy_;
}

}  // namespace strand
