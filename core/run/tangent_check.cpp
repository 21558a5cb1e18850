#include "core/run/tangent_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <span>
#include <vector>

namespace strand {

namespace {

constexpr double kStep = 1e-6;  // h_j = kStep · max(1, |x_j|), as the SDK's default step
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

/// A force (P of an element, F of a controller) of the state's local d and v.
using Force = std::function<void(std::span<const double> d, std::span<const double> v, std::span<double> out)>;

/// What one compared matrix is, for the report.
struct Subject {
  std::string where;
  std::string matrix;
  std::span<const DofId> rows, columns;  // the DOF of each row and column
};

// Compares `analytic` (rows × x.size(), column-major), the derivative of force with respect
// to d (wrt_velocity false) or v, with central differences at (d, v); keeps the worst entry.
void compare(const Force& force, std::vector<double> d, std::vector<double> v, bool wrt_velocity,
             std::span<const double> analytic, const Subject& subject, const Model& model, TangentCheckReport& worst) {
  std::vector<double>& x = wrt_velocity ? v : d;
  const std::size_t rows = subject.rows.size(), columns = x.size();
  std::vector<double> fd(rows * columns), noise(rows * columns), plus(rows), minus(rows);
  for (std::size_t j = 0; j < columns; ++j) {
    const double x0 = x[j], h = kStep * std::max(1.0, std::abs(x0));
    x[j] = x0 + h;
    force(d, v, plus);
    x[j] = x0 - h;
    force(d, v, minus);
    x[j] = x0;
    for (std::size_t i = 0; i < rows; ++i) {
      fd[j * rows + i] = (plus[i] - minus[i]) / (2.0 * h);
      // The difference quotient cannot resolve less than the round-off of the two forces.
      noise[j * rows + i] = 100.0 * kEpsilon * (std::abs(plus[i]) + std::abs(minus[i])) / (2.0 * h);
    }
  }
  double scale = 0.0;
  for (std::size_t k = 0; k < fd.size(); ++k) scale = std::max({scale, std::abs(analytic[k]), std::abs(fd[k])});
  for (std::size_t k = 0; k < fd.size(); ++k) {
    const double difference = std::abs(analytic[k] - fd[k]);
    const double error = !std::isfinite(analytic[k]) || !std::isfinite(fd[k]) ? std::numeric_limits<double>::infinity()
                         : difference <= noise[k] || scale == 0.0          ? 0.0
                                                                             : difference / scale;
    if (!worst.matrix.empty() && !(error > worst.worst_relative_error)) continue;
    const std::size_t i = k % rows, j = k / rows;
    worst.worst_relative_error = error;
    worst.where = subject.where;
    worst.matrix = subject.matrix;
    worst.row = static_cast<int>(i);
    worst.column = static_cast<int>(j);
    worst.row_dof = model.describe_dof(subject.rows[i]);
    worst.column_dof = model.describe_dof(subject.columns[j]);
    worst.analytic = analytic[k];
    worst.finite_difference = fd[k];
  }
}

// The values of `dofs` in the state (prescribed ones at the System's time).
void gather(const System& system, const State& state, std::span<const DofId> dofs, std::vector<double>& d,
            std::vector<double>& v) {
  d.resize(dofs.size());
  v.resize(dofs.size());
  for (std::size_t i = 0; i < dofs.size(); ++i) {
    d[i] = system.dof_value(state.d, dofs[i], 0);
    v[i] = system.dof_value(state.v, dofs[i], 1);
  }
}

void check_elements(const System& system, const State& state, TangentCheckReport& report) {
  const Model& model = system.model();
  std::vector<double> d, v, p, k, c;
  for (const ElementSet& set : model.element_sets) {
    for (std::size_t e = 0; e < set.elements.size(); ++e) {
      const Element& element = *set.elements[e];
      const std::span<const DofId> dofs = set.element_dofs(e);
      const std::size_t n = dofs.size();
      gather(system, state, dofs, d, v);
      const bool damped = element.velocity_dependent();
      p.assign(n, 0.0);
      k.assign(n * n, 0.0);
      c.assign(damped ? n * n : 0, 0.0);
      element.evaluate({d, v, p, k, c});
      const Force force = [&element](std::span<const double> dd, std::span<const double> vv, std::span<double> out) {
        element.evaluate({dd, vv, out, {}, {}});
      };
      const std::string where = "element set '" + set.name + "' (" + set.type + "), element " + std::to_string(e);
      compare(force, d, v, false, k, {where, "dP/dd", dofs, dofs}, model, report);
      if (damped) compare(force, d, v, true, c, {where, "dP/dv", dofs, dofs}, model, report);
      ++report.tangents_checked;
    }
  }
}

void check_force_providers(const System& system, const State& state, TangentCheckReport& report) {
  const Model& model = system.model();
  std::vector<double> d, v, f, df_dd, df_dv;
  for (const ForceProvider& provider : model.forces) {
    const Controller& controller = *provider.controller;
    const Coupling& coupling = controller.coupling();
    const std::size_t acts = coupling.acts_on.size(), senses = coupling.senses.size();
    gather(system, state, coupling.senses, d, v);
    f.assign(acts, 0.0);
    df_dd.assign(acts * senses, 0.0);
    df_dv.assign(acts * senses, 0.0);
    const double t = state.t;
    controller.evaluate({t, d, v, f, df_dd, df_dv, {}});
    const Force force = [&controller, t](std::span<const double> dd, std::span<const double> vv, std::span<double> out) {
      controller.evaluate({t, dd, vv, out, {}, {}, {}});
    };
    const std::string where =
        std::string(provider.is_load ? "load" : "controller") + " '" + provider.name + "' (" + provider.type + ")";
    compare(force, d, v, false, df_dd, {where, "dF/dd", coupling.acts_on, coupling.senses}, model, report);
    compare(force, d, v, true, df_dv, {where, "dF/dv", coupling.acts_on, coupling.senses}, model, report);
    ++report.tangents_checked;
  }
}

}  // namespace

std::string TangentCheckReport::describe() const {
  if (matrix.empty()) return "no tangent to check (" + std::to_string(tangents_checked) + " elements and controllers)";
  return "worst tangent entry at t = " + number(t) + ": " + where + ", " + matrix + "(" + std::to_string(row) + ", " +
         std::to_string(column) + ") [" + row_dof + ", " + column_dof + "]: analytic " + number(analytic) +
         ", finite difference " + number(finite_difference) + ", relative error " + number(worst_relative_error) +
         " (tolerance " + number(tolerance) + "; " + std::to_string(tangents_checked) + " elements and controllers checked)";
}

TangentCheckReport check_tangents(System& system, const State& state, double tolerance) {
  TangentCheckReport report;
  report.t = state.t;
  report.tolerance = tolerance;
  system.set_time(state.t);  // the prescribed DOFs' values at the state's time
  check_elements(system, state, report);
  check_force_providers(system, state, report);
  return report;
}

}  // namespace strand
