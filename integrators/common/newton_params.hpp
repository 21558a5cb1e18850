#pragma once
// The Newton parameters the α-family integrators accept, with newmark's names, defaults and
// ranges, so that `tolerance`, `criterion`, ... mean the same in every dynamic integrator.
// Each integrator includes them in its own binder: b.include(&Settings::newton, newton_params()).
#include <string>

#include "core/api/param_binder.hpp"
#include "integrators/common/newton_on_accelerations.hpp"

namespace strand::alpha_family {

inline ParamBinder<NewtonSettings> newton_params() {
  using S = NewtonSettings;
  ParamBinder<S> b;
  b.real("tolerance", &S::tolerance, "Newton tolerance on the residual ratio").defaults_to(1e-8).positive().below(1.0);
  b.integer("max_iterations", &S::max_iterations, "Newton iterations before the step fails")
      .defaults_to(20L).at_least(1);
  b.choice("criterion", &S::criterion,
           {{"initial_ratio", Criterion::initial_ratio}, {"successive_ratio", Criterion::successive_ratio}},
           "residual ratio: ||R(i)||/||R(0)|| or ||R(i+1)||/||R(i)||")
      .defaults_to("initial_ratio");
  b.real("roundoff_floor", &S::roundoff_floor, "converged when ||R|| is below this times the force magnitude")
      .defaults_to(1e-13).non_negative().below(1e-3);
  b.real("roundoff_plateau", &S::plateau_factor,
         "converged when a full update does not halve an ||R|| below this times the internal forces' round-off")
      .defaults_to(100.0).non_negative();
  b.boolean("line_search", &S::line_search, "halve the Newton update while it increases ||R||").defaults_to(true);
  return b;
}

}  // namespace strand::alpha_family
