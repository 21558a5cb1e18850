#include "core/analysis/modal_analysis.hpp"

// GCC 12 reports a false -Wuse-after-free inside Eigen's aligned_free when Spectra's
// UpperHessenbergEigen::doComputeEigenvectors is inlined at -O3 (the flagged pointer is
// a temporary's storage freed once, by its destructor). Middle-end warnings ignore the
// system-header rule, so it is silenced for this file only.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
#pragma GCC diagnostic ignored "-Wuse-after-free"
#endif
#include <Spectra/GenEigsRealShiftSolver.h>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <sstream>

#include "core/api/error.hpp"
#include "core/linalg/linear_solver.hpp"

namespace strand {

namespace {

using Complex = std::complex<double>;
using ComplexVector = Eigen::VectorXcd;

/// One computed eigenpair K φ = λ M φ, before normalization, sorting and flagging.
struct EigenPair {
  Complex lambda;
  ComplexVector phi;
};

double max_abs_value(const SparseMatrix& a) {
  double largest = 0.0;
  for (Eigen::Index i = 0; i < a.nonZeros(); ++i) largest = std::max(largest, std::abs(a.valuePtr()[i]));
  return largest;
}

/// max|K − Kᵀ| / max|K| (0 for K = 0).
double relative_asymmetry(const SparseMatrix& k) {
  const SparseMatrix transposed = k.transpose();
  const SparseMatrix difference = k - transposed;
  const double scale = max_abs_value(k);
  return scale > 0.0 ? max_abs_value(difference) / scale : 0.0;
}

SparseMatrix symmetric_part(const SparseMatrix& k) {
  const SparseMatrix transposed = k.transpose();
  SparseMatrix s = 0.5 * (k + transposed);
  s.makeCompressed();
  return s;
}

/// Indices of the `count` values of smallest |λ| (ties: smaller Re λ, then Im λ), ascending.
std::vector<int> smallest_magnitudes(const ComplexVector& lambdas, int count) {
  std::vector<int> order(lambdas.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const Complex x = lambdas[a], y = lambdas[b];
    if (std::abs(x) != std::abs(y)) return std::abs(x) < std::abs(y);
    if (x.real() != y.real()) return x.real() < y.real();
    return x.imag() < y.imag();
  });
  order.resize(std::min<std::size_t>(order.size(), static_cast<std::size_t>(count)));
  return order;
}

template <class EigenvectorMatrix>
std::vector<EigenPair> select_pairs(const ComplexVector& lambdas, const EigenvectorMatrix& vectors, int count) {
  std::vector<EigenPair> pairs;
  for (int i : smallest_magnitudes(lambdas, count))
    pairs.push_back({lambdas[i], vectors.col(i).template cast<Complex>()});
  return pairs;
}

const char* const kMassNotPositiveDefinite =
    "modal analysis: the mass matrix is not positive definite; every free equation needs mass (or rotary "
    "inertia) for K φ = ω² M φ";

void require_positive_definite_mass(const Eigen::LLT<Matrix>& mass) {
  if (mass.info() != Eigen::Success) throw Error(kMassNotPositiveDefinite);
}

/// The Spectra path does not factor M: a zero or negative diagonal entry (an equation without
/// mass) is the failure it can see cheaply.
void require_positive_mass_diagonal(const SparseMatrix& m) {
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    if (!(m.coeff(i, i) > 0.0)) throw Error(kMassNotPositiveDefinite);
}

// --- dense path: all n eigenpairs -------------------------------------------------------

/// K symmetric: K φ = λ M φ with M = L Lᵀ reduced to the symmetric L⁻¹ K L⁻ᵀ. Real λ.
std::vector<EigenPair> dense_symmetric(const SparseMatrix& k, const SparseMatrix& m, int count) {
  const Matrix mass(m);
  require_positive_definite_mass(Eigen::LLT<Matrix>(mass));
  const Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> solver(Matrix(k), mass,
                                                                 Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (solver.info() != Eigen::Success) throw Error("modal analysis: the dense symmetric eigensolver failed");
  return select_pairs(solver.eigenvalues().cast<Complex>(), solver.eigenvectors(), count);
}

/// K not symmetric (controllers): the standard eigenproblem of A = M⁻¹K, λ and φ complex.
std::vector<EigenPair> dense_general(const SparseMatrix& k, const SparseMatrix& m, int count) {
  const Eigen::LLT<Matrix> mass{Matrix(m)};
  require_positive_definite_mass(mass);
  const Eigen::EigenSolver<Matrix> solver(mass.solve(Matrix(k)), true);
  if (solver.info() != Eigen::Success) throw Error("modal analysis: the dense eigensolver (M⁻¹K) failed");
  return select_pairs(solver.eigenvalues(), solver.eigenvectors(), count);
}

// --- Spectra path: shift-invert about σ ---------------------------------------------------

/// y = (K − σM)⁻¹ x, factored by a strand LinearSolver (Spectra's OpType interface).
class ShiftedStiffnessSolve {
 public:
  using Scalar = double;
  ShiftedStiffnessSolve(const SparseMatrix& k, const SparseMatrix& m, const std::string& solver)
      : k_(k), m_(m), solver_(make_linear_solver(solver, static_cast<int>(k.rows()))),
        b_(k.rows()), x_(k.rows()) {}

  Eigen::Index rows() const { return k_.rows(); }
  Eigen::Index cols() const { return k_.cols(); }

  void set_shift(double sigma) {
    shifted_ = k_ - sigma * m_;
    shifted_.makeCompressed();
    solver_->analyze(shifted_);
    if (!solver_->factorize(shifted_)) {
      std::ostringstream o;
      o << "modal analysis: K − σM is singular for the shift σ = " << sigma << "; choose another shift";
      throw Error(o.str());
    }
  }

  void perform_op(const double* x_in, double* y_out) const {
    b_ = Eigen::Map<const Vector>(x_in, rows());
    solver_->solve(b_, x_);
    Eigen::Map<Vector>(y_out, rows()) = x_;
  }

 private:
  const SparseMatrix& k_;
  const SparseMatrix& m_;
  SparseMatrix shifted_;
  std::unique_ptr<LinearSolver> solver_;
  mutable Vector b_, x_;
};

/// y = (K − σM)⁻¹ M x = (M⁻¹K − σI)⁻¹ x: the shift-invert of M⁻¹K for the general solver.
class ShiftedGeneralSolve {
 public:
  using Scalar = double;
  ShiftedGeneralSolve(ShiftedStiffnessSolve& solve, const SparseMatrix& m) : solve_(solve), m_(m), mx_(m.rows()) {}
  Eigen::Index rows() const { return solve_.rows(); }
  Eigen::Index cols() const { return solve_.cols(); }
  void set_shift(double sigma) { solve_.set_shift(sigma); }
  void perform_op(const double* x_in, double* y_out) const {
    mx_.noalias() = m_ * Eigen::Map<const Vector>(x_in, rows());
    solve_.perform_op(mx_.data(), y_out);
  }

 private:
  ShiftedStiffnessSolve& solve_;
  const SparseMatrix& m_;
  mutable Vector mx_;
};

/// σ = −1e-6 · max_i K_ii/M_ii: each ratio is a Rayleigh quotient of K φ = λ M φ, so the
/// largest is a lower bound of the stiffest λ. The shift sits just below zero on that scale:
/// K − σM stays regular when K has rigid-body null vectors, and the modes nearest σ are
/// those of smallest |λ|.
double default_shift(const SparseMatrix& k, const SparseMatrix& m) {
  double largest_ratio = 0.0;
  for (Eigen::Index i = 0; i < k.rows(); ++i)
    if (m.coeff(i, i) > 0.0) largest_ratio = std::max(largest_ratio, std::abs(k.coeff(i, i)) / m.coeff(i, i));
  return largest_ratio > 0.0 ? -1e-6 * largest_ratio : -1.0;
}

/// Spectra's Krylov subspace: at least 2·nev + 1 vectors, 20 for small nev, at most n.
Eigen::Index krylov_size(int nev, Eigen::Index n) {
  return std::min<Eigen::Index>(n, std::max<Eigen::Index>(2 * nev + 1, 20));
}

constexpr int kSpectraMaxRestarts = 1000;
constexpr double kSpectraTolerance = 1e-12;  // on each Ritz value ν, relative

template <class Solver>
void check_spectra(const Solver& solver, int requested, double sigma) {
  if (solver.info() == Spectra::CompInfo::Successful) return;
  std::ostringstream o;
  o << "modal analysis: the Spectra eigensolver did not converge (" << requested
    << " modes requested, shift σ = " << sigma << ", " << solver.num_iterations()
    << " restarts); try --method dense or another shift";
  throw Error(o.str());
}

std::vector<EigenPair> spectra_symmetric(const SparseMatrix& k, const SparseMatrix& m, int count, double sigma,
                                         const std::string& linear_solver, int& iterations) {
  using MassProduct = Spectra::SparseSymMatProd<double, Eigen::Lower, Eigen::ColMajor, int>;
  ShiftedStiffnessSolve op(k, m, linear_solver);
  MassProduct mass(m);
  Spectra::SymGEigsShiftSolver<ShiftedStiffnessSolve, MassProduct, Spectra::GEigsMode::ShiftInvert> solver(
      op, mass, count, krylov_size(count, k.rows()), sigma);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, kSpectraMaxRestarts, kSpectraTolerance);
  check_spectra(solver, count, sigma);
  iterations = static_cast<int>(solver.num_iterations());
  return select_pairs(solver.eigenvalues().cast<Complex>(), solver.eigenvectors(), count);
}

std::vector<EigenPair> spectra_general(const SparseMatrix& k, const SparseMatrix& m, int count, double sigma,
                                       const std::string& linear_solver, int& iterations) {
  ShiftedStiffnessSolve stiffness(k, m, linear_solver);
  ShiftedGeneralSolve op(stiffness, m);
  Spectra::GenEigsRealShiftSolver<ShiftedGeneralSolve> solver(op, count, krylov_size(count + 2, k.rows()), sigma);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, kSpectraMaxRestarts, kSpectraTolerance);
  check_spectra(solver, count, sigma);
  iterations = static_cast<int>(solver.num_iterations());
  return select_pairs(solver.eigenvalues(), solver.eigenvectors(), count);
}

