// LinearSolver::save_state / restore_state (checkpoints): KLU's refactorizations depend on the
// pivot order of its last fresh factorization; a restored solver continues bit for bit.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "core/api/error.hpp"
#include "core/linalg/klu_solver.hpp"
#include "core/linalg/linear_solver.hpp"

namespace strand {
namespace {

// A full n×n pattern; in `pivoting` matrices every column's largest entry is off the
// diagonal (the diagonal is tiny), so partial pivoting picks off-diagonal pivots; otherwise
// the matrix is diagonally dominant and the pivots are the diagonal.
SparseMatrix matrix(int n, bool pivoting, unsigned seed, double tiny = 1e-4) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      double x = u(rng);
      if (i == j) x = pivoting ? tiny * x : 10.0 * n * x;
      t.emplace_back(i, j, x);
    }
  SparseMatrix a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  return a;
}

bool same_bits(const Vector& a, const Vector& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

TEST(SolverState, KluRestoredPivotOrderGivesTheSameBits) {
  const int n = 8;
  const SparseMatrix first = matrix(n, true, 1), later = matrix(n, false, 2);
  const Vector b = Vector::LinSpaced(n, 1.0, 2.0);

  KluSolver run;  // factors `first` afresh, then refactors `later` with first's pivots
  run.analyze(first);
  ASSERT_TRUE(run.factorize(first));
  const std::vector<double> saved = run.save_state();
  ASSERT_EQ(saved.size(), static_cast<std::size_t>(first.nonZeros()));
  ASSERT_TRUE(run.factorize(later));
  ASSERT_EQ(run.fresh_factorization_count(), 1) << "the second factorization should reuse the pivots";
  Vector x_run;
  run.solve(b, x_run);

  // The pivot order matters in the last bits: `later` factored afresh solves differently.
  KluSolver fresh;
  fresh.analyze(later);
  ASSERT_TRUE(fresh.factorize(later));
  Vector x_fresh;
  fresh.solve(b, x_fresh);
  EXPECT_FALSE(same_bits(x_fresh, x_run)) << "this test needs matrices whose pivot orders differ";
  EXPECT_LT((x_fresh - x_run).norm(), 1e-10 * x_run.norm());

  // A solver restored from the saved state refactors as `run` did.
  KluSolver restored;
  restored.analyze(later);
  restored.restore_state(later, saved);
  ASSERT_TRUE(restored.factorize(later));
  EXPECT_EQ(restored.fresh_factorization_count(), 0);
  Vector x_restored;
  restored.solve(b, x_restored);
  EXPECT_TRUE(same_bits(x_restored, x_run));
  EXPECT_EQ(restored.save_state(), saved);
}

TEST(SolverState, KluStateFollowsAFallbackToFreshPivots) {
  // When reused pivots are poor the matrix is factored afresh: the state is then that matrix.
  const int n = 6;
  const SparseMatrix dominant = matrix(n, false, 3), pivoting = matrix(n, true, 4, 1e-15);
  KluSolver s;
  s.analyze(dominant);
  ASSERT_TRUE(s.factorize(dominant));
  EXPECT_EQ(s.save_state(), std::vector<double>(dominant.valuePtr(), dominant.valuePtr() + dominant.nonZeros()));
  ASSERT_TRUE(s.factorize(pivoting));  // diagonal pivots of ~1e-15 against ~1: fresh pivots
  ASSERT_EQ(s.fresh_factorization_count(), 2);
  EXPECT_EQ(s.save_state(), std::vector<double>(pivoting.valuePtr(), pivoting.valuePtr() + pivoting.nonZeros()));
}

TEST(SolverState, BadStatesAreErrors) {
  const SparseMatrix a = matrix(4, false, 5);
  KluSolver s;
  EXPECT_THROW(s.restore_state(a, std::vector<double>(16, 1.0)), Error);  // before analyze
  s.analyze(a);
  EXPECT_THROW(s.restore_state(a, std::vector<double>(3, 1.0)), Error);   // wrong size
  EXPECT_THROW(s.restore_state(a, std::vector<double>(16, 0.0)), Error);  // does not factor
  s.restore_state(a, {});  // no pivot order in use: fine, factorize starts afresh
  EXPECT_TRUE(s.save_state().empty());
  EXPECT_TRUE(s.factorize(a));
  // Solvers that factor afresh keep nothing and accept only an empty state.
  const auto dense = make_linear_solver("dense", 4);
  dense->analyze(a);
  ASSERT_TRUE(dense->factorize(a));
  EXPECT_TRUE(dense->save_state().empty());
  EXPECT_THROW(dense->restore_state(a, std::vector<double>{1.0}), Error);
}

}  // namespace
}  // namespace strand
