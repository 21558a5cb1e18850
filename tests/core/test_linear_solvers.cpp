// Tests of every linear solver backend behind the LinearSolver interface.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/api/error.hpp"
#include "core/linalg/banded_lu_solver.hpp"
#include "core/linalg/cholmod_solver.hpp"
#include "core/linalg/klu_solver.hpp"
#include "core/linalg/linear_solver.hpp"

namespace strand {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

SparseMatrix from_triplets(int n, const Triplets& triplets) {
  SparseMatrix a(n, n);
  a.setFromTriplets(triplets.begin(), triplets.end());
  a.makeCompressed();
  return a;
}

// Unsymmetric pattern: the diagonal plus up to four random rows per column.
SparseMatrix random_unsymmetric_pattern(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> row(0, n - 1);
  Triplets triplets;
  for (int col = 0; col < n; ++col) {
    triplets.emplace_back(col, col, 1.0);
    for (int k = 0; k < std::min(4, n - 1); ++k) triplets.emplace_back(row(rng), col, 1.0);
  }
  return from_triplets(n, triplets);
}

// Fills the pattern with random off-diagonal values in [-1, 1] and a diagonal of random sign
// that dominates its row, so the matrix is nonsingular but not symmetric or definite.
void fill_diagonally_dominant(SparseMatrix& a, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Vector row_abs_sum = Vector::Zero(a.rows());
  for (int col = 0; col < a.outerSize(); ++col)
    for (SparseMatrix::InnerIterator it(a, col); it; ++it)
      if (it.row() != col) {
        it.valueRef() = value(rng);
        row_abs_sum(it.row()) += std::abs(it.value());
      }
  for (int i = 0; i < a.rows(); ++i)
    a.coeffRef(i, i) = (value(rng) < 0.0 ? -1.0 : 1.0) * (row_abs_sum(i) + 1.0);
}

// A = B^T B + n I with B sparse random (diagonal plus two random entries per column).
SparseMatrix random_spd(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> row(0, n - 1);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Triplets triplets;
  for (int col = 0; col < n; ++col) {
    triplets.emplace_back(col, col, value(rng));
    for (int k = 0; k < std::min(2, n - 1); ++k) triplets.emplace_back(row(rng), col, value(rng));
  }
  const SparseMatrix b = from_triplets(n, triplets);
  SparseMatrix identity(n, n);
  identity.setIdentity();
  SparseMatrix a = SparseMatrix(b.transpose()) * b + double(n) * identity;
  a.makeCompressed();
  return a;
}

bool same_pattern(const SparseMatrix& a, const SparseMatrix& b) {
  if (a.rows() != b.rows() || a.nonZeros() != b.nonZeros()) return false;
  for (int k = 0; k <= a.outerSize(); ++k)
    if (a.outerIndexPtr()[k] != b.outerIndexPtr()[k]) return false;
  for (int k = 0; k < a.nonZeros(); ++k)
    if (a.innerIndexPtr()[k] != b.innerIndexPtr()[k]) return false;
  return true;
}

Vector random_vector(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Vector v(n);
  for (int i = 0; i < n; ++i) v(i) = value(rng);
  return v;
}

double relative_residual(const SparseMatrix& a, const Vector& x, const Vector& b) {
  return (a * x - b).norm() / b.norm();
}

// Factorizes and solves with a random right-hand side; returns the relative residual.
double factorize_and_solve(LinearSolver& solver, const SparseMatrix& a, unsigned seed) {
  EXPECT_TRUE(solver.factorize(a));
  const Vector b = random_vector(static_cast<int>(a.rows()), seed);
  Vector x;
  solver.solve(b, x);
  return relative_residual(a, x, b);
}

constexpr double kTolerance = 1e-10;
const std::vector<int> kSizes = {1, 5, 50, 400};

class LinearSolverBackend : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<LinearSolver> make(int size, bool spd) const {
    return make_linear_solver(GetParam(), size, spd);
  }
};

