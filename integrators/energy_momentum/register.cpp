// Registers the `energy_momentum` integrator.
#include "core/api/param_binder.hpp"
#include "core/plugin/plugin_api.hpp"
#include "integrators/energy_momentum/energy_momentum.hpp"

namespace strand::energy_momentum {

namespace {

ParamBinder<EnergyMomentumSettings> param_binder() {
  using S = EnergyMomentumSettings;
  ParamBinder<S> b;
  b.real("tolerance", &S::tolerance, "Newton tolerance on the residual ratio").defaults_to(1e-10).positive().below(1.0);
  b.integer("max_iterations", &S::max_iterations, "Newton iterations before the step fails")
      .defaults_to(20L).at_least(1);
  b.choice("criterion", &S::criterion,
           {{"initial_ratio", Criterion::initial_ratio}, {"successive_ratio", Criterion::successive_ratio}},
           "residual ratio: ||R(i)||/||R(0)|| or ||R(i+1)||/||R(i)||")
      .defaults_to("initial_ratio");
  b.real("roundoff_floor", &S::roundoff_floor, "converged when ||R|| is below this times the force magnitude")
      .defaults_to(1e-13).non_negative().below(1e-3);
  b.boolean("line_search", &S::line_search, "halve the Newton update while it increases ||R||").defaults_to(true);
  return b;
}

void register_energy_momentum(Registrar& r) {
  const ParamBinder<EnergyMomentumSettings> params = param_binder();
  r.add(IntegratorType{"energy_momentum",
                       "energy–momentum conserving midpoint rule (Simo–Tarnow): exact energy balance, "
                       "linear and angular momentum kept; every element must be a ConservingElement",
                       params.schema(), [params](const Params& p) -> std::unique_ptr<Integrator> {
                         return std::make_unique<EnergyMomentumIntegrator>(params.read(p));
                       }});
}

}  // namespace

}  // namespace strand::energy_momentum

STRAND_PLUGIN("energy_momentum", "1.0.0", strand::energy_momentum::register_energy_momentum)
