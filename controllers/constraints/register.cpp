// Registers the constraint types `fixed` and `prescribed`.
#include "controllers/constraints/constraints.hpp"
#include "core/plugin/plugin_api.hpp"

namespace strand::constraints {

namespace {

void register_constraints(Registrar& r) {
  r.add(ConstraintType{"fixed", "DOFs of a node held at zero (eliminated)", fixed_schema(), apply_fixed});
  r.add(ConstraintType{"prescribed", "one DOF moved along a given motion d(t) (eliminated; its rate and "
                                     "acceleration enter the other equations)",
                       prescribed_schema(), apply_prescribed});
}

}  // namespace

}  // namespace strand::constraints

STRAND_PLUGIN("constraints", "1.1.0", strand::constraints::register_constraints)
