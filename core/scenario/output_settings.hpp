#pragma once
// The keys of a scenario's output.vtk: and output.geometry: blocks, and the settings read from
// them (the writers themselves are in core/output/).
#include "core/api/params.hpp"
#include "core/scenario/scenario.hpp"

namespace strand {

ParamSchema vtk_output_schema();
ParamSchema geometry_output_schema();
/// Settings from validated blocks (every and times are exclusive: a located error).
VtkOutputSettings vtk_output_settings(const Params& p);
GeometryOutputSettings geometry_output_settings(const Params& p);

}  // namespace strand