// --- results ------------------------------------------------------------------------------

/// φ ← φ / √(φᴴMφ), then the phase that makes the largest |component| real and positive
/// (so that the dense and Spectra paths give the same vector). For M symmetric,
/// φᴴMφ = Re φᵀ M Re φ + Im φᵀ M Im φ.
void normalize(ComplexVector& phi, const SparseMatrix& m) {
  const Vector re = phi.real(), im = phi.imag();
  const double mass_norm = std::sqrt(re.dot(m * re) + im.dot(m * im));
  if (mass_norm > 0.0) phi /= mass_norm;
  Eigen::Index largest = 0;
  phi.cwiseAbs().maxCoeff(&largest);
  if (std::abs(phi[largest]) > 0.0) phi *= std::conj(phi[largest]) / std::abs(phi[largest]);
}

Mode make_mode(EigenPair pair, const SparseMatrix& m) {
  Mode mode;
  // An exactly real λ gets Im λ = +0, so that √λ of a negative λ is +i√|λ|.
  mode.eigenvalue = pair.lambda.imag() == 0.0 ? Complex(pair.lambda.real(), 0.0) : pair.lambda;
  mode.omega = std::sqrt(mode.eigenvalue);
  normalize(pair.phi, m);
  mode.shape = pair.phi.real();
  if (!mode.is_real()) mode.shape_imag = pair.phi.imag();
  return mode;
}