TEST_P(LinearSolverBackend, SolvesAndRefactorsRandomUnsymmetricSystems) {
  if (GetParam() == "cholmod") GTEST_SKIP() << "cholmod needs a symmetric positive definite A";
  for (int n : kSizes) {
    SCOPED_TRACE("n = " + std::to_string(n));
    SparseMatrix a = random_unsymmetric_pattern(n, 100u + n);
    fill_diagonally_dominant(a, 1u);
    const auto solver = make(n, false);
    solver->analyze(a);
    EXPECT_LT(factorize_and_solve(*solver, a, 7u), kTolerance);
    for (unsigned round = 2; round <= 5; ++round) {  // new values, same pattern
      fill_diagonally_dominant(a, round);
      EXPECT_LT(factorize_and_solve(*solver, a, 7u + round), kTolerance);
    }
  }
}

TEST_P(LinearSolverBackend, SolvesAndRefactorsRandomSpdSystems) {
  for (int n : kSizes) {
    SCOPED_TRACE("n = " + std::to_string(n));
    // The pattern of B^T B + n I depends only on B's pattern; keep it, vary the values.
    const SparseMatrix first = random_spd(n, 11u);
    const auto solver = make(n, true);
    solver->analyze(first);
    EXPECT_LT(factorize_and_solve(*solver, first, 3u), kTolerance);
    SparseMatrix refactored = first;
    for (unsigned round = 1; round <= 3; ++round) {
      // Same pattern, new SPD values: scale the off-diagonals and shift the diagonal.
      for (int col = 0; col < refactored.outerSize(); ++col)
        for (SparseMatrix::InnerIterator it(refactored, col); it; ++it)
          it.valueRef() =
              first.coeff(it.row(), col) * (it.row() == col ? 1.0 + round : 0.5 * round);
      ASSERT_TRUE(same_pattern(first, refactored));
      EXPECT_LT(factorize_and_solve(*solver, refactored, 3u + round), kTolerance);
    }
  }
}

TEST_P(LinearSolverBackend, ReportsZeroRowAndColumnAsSingularAndRecovers) {
  const int n = 30;
  const SparseMatrix good = random_spd(n, 5u);
  SparseMatrix singular = good;  // same pattern, row and column 7 numerically zero
  for (int col = 0; col < n; ++col)
    for (SparseMatrix::InnerIterator it(singular, col); it; ++it)
      if (it.row() == 7 || col == 7) it.valueRef() = 0.0;
  const auto solver = make(n, true);
  solver->analyze(good);
  EXPECT_LT(factorize_and_solve(*solver, good, 1u), kTolerance);
  EXPECT_FALSE(solver->factorize(singular));
  Vector x;
  EXPECT_THROW(solver->solve(Vector::Ones(n), x), Error);
  EXPECT_LT(factorize_and_solve(*solver, good, 2u), kTolerance);
}

TEST_P(LinearSolverBackend, ReportsStructurallyEmptyRowAndColumnAsSingular) {
  const int n = 30;
  SparseMatrix a = random_spd(n, 6u);
  a.prune([](Eigen::Index row, Eigen::Index col, double) { return row != 12 && col != 12; });
  a.makeCompressed();
  const auto solver = make(n, true);
  solver->analyze(a);
  EXPECT_FALSE(solver->factorize(a));
}

TEST_P(LinearSolverBackend, ReportsIdenticalRowsAsSingular) {
  // B with two equal columns makes B^T B symmetric positive semidefinite with rows (and
  // columns) 2 and 5 identical: singular for every backend, cholmod included.
  const int n = 8;
  Matrix b = Matrix::Random(n, n);
  b.col(5) = b.col(2);
  const Matrix dense = b.transpose() * b;
  ASSERT_EQ(dense.row(2), dense.row(5));
  SparseMatrix a = dense.sparseView();
  a.makeCompressed();
  const auto solver = make(n, true);
  solver->analyze(a);
  EXPECT_FALSE(solver->factorize(a));
}

