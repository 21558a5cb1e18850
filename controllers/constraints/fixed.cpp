#include <optional>
#include <string>
#include <vector>

#include "controllers/constraints/constraints.hpp"
#include "core/api/build_context.hpp"
#include "core/api/param_binder.hpp"

namespace strand::constraints {

namespace {

struct FixedParams {
  std::optional<std::vector<std::string>> dofs;  ///< absent: every DOF of the node
};

}  // namespace

ConstraintType fixed_type() {
  ParamBinder<FixedParams> b;
  b.by_hand().text("node", "node whose DOFs are fixed");  // resolved by BuildContext
  b.text_list("dofs", &FixedParams::dofs, "DOF names to fix (default: every DOF of the node)");
  return ConstraintType{"fixed", "DOFs of a node held at zero (eliminated)", b.schema(),
                        [b](const Params& p, BuildContext& ctx) {
                          const FixedParams in = b.read(p);
                          const std::vector<std::string> names = in.dofs ? *in.dofs : ctx.dof_names(p, "node");
                          if (names.empty()) throw p.error("node", "node '" + p.text("node") + "' has no DOFs to fix");
                          for (const auto& name : names) ctx.fix(ctx.dof(p, "node", name));
                        }};
}

}  // namespace strand::constraints
