// Registers the `hht` integrator.
#include "core/plugin/plugin_api.hpp"
#include "integrators/common/newton_params.hpp"
#include "integrators/hht/hht.hpp"

namespace strand::hht {

namespace {

ParamSchema schema() {
  ParamSchema s;
  s.real("alpha", "HHT α (0: trapezoidal rule; −1/3: the most dissipative)")
      .defaults_to(-0.05).at_least(-1.0 / 3.0).at_most(0.0);
  s.real("beta", "Newmark β (default (1 − α)²/4)").positive().at_most(0.5).optional();
  s.real("gamma", "Newmark γ (default 1/2 − α)").at_least(0.5).at_most(1.0).optional();
  alpha_family::add_newton_params(s);
  return s;
}

std::unique_ptr<Integrator> make(const Params& p) {
  HhtSettings s = HhtSettings::from_alpha(p.real("alpha"));
  if (p.has("beta")) s.beta = p.real("beta");
  if (p.has("gamma")) s.gamma = p.real("gamma");
  s.newton = alpha_family::newton_settings(p);
  return std::make_unique<HhtIntegrator>(s);
}

void register_hht(Registrar& r) {
  r.add(IntegratorType{"hht",
                       "Hilber–Hughes–Taylor α (1977): M a + (1+α)(P−F)_{n+1} − α(P−F)_n = 0, Newton on the "
                       "accelerations with the exact element and controller tangents",
                       schema(), make});
}

}  // namespace

}  // namespace strand::hht

STRAND_PLUGIN("hht", "1.0.0", strand::hht::register_hht)