TEST_P(LinearSolverBackend, ReportsIdenticalRowsOfUnsymmetricMatrixAsSingular) {
  if (GetParam() == "cholmod") GTEST_SKIP() << "cholmod needs a symmetric positive definite A";
  const int n = 8;
  Matrix dense = Matrix::Random(n, n);
  dense.row(6) = dense.row(1);
  SparseMatrix a = dense.sparseView();
  a.makeCompressed();
  const auto solver = make(n, false);
  solver->analyze(a);
  EXPECT_FALSE(solver->factorize(a));
}

TEST_P(LinearSolverBackend, ReportsNonFiniteEntriesAsSingular) {
  const int n = 10;
  SparseMatrix a = random_spd(n, 8u);
  const auto solver = make(n, true);
  solver->analyze(a);
  a.coeffRef(3, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(solver->factorize(a));
}

// 2x2 blocks [[d, 1], [1, 1]] weakly coupled to their neighbours. With d = 1e3 the natural
// pivots are the diagonal; with d = 1e-10 reusing them gives an element growth of 1e10.
SparseMatrix blocks_with_diagonal(int blocks, double d) {
  Triplets triplets;
  for (int k = 0; k < blocks; ++k) {
    const int i = 2 * k;
    triplets.emplace_back(i, i, d);
    triplets.emplace_back(i, i + 1, 1.0);
    triplets.emplace_back(i + 1, i, 1.0);
    triplets.emplace_back(i + 1, i + 1, 1.0);
    if (k + 1 < blocks) {
      triplets.emplace_back(i + 1, i + 2, 0.01);
      triplets.emplace_back(i + 2, i + 1, 0.01);
    }
  }
  return from_triplets(2 * blocks, triplets);
}

TEST_P(LinearSolverBackend, StaysAccurateWhenPreviousPivotsBecomePoor) {
  const SparseMatrix large = blocks_with_diagonal(20, 1e3);   // positive definite
  const SparseMatrix tiny = blocks_with_diagonal(20, 1e-10);  // indefinite: det of a block < 0
  ASSERT_TRUE(same_pattern(large, tiny));
  const auto solver = make(40, false);
  solver->analyze(large);
  EXPECT_LT(factorize_and_solve(*solver, large, 1u), kTolerance);
  if (solver->name() == "cholmod") {
    EXPECT_FALSE(solver->factorize(tiny));
  } else {
    EXPECT_LT(factorize_and_solve(*solver, tiny, 2u), kTolerance);
  }
  EXPECT_LT(factorize_and_solve(*solver, large, 3u), kTolerance);
}

TEST_P(LinearSolverBackend, RejectsMisuse) {
  const SparseMatrix a = random_spd(6, 9u);
  const auto solver = make(6, true);
  Vector x;
  EXPECT_THROW(solver->factorize(a), Error);
  EXPECT_THROW(solver->solve(Vector::Ones(6), x), Error);
  solver->analyze(a);
  EXPECT_THROW(solver->solve(Vector::Ones(6), x), Error);
  ASSERT_TRUE(solver->factorize(a));
  EXPECT_THROW(solver->solve(Vector::Ones(5), x), Error);
  EXPECT_THROW(solver->factorize(random_spd(7, 9u)), Error);
}

INSTANTIATE_TEST_SUITE_P(AllBackends, LinearSolverBackend,
                         ::testing::ValuesIn(linear_solver_names()),
                         [](const auto& test_info) { return test_info.param; });

TEST(KluSolver, FallsBackToFreshPivotsWhenReusedOnesArePoor) {
  const SparseMatrix large = blocks_with_diagonal(20, 1e3);
  SparseMatrix tiny = blocks_with_diagonal(20, 1e-10);
  KluSolver solver;
  solver.analyze(large);
  EXPECT_LT(factorize_and_solve(solver, large, 1u), kTolerance);
  EXPECT_LT(factorize_and_solve(solver, large, 2u), kTolerance);
  EXPECT_EQ(solver.fresh_factorization_count(), 1);  // the second one reused the pivots
  EXPECT_LT(factorize_and_solve(solver, tiny, 3u), kTolerance);
  EXPECT_EQ(solver.fresh_factorization_count(), 2);  // reused diagonal pivots were rejected
  for (int k = 0; k < tiny.nonZeros(); ++k) tiny.valuePtr()[k] *= 1.1;
  EXPECT_LT(factorize_and_solve(solver, tiny, 4u), kTolerance);
  EXPECT_EQ(solver.fresh_factorization_count(), 2);  // the new pivots suit this matrix
}

// Symmetric with one negative diagonal entry, hence indefinite.
SparseMatrix indefinite(SparseMatrix a) {
  a.coeffRef(a.rows() / 2, a.rows() / 2) = -1.0;
  return a;
}

// Tridiagonal [-1 3 -1]: sparse enough that CHOLMOD picks its simplicial factorization.
SparseMatrix tridiagonal_spd(int n) {
  Triplets triplets;
  for (int i = 0; i < n; ++i) {
    triplets.emplace_back(i, i, 3.0);
    if (i + 1 < n) {
      triplets.emplace_back(i, i + 1, -1.0);
      triplets.emplace_back(i + 1, i, -1.0);
    }
  }
  return from_triplets(n, triplets);
}

TEST(CholmodSolver, ReportsIndefiniteMatrices) {
  // Simplicial (tridiagonal) and supernodal (dense B^T B) factorizations both must notice.
  const Matrix b = Matrix::Random(150, 150);
  SparseMatrix dense_spd =
      Matrix(b.transpose() * b + 150.0 * Matrix::Identity(150, 150)).sparseView();
  dense_spd.makeCompressed();
  for (const SparseMatrix& spd : {tridiagonal_spd(400), dense_spd}) {
    SCOPED_TRACE("nonzeros = " + std::to_string(spd.nonZeros()));
    CholmodSolver solver;
    solver.analyze(spd);
    EXPECT_LT(factorize_and_solve(solver, spd, 1u), kTolerance);
    EXPECT_FALSE(solver.factorize(indefinite(spd)));
    EXPECT_LT(factorize_and_solve(solver, spd, 2u), kTolerance);
  }
}

TEST(CholmodSolver, ReadsOnlyTheUpperTriangle) {
  const SparseMatrix spd = random_spd(50, 22u);
  SparseMatrix lower_garbled = spd;
  for (int col = 0; col < lower_garbled.outerSize(); ++col)
    for (SparseMatrix::InnerIterator it(lower_garbled, col); it; ++it)
      if (it.row() > col) it.valueRef() = 1e6;
  CholmodSolver solver;
  solver.analyze(lower_garbled);
  ASSERT_TRUE(solver.factorize(lower_garbled));
  const Vector b = random_vector(50, 3u);
  Vector x;
  solver.solve(b, x);
  EXPECT_LT(relative_residual(spd, x, b), kTolerance);
}

TEST(MakeLinearSolver, CreatesEveryNamedBackend) {
  for (const std::string& name : linear_solver_names()) {
    if (name == "auto") continue;
    EXPECT_EQ(make_linear_solver(name, 100)->name(), name);
  }
}

TEST(MakeLinearSolver, UnknownNameListsValidNames) {
  try {
    make_linear_solver("nope", 10);
    FAIL() << "expected strand::Error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'nope'"), std::string::npos) << message;
    for (const std::string& name : linear_solver_names())
      EXPECT_NE(message.find(name), std::string::npos) << message;
  }
}

