// Registers the `nodal_force` load and the load-history functions.
#include "controllers/loads/nodal_force.hpp"
#include "controllers/loads/time_functions.hpp"
#include "core/api/param_binder.hpp"
#include "core/plugin/plugin_api.hpp"

namespace strand::loads {

namespace {

struct NodalForceParams {
  std::string dof;
  double value = 0.0;
};

struct ConstantParams {
  double value = 1.0;
};

struct RampParams {
  double t0 = 0.0;
  double t1 = 0.0;
};

struct HarmonicParams {
  double amplitude = 1.0;
  double frequency = 0.0;
  double phase = 0.0;
};

struct HatParams {
  double peak = 1.0;
  double t_peak = 0.0;
  double t_end = 0.0;
};

void register_nodal_force(Registrar& r) {
  ParamBinder<NodalForceParams> b;
  b.by_hand().text("node", "node the force acts on");  // resolved by BuildContext::dof
  b.text("dof", &NodalForceParams::dof, "DOF it acts on: ux, uy (force) or rz (moment)");
  b.real("value", &NodalForceParams::value, "magnitude (multiplied by the history)");
  b.by_hand().object("history", "function", "time history f(t) (default: constant 1)").optional();
  r.add_load(ControllerType{"nodal_force", "dead force or moment on one DOF: value · history(t)", b.schema(),
                            [b](const Params& p, BuildContext& ctx) -> std::unique_ptr<Controller> {
                              const NodalForceParams in = b.read(p);
                              std::unique_ptr<TimeFunction> history;
                              if (p.has("history")) history = ctx.function(p, "history");
                              return std::make_unique<NodalForce>(ctx.dof(p, "node", in.dof), in.value,
                                                                  std::move(history));
                            }});
}

void register_functions(Registrar& r) {
  ParamBinder<ConstantParams> constant;
  constant.real("value", &ConstantParams::value, "the constant").defaults_to(1.0);
  r.add(FunctionType{"constant", "f(t) = value", constant.schema(),
                     [constant](const Params& p, BuildContext&) -> std::unique_ptr<TimeFunction> {
                       return std::make_unique<Constant>(constant.read(p).value);
                     }});

  ParamBinder<RampParams> ramp;
  ramp.real("t0", &RampParams::t0, "start of the ramp").defaults_to(0.0);
  ramp.real("t1", &RampParams::t1, "end of the ramp (f = 1 after)");
  r.add(FunctionType{"linear_ramp", "0 before t0, linear to 1 at t1, 1 after", ramp.schema(),
                     [ramp](const Params& p, BuildContext&) -> std::unique_ptr<TimeFunction> {
                       const RampParams in = ramp.read(p);
                       if (!(in.t1 > in.t0)) throw p.error("t1", "must be > t0");
                       return std::make_unique<LinearRamp>(in.t0, in.t1);
                     }});

  ParamBinder<HarmonicParams> harmonic;
  harmonic.real("amplitude", &HarmonicParams::amplitude, "amplitude").defaults_to(1.0);
  harmonic.real("frequency", &HarmonicParams::frequency, "frequency in Hz").positive();
  harmonic.real("phase", &HarmonicParams::phase, "phase in radians").defaults_to(0.0);
  r.add(FunctionType{"harmonic", "amplitude · sin(2π frequency t + phase)", harmonic.schema(),
                     [harmonic](const Params& p, BuildContext&) -> std::unique_ptr<TimeFunction> {
                       const HarmonicParams in = harmonic.read(p);
                       return std::make_unique<Harmonic>(in.amplitude, in.frequency, in.phase);
                     }});

  ParamBinder<HatParams> hat;
  hat.real("peak", &HatParams::peak, "peak value").defaults_to(1.0);
  hat.real("t_peak", &HatParams::t_peak, "time of the peak").positive();
  hat.real("t_end", &HatParams::t_end, "end of the pulse").positive();
  r.add(FunctionType{"hat_pulse", "linear rise from 0 to peak at t_peak, linear fall to 0 at t_end", hat.schema(),
                     [hat](const Params& p, BuildContext&) -> std::unique_ptr<TimeFunction> {
                       const HatParams in = hat.read(p);
                       if (!(in.t_end > in.t_peak)) throw p.error("t_end", "must be > t_peak");
                       return std::make_unique<HatPulse>(in.peak, in.t_peak, in.t_end);
                     }});
}

void register_loads(Registrar& r) {
  register_nodal_force(r);
  register_functions(r);
}

}  // namespace

}  // namespace strand::loads

STRAND_PLUGIN("loads", "1.0.0", strand::loads::register_loads)
