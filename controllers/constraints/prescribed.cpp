#include <string>

#include "controllers/constraints/constraints.hpp"
#include "core/api/build_context.hpp"
#include "core/api/param_binder.hpp"

namespace strand::constraints {

namespace {

struct PrescribedParams {
  std::string dof;
};

}  // namespace

ConstraintType prescribed_type() {
  ParamBinder<PrescribedParams> b;
  // The node and the motion are resolved by key through BuildContext.
  b.by_hand().text("node", "node whose DOF is driven");
  b.text("dof", &PrescribedParams::dof, "the driven DOF (ux, uy, rz, ...)");
  b.by_hand().object("motion", "function",
                     "the motion d(t) with its rate and acceleration, e.g. {type: spin_up, ...}");
  return ConstraintType{"prescribed",
                        "one DOF moved along a given motion d(t) (eliminated; its rate and acceleration enter the "
                        "other equations)",
                        b.schema(), [b](const Params& p, BuildContext& ctx) {
                          ctx.prescribe(ctx.dof(p, "node", b.read(p).dof), ctx.function(p, "motion"));
                        }};
}

}  // namespace strand::constraints
