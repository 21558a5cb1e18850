#pragma once
// The constraint types: DOFs held at zero, or moved along a prescribed history. Both are
// eliminated from the equations by the DofMap.
#include "core/api/build_context.hpp"
#include "core/api/params.hpp"

namespace strand::constraints {

ParamSchema fixed_schema();
/// Holds the listed DOFs (all of the node's by default) at zero.
void apply_fixed(const Params& p, BuildContext& ctx);

ParamSchema prescribed_schema();
/// d(t) = motion(t) on one DOF; its rate and acceleration drive the rest of the model.
void apply_prescribed(const Params& p, BuildContext& ctx);

}  // namespace strand::constraints