ModalMethod choose_method(const ModalOptions& options, int n) {
  const bool spectra_possible = options.count <= n - 2;
  switch (options.method) {
    case ModalMethod::dense: return ModalMethod::dense;
    case ModalMethod::spectra:
      if (!spectra_possible)
        throw Error("modal analysis: the Spectra path computes at most n − 2 = " + std::to_string(n - 2) +
                    " of the n = " + std::to_string(n) + " modes (" + std::to_string(options.count) +
                    " requested); use the dense path");
      return ModalMethod::spectra;
    case ModalMethod::automatic: break;
  }
  return n <= options.dense_limit || !spectra_possible ? ModalMethod::dense : ModalMethod::spectra;
}

void require_finite(const SparseMatrix& k) {
  for (Eigen::Index i = 0; i < k.nonZeros(); ++i)
    if (!std::isfinite(k.valuePtr()[i])) throw Error("modal analysis: the tangent stiffness K has non-finite entries");
}

}  // namespace

std::string to_string(ModalMethod method) {
  switch (method) {
    case ModalMethod::automatic: return "auto";
    case ModalMethod::dense: return "dense";
    case ModalMethod::spectra: return "spectra";
  }
  return "?";
}

ModalMethod parse_modal_method(const std::string& name) {
  if (name == "auto") return ModalMethod::automatic;
  if (name == "dense") return ModalMethod::dense;
  if (name == "spectra") return ModalMethod::spectra;
  throw Error("unknown modal method '" + name + "'; expected one of: auto, dense, spectra");
}

double Mode::frequency() const { return omega.real() / (2.0 * std::numbers::pi); }

