// Registers the `static` integrator.
#include "core/plugin/plugin_api.hpp"
#include "integrators/static/static_solver.hpp"

namespace strand::static_solver {

namespace {

ParamSchema schema() {
  ParamSchema s;
  s.real("tolerance", "Newton tolerance on ||R(i)||/||R(0)|| within a load step").defaults_to(1e-10).positive().below(1.0);
  s.real("correction_tolerance", "also converged when a Newton update ||Δd|| is below this times ||d||")
      .defaults_to(1e-12).non_negative().below(1e-3);
  s.integer("max_iterations", "Newton iterations before the load step fails").defaults_to(25L).at_least(1);
  s.real("roundoff_floor", "converged when ||R|| is below this times the force magnitude")
      .defaults_to(1e-13).non_negative().below(1e-3);
  s.boolean("line_search", "halve the Newton update while the trial fails line_search_test").defaults_to(false);
  s.choice("line_search_test", {"correction", "residual"},
           "trial accepted when ||J⁻¹R|| < ||Δd|| (correction) or ||R|| decreases (residual)")
      .defaults_to(std::string("correction"));
  return s;
}

std::unique_ptr<Integrator> make(const Params& p) {
  StaticSettings s;
  s.tolerance = p.real("tolerance");
  s.correction_tolerance = p.real("correction_tolerance");
  s.max_iterations = static_cast<int>(p.integer("max_iterations"));
  s.roundoff_floor = p.real("roundoff_floor");
  s.line_search = p.boolean("line_search");
  s.line_search_test = p.text("line_search_test") == "residual" ? LineSearchTest::residual : LineSearchTest::correction;
  return std::make_unique<StaticIntegrator>(s);
}

void register_static(Registrar& r) {
  r.add(IntegratorType{"static",
                       "static equilibrium F(t, d) = P(d) by Newton with the exact tangent; time is the "
                       "load parameter (load steps of dt, loads ramped by their histories)",
                       schema(), make});
}

}  // namespace

}  // namespace strand::static_solver

STRAND_PLUGIN("static", "1.0.0", strand::static_solver::register_static)
