#pragma once
// The constraint types: DOFs held at zero, or moved along a prescribed history. Both are
// eliminated from the equations by the DofMap.
#include "core/plugin/registry.hpp"

namespace strand::constraints {

/// `fixed`: holds the listed DOFs (all of the node's by default) at zero.
ConstraintType fixed_type();

/// `prescribed`: d(t) = motion(t) on one DOF; its rate and acceleration drive the rest of the
/// model.
ConstraintType prescribed_type();

}  // namespace strand::constraints
