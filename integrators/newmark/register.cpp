// Registers the `newmark` integrator.
#include "core/plugin/plugin_api.hpp"
#include "integrators/common/newton_params.hpp"
#include "integrators/newmark/newmark.hpp"

namespace strand::newmark {

namespace {

ParamBinder<NewmarkSettings> param_binder() {
  using S = NewmarkSettings;
  ParamBinder<S> b;
  b.real("beta", &S::beta, "Newmark β (1/4: trapezoidal rule)").defaults_to(0.25).positive().at_most(0.5);
  b.real("gamma", &S::gamma, "Newmark γ (1/2: no numerical damping)").defaults_to(0.5).at_least(0.5).at_most(1.0);
  b.choice("predictor", &S::predictor,
           {{"zero", Predictor::zero}, {"constant", Predictor::constant}, {"two_step", Predictor::two_step}},
           "accelerations Newton starts a step from: 0 (the note's Eqs. 15-16), a_n, or a_(n-1) (exact for "
           "constant and for period-2 accelerations, i.e. modes far above 1/dt under the trapezoidal rule)")
      .defaults_to("zero");
  b.include(&S::newton, alpha_family::newton_params());
  return b;
}

void register_newmark(Registrar& r) {
  const ParamBinder<NewmarkSettings> params = param_binder();
  r.add(IntegratorType{"newmark",
                       "Newmark–Newton (Simo & Vu-Quoc 1986; slewing note Section 4), Newton on the "
                       "accelerations with the exact element and controller tangents",
                       params.schema(), [params](const Params& p) -> std::unique_ptr<Integrator> {
                         return std::make_unique<NewmarkIntegrator>(params.read(p));
                       }});
}

}  // namespace

}  // namespace strand::newmark

STRAND_PLUGIN("newmark", "1.0.0", strand::newmark::register_newmark)
