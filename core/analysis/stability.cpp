#include "core/analysis/stability.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/api/error.hpp"

namespace strand {

namespace {

using Complex = std::complex<double>;

/// The Newton matrix with the given coefficients at (t, d, v), as a dense matrix.
Matrix tangent(System& system, double t, const Vector& d, const Vector& v, const MatrixCoefficients& c,
               Vector& force) {
  system.evaluate(t, d, v, force, &c);
  Matrix j(system.jacobian());
  if (!j.allFinite()) throw Error("stability analysis: a tangent matrix has non-finite entries");
  return j;
}

/// The eigenvalue scale γ = √(‖K‖/‖M‖) of Fan, Lin & Van Dooren (2004): with λ = γμ the
/// blocks of the companion form are of order one, which makes the QR iteration converge in
/// fewer sweeps and keeps round-off small on the neutral modes.
double eigenvalue_scale(const Matrix& m, const Matrix& k) {
  const double ratio = k.norm() / m.norm();
  return ratio > 0.0 && std::isfinite(ratio) ? std::sqrt(ratio) : 1.0;
}

/// The companion form of (μ² γ²M + μ γC + K) x = 0: [0 I; −M⁻¹K/γ² −M⁻¹C/γ].
Matrix companion(const Matrix& m, const Matrix& c, const Matrix& k, double gamma) {
  const Eigen::LLT<Matrix> mass(m);
  if (mass.info() != Eigen::Success)
    throw Error("stability analysis: the mass matrix is not positive definite; every free equation needs mass "
                "(or rotary inertia)");
  const Eigen::Index n = m.rows();
  Matrix a(2 * n, 2 * n);
  a.topLeftCorner(n, n).setZero();
  a.topRightCorner(n, n).setIdentity();
  a.bottomLeftCorner(n, n) = mass.solve(k) / (-gamma * gamma);
  a.bottomRightCorner(n, n) = mass.solve(c) / (-gamma);
  return a;
}

std::vector<Complex> sorted_by_magnitude(const Eigen::VectorXcd& values) {
  std::vector<Complex> out(values.data(), values.data() + values.size());
  std::stable_sort(out.begin(), out.end(), [](Complex x, Complex y) {
    if (std::abs(x) != std::abs(y)) return std::abs(x) < std::abs(y);
    if (x.real() != y.real()) return x.real() < y.real();
    return x.imag() < y.imag();
  });
  return out;
}

ModeGrowth classify(Complex lambda, double zero_threshold, double neutral_band) {
  if (std::abs(lambda) <= zero_threshold) return ModeGrowth::zero;
  if (lambda.real() > neutral_band) return ModeGrowth::growing;
  if (lambda.real() < -neutral_band) return ModeGrowth::decaying;
  return ModeGrowth::neutral;
}

StabilityVerdict verdict(const StabilityResult& r, double largest_magnitude) {
  StabilityVerdict out;
  out.largest_real_part = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < r.eigenvalues.size(); ++i) {
    if (r.growth[i] == ModeGrowth::zero || std::abs(r.eigenvalues[i]) > largest_magnitude) continue;
    if (r.growth[i] == ModeGrowth::growing) ++out.growing;
    if (r.eigenvalues[i].real() > out.largest_real_part) {
      out.largest_real_part = r.eigenvalues[i].real();
      out.critical = static_cast<int>(i);
    }
  }
  out.stable = out.growing == 0;
  return out;
}

}  // namespace

const char* to_string(ModeGrowth growth) {
  switch (growth) {
    case ModeGrowth::zero: return "zero";
    case ModeGrowth::decaying: return "decaying";
    case ModeGrowth::neutral: return "neutral";
    case ModeGrowth::growing: return "growing";
  }
  return "?";
}

