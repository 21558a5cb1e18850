// Registers the `generalized_alpha` integrator.
#include "core/plugin/plugin_api.hpp"
#include "integrators/common/newton_params.hpp"
#include "integrators/generalized_alpha/generalized_alpha.hpp"

namespace strand::generalized_alpha {

namespace {

ParamSchema schema() {
  ParamSchema s;
  s.real("rho_inf", "spectral radius at ωΔt → ∞ (1: no numerical dissipation; 0: annihilates the highest modes)")
      .defaults_to(0.8).at_least(0.0).at_most(1.0);
  s.choice("forces_at", {"end_of_step", "interpolated_state"},
           "M ẍ = F − P at t_{n+1} with an auxiliary acceleration (Arnold & Brüls), or M a_{n+1−αm} = F − P "
           "at the αf-interpolated state (Chung & Hulbert as published)")
      .defaults_to(std::string("end_of_step"));
  alpha_family::add_newton_params(s);
  return s;
}

std::unique_ptr<Integrator> make(const Params& p) {
  GeneralizedAlphaSettings s;
  s.rho_inf = p.real("rho_inf");
  s.c = AlphaCoefficients::from_rho_inf(s.rho_inf);
  s.forces_at = p.text("forces_at") == "interpolated_state" ? ForcesAt::interpolated_state : ForcesAt::end_of_step;
  s.newton = alpha_family::newton_settings(p);
  return std::make_unique<GeneralizedAlphaIntegrator>(s);
}

void register_generalized_alpha(Registrar& r) {
  r.add(IntegratorType{"generalized_alpha",
                       "generalized-α (Chung & Hulbert 1993) with one parameter ρ∞, Newton on the accelerations "
                       "with the exact element and controller tangents",
                       schema(), make});
}

}  // namespace

}  // namespace strand::generalized_alpha

STRAND_PLUGIN("generalized_alpha", "1.0.0", strand::generalized_alpha::register_generalized_alpha)