double Mode::period() const {
  return omega.real() > 0.0 ? 2.0 * std::numbers::pi / omega.real() : std::numeric_limits<double>::infinity();
}

ModalResult modal_analysis(System& system, double t, const Vector& d, const Vector& v, const ModalOptions& options) {
  const int n = system.size();
  if (n == 0) throw Error("modal analysis: the model has no free equations");
  if (options.count < 1) throw Error("modal analysis: the number of modes must be at least 1");

  // K = ∂P/∂d − ∂F/∂d at (t, d, v): the Newton matrix with coefficients (mass, damping,
  // stiffness) = (0, 0, 1).
  Vector force;
  const MatrixCoefficients stiffness_only{0.0, 0.0, 1.0};
  system.evaluate(t, d, v, force, &stiffness_only);
  SparseMatrix k = system.jacobian();
  require_finite(k);
  const SparseMatrix& m = system.mass_matrix();

  ModalResult result;
  result.equations = n;
  result.asymmetry = relative_asymmetry(k);
  result.symmetric = result.asymmetry <= options.symmetry_tolerance;
  if (result.symmetric) k = symmetric_part(k);  // exactly symmetric for the symmetric solvers
  result.method = choose_method(options, n);

  std::vector<EigenPair> pairs;
  if (result.method == ModalMethod::dense) {
    pairs = result.symmetric ? dense_symmetric(k, m, options.count) : dense_general(k, m, options.count);
  } else {
    require_positive_mass_diagonal(m);
    result.shift = options.shift ? *options.shift : default_shift(k, m);
    pairs = result.symmetric
                ? spectra_symmetric(k, m, options.count, result.shift, options.solver, result.iterations)
                : spectra_general(k, m, options.count, result.shift, options.solver, result.iterations);
  }

  double largest_omega = 0.0;
  for (auto& pair : pairs) {
    result.modes.push_back(make_mode(std::move(pair), m));
    largest_omega = std::max(largest_omega, std::abs(result.modes.back().omega));
  }
  result.rigid_tolerance = options.rigid_tolerance;
  result.rigid_threshold = options.rigid_tolerance * largest_omega;
  for (Mode& mode : result.modes) mode.rigid = std::abs(mode.omega) <= result.rigid_threshold;
  return result;
}

ModalResult modal_analysis(System& system, const ModalOptions& options) {
  const State state = system.initial_state();
  return modal_analysis(system, 0.0, state.d, state.v, options);
}

std::vector<ModalCheckResult> evaluate_modal_checks(const std::vector<ModalCheckSpec>& specs,
                                                    const ModalResult& result) {
  std::vector<ModalCheckResult> out;
  for (const ModalCheckSpec& s : specs) {
    ModalCheckResult c;
    c.spec = &s;
    c.value = std::numeric_limits<double>::quiet_NaN();
    if (s.mode >= 1 && static_cast<std::size_t>(s.mode) <= result.modes.size()) {
      const Mode& mode = result.modes[s.mode - 1];
      switch (s.quantity) {
        case ModalCheckSpec::Quantity::period: c.value = mode.period(); break;
        case ModalCheckSpec::Quantity::frequency: c.value = mode.frequency(); break;
        case ModalCheckSpec::Quantity::omega: c.value = mode.omega.real(); break;
      }
    }
    c.abs_error = std::abs(c.value - s.expected);
    c.rel_error = s.expected != 0.0 ? c.abs_error / std::abs(s.expected) : c.abs_error;
    c.passed = std::isfinite(c.value) && c.abs_error <= s.abs_tolerance && c.rel_error <= s.rel_tolerance;
    out.push_back(c);
  }
  return out;
}

std::string format_modal_check(const ModalCheckResult& r) {
  static const char* quantity_names[] = {"period", "frequency", "omega"};
  const ModalCheckSpec& s = *r.spec;
  std::ostringstream o;
  o.precision(8);
  o << "modal check " << s.name << ": mode " << s.mode << " " << quantity_names[static_cast<int>(s.quantity)];
  if (std::isnan(r.value)) o << " was not computed, expected " << s.expected << " FAIL";
  else {
    o << " = " << r.value << ", expected " << s.expected;
    o.precision(3);
    o << " (abs err " << r.abs_error << ", rel err " << r.rel_error << ") " << (r.passed ? "PASS" : "FAIL");
  }
  if (!s.source.empty()) o << " [" << s.source << "]";
  return o.str();
}

}  // namespace strand
