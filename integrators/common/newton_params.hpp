#pragma once
// The Newton parameters the α-family integrators accept, with newmark's names, defaults and
// ranges, so that `tolerance`, `criterion`, ... mean the same in every dynamic integrator.
#include <string>

#include "core/api/params.hpp"
#include "integrators/common/newton_on_accelerations.hpp"

namespace strand::alpha_family {

inline void add_newton_params(ParamSchema& s) {
  s.real("tolerance", "Newton tolerance on the residual ratio").defaults_to(1e-8).positive().below(1.0);
  s.integer("max_iterations", "Newton iterations before the step fails").defaults_to(20L).at_least(1);
  s.choice("criterion", {"initial_ratio", "successive_ratio"},
           "residual ratio: ||R(i)||/||R(0)|| or ||R(i+1)||/||R(i)||")
      .defaults_to(std::string("initial_ratio"));
  s.real("roundoff_floor", "converged when ||R|| is below this times the force magnitude")
      .defaults_to(1e-13).non_negative().below(1e-3);
  s.real("roundoff_plateau",
         "converged when a full update does not halve an ||R|| below this times the internal forces' round-off")
      .defaults_to(100.0).non_negative();
  s.boolean("line_search", "halve the Newton update while it increases ||R||").defaults_to(true);
}

inline NewtonSettings newton_settings(const Params& p) {
  NewtonSettings s;
  s.tolerance = p.real("tolerance");
  s.max_iterations = static_cast<int>(p.integer("max_iterations"));
  s.criterion = p.text("criterion") == "successive_ratio" ? Criterion::successive_ratio : Criterion::initial_ratio;
  s.roundoff_floor = p.real("roundoff_floor");
  s.plateau_factor = p.real("roundoff_plateau");
  s.line_search = p.boolean("line_search");
  return s;
}

}  // namespace strand::alpha_family