TEST(MakeLinearSolver, AutoPicksBySizeAndSymmetry) {
  EXPECT_EQ(make_linear_solver("auto", 1)->name(), "dense");
  EXPECT_EQ(make_linear_solver("auto", 1, true)->name(), "dense");
  EXPECT_EQ(make_linear_solver("auto", 5000, false)->name(), "klu");
  EXPECT_EQ(make_linear_solver("auto", 5000, true)->name(), "cholmod");
}

}  // namespace
}  // namespace strand

namespace strand {
namespace {

// A random matrix with lower bandwidth kl and upper ku (both >= 1), diagonally dominant
// except in 2×2 blocks [[small, 10], [10, small]] at rows 3k, 3k + 1: the banded LU must
// interchange rows there (and its U grows to kl + ku above the diagonal).
SparseMatrix random_band_needing_pivots(int n, int kl, int ku, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Triplets triplets;
  for (int j = 0; j < n; ++j)
    for (int i = std::max(0, j - ku); i <= std::min(n - 1, j + kl); ++i) {
      const bool swapped_block = std::min(i, j) % 3 == 0 && std::abs(i - j) <= 1 && std::max(i, j) < n;
      double x = value(rng);
      if (swapped_block && i != j) x += 10.0 * (std::min(i, j) % 3 == 0 && std::abs(i - j) == 1 ? 1.0 : 0.0);
      if (i == j && !(i % 3 == 0 && i + 1 < n) && !(i % 3 == 1)) x += 10.0;
      triplets.emplace_back(i, j, x);
    }
  return from_triplets(n, triplets);
}

TEST(BandedLuSolver, MeasuresTheBandAndPivotsLikeDenseLu) {
  for (auto [kl, ku] : {std::pair{5, 5}, std::pair{2, 7}, std::pair{6, 1}, std::pair{1, 1}, std::pair{0, 0}}) {
    SCOPED_TRACE("kl = " + std::to_string(kl) + ", ku = " + std::to_string(ku));
    const int n = 200;
    SparseMatrix a = random_band_needing_pivots(n, kl, ku, 5u + kl);
    if (kl == 0 && ku == 0) a = SparseMatrix(Matrix(Vector::LinSpaced(n, 1.0, 2.0).asDiagonal()).sparseView());
    a.makeCompressed();
    const Bandwidth band = bandwidth_of(a);
    EXPECT_EQ(band.lower, kl);
    EXPECT_EQ(band.upper, ku);
    BandedLuSolver banded;
    banded.analyze(a);
    ASSERT_TRUE(banded.factorize(a));
    const Vector b = random_vector(n, 8u);
    Vector x;
    banded.solve(b, x);
    const Vector reference = Matrix(a).partialPivLu().solve(b);
    EXPECT_LT((x - reference).norm() / reference.norm(), 1e-11);
    EXPECT_LT(relative_residual(a, x, b), 1e-12);
  }
}

// The slewing note's pattern: a chain whose root rotation also couples to the tip (the
// controller senses the tip): the band would be the whole matrix.
SparseMatrix chain_pattern(int nodes, bool tip_coupling) {
  Triplets triplets;
  for (int e = 0; e + 1 < nodes; ++e)
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) triplets.emplace_back(3 * e + a, 3 * e + b, 1.0);
  if (tip_coupling)
    for (int k = 0; k < 3; ++k) triplets.emplace_back(2, 3 * (nodes - 1) + k, 1.0);
  return from_triplets(3 * nodes, triplets);
}

TEST(MakeLinearSolver, AutoPicksBandedForChainsAndKluForWideBands) {
  EXPECT_EQ(make_linear_solver("auto", chain_pattern(11, false))->name(), "banded");
  EXPECT_EQ(make_linear_solver("auto", chain_pattern(10000, false))->name(), "banded");
  // The root rotation's coupling to the tip: one border equation, the rest a band.
  EXPECT_EQ(make_linear_solver("auto", chain_pattern(11, true))->name(), "banded");
  EXPECT_EQ(make_linear_solver("auto", chain_pattern(10000, true))->name(), "banded");
  EXPECT_EQ(make_linear_solver("auto", random_unsymmetric_pattern(400, 3u))->name(), "klu");
  EXPECT_EQ(make_linear_solver("klu", chain_pattern(11, false))->name(), "klu");  // named: as asked
}

TEST(BandStructure, PutsTheEquationsThatReachFarIntoTheBorder) {
  const BandStructure plain = band_structure_of(chain_pattern(11, false));
  EXPECT_TRUE(plain.border.empty());
  EXPECT_EQ(plain.band.lower, 5);
  EXPECT_EQ(plain.band.upper, 5);
  // Row 2 (the root rotation) reaches the tip's columns: it alone is the border, and the
  // other equations keep the chain's band (5 on each side, one less where row 2 was skipped).
  const BandStructure tip = band_structure_of(chain_pattern(11, true));
  EXPECT_EQ(tip.border, std::vector<int>{2});
  EXPECT_LE(tip.band.lower, 5);
  EXPECT_LE(tip.band.upper, 5);
  // Two far couplings in different rows and columns: two border equations.
  Triplets triplets;
  const int n = 300;
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - 2); j <= std::min(n - 1, i + 2); ++j) triplets.emplace_back(i, j, 1.0);
  triplets.emplace_back(10, 250, 1.0);
  triplets.emplace_back(280, 40, 1.0);
  const BandStructure two = band_structure_of(from_triplets(n, triplets));
  EXPECT_EQ(two.border.size(), 2u);
  EXPECT_EQ(two.band.lower, 2);
  EXPECT_EQ(two.band.upper, 2);
}

