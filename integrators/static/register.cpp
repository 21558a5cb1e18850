// Registers the `static` integrator.
#include "core/api/param_binder.hpp"
#include "core/plugin/plugin_api.hpp"
#include "integrators/static/static_solver.hpp"

namespace strand::static_solver {

namespace {

ParamBinder<StaticSettings> param_binder() {
  using S = StaticSettings;
  ParamBinder<S> b;
  b.real("tolerance", &S::tolerance, "Newton tolerance on ||R(i)||/||R(0)|| within a load step")
      .defaults_to(1e-10).positive().below(1.0);
  b.real("correction_tolerance", &S::correction_tolerance,
         "also converged when a Newton update ||Δd|| is below this times ||d||")
      .defaults_to(1e-12).non_negative().below(1e-3);
  b.integer("max_iterations", &S::max_iterations, "Newton iterations before the load step fails")
      .defaults_to(25L).at_least(1);
  b.real("roundoff_floor", &S::roundoff_floor, "converged when ||R|| is below this times the force magnitude")
      .defaults_to(1e-13).non_negative().below(1e-3);
  b.boolean("line_search", &S::line_search, "halve the Newton update while the trial fails line_search_test")
      .defaults_to(false);
  b.choice("line_search_test", &S::line_search_test,
           {{"correction", LineSearchTest::correction}, {"residual", LineSearchTest::residual}},
           "trial accepted when ||J⁻¹R|| < ||Δd|| (correction) or ||R|| decreases (residual)")
      .defaults_to("correction");
  return b;
}

void register_static(Registrar& r) {
  const ParamBinder<StaticSettings> params = param_binder();
  r.add(IntegratorType{"static",
                       "static equilibrium F(t, d) = P(d) by Newton with the exact tangent; time is the "
                       "load parameter (load steps of dt, loads ramped by their histories)",
                       params.schema(), [params](const Params& p) -> std::unique_ptr<Integrator> {
                         return std::make_unique<StaticIntegrator>(params.read(p));
                       }});
}

}  // namespace

}  // namespace strand::static_solver

STRAND_PLUGIN("static", "1.0.0", strand::static_solver::register_static)
