// Registers the `hht` integrator.
#include <optional>

#include "core/plugin/plugin_api.hpp"
#include "integrators/common/newton_params.hpp"
#include "integrators/hht/hht.hpp"

namespace strand::hht {

namespace {

/// What the block gives; β and γ default to HHT's values for α (HhtSettings::from_alpha).
struct HhtParams {
  double alpha = -0.05;
  std::optional<double> beta;
  std::optional<double> gamma;
  alpha_family::NewtonSettings newton;
};

ParamBinder<HhtParams> param_binder() {
  using S = HhtParams;
  ParamBinder<S> b;
  b.real("alpha", &S::alpha, "HHT α (0: trapezoidal rule; −1/3: the most dissipative)")
      .defaults_to(-0.05).at_least(-1.0 / 3.0).at_most(0.0);
  b.real("beta", &S::beta, "Newmark β (default (1 − α)²/4)").positive().at_most(0.5);
  b.real("gamma", &S::gamma, "Newmark γ (default 1/2 − α)").at_least(0.5).at_most(1.0);
  b.include(&S::newton, alpha_family::newton_params());
  return b;
}

HhtSettings settings_of(const HhtParams& in) {
  HhtSettings s = HhtSettings::from_alpha(in.alpha);
  if (in.beta) s.beta = *in.beta;
  if (in.gamma) s.gamma = *in.gamma;
  s.newton = in.newton;
  return s;
}

void register_hht(Registrar& r) {
  const ParamBinder<HhtParams> params = param_binder();
  r.add(IntegratorType{"hht",
                       "Hilber–Hughes–Taylor α (1977): M a + (1+α)(P−F)_{n+1} − α(P−F)_n = 0, Newton on the "
                       "accelerations with the exact element and controller tangents",
                       params.schema(), [params](const Params& p) -> std::unique_ptr<Integrator> {
                         return std::make_unique<HhtIntegrator>(settings_of(params.read(p)));
                       }});
}

}  // namespace

}  // namespace strand::hht

STRAND_PLUGIN("hht", "1.0.0", strand::hht::register_hht)
