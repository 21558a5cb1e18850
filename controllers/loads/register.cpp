// Registers the `nodal_force` load and the load-history functions.
#include "controllers/loads/nodal_force.hpp"
#include "controllers/loads/time_functions.hpp"
#include "core/plugin/plugin_api.hpp"

namespace strand::loads {

namespace {

ParamSchema nodal_force_schema() {
  ParamSchema s;
  s.text("node", "node the force acts on");
  s.text("dof", "DOF it acts on: ux, uy (force) or rz (moment)");
  s.real("value", "magnitude (multiplied by the history)");
  s.object("history", "function", "time history f(t) (default: constant 1)").optional();
  return s;
}

std::unique_ptr<Controller> make_nodal_force(const Params& p, BuildContext& ctx) {
  std::unique_ptr<TimeFunction> history;
  if (p.has("history")) history = ctx.function(p, "history");
  return std::make_unique<NodalForce>(ctx.dof(p, "node", p.text("dof")), p.real("value"), std::move(history));
}

void register_loads(Registrar& r) {
  r.add_load(ControllerType{"nodal_force", "dead force or moment on one DOF: value · history(t)",
                            nodal_force_schema(), make_nodal_force});

  ParamSchema constant;
  constant.real("value", "the constant").defaults_to(1.0);
  r.add(FunctionType{"constant", "f(t) = value", constant,
                     [](const Params& p, BuildContext&) -> std::unique_ptr<TimeFunction> {
                       return std::make_unique<Constant>(p.real("value"));
                     }});

  ParamSchema ramp;
  ramp.real("t0", "start of the ramp").defaults_to(0.0);
  ramp.real("t1", "end of the ramp (f = 1 after)");
  r.add(FunctionType{"linear_ramp", "0 before t0, linear to 1 at t1, 1 after", ramp,
                     [](const Params& p, BuildContext&) -> std::unique_ptr<TimeFunction> {
                       if (!(p.real("t1") > p.real("t0"))) throw p.error("t1", "must be > t0");
                       return std::make_unique<LinearRamp>(p.real("t0"), p.real("t1"));
                     }});

  ParamSchema harmonic;
  harmonic.real("amplitude", "amplitude").defaults_to(1.0);
  harmonic.real("frequency", "frequency in Hz").positive();
  harmonic.real("phase", "phase in radians").defaults_to(0.0);
  r.add(FunctionType{"harmonic", "amplitude · sin(2π frequency t + phase)", harmonic,
                     [](const Params& p, BuildContext&) -> std::unique_ptr<TimeFunction> {
                       return std::make_unique<Harmonic>(p.real("amplitude"), p.real("frequency"), p.real("phase"));
                     }});

  ParamSchema hat;
  hat.real("peak", "peak value").defaults_to(1.0);
  hat.real("t_peak", "time of the peak").positive();
  hat.real("t_end", "end of the pulse").positive();
  r.add(FunctionType{"hat_pulse", "linear rise from 0 to peak at t_peak, linear fall to 0 at t_end", hat,
                     [](const Params& p, BuildContext&) -> std::unique_ptr<TimeFunction> {
                       if (!(p.real("t_end") > p.real("t_peak"))) throw p.error("t_end", "must be > t_peak");
                       return std::make_unique<HatPulse>(p.real("peak"), p.real("t_peak"), p.real("t_end"));
                     }});
}

}  // namespace

}  // namespace strand::loads

STRAND_PLUGIN("loads", "1.0.0", strand::loads::register_loads)