// A chain's matrix with the tip coupling of chain_pattern and random values, diagonally
// dominant save for the 2×2 pivoting blocks of random_band_needing_pivots, whose border
// equation sits inside the band: the block factorization against dense LU.
TEST(BandedLuSolver, FactorsBorderedBandsLikeDenseLu) {
  for (int nodes : {3, 11, 200}) {
    SCOPED_TRACE("nodes = " + std::to_string(nodes));
    SparseMatrix a = chain_pattern(nodes, true);
    fill_diagonally_dominant(a, 4u + nodes);
    for (int k = 0; k < a.outerSize(); ++k)  // weaken some diagonals so that rows interchange
      if (k % 3 == 1) a.coeffRef(k, k) *= 1e-3;
    BandedLuSolver banded;
    banded.analyze(a);
    if (nodes > 3) {  // at 9 equations the band is small anyway
      EXPECT_EQ(banded.border(), std::vector<int>{2});
    }
    for (unsigned round = 0; round < 3; ++round) {
      if (round > 0) fill_diagonally_dominant(a, 40u + round);
      ASSERT_TRUE(banded.factorize(a));
      EXPECT_FALSE(banded.used_fallback());
      const Vector b = random_vector(static_cast<int>(a.rows()), 9u + round);
      Vector x;
      banded.solve(b, x);
      const Vector reference = Matrix(a).partialPivLu().solve(b);
      EXPECT_LT((x - reference).norm() / reference.norm(), 1e-11);
      EXPECT_LT(relative_residual(a, x, b), 1e-12);
    }
  }
}

