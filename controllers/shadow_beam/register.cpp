// Registers the `shadow_beam` slewing controller (Eischen, Silverberg & Wang).
#include <cmath>

#include "controllers/shadow_beam/shadow_beam.hpp"
#include "core/plugin/plugin_api.hpp"

namespace strand::shadow_beam {

namespace {

ParamSchema schema() {
  ParamSchema s;
  s.text("root", "hinge node: the torque acts on its rotation rz, and θ1 is that rotation");
  s.text("tip", "tip node whose inertial displacements (ux, uy) are sensed");
  s.object("path", "function", "desired path θ0(t), e.g. {type: rest_to_rest_quintic, theta_end: 1.5708, t_end: 5}");
  s.real("alpha1", "α1: angular rate gain (closed-loop damping rate), Eq. 12").defaults_to(0.0).non_negative();
  s.real("alpha2", "α2: angular displacement gain (closed-loop frequency), Eq. 12").defaults_to(0.0).non_negative();
  s.real("beta_c", "β_c: collocation gain, 0 = collocated, 1 = tip angle, Eq. 13").defaults_to(0.0).non_negative();
  s.real("inertia", "I_m: rigid-beam inertia about the hinge (default m L²/3 of `beam`), Eq. 11").positive().optional();
  s.text("beam", "element set whose translational mass m gives I_m = m L²/3").optional();
  s.real("length", "L: unstretched length (default: distance from root to tip)").positive().optional();
  return s;
}

/// The path's end when its parameters give it (the rest_to_rest_* paths' theta_end and
/// t_end): then the controller declares the maneuver's rest state.
std::optional<PathEnd> path_end(const Params& p) {
  const Params& path = p.object("path").params;
  if (!path.has("theta_end") || !path.has("t_end")) return std::nullopt;
  return PathEnd{path.real("theta_end"), path.real("t_end")};
}

std::unique_ptr<Controller> make(const Params& p, BuildContext& ctx) {
  const Eigen::Vector2d span = ctx.position(p, "tip") - ctx.position(p, "root");
  if (!(span.norm() > 0.0)) throw p.error("tip", "the tip node coincides with the root node");
  ShadowBeamGains g;
  g.alpha1 = p.real("alpha1");
  g.alpha2 = p.real("alpha2");
  g.beta_c = p.real("beta_c");
  g.length = p.has("length") ? p.real("length") : span.norm();
  g.reference_angle = std::atan2(span.y(), span.x());
  if (p.has("inertia")) {
    g.inertia = p.real("inertia");
  } else {
    if (!p.has("beam")) throw p.error("give either 'inertia' (I_m) or 'beam' (the element set whose m L²/3 is I_m)");
    g.inertia = ctx.element_set_mass(p, "beam") * g.length * g.length / 3.0;  // Eq. 11: I_m = m L²/3
  }
  return std::make_unique<ShadowBeamController>(g, ctx.function(p, "path"), ctx.dof(p, "root", "rz"),
                                                ctx.dof(p, "tip", "ux"), ctx.dof(p, "tip", "uy"), path_end(p));
}

void register_shadow_beam(Registrar& r) {
  r.add_controller(ControllerType{"shadow_beam",
                                  "slewing torque M = M0 + Mc on the root rotation from the shadow-beam law "
                                  "(Eischen, Silverberg & Wang, Eqs. 1–13), with exact tangents",
                                  schema(), make});
}

}  // namespace

}  // namespace strand::shadow_beam

STRAND_PLUGIN("shadow_beam", "1.0.0", strand::shadow_beam::register_shadow_beam)
