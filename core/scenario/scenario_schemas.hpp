#pragma once
// The keys of the host's own blocks of a scenario file (plugins:, model.nodes[], lines, run:,
// output:, probes, checks, …), each a ParamSchema the loader validates against; the plugins'
// blocks have their types' schemas. docs/scenario-format.md lists the same keys (a test
// compares them).
#include "core/api/params.hpp"

namespace strand {

ParamSchema plugins_schema();
ParamSchema node_schema();
ParamSchema line_schema();
ParamSchema run_schema();
ParamSchema step_control_schema();
ParamSchema initial_condition_schema();
ParamSchema output_schema();
ParamSchema probe_schema();
ParamSchema check_schema();
ParamSchema modal_check_schema();
ParamSchema format_schema();

}  // namespace strand
