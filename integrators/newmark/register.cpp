// Registers the `newmark` integrator.
#include "core/plugin/plugin_api.hpp"
#include "integrators/common/newton_params.hpp"
#include "integrators/newmark/newmark.hpp"

namespace strand::newmark {

namespace {

ParamSchema schema() {
  ParamSchema s;
  s.real("beta", "Newmark β (1/4: trapezoidal rule)").defaults_to(0.25).positive().at_most(0.5);
  s.real("gamma", "Newmark γ (1/2: no numerical damping)").defaults_to(0.5).at_least(0.5).at_most(1.0);
  s.choice("predictor", {"zero", "constant", "two_step"},
           "accelerations Newton starts a step from: 0 (the note's Eqs. 15-16), a_n, or a_(n-1) (exact for "
           "constant and for period-2 accelerations, i.e. modes far above 1/dt under the trapezoidal rule)")
      .defaults_to(std::string("zero"));
  alpha_family::add_newton_params(s);
  return s;
}

std::unique_ptr<Integrator> make(const Params& p) {
  NewmarkSettings s;
  s.beta = p.real("beta");
  s.gamma = p.real("gamma");
  const std::string predictor = p.text("predictor");
  s.predictor = predictor == "constant" ? Predictor::constant : predictor == "two_step" ? Predictor::two_step : Predictor::zero;
  s.newton = alpha_family::newton_settings(p);
  return std::make_unique<NewmarkIntegrator>(s);
}

void register_newmark(Registrar& r) {
  r.add(IntegratorType{"newmark",
                       "Newmark–Newton (Simo & Vu-Quoc 1986; slewing note Section 4), Newton on the "
                       "accelerations with the exact element and controller tangents",
                       schema(), make});
}

}  // namespace

}  // namespace strand::newmark

STRAND_PLUGIN("newmark", "1.0.0", strand::newmark::register_newmark)
