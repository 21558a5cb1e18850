// Registers the `shadow_beam` slewing controller (Eischen, Silverberg & Wang).
#include <cmath>
#include <optional>

#include "controllers/shadow_beam/shadow_beam.hpp"
#include "core/api/param_binder.hpp"
#include "core/plugin/plugin_api.hpp"

namespace strand::shadow_beam {

namespace {

/// The gains and the optional beam data; I_m and L have defaults derived from the model.
struct ShadowBeamParams {
  double alpha1 = 0.0;
  double alpha2 = 0.0;
  double beta_c = 0.0;
  std::optional<double> inertia;
  std::optional<double> length;
};

ParamBinder<ShadowBeamParams> param_binder() {
  using S = ShadowBeamParams;
  ParamBinder<S> b;
  // Nodes, the element set and the path are read by key through BuildContext.
  b.by_hand().text("root", "hinge node: the torque acts on its rotation rz, and θ1 is that rotation");
  b.by_hand().text("tip", "tip node whose inertial displacements (ux, uy) are sensed");
  b.by_hand().object("path", "function",
                     "desired path θ0(t), e.g. {type: rest_to_rest_quintic, theta_end: 1.5708, t_end: 5}");
  b.real("alpha1", &S::alpha1, "α1: angular rate gain (closed-loop damping rate), Eq. 12").defaults_to(0.0).non_negative();
  b.real("alpha2", &S::alpha2, "α2: angular displacement gain (closed-loop frequency), Eq. 12")
      .defaults_to(0.0).non_negative();
  b.real("beta_c", &S::beta_c, "β_c: collocation gain, 0 = collocated, 1 = tip angle, Eq. 13")
      .defaults_to(0.0).non_negative();
  b.real("inertia", &S::inertia, "I_m: rigid-beam inertia about the hinge (default m L²/3 of `beam`), Eq. 11")
      .positive();
  b.by_hand().text("beam", "element set whose translational mass m gives I_m = m L²/3").optional();
  b.real("length", &S::length, "L: unstretched length (default: distance from root to tip)").positive();
  return b;
}

/// The path's end when its parameters give it (the rest_to_rest_* paths' theta_end and
/// t_end): then the controller declares the maneuver's rest state.
std::optional<PathEnd> path_end(const Params& p) {
  const Params& path = p.object("path").params;
  if (!path.has("theta_end") || !path.has("t_end")) return std::nullopt;
  return PathEnd{path.real("theta_end"), path.real("t_end")};
}

std::unique_ptr<Controller> make(const ShadowBeamParams& in, const Params& p, BuildContext& ctx) {
  const Eigen::Vector2d span = ctx.position(p, "tip") - ctx.position(p, "root");
  if (!(span.norm() > 0.0)) throw p.error("tip", "the tip node coincides with the root node");
  ShadowBeamGains g;
  g.alpha1 = in.alpha1;
  g.alpha2 = in.alpha2;
  g.beta_c = in.beta_c;
  g.length = in.length.value_or(span.norm());
  g.reference_angle = std::atan2(span.y(), span.x());
  if (in.inertia) {
    g.inertia = *in.inertia;
  } else {
    if (!p.has("beam")) throw p.error("give either 'inertia' (I_m) or 'beam' (the element set whose m L²/3 is I_m)");
    g.inertia = ctx.element_set_mass(p, "beam") * g.length * g.length / 3.0;  // Eq. 11: I_m = m L²/3
  }
  return std::make_unique<ShadowBeamController>(g, ctx.function(p, "path"), ctx.dof(p, "root", "rz"),
                                                ctx.dof(p, "tip", "ux"), ctx.dof(p, "tip", "uy"), path_end(p));
}

void register_shadow_beam(Registrar& r) {
  const ParamBinder<ShadowBeamParams> params = param_binder();
  r.add_controller(ControllerType{"shadow_beam",
                                  "slewing torque M = M0 + Mc on the root rotation from the shadow-beam law "
                                  "(Eischen, Silverberg & Wang, Eqs. 1–13), with exact tangents",
                                  params.schema(),
                                  [params](const Params& p, BuildContext& ctx) { return make(params.read(p), p, ctx); }});
}

}  // namespace

}  // namespace strand::shadow_beam

STRAND_PLUGIN("shadow_beam", "1.0.0", strand::shadow_beam::register_shadow_beam)
