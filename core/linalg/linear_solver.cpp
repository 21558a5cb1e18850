#include "core/linalg/linear_solver.hpp"

#include "core/api/error.hpp"
#include "core/linalg/banded_lu_solver.hpp"
#include "core/linalg/cholmod_solver.hpp"
#include "core/linalg/dense_lu_solver.hpp"
#include "core/linalg/eigen_sparselu_solver.hpp"
#include "core/linalg/klu_solver.hpp"
#include "core/linalg/umfpack_solver.hpp"

namespace strand {

namespace {

// "auto" uses dense LU up to this many unknowns.
// Measured 2026-12-12 (g++ 12 -O2, single thread on a shared 2-core machine; factorize + solve, KLU
// timed on the refactor path, block-tridiagonal matrices with 3 DOF per node, microseconds):
//   n      3     6     9    12    18    30    60    99   150   201   300
//   dense 0.30  0.69  1.19  1.80  3.59  7.47  29.2  95.7  254   539  1694
//   klu   0.09  0.25  0.39  0.56  0.97  1.62  3.44  5.90  8.72  11.5  17.8
// Dense is slower from n = 2 up (even for fully dense 2x2..6x6 matrices); only at n = 1 is it
// faster (0.03 vs 0.04). Most of the dense cost at small n is the rcond() estimate used for
// singularity detection (0.39 of 0.69 us at n = 6); with an O(n) pivot-ratio check instead,
// dense would win up to n ~ 9-12.
constexpr int kDenseThreshold = 1;

// "auto" picks the banded LU when its storage, (2 kl + ku + 1) per column plus three columns
// per border equation (band_structure_of), is at most this many times the pattern's nonzeros.
constexpr double kBandedStorageRatio = 3.0;

bool prefer_banded(const SparseMatrix& pattern) {
  const BandStructure structure = band_structure_of(pattern);
  return structure.storage(static_cast<int>(pattern.rows())) <= kBandedStorageRatio * static_cast<double>(pattern.nonZeros());
}

}  // namespace

std::vector<std::string> linear_solver_names() {
  return {"auto", "klu", "banded", "umfpack", "cholmod", "sparselu", "dense"};
}

std::unique_ptr<LinearSolver> make_linear_solver(const std::string& name, int size,
                                                 bool symmetric_positive_definite) {
  if (name == "auto") {
    if (size <= kDenseThreshold) return std::make_unique<DenseLuSolver>();
    if (symmetric_positive_definite) return std::make_unique<CholmodSolver>();
    return std::make_unique<KluSolver>();
  }
  if (name == "klu") return std::make_unique<KluSolver>();
  if (name == "banded") return std::make_unique<BandedLuSolver>();
  if (name == "umfpack") return std::make_unique<UmfpackSolver>();
  if (name == "cholmod") return std::make_unique<CholmodSolver>();
  if (name == "sparselu") return std::make_unique<EigenSparseLuSolver>();
  if (name == "dense") return std::make_unique<DenseLuSolver>();

  std::string valid;
  for (const std::string& known : linear_solver_names())
    valid += (valid.empty() ? "" : ", ") + known;
  throw Error("unknown linear solver '" + name + "'; expected one of: " + valid);
}

std::string resolved_linear_solver_name(const std::string& name, const SparseMatrix& pattern,
                                        bool symmetric_positive_definite) {
  if (name != "auto") return name;
  const int size = static_cast<int>(pattern.rows());
  if (size <= kDenseThreshold) return "dense";
  if (prefer_banded(pattern)) return "banded";
  return symmetric_positive_definite ? "cholmod" : "klu";
}

std::unique_ptr<LinearSolver> make_linear_solver(const std::string& name, const SparseMatrix& pattern,
                                                 bool symmetric_positive_definite) {
  return make_linear_solver(resolved_linear_solver_name(name, pattern, symmetric_positive_definite),
                            static_cast<int>(pattern.rows()), symmetric_positive_definite);
}

}  // namespace strand
