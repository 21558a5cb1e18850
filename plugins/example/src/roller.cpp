#include "roller.hpp"

#include "core/api/build_context.hpp"

namespace example {

void apply_roller(const strand::Params& p, strand::BuildContext& ctx) {
  // ctx.dof reports a node that does not exist, or has no such DOF, at the `node` key.
  ctx.fix(ctx.dof(p, "node", p.text("across")));
}

strand::ConstraintType roller_type() {
  strand::ConstraintType type;
  type.name = "roller";
  type.doc = "roller support: the node's displacement across its track held at zero, the rest free";
  type.schema.text("node", "node on the roller");
  type.schema.choice("across", {"ux", "uy"}, "the translation held at zero (uy: a horizontal track)")
      .defaults_to(std::string("uy"));
  type.apply = apply_roller;
  return type;
}

}  // namespace example
