// Registers the constraint types `fixed` and `prescribed`.
#include "controllers/constraints/constraints.hpp"
#include "core/plugin/plugin_api.hpp"

namespace strand::constraints {

namespace {

void register_constraints(Registrar& r) {
  r.add(fixed_type());
  r.add(prescribed_type());
}

}  // namespace

}  // namespace strand::constraints

STRAND_PLUGIN("constraints", "1.1.0", strand::constraints::register_constraints)
