// Registers the `energy_momentum` integrator.
#include "core/plugin/plugin_api.hpp"
#include "integrators/energy_momentum/energy_momentum.hpp"

namespace strand::energy_momentum {

namespace {

ParamSchema schema() {
  ParamSchema s;
  s.real("tolerance", "Newton tolerance on the residual ratio").defaults_to(1e-10).positive().below(1.0);
  s.integer("max_iterations", "Newton iterations before the step fails").defaults_to(20L).at_least(1);
  s.choice("criterion", {"initial_ratio", "successive_ratio"},
           "residual ratio: ||R(i)||/||R(0)|| or ||R(i+1)||/||R(i)||")
      .defaults_to(std::string("initial_ratio"));
  s.real("roundoff_floor", "converged when ||R|| is below this times the force magnitude")
      .defaults_to(1e-13).non_negative().below(1e-3);
  s.boolean("line_search", "halve the Newton update while it increases ||R||").defaults_to(true);
  return s;
}

std::unique_ptr<Integrator> make(const Params& p) {
  EnergyMomentumSettings s;
  s.tolerance = p.real("tolerance");
  s.max_iterations = static_cast<int>(p.integer("max_iterations"));
  s.criterion = p.text("criterion") == "successive_ratio" ? Criterion::successive_ratio : Criterion::initial_ratio;
  s.roundoff_floor = p.real("roundoff_floor");
  s.line_search = p.boolean("line_search");
  return std::make_unique<EnergyMomentumIntegrator>(s);
}

void register_energy_momentum(Registrar& r) {
  r.add(IntegratorType{"energy_momentum",
                       "energy–momentum conserving midpoint rule (Simo–Tarnow): exact energy balance, "
                       "linear and angular momentum kept; every element must be a ConservingElement",
                       schema(), make});
}

}  // namespace

}  // namespace strand::energy_momentum

STRAND_PLUGIN("energy_momentum", "1.0.0", strand::energy_momentum::register_energy_momentum)