StabilityResult stability_analysis(System& system, double t, const Vector& d, const Vector& v,
                                   const StabilityOptions& options) {
  const int n = system.size();
  if (n == 0) throw Error("stability analysis: the model has no free equations");
  Vector force;
  const Matrix c = tangent(system, t, d, v, {0.0, 1.0, 0.0}, force);
  const Matrix k = tangent(system, t, d, v, {0.0, 0.0, 1.0}, force);
  const Matrix m(system.mass_matrix());

  const double gamma = eigenvalue_scale(m, k);
  const Eigen::EigenSolver<Matrix> solver(companion(m, c, k, gamma), false);
  if (solver.info() != Eigen::Success) throw Error("stability analysis: the dense eigensolver did not converge");

  StabilityResult r;
  r.equations = n;
  r.equilibrium_residual = force.norm();
  r.eigenvalues = sorted_by_magnitude(gamma * solver.eigenvalues());
  const double largest = std::abs(r.eigenvalues.back());
  r.zero_threshold = options.zero_tolerance * largest;
  r.neutral_band = options.growth_tolerance * largest;
  for (const Complex lambda : r.eigenvalues) r.growth.push_back(classify(lambda, r.zero_threshold, r.neutral_band));
  r.cutoff = options.cutoff;
  r.all = verdict(r, std::numeric_limits<double>::infinity());
  r.below_cutoff = options.cutoff ? verdict(r, *options.cutoff) : r.all;
  return r;
}

std::optional<double> parse_frequency_cutoff(const std::string& text, double dt) {
  if (text.empty() || text == "none") return std::nullopt;
  if (text == "nyquist") return std::numbers::pi / dt;
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(value > 0.0) || !std::isfinite(value))
    throw Error("--cutoff " + text + ": expected a positive frequency ω_c, 'nyquist' (π/Δt) or 'none'");
  return value;
}

std::optional<ManeuverEnd> find_maneuver_end(const Model& model) {
  std::optional<ManeuverEnd> end;
  for (const ForceProvider& force : model.forces) {
    const std::optional<RestState> rest = force.controller->rest_state();
    if (!rest) continue;
    if (end)
      throw Error("controllers " + end->controller + " and " + force.name +
                  " both declare a rest state to steer the model to; the stability analysis and sweeps need at most one");
    if (rest->pivot < 0 || rest->pivot >= model.dof_count())
      throw Error("controller " + force.name + " declares a rest state about DOF " + std::to_string(rest->pivot) +
                  ", which the model does not have");
    const int node = model.dof_node(rest->pivot);
    end = ManeuverEnd{force.name, model.nodes[node].name, node, rest->angle, rest->from};
  }
  return end;
}

State rigidly_rotated_rest_state(const System& system, int root, double angle, double t) {
  const Model& model = system.model();
  const std::string& root_name = model.nodes.at(root).name;
  const Eigen::Vector2d pivot = model.nodes[root].position;
  const Eigen::Rotation2Dd rotation(angle);

  State state;
  state.t = t;
  state.d = Vector::Zero(system.size());
  state.v = Vector::Zero(system.size());
  state.a = Vector::Zero(system.size());
  for (DofId dof = 0; dof < model.dof_count(); ++dof) {
    const Eigen::Vector2d x = model.nodes[model.dof_node(dof)].position - pivot;
    const Eigen::Vector2d u = rotation * x - x;
    const std::string& name = model.dof_name(dof);
    double value = 0.0;
    if (name == "ux") value = u.x();
    else if (name == "uy") value = u.y();
    else if (name == "rz") value = angle;
    else throw Error("rigid rotation: DOF " + model.describe_dof(dof) + " is not ux, uy or rz");
    const int e = system.dofs().equation(dof);
    if (e >= 0) state.d[e] = value;
    else if (std::abs(value) > 1e-12 * std::max(1.0, x.norm()))
      throw Error("rigid rotation about '" + root_name + "' moves the fixed DOF " + model.describe_dof(dof));
  }
  return state;
}

State default_linearization_state(const System& system) {
  if (const auto end = find_maneuver_end(system.model()))
    return rigidly_rotated_rest_state(system, end->root_node, end->angle, end->time + 1.0);
  State state = system.initial_state();
  state.t = 0.0;
  return state;
}

}  // namespace strand
