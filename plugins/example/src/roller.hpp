#pragma once
// A roller support: a node that rolls along a straight track, so its displacement across the
// track is held at zero (that DOF is fixed: eliminated from the equations), while the
// translation along the track and the rotation stay free.
//
// A constraint is no object that lives through the run: its `apply` acts once, while the
// model is built, through the BuildContext (fix a DOF, or prescribe its motion).
#include "core/plugin/registry.hpp"

namespace example {

/// Fixes the DOF named by `across` ("ux" or "uy") of the node named by `node`.
void apply_roller(const strand::Params& p, strand::BuildContext& ctx);

/// The `roller` constraint type: name, parameter schema and apply function.
strand::ConstraintType roller_type();

}  // namespace example
