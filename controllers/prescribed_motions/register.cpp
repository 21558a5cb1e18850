// Registers the prescribed-motion function `spin_up` and the `hub_frame` sensor.
#include <algorithm>

#include "controllers/prescribed_motions/hub_frame.hpp"
#include "controllers/prescribed_motions/spin_up.hpp"
#include "core/api/param_binder.hpp"
#include "core/plugin/plugin_api.hpp"

namespace strand::prescribed_motions {

namespace {

struct SpinUpParams {
  double omega = 0.0;
  double t_spin = 0.0;
};

ParamBinder<SpinUpParams> spin_up_params() {
  ParamBinder<SpinUpParams> b;
  b.real("omega", &SpinUpParams::omega, "ω: the rate reached at t_spin and kept after [rad/s]");
  b.real("t_spin", &SpinUpParams::t_spin, "T: the spin-up time").positive();
  return b;
}

/// Both keys are nodes, which BuildContext resolves by key: nothing to bind.
ParamSchema hub_frame_schema() {
  ParamSchema s;
  s.text("hub", "node whose rotation rz turns the frame (its ux, uy move it, when it has them)");
  s.text("node", "node whose displacement (ux, uy) is expressed in the hub's frame");
  return s;
}

std::unique_ptr<Controller> make_hub_frame(const Params& p, BuildContext& ctx) {
  const auto hub_dofs = ctx.dof_names(p, "hub");
  const auto has = [&](const char* name) { return std::find(hub_dofs.begin(), hub_dofs.end(), name) != hub_dofs.end(); };
  std::optional<DofId> hub_ux, hub_uy;
  if (has("ux")) hub_ux = ctx.dof(p, "hub", "ux");
  if (has("uy")) hub_uy = ctx.dof(p, "hub", "uy");
  if ((ctx.position(p, "node") - ctx.position(p, "hub")).norm() == 0.0)
    throw p.error("node", "the node's reference position coincides with the hub's");
  return std::make_unique<HubFrameSensor>(ctx.position(p, "hub"), ctx.position(p, "node"), ctx.dof(p, "hub", "rz"),
                                          hub_ux, hub_uy, ctx.dof(p, "node", "ux"), ctx.dof(p, "node", "uy"));
}

void register_prescribed_motions(Registrar& r) {
  const ParamBinder<SpinUpParams> spin_up = spin_up_params();
  r.add(FunctionType{"spin_up",
                     "spin-up ψ(t) = (ω/T)[t²/2 + (T/2π)²(cos(2πt/T) − 1)] for t ≤ T, ω(t − T/2) after "
                     "(Simo & Vu-Quoc 1986; Kane, Ryan & Banerjee 1987)",
                     spin_up.schema(), [spin_up](const Params& p, BuildContext&) -> std::unique_ptr<TimeFunction> {
                       const SpinUpParams in = spin_up.read(p);
                       return std::make_unique<SpinUp>(in.omega, in.t_spin);
                     }});
  r.add_controller(ControllerType{"hub_frame",
                                  "sensor (no force): signals u, w, a node's displacement along and across its "
                                  "reference direction in the frame turning with a hub node's rz",
                                  hub_frame_schema(), make_hub_frame});
}

}  // namespace

}  // namespace strand::prescribed_motions

STRAND_PLUGIN("prescribed_motions", "1.0.0", strand::prescribed_motions::register_prescribed_motions)