// What a System with band assembly does: A's entries written straight into the band and the
// far slots (every other band value zero).
void assemble_in_band(BandedLuSolver& banded, const SparseMatrix& a) {
  ASSERT_TRUE(banded.band_assembly_possible());
  double* band = banded.band_values();
  std::fill(band, band + banded.band_stride() * static_cast<std::size_t>(a.cols()), 0.0);
  for (int j = 0; j < a.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(a, j); it; ++it) {
      const int i = static_cast<int>(it.row());
      if (banded.in_band(i, j)) {
        band[static_cast<std::size_t>(j) * banded.band_stride() + static_cast<std::size_t>(banded.band_diagonal() + i - j)] = it.value();
      } else {
        double* far = banded.far_value(i, j);
        ASSERT_NE(far, nullptr) << "entry (" << i << ", " << j << ") is in neither the band nor a far slot";
        *far = it.value();
      }
    }
}

// The same bordered matrices assembled in place: the border moved out of the band, its Schur
// complement formed in the forward pass, and one back substitution; as the copying path to
// round-off, and with the forward substitution fused into the elimination.
TEST(BandedLuSolver, FactorsBorderedBandsAssembledInPlace) {
  for (int nodes : {3, 11, 200}) {
    SCOPED_TRACE("nodes = " + std::to_string(nodes));
    SparseMatrix a = chain_pattern(nodes, true);
    fill_diagonally_dominant(a, 14u + nodes);
    for (int k = 0; k < a.outerSize(); ++k)
      if (k % 3 == 1) a.coeffRef(k, k) *= 1e-3;
    BandedLuSolver banded, copying;
    banded.analyze(a);
    copying.analyze(a);
    if (nodes > 3) {
      EXPECT_EQ(banded.border(), std::vector<int>{2});
      EXPECT_GT(banded.far_count(), 0);
    }
    EXPECT_EQ(banded.far_value(0, 0), nullptr);  // in the band
    const Vector b = random_vector(static_cast<int>(a.rows()), 19u);
    const Vector reference = Matrix(a).partialPivLu().solve(b);
    assemble_in_band(banded, a);
    Vector x;
    ASSERT_TRUE(banded.factorize_assembled(&b, &x));
    EXPECT_FALSE(banded.used_fallback());
    EXPECT_LT((x - reference).norm() / reference.norm(), 1e-11);
    EXPECT_LT(relative_residual(a, x, b), 1e-12);
    Vector again;
    banded.solve(b, again);  // the factors stay: a solve gives the fused solve's bits
    EXPECT_TRUE(again == x);
    ASSERT_TRUE(copying.factorize(a));
    Vector copied;
    copying.solve(b, copied);
    EXPECT_TRUE(copied == x) << "the copy into the band and the assembly in it factor the same values";
  }
}

