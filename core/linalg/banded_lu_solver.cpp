#include "core/linalg/banded_lu_solver.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.hpp"
#include "core/linalg/umfpack_solver.hpp"

namespace strand {

namespace {

// As KluSolver's kSingularPivotRatio: below it the factors count as singular.
constexpr double kSingularPivotRatio = 1e-14;

// A band of at most this many entries per nonzero needs no border (the beam's: 16 / 9).
constexpr double kNarrowBandRatio = 3.0;

// Every equation's interior position (its rank among the non-border equations), −1 for the border.
std::vector<int> interior_positions(int n, const std::vector<int>& border) {
  std::vector<int> position(static_cast<std::size_t>(n), 0);
  for (int b : border) position[static_cast<std::size_t>(b)] = -1;
  int next = 0;
  for (int& p : position) p = p < 0 ? -1 : next++;
  return position;
}

// Bandwidths of the entries between interior equations, in interior positions.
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
  return (2.0 * band.lower + band.upper + 1.0) * (size - k) + 3.0 * k * size;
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
  interior_ = size_ - k;
  position_.clear();
  interior_equation_.clear();
  if (k > 0) {
    position_ = interior_positions(size_, border_);
    for (int b = 0; b < k; ++b) position_[static_cast<std::size_t>(border_[static_cast<std::size_t>(b)])] = interior_ + b;
    interior_equation_.resize(static_cast<std::size_t>(interior_));
    for (int i = 0; i < size_; ++i)
      if (position_[static_cast<std::size_t>(i)] < interior_) interior_equation_[static_cast<std::size_t>(position_[static_cast<std::size_t>(i)])] = i;
  }
  const std::size_t border_block = static_cast<std::size_t>(k) * static_cast<std::size_t>(interior_);
  w_.assign(border_block, 0.0);
  a21_.assign(border_block, 0.0);
  schur_.setZero(k, k);
  z_.setZero(k);
  x2_.setZero(k);
  y_.assign(k > 0 ? static_cast<std::size_t>(interior_) : 0, 0.0);
  kv_ = band_.upper + band_.lower;
  ld_ = static_cast<std::size_t>(kv_ + band_.lower + 1);
  lu_.assign(ld_ * static_cast<std::size_t>(interior_), 0.0);
  pivot_row_.assign(static_cast<std::size_t>(interior_), 0);
  inverse_pivot_.assign(static_cast<std::size_t>(interior_), 0.0);
}

void BandedLuSolver::load_column(const SparseMatrix& a, int r) {
  double* column = &lu_[static_cast<std::size_t>(r) * ld_];
  std::fill(column, column + ld_, 0.0);
  if (border_.empty()) {
    for (int k = a.outerIndexPtr()[r]; k < a.outerIndexPtr()[r + 1]; ++k) at(a.innerIndexPtr()[k], r) = a.valuePtr()[k];
    return;
  }
  const int j = interior_equation_[static_cast<std::size_t>(r)];
  for (int k = a.outerIndexPtr()[j]; k < a.outerIndexPtr()[j + 1]; ++k) {
    const int p = position_[static_cast<std::size_t>(a.innerIndexPtr()[k])];
    if (p < interior_)
      at(p, r) = a.valuePtr()[k];
    else
      a21_[static_cast<std::size_t>(p - interior_) * static_cast<std::size_t>(interior_) + static_cast<std::size_t>(r)] = a.valuePtr()[k];
  }
}

void BandedLuSolver::load_border_columns(const SparseMatrix& a) {
  std::fill(w_.begin(), w_.end(), 0.0);
  std::fill(a21_.begin(), a21_.end(), 0.0);
  schur_.setZero();
  for (std::size_t b = 0; b < border_.size(); ++b) {
    const int j = border_[b];
    for (int k = a.outerIndexPtr()[j]; k < a.outerIndexPtr()[j + 1]; ++k) {
      const int p = position_[static_cast<std::size_t>(a.innerIndexPtr()[k])];
      if (p < interior_)
        w_[b * static_cast<std::size_t>(interior_) + static_cast<std::size_t>(p)] = a.valuePtr()[k];
      else
        schur_(p - interior_, static_cast<Eigen::Index>(b)) = a.valuePtr()[k];
    }
  }
}

bool BandedLuSolver::factor_band(const SparseMatrix* a, double* y) {
  const int n = interior_, kl = band_.lower, ku = band_.upper;
  // Columns enter the band just before the first elimination step that can reach them
  // (step j updates columns up to j + kv), so each is copied while it is still in cache.
  if (a != nullptr)
    for (int c = 0; c < std::min(kv_, n); ++c) load_column(*a, c);
  int farthest_pivot = 0;
  int last_column = 0;  // the last column the row interchanges so far reach (ju in dgbtf2)
  for (int j = 0; j < n; ++j) {
    if (a != nullptr && j + kv_ < n) load_column(*a, j + kv_);
    const int below = std::min(kl, n - 1 - j);  // subdiagonal entries of column j
    double* column = &at(j, j);                // column[r] = A(j + r, j)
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
    }
    const double inverse = 1.0 / u;
    inverse_pivot_[static_cast<std::size_t>(j)] = inverse;
    if (below == 0) continue;
    for (int r = 1; r <= below; ++r) column[r] *= inverse;  // the multipliers L(j + r, j)
    if (y != nullptr)
      for (int r = 1; r <= below; ++r) y[j + r] -= column[r] * y[j];
    for (int c = j + 1; c <= last_column; ++c) {
      double* target = &at(j, c);  // target[r] = A(j + r, c)
      const double f = target[0];
      if (f == 0.0) continue;
      for (int r = 1; r <= below; ++r) target[r] -= column[r] * f;
    }
  }
  // Row interchanges reach U's columns up to ku + pivot beyond the diagonal: without them U
  // has A's upper bandwidth, and the solve skips the fill rows, which stay zero.
  u_upper_ = std::min(kv_, ku + farthest_pivot);
  return true;
}

