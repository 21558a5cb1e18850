#pragma once
// run.check_tangents: every element's tangent (∂P/∂d, and ∂P/∂v when velocity dependent) and
// every controller's and load's (∂F/∂d, ∂F/∂v) against central finite differences of their
// forces at one state of the model, as the SDK's check_element_tangent and
// check_controller_tangent do on states of their own (plugins/sdk/src/tangent_checks.cpp):
// a wrong tangent costs Newton its quadratic convergence, or its convergence, without any
// other sign. The plugins are evaluated through their interfaces (core/api/element.hpp,
// core/api/controller.hpp) at the DOF values the System gives them.
#include <string>

#include "core/api/types.hpp"
#include "core/assembly/system.hpp"

namespace strand {

/// The worst tangent entry over the model.
struct TangentCheckReport {
  double t = 0.0;          ///< time of the state checked
  double tolerance = 0.0;  ///< run.tangent_tolerance
  int tangents_checked = 0;  ///< elements and force providers compared
  /// |analytic − finite difference| / (the largest |entry| of that matrix, analytic or finite
  /// difference); 0 when within the finite difference's round-off; infinity when not finite.
  double worst_relative_error = 0.0;
  std::string where;   ///< "element set 'beam' (svq_beam2d), element 3" or "controller 'slew' (shadow_beam)"
  std::string matrix;  ///< "dP/dd", "dP/dv", "dF/dd" or "dF/dv"; empty when nothing was compared
  int row = -1;        ///< local index (element DOF, or acts_on entry)
  int column = -1;     ///< local index (element DOF, or senses entry)
  std::string row_dof, column_dof;  ///< the DOFs of row and column ("beam.3.uy")
  double analytic = 0.0;
  double finite_difference = 0.0;

  bool passed() const { return worst_relative_error <= tolerance; }
  /// "worst tangent entry: element set 'spring' (linear_spring), element 0, dP/dd(0, 2) [b.ux, c.ux]:
  /// analytic 1, finite difference 1, relative error 3.1e-10 (tolerance 1e-06)"
  std::string describe() const;
};

/// Compares the tangents of every element and force provider at `state` (prescribed DOFs at
/// state.t) with central differences, step h_j = 1e-6 · max(1, |x_j|).
TangentCheckReport check_tangents(System& system, const State& state, double tolerance);

}  // namespace strand