// A hinge held only by its border equation: A11 (the border removed) is singular, A is not.
TEST(BandedLuSolver, FallsBackWhenOnlyTheBorderMakesTheMatrixRegular) {
  const int n = 40;
  Triplets triplets;
  for (int i = 0; i < n; ++i) {
    triplets.emplace_back(i, i, i == 1 ? 0.0 : 4.0);  // row 1 has no pivot of its own
    if (i + 1 < n) {
      triplets.emplace_back(i, i + 1, i == 0 || i == 1 ? 0.0 : 1.0);
      triplets.emplace_back(i + 1, i, i == 0 || i == 1 ? 0.0 : 1.0);
    }
  }
  triplets.emplace_back(1, n - 1, 1.0);  // row and column 1 reach far: the border
  triplets.emplace_back(n - 1, 1, 1.0);
  const SparseMatrix a = from_triplets(n, triplets);
  BandedLuSolver banded;
  banded.analyze(a);
  ASSERT_EQ(banded.border().size(), 1u);
  ASSERT_TRUE(banded.factorize(a));
  EXPECT_TRUE(banded.used_fallback());
  const Vector b = random_vector(n, 3u);
  Vector x;
  banded.solve(b, x);
  EXPECT_LT(relative_residual(a, x, b), 1e-12);
  // Assembled in place: the fallback takes the values as they were assembled, which the
  // factorization has overwritten in the band.
  assemble_in_band(banded, a);
  Vector fused;
  ASSERT_TRUE(banded.factorize_assembled(&b, &fused));
  EXPECT_TRUE(banded.used_fallback());
  EXPECT_LT(relative_residual(a, fused, b), 1e-12);
  Vector again;
  banded.solve(b, again);
  EXPECT_LT(relative_residual(a, again, b), 1e-12);
}

}  // namespace
}  // namespace strand