bool BandedLuSolver::factor_with_fallback(const SparseMatrix& a) {
  // UMFPACK factors every matrix afresh: the solver stays without state between factorizations.
  if (!fallback_) {
    fallback_ = std::make_unique<UmfpackSolver>();
    fallback_->analyze(a);
  }
  use_fallback_ = fallback_->factorize(a);
  factorized_ = use_fallback_;
  return factorized_;
}

bool BandedLuSolver::factorize(const SparseMatrix& a) {
  if (size_ < 0) throw Error("banded: factorize called before analyze");
  if (a.rows() != size_ || a.cols() != size_ || a.nonZeros() != nonzeros_ || !a.isCompressed())
    throw Error("banded: factorize got a matrix whose pattern differs from the analyzed one");
  factorized_ = false;
  use_fallback_ = false;
  smallest_pivot_ = INFINITY;
  largest_pivot_ = 0.0;
  const bool bordered = !border_.empty();
  if (bordered) load_border_columns(a);
  if (!factor_band(&a)) return bordered && factor_with_fallback(a);
  if (bordered) {
    if (interior_ > 0 && smallest_pivot_ / largest_pivot_ < kSingularPivotRatio) return factor_with_fallback(a);
    const std::size_t m = static_cast<std::size_t>(interior_);
    const Eigen::Index k = static_cast<Eigen::Index>(border_.size());
    for (Eigen::Index b = 0; b < k; ++b) band_solve(&w_[static_cast<std::size_t>(b) * m]);  // W = A11⁻¹ A12
    for (Eigen::Index c = 0; c < k; ++c)  // S = A22 − A21 W
      for (Eigen::Index r = 0; r < k; ++r) {
        const double* row = &a21_[static_cast<std::size_t>(r) * m];
        const double* column = &w_[static_cast<std::size_t>(c) * m];
        double sum = 0.0;
        for (std::size_t i = 0; i < m; ++i) sum += row[i] * column[i];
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
  }
  factorized_ = smallest_pivot_ / largest_pivot_ >= kSingularPivotRatio;
  return factorized_;
}

bool BandedLuSolver::factorize_assembled(const Vector* b, Vector* x) {
  if (!band_assembly_possible()) throw Error("banded: factorize_assembled needs an analyzed matrix without a border");
  if (b != nullptr && b->size() != size_) throw Error("banded: right-hand side has the wrong size");
  use_fallback_ = false;
  smallest_pivot_ = INFINITY;
  largest_pivot_ = 0.0;
  if (b != nullptr) *x = *b;
  factorized_ = factor_band(nullptr, b != nullptr ? x->data() : nullptr) && smallest_pivot_ / largest_pivot_ >= kSingularPivotRatio;
  if (factorized_ && b != nullptr) back_substitute(x->data());
  return factorized_;
}

void BandedLuSolver::band_solve(double* y) const {
  const int n = interior_, kl = band_.lower;
  for (int j = 0; j < n; ++j) {  // L y = P b, interchanges applied as they were made
    const int p = pivot_row_[static_cast<std::size_t>(j)];
    if (p != j) std::swap(y[p], y[j]);
    const int below = std::min(kl, n - 1 - j);
    const double* column = &at(j, j);
    for (int r = 1; r <= below; ++r) y[j + r] -= column[r] * y[j];
  }
  back_substitute(y);
}

void BandedLuSolver::back_substitute(double* y) const {
  const int n = interior_;
  for (int j = n - 1; j >= 0; --j) {  // U x = y by columns; U has upper bandwidth u_upper ≤ kv
    const double* column = &at(j, j);  // column[-s] = U(j − s, j)
    const double xj = y[j] * inverse_pivot_[static_cast<std::size_t>(j)];
    y[j] = xj;
    const int above = std::min(u_upper_, j);
    double* target = y + (j - above);  // y[j − above .. j − 1], in increasing order
    const double* u = column - above;
    for (int s = 0; s < above; ++s) target[s] -= u[s] * xj;
  }
}

void BandedLuSolver::solve(const Vector& b, Vector& x) {
  if (!factorized_) throw Error("banded: solve called without a successful factorization");
  if (b.size() != size_) throw Error("banded: right-hand side has the wrong size");
  if (use_fallback_) {
    fallback_->solve(b, x);
    return;
  }
  if (border_.empty()) {
    x = b;
    band_solve(x.data());
    return;
  }
  // [A11 A12; A21 A22] [x1; x2] = [b1; b2]: y = A11⁻¹ b1, S x2 = b2 − A21 y, x1 = y − W x2.
  const std::size_t m = static_cast<std::size_t>(interior_);
  const std::size_t k = border_.size();
  for (std::size_t r = 0; r < m; ++r) y_[r] = b[interior_equation_[r]];
  band_solve(y_.data());
  for (std::size_t c = 0; c < k; ++c) {
    const double* row = &a21_[c * m];
    double sum = 0.0;
    for (std::size_t r = 0; r < m; ++r) sum += row[r] * y_[r];
    z_[static_cast<Eigen::Index>(c)] = b[border_[c]] - sum;
  }
  x2_ = schur_lu_.solve(z_);
  for (std::size_t c = 0; c < k; ++c) {
    const double* column = &w_[c * m];
    const double xc = x2_[static_cast<Eigen::Index>(c)];
    for (std::size_t r = 0; r < m; ++r) y_[r] -= column[r] * xc;
  }
  x.resize(size_);
  for (std::size_t r = 0; r < m; ++r) x[interior_equation_[r]] = y_[r];
  for (std::size_t c = 0; c < k; ++c) x[border_[c]] = x2_[static_cast<Eigen::Index>(c)];
}

}  // namespace strand
