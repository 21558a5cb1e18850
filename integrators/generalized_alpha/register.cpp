// Registers the `generalized_alpha` integrator.
#include "core/plugin/plugin_api.hpp"
#include "integrators/common/newton_params.hpp"
#include "integrators/generalized_alpha/generalized_alpha.hpp"

namespace strand::generalized_alpha {

namespace {

ParamBinder<GeneralizedAlphaSettings> param_binder() {
  using S = GeneralizedAlphaSettings;
  ParamBinder<S> b;
  b.real("rho_inf", &S::rho_inf,
         "spectral radius at ωΔt → ∞ (1: no numerical dissipation; 0: annihilates the highest modes)")
      .defaults_to(0.8).at_least(0.0).at_most(1.0);
  b.choice("forces_at", &S::forces_at,
           {{"end_of_step", ForcesAt::end_of_step}, {"interpolated_state", ForcesAt::interpolated_state}},
           "M ẍ = F − P at t_{n+1} with an auxiliary acceleration (Arnold & Brüls), or M a_{n+1−αm} = F − P "
           "at the αf-interpolated state (Chung & Hulbert as published)")
      .defaults_to("end_of_step");
  b.include(&S::newton, alpha_family::newton_params());
  return b;
}

void register_generalized_alpha(Registrar& r) {
  const ParamBinder<GeneralizedAlphaSettings> params = param_binder();
  r.add(IntegratorType{"generalized_alpha",
                       "generalized-α (Chung & Hulbert 1993) with one parameter ρ∞, Newton on the accelerations "
                       "with the exact element and controller tangents",
                       params.schema(), [params](const Params& p) -> std::unique_ptr<Integrator> {
                         GeneralizedAlphaSettings s = params.read(p);
                         s.c = AlphaCoefficients::from_rho_inf(s.rho_inf);  // derived from ρ∞
                         return std::make_unique<GeneralizedAlphaIntegrator>(s);
                       }});
}

}  // namespace

}  // namespace strand::generalized_alpha

STRAND_PLUGIN("generalized_alpha", "1.0.0", strand::generalized_alpha::register_generalized_alpha)
