#include "core/scenario/scenario_schemas.hpp"

#include <string>
#include <vector>

#include "core/linalg/linear_solver.hpp"

namespace strand {

ParamSchema plugins_schema() {
  ParamSchema s;
  s.text_list("paths", "extra plugin directories, relative to the scenario file").optional();
  return s;
}

ParamSchema node_schema() {
  ParamSchema s;
  s.text("name", "node name");
  s.real("x", "reference x coordinate").defaults_to(0.0);
  s.real("y", "reference y coordinate").defaults_to(0.0);
  return s;
}

ParamSchema line_schema() {
  ParamSchema s;
  s.real_list("from", "start point [x, y]").size(2).optional();
  s.real_list("to", "end point [x, y]").size(2).optional();
  s.text("from_node", "existing node to start at (instead of from)").optional();
  s.text("to_node", "existing node to end at (instead of to)").optional();
  // The bound keeps a typo from asking for more memory than any machine has.
  s.integer("elements", "number of elements along the line").at_least(1).at_most(10000000);
  return s;
}

ParamSchema run_schema() {
  ParamSchema s;
  s.real("t_end", "end time of the simulation").positive();
  s.real("dt", "time step").positive();
  s.real("dt_min", "smallest step the step control may cut to (default dt/1024)").positive().optional();
  s.integer("grow_after", "successful steps before a cut step is doubled back").at_least(1).defaults_to(4L);
  s.choice("solver", linear_solver_names(), "linear solver").defaults_to(std::string("auto"));
  s.integer("threads", "threads that evaluate and assemble the elements (results do not depend on it)")
      .at_least(1).at_most(256).defaults_to(1L);
  s.boolean("fixed_step", "a Newton failure stops the run instead of halving the step").defaults_to(false);
  s.boolean("check_tangents", "compare every element's and controller's tangent with finite differences at t = 0")
      .defaults_to(false);
  s.real("tangent_tolerance", "with check_tangents: largest accepted relative error of a tangent entry (default 1e-6)")
      .positive().optional();
  return s;
}

ParamSchema step_control_schema() {
  ParamSchema s;
  s.real("relative_tolerance", "local error accepted relative to |d|").positive().defaults_to(1e-4);
  s.real("absolute_tolerance", "local error accepted where d is near zero").positive().defaults_to(1e-8);
  return s;
}

ParamSchema initial_condition_schema() {
  ParamSchema s;
  s.text("node", "node name");
  s.text("dof", "DOF name (ux, uy, rz, ...)");
  s.real("d", "initial displacement").defaults_to(0.0);
  s.real("v", "initial velocity").defaults_to(0.0);
  return s;
}

ParamSchema output_schema() {
  ParamSchema s;
  s.integer("every", "record every k-th accepted step").at_least(1).defaults_to(1L);
  s.integer("flush_every", "flush output files every k records").at_least(1).defaults_to(10L);
  return s;
}

ParamSchema probe_schema() {
  ParamSchema s;
  s.text("name", "column name in probes.csv").optional();
  s.text("node", "node name (a DOF probe)").optional();
  s.text("dof", "DOF name (a DOF probe)").optional();
  s.choice("quantity", {"displacement", "velocity", "acceleration"}, "what to record of the DOF")
      .defaults_to(std::string("displacement"));
  s.text("signal", "controller signal as CONTROLLER.SIGNAL (a signal probe)").optional();
  s.choice("system", {"kinetic_energy", "strain_energy", "total_energy", "linear_momentum_x", "linear_momentum_y",
                      "angular_momentum"},
           "a whole-model quantity (a system probe): ½vᵀMv, the elements' stored energy, their sum, "
           "Σ(Mv) over ux or uy, the angular momentum about the origin")
      .optional();
  return s;
}

ParamSchema check_schema() {
  ParamSchema s;
  s.text("name", "check name");
  s.text("probe", "probe (column of probes.csv) to check");
  s.choice("at", {"end", "max", "min", "max_abs", "time"}, "which value of the probe").defaults_to(std::string("end"));
  s.real("time", "for at: time, the record nearest this time").optional();
  s.real("expected", "the independent value");
  s.real("abs_tolerance", "largest accepted |value − expected|").positive().optional();
  s.real("rel_tolerance", "largest accepted |value − expected| / |expected|").positive().optional();
  s.text("source", "where the expected value comes from").defaults_to(std::string(""));
  return s;
}

ParamSchema modal_check_schema() {
  ParamSchema s;
  s.text("name", "check name (default: mode_N_period, mode_N_frequency or mode_N_omega)").optional();
  s.integer("mode", "mode number: 1 is the lowest |ω|, rigid-body modes included").at_least(1);
  s.real("expected_period", "the independent period 2π/ω").positive().optional();
  s.real("expected_frequency", "the independent frequency ω/2π").positive().optional();
  s.real("expected_omega", "the independent circular frequency ω").non_negative().optional();
  s.real("abs_tolerance", "largest accepted |value − expected|").positive().optional();
  s.real("rel_tolerance", "largest accepted |value − expected| / |expected|").positive().optional();
  s.text("source", "where the expected value comes from").defaults_to(std::string(""));
  return s;
}

ParamSchema format_schema() {
  ParamSchema s;
  s.integer("format_version", "scenario file format version").at_least(1).at_most(1).defaults_to(1L);
  return s;
}

}  // namespace strand
