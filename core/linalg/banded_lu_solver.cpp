#include "core/linalg/banded_lu_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <type_traits>

#include "core/api/error.hpp"
#include "core/linalg/umfpack_solver.hpp"

namespace strand {

namespace {

// As KluSolver's kSingularPivotRatio: below it the factors count as singular.
constexpr double kSingularPivotRatio = 1e-14;

// A band of at most this many entries per nonzero needs no border (the beam's: 16 / 9).
constexpr double kNarrowBandRatio = 3.0;

// Every equation's own number, −1 for the border.
std::vector<int> interior_positions(int n, const std::vector<int>& border) {
  std::vector<int> position(static_cast<std::size_t>(n), 0);
  std::iota(position.begin(), position.end(), 0);
  for (int b : border) position[static_cast<std::size_t>(b)] = -1;
  return position;
}

// Bandwidths of the entries between non-border equations.
Bandwidth interior_bandwidth(const SparseMatrix& a, const std::vector<int>& position) {
  Bandwidth band;
  for (int j = 0; j < a.outerSize(); ++j) {
    const int c = position[static_cast<std::size_t>(j)];
    if (c < 0) continue;
    for (SparseMatrix::InnerIterator it(a, j); it; ++it) {
      const int r = position[static_cast<std::size_t>(it.row())];
      if (r < 0) continue;
      band.lower = std::max(band.lower, r - c);
      band.upper = std::max(band.upper, c - r);
    }
  }
  return band;
}

}  // namespace

Bandwidth bandwidth_of(const SparseMatrix& a) {
  return interior_bandwidth(a, interior_positions(static_cast<int>(a.rows()), {}));  // no border
}

double BandStructure::storage(int size) const {
  const double k = static_cast<double>(border.size());
  return (2.0 * band.lower + band.upper + 1.0) * size + 3.0 * k * size;
}

BandStructure band_structure_of(const SparseMatrix& a) {
  const int n = static_cast<int>(a.rows());
  BandStructure best;
  best.band = bandwidth_of(a);
  if (best.storage(n) <= kNarrowBandRatio * static_cast<double>(a.nonZeros())) return best;
  BandStructure current = best;
  for (int step = 0; step < kMaxBorderEquations && static_cast<int>(current.border.size()) + 1 < n; ++step) {
    // The interior entry farthest from the diagonal; one of its two equations joins the border.
    const std::vector<int> position = interior_positions(n, current.border);
    int far_row = -1, far_column = -1, distance = 0;
    for (int j = 0; j < n; ++j) {
      const int c = position[static_cast<std::size_t>(j)];
      if (c < 0) continue;
      for (SparseMatrix::InnerIterator it(a, j); it; ++it) {
        const int r = position[static_cast<std::size_t>(it.row())];
        if (r >= 0 && std::abs(r - c) > distance) {
          distance = std::abs(r - c);
          far_row = static_cast<int>(it.row());
          far_column = j;
        }
      }
    }
    if (distance == 0) break;  // the interior is diagonal
    BandStructure choice;
    for (int candidate : {far_row, far_column}) {
      BandStructure trial = current;
      trial.border.push_back(candidate);
      trial.band = interior_bandwidth(a, interior_positions(n, trial.border));
      if (choice.border.empty() || trial.storage(n) < choice.storage(n)) choice = std::move(trial);
    }
    current = std::move(choice);
    if (current.storage(n) < best.storage(n)) best = current;
  }
  std::sort(best.border.begin(), best.border.end());
  return best;
}

BandedLuSolver::BandedLuSolver() = default;
BandedLuSolver::~BandedLuSolver() = default;

void BandedLuSolver::analyze(const SparseMatrix& a) {
  if (a.rows() != a.cols() || !a.isCompressed())
    throw Error("banded: analyze needs a square compressed matrix");
  factorized_ = false;
  use_fallback_ = false;
  fallback_.reset();
  size_ = static_cast<int>(a.rows());
  nonzeros_ = static_cast<int>(a.nonZeros());
  const BandStructure structure = band_structure_of(a);
  border_ = structure.border;
  band_ = structure.band;
  const int k = static_cast<int>(border_.size());
  border_index_.assign(k > 0 ? static_cast<std::size_t>(size_) : 0, -1);
  for (int b = 0; b < k; ++b) border_index_[static_cast<std::size_t>(border_[static_cast<std::size_t>(b)])] = b;
  far_row_.clear();
  far_column_.clear();
  for (int j = 0; j < size_; ++j)
    for (SparseMatrix::InnerIterator it(a, j); it; ++it)
      if (!in_band(static_cast<int>(it.row()), j)) {
        far_row_.push_back(static_cast<int>(it.row()));
        far_column_.push_back(j);
      }
  far_values_.assign(far_row_.size(), 0.0);
  const std::size_t border_block = static_cast<std::size_t>(k) * static_cast<std::size_t>(size_);
  z_.assign(border_block, 0.0);
  w_.assign(border_block, 0.0);
  schur_.setZero(k, k);
  border_rhs_.setZero(k);
  x2_.setZero(k);
  kv_ = band_.upper + band_.lower;
  ld_ = static_cast<std::size_t>(kv_ + band_.lower + 1);
  // Column 0's first row of U above the diagonal starts a cache line: with a column of 8·ld
  // bytes a multiple of 64 (ld = 16 for kl = ku = 5), every column's U rows above the
  // diagonal (ku of them without row interchanges) and the diagonal then lie in one line, the
  // one line a column the back substitution reads.
  constexpr std::size_t kLine = 64 / sizeof(double);
  lu_size_ = ld_ * static_cast<std::size_t>(size_);
  lu_storage_.assign(lu_size_ + kLine, 0.0);
  const std::size_t first_u = static_cast<std::size_t>(band_.lower);  // kv − ku
  const std::size_t line_offset = reinterpret_cast<std::uintptr_t>(lu_storage_.data() + first_u) % 64 / sizeof(double);
  lu_ = lu_storage_.data() + (kLine - line_offset) % kLine;
  pivot_row_.assign(static_cast<std::size_t>(size_), 0);
  pattern_ = k > 0 ? a : SparseMatrix();
  saved_band_.clear();
  saved_far_.clear();
}

double* BandedLuSolver::far_value(int i, int j) {
  // The far entries are in column order, rows ascending within a column.
  const auto first = std::lower_bound(far_column_.begin(), far_column_.end(), j);
  const auto last = std::upper_bound(first, far_column_.end(), j);
  const auto begin = far_row_.begin() + (first - far_column_.begin());
  const auto row = std::lower_bound(begin, begin + (last - first), i);
  if (row == begin + (last - first) || *row != i) return nullptr;
  return &far_values_[static_cast<std::size_t>(row - far_row_.begin())];
}

void BandedLuSolver::load(const SparseMatrix& a) {
  std::fill(lu_, lu_ + lu_size_, 0.0);
  std::size_t f = 0;
  for (int j = 0; j < size_; ++j)
    for (int p = a.outerIndexPtr()[j]; p < a.outerIndexPtr()[j + 1]; ++p) {
      const int i = a.innerIndexPtr()[p];
      if (in_band(i, j)) {
        at(i, j) = a.valuePtr()[p];
        continue;
      }
      if (f == far_row_.size() || far_row_[f] != i || far_column_[f] != j)
        throw Error("banded: factorize got a matrix whose pattern differs from the analyzed one");
      far_values_[f++] = a.valuePtr()[p];
    }
}

void BandedLuSolver::extract_border(double* y) {
  const int n = size_, kl = band_.lower, ku = band_.upper;
  std::fill(z_.begin(), z_.end(), 0.0);
  std::fill(w_.begin(), w_.end(), 0.0);
  schur_.setZero();
  const auto index = [&](int equation) { return border_index_[static_cast<std::size_t>(equation)]; };
  for (std::size_t b = 0; b < border_.size(); ++b) {
    const int q = border_[b];
    double* a12 = &z_[b * static_cast<std::size_t>(n)];
    double* a21 = &w_[b * static_cast<std::size_t>(n)];
    for (int i = std::max(0, q - ku); i <= std::min(n - 1, q + kl); ++i) {  // column q: A12 and A22
      double& entry = at(i, q);
      if (index(i) >= 0)
        schur_(index(i), static_cast<Eigen::Index>(b)) += entry;
      else
        a12[i] = entry;
      entry = 0.0;
    }
    for (int c = std::max(0, q - kl); c <= std::min(n - 1, q + ku); ++c) {  // row q: A21 (A22 went with its column)
      if (index(c) >= 0) continue;
      double& entry = at(q, c);
      a21[c] = entry;
      entry = 0.0;
    }
    at(q, q) = 1.0;
    if (y != nullptr) {
      border_rhs_[static_cast<Eigen::Index>(b)] = y[q];
      y[q] = 0.0;
    }
  }
  for (std::size_t f = 0; f < far_row_.size(); ++f) {  // every far entry is in a border row or column
    const int r = far_row_[f], c = far_column_[f];
    const double v = far_values_[f];
    if (index(c) >= 0 && index(r) >= 0)
      schur_(index(r), index(c)) += v;
    else if (index(c) >= 0)
      z_[static_cast<std::size_t>(index(c)) * static_cast<std::size_t>(n) + static_cast<std::size_t>(r)] = v;
    else
      w_[static_cast<std::size_t>(index(r)) * static_cast<std::size_t>(n) + static_cast<std::size_t>(c)] = v;
  }
}

namespace {

// Bandwidths known at compile time for the common cases (a beam's 3 DOFs a node: 5 and 5),
// so that the short loops over a column's kl rows unroll; any other band takes RuntimeBand.
template <int L, int U>
struct FixedBand {
  static constexpr std::integral_constant<int, L> lower{};
  static constexpr std::integral_constant<int, U> upper{};
};
struct RuntimeBand {
  int lower, upper;
};

// A band larger than this is streamed from memory, not from a core's cache: the hardware
// prefetcher, which stops at every 4 KiB page (32 columns of a beam's band), then falls
// behind the factorization and the back substitution, and they prefetch the column
// kPrefetchColumns ahead themselves (at 10^6 elements: factorization −20 %, back substitution −15 %).
constexpr std::size_t kCachedBandBytes = std::size_t{2} << 20;

// Calls f with a compile-time count when `count` is one of those the kernels unroll.
template <class F>
void with_count(int count, F&& f) {
  switch (count) {
    case 2: return f(std::integral_constant<int, 2>{});
    case 5: return f(std::integral_constant<int, 5>{});
    case 10: return f(std::integral_constant<int, 10>{});
    default: return f(count);
  }
}

}  // namespace

bool BandedLuSolver::band_streamed() const { return lu_size_ * sizeof(double) > kCachedBandBytes; }

bool BandedLuSolver::factor_band(double* y, const double* source) {
  if (band_.lower == 5 && band_.upper == 5) return factor_band_in(FixedBand<5, 5>{}, y, source);
  if (band_.lower == 2 && band_.upper == 2) return factor_band_in(FixedBand<2, 2>{}, y, source);
  return factor_band_in(RuntimeBand{band_.lower, band_.upper}, y, source);
}

template <class Band>
bool BandedLuSolver::factor_band_in(Band band, double* y, const double* source) {
  const int n = size_;
  const int ku = band.upper;
  const std::size_t k = border_.size();
  const std::size_t stride = static_cast<std::size_t>(n);
  int farthest_pivot = 0;
  int last_column = 0;  // the last column the row interchanges so far reach (ju in dgbtf2)
  const bool stream = band_streamed();
  // Column j's elimination with `below` subdiagonal entries (kl but in the last kl columns).
  const auto eliminate = [&](int j, auto below) {
    if (k > 0 && border_index_[static_cast<std::size_t>(j)] >= 0) {  // a unit row and column: nothing to eliminate
      pivot_row_[static_cast<std::size_t>(j)] = j;  // its diagonal 1 is its own inverse
      return true;
    }
    double* column = &at(j, j);  // column[r] = A(j + r, j)
    if (stream && j + kPrefetchColumns < n) {  // both cache lines of the column, for writing
      const double* ahead = column + kPrefetchColumns * static_cast<std::ptrdiff_t>(ld_) - kv_;
      __builtin_prefetch(ahead, 1);
      __builtin_prefetch(ahead + 8, 1);
    }
    int pivot = 0;
    for (int r = 1; r <= below; ++r)
      if (std::abs(column[r]) > std::abs(column[pivot])) pivot = r;
    pivot_row_[static_cast<std::size_t>(j)] = j + pivot;
    farthest_pivot = std::max(farthest_pivot, pivot);
    const double u = column[pivot];
    if (!std::isfinite(u) || u == 0.0) return false;
    smallest_pivot_ = std::min(smallest_pivot_, std::abs(u));
    largest_pivot_ = std::max(largest_pivot_, std::abs(u));
    last_column = std::max(last_column, std::min(j + ku + pivot, n - 1));
    if (pivot != 0) {  // swap rows j and j + pivot in columns j..last_column
      for (int c = j; c <= last_column; ++c) std::swap(at(j, c), at(j + pivot, c));
      if (y != nullptr) std::swap(y[j], y[j + pivot]);
      for (std::size_t b = 0; b < k; ++b) std::swap(z_[b * stride + j], z_[b * stride + j + pivot]);
    }
    const double inverse = 1.0 / u;
    column[0] = inverse;  // U's diagonal kept as its inverse: the back substitution's factor, in its cache line
    if (k > 0) {  // Uᵀ W = A21ᵀ, row j: U's column j is complete now (rows above j are final)
      const int above = std::min(j, ku + farthest_pivot);
      const double* u_column = column - above;  // u_column[s] = U(j − above + s, j)
      for (std::size_t b = 0; b < k; ++b) {
        double* wb = &w_[b * stride + static_cast<std::size_t>(j - above)];
        double sum = wb[above];
        for (int s = 0; s < above; ++s) sum -= u_column[s] * wb[s];
        wb[above] = sum * inverse;
      }
    }
    if (below == 0) return true;
    for (int r = 1; r <= below; ++r) column[r] *= inverse;  // the multipliers L(j + r, j)
    if (y != nullptr)
      for (int r = 1; r <= below; ++r) y[j + r] -= column[r] * y[j];
    for (std::size_t b = 0; b < k; ++b) {  // Z = L⁻¹ P A12
      double* zb = &z_[b * stride];
      for (int r = 1; r <= below; ++r) zb[j + r] -= column[r] * zb[j];
    }
    const auto update = [&](const double* multiplier) {  // multiplier[r] = L(j + r, j)
      for (int c = j + 1; c <= last_column; ++c) {
        double* target = &at(j, c);  // target[r] = A(j + r, c)
        const double f = target[0];
        if (f == 0.0) continue;
        for (int r = 1; r <= below; ++r) target[r] -= multiplier[r] * f;
      }
    };
    if constexpr (std::is_integral_v<decltype(below)>) {
      update(column);
    } else {  // the multipliers in registers: the compiler cannot tell they are not the targets
      double multiplier[below + 1];
      for (int r = 1; r <= below; ++r) multiplier[r] = column[r];
      update(multiplier);
    }
    return true;
  };
  const int full = std::max(0, n - static_cast<int>(band.lower));  // columns with all kl entries below
  // With source, y's entry i is copied from it when column i − kl first reaches it.
  if (source != nullptr) std::copy_n(source, std::min(static_cast<int>(band.lower), n), y);
  for (int j = 0; j < full; ++j) {
    if (source != nullptr) y[j + band.lower] = source[j + band.lower];
    if (!eliminate(j, band.lower)) return false;
  }
  for (int j = full; j < n; ++j)
    if (!eliminate(j, n - 1 - j)) return false;
  // Row interchanges reach U's columns up to ku + pivot beyond the diagonal: without them U
  // has A's upper bandwidth, and the solve skips the fill rows, which stay zero.
  u_upper_ = std::min(kv_, ku + farthest_pivot);
  return true;
}

bool BandedLuSolver::factor_with_fallback(const SparseMatrix* original) {
  // UMFPACK factors every matrix afresh: the solver stays without state between factorizations.
  if (original == nullptr) {  // A as assembled: its values in the pattern's order
    double* values = pattern_.valuePtr();
    std::size_t f = 0;
    for (int j = 0; j < size_; ++j)
      for (int p = pattern_.outerIndexPtr()[j]; p < pattern_.outerIndexPtr()[j + 1]; ++p) {
        const int i = pattern_.innerIndexPtr()[p];
        values[p] = in_band(i, j) ? saved_band_[static_cast<std::size_t>(j) * ld_ + static_cast<std::size_t>(kv_ + i - j)]
                                  : saved_far_[f++];
      }
    original = &pattern_;
  }
  if (!fallback_) {
    fallback_ = std::make_unique<UmfpackSolver>();
    fallback_->analyze(*original);
  }
  use_fallback_ = fallback_->factorize(*original);
  factorized_ = use_fallback_;
  return factorized_;
}

bool BandedLuSolver::factor_loaded(const SparseMatrix* original, double* y, const double* source) {
  factorized_ = false;
  use_fallback_ = false;
  smallest_pivot_ = INFINITY;
  largest_pivot_ = 0.0;
  if (!bordered()) {
    factorized_ = factor_band(y, source) && smallest_pivot_ / largest_pivot_ >= kSingularPivotRatio;
    return factorized_;
  }
  extract_border(y);
  if (!factor_band(y)) return factor_with_fallback(original);
  if (largest_pivot_ > 0.0 && smallest_pivot_ / largest_pivot_ < kSingularPivotRatio) return factor_with_fallback(original);
  const Eigen::Index k = static_cast<Eigen::Index>(border_.size());
  const std::size_t n = static_cast<std::size_t>(size_);
  for (Eigen::Index c = 0; c < k; ++c)  // S = A22 − Wᵀ Z
    for (Eigen::Index r = 0; r < k; ++r) {
      const double* w = &w_[static_cast<std::size_t>(r) * n];
      const double* z = &z_[static_cast<std::size_t>(c) * n];
      double sum = 0.0;
      for (std::size_t i = 0; i < n; ++i) sum += w[i] * z[i];
      schur_(r, c) -= sum;
    }
  if (!schur_.allFinite()) return false;
  schur_lu_.compute(schur_);
  for (Eigen::Index i = 0; i < k; ++i) {
    const double u = std::abs(schur_lu_.matrixLU()(i, i));
    if (u == 0.0) return false;
    smallest_pivot_ = std::min(smallest_pivot_, u);
    largest_pivot_ = std::max(largest_pivot_, u);
  }
  factorized_ = smallest_pivot_ / largest_pivot_ >= kSingularPivotRatio;
  return factorized_;
}

bool BandedLuSolver::factorize(const SparseMatrix& a) {
  if (size_ < 0) throw Error("banded: factorize called before analyze");
  if (a.rows() != size_ || a.cols() != size_ || a.nonZeros() != nonzeros_ || !a.isCompressed())
    throw Error("banded: factorize got a matrix whose pattern differs from the analyzed one");
  load(a);
  return factor_loaded(&a, nullptr);
}

bool BandedLuSolver::factorize_assembled(const Vector* b, Vector* x) {
  if (size_ < 0) throw Error("banded: factorize_assembled called before analyze");
  if (b != nullptr && b->size() != size_) throw Error("banded: right-hand side has the wrong size");
  if (bordered()) {  // the fallback's copy: factoring overwrites the assembled values
    saved_band_.assign(lu_, lu_ + lu_size_);
    saved_far_ = far_values_;
  }
  // Without a border, x takes b's entries as the elimination reaches them (one pass less);
  // the border's extraction needs all of y first.
  const double* source = nullptr;
  if (b != nullptr && bordered()) {
    *x = *b;
  } else if (b != nullptr) {
    x->resize(size_);
    source = b->data();
  }
  const bool ok = factor_loaded(nullptr, b != nullptr ? x->data() : nullptr, source);
  if (ok && b != nullptr) {
    if (use_fallback_)
      fallback_->solve(*b, *x);
    else
      finish_solve(x->data());
  }
  return ok;
}

void BandedLuSolver::forward_substitute(double* y) const {
  with_count(band_.lower, [&](auto kl) {
    const int n = size_;
    const auto step = [&](int j, auto below) {  // L y = P b, interchanges applied as they were made
      const int p = pivot_row_[static_cast<std::size_t>(j)];
      if (p != j) std::swap(y[p], y[j]);
      const double* column = &at(j, j);
      for (int r = 1; r <= below; ++r) y[j + r] -= column[r] * y[j];
    };
    const int full = std::max(0, n - static_cast<int>(kl));
    for (int j = 0; j < full; ++j) step(j, kl);
    for (int j = full; j < n; ++j) step(j, n - 1 - j);
  });
}

void BandedLuSolver::finish_solve(double* y) {
  const std::size_t k = border_.size(), n = static_cast<std::size_t>(size_);
  if (k > 0) {  // x2 = S⁻¹ (b2 − Wᵀ y), y −= Z x2
    for (std::size_t c = 0; c < k; ++c) {
      const double* w = &w_[c * n];
      double sum = 0.0;
      for (std::size_t i = 0; i < n; ++i) sum += w[i] * y[i];
      border_rhs_[static_cast<Eigen::Index>(c)] -= sum;
    }
    x2_ = schur_lu_.solve(border_rhs_);
    for (std::size_t c = 0; c < k; ++c) {
      const double* z = &z_[c * n];
      const double xc = x2_[static_cast<Eigen::Index>(c)];
      for (std::size_t i = 0; i < n; ++i) y[i] -= z[i] * xc;
    }
  }
  back_substitute(y);
  for (std::size_t c = 0; c < k; ++c) y[border_[c]] = x2_[static_cast<Eigen::Index>(c)];
}

void BandedLuSolver::back_substitute(double* y) const {
  const auto sweep = [&](auto upper, auto stream) {  // U has upper bandwidth u_upper ≤ kv
    const auto step = [&](int j, auto above) {  // U x = y by columns
      const double* column = &at(j, j);  // column[-s] = U(j − s, j)
      if (stream && j >= kPrefetchColumns)  // the line of U's rows kPrefetchColumns columns on
        __builtin_prefetch(column - kPrefetchColumns * static_cast<std::ptrdiff_t>(ld_) - above);
      const double xj = y[j] * column[0];  // column[0] = 1 / U(j, j)
      y[j] = xj;
      double* target = y + (j - above);  // y[j − above .. j − 1], in increasing order
      const double* u = column - above;
      for (int s = 0; s < above; ++s) target[s] -= u[s] * xj;
    };
    const int head = std::min(static_cast<int>(upper), size_);  // columns with fewer than u_upper rows above
    for (int j = size_ - 1; j >= head; --j) step(j, upper);
    for (int j = head - 1; j >= 0; --j) step(j, j);
  };
  with_count(u_upper_, [&](auto upper) {
    if (band_streamed())
      sweep(upper, std::true_type{});
    else
      sweep(upper, std::false_type{});
  });
}

void BandedLuSolver::solve(const Vector& b, Vector& x) {
  if (!factorized_) throw Error("banded: solve called without a successful factorization");
  if (b.size() != size_) throw Error("banded: right-hand side has the wrong size");
  if (use_fallback_) {
    fallback_->solve(b, x);
    return;
  }
  x = b;
  for (std::size_t c = 0; c < border_.size(); ++c) {
    border_rhs_[static_cast<Eigen::Index>(c)] = x[border_[c]];
    x[border_[c]] = 0.0;
  }
  forward_substitute(x.data());
  finish_solve(x.data());
}

}  // namespace strand
