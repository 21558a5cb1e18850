// Registers the Simo–Vu-Quoc plane beam: `svq_beam2d` (two nodes, one-point integration) and
// `svq_beam2d3` (three nodes, two-point integration).
#include "core/api/param_binder.hpp"
#include "core/plugin/plugin_api.hpp"
#include "elements/svq_beam2d/svq_beam2d.hpp"

namespace strand::svq {

namespace {

/// What an element set of either beam gives: its section and its mass matrix.
struct BeamParams {
  SvqBeamSection section;
  MassKind mass = MassKind::consistent;
};

ParamBinder<SvqBeamSection> section_params() {
  using S = SvqBeamSection;
  ParamBinder<S> b;
  b.real("E", &S::E, "Young's modulus").positive();
  b.real("G", &S::G, "shear modulus").positive();
  b.real("A", &S::A, "cross-section area").positive();
  b.real("I", &S::I, "second moment of area").positive();
  b.real("rho", &S::rho, "mass density (per unit volume)").positive();
  b.real("shear_factor", &S::shear_factor, "shear correction factor k_s (shear stiffness k_s G A)")
      .defaults_to(1.0).positive();
  b.real("rotary_inertia", &S::rotary_inertia, "rotary inertia per unit length ρI of the sections (default rho·I)")
      .positive();
  return b;
}

ParamBinder<BeamParams> beam_params() {
  ParamBinder<BeamParams> b;
  b.include(&BeamParams::section, section_params());
  b.choice("mass", &BeamParams::mass, {{"consistent", MassKind::consistent}, {"lumped", MassKind::lumped}},
           "mass matrix")
      .defaults_to("consistent");
  return b;
}

void register_svq_beam2d(Registrar& r) {
  const ParamBinder<BeamParams> params = beam_params();
  ElementType two;
  two.name = "svq_beam2d";
  two.doc = "Simo–Vu-Quoc geometrically exact plane beam, 2 nodes, linear, one-point reduced integration";
  two.schema = params.schema();
  two.nodes_per_element = 2;
  two.node_dofs = {"ux", "uy", "rz"};
  two.make = [params](const Params& p, std::span<const Eigen::Vector2d> x) -> std::unique_ptr<Element> {
    const BeamParams beam = params.read(p);
    return std::make_unique<SvqBeam2d>(beam.section, beam.mass, x[0], x[1]);
  };
  r.add(std::move(two));

  ElementType three;
  three.name = "svq_beam2d3";
  three.doc = "Simo–Vu-Quoc plane beam, 3 nodes (end, middle, end), quadratic, two-point reduced integration";
  three.schema = params.schema();
  three.nodes_per_element = 3;
  three.node_dofs = {"ux", "uy", "rz"};
  three.make = [params](const Params& p, std::span<const Eigen::Vector2d> x) -> std::unique_ptr<Element> {
    if ((x[1] - 0.5 * (x[0] + x[2])).norm() > 1e-9 * (x[2] - x[0]).norm())
      throw std::invalid_argument("the middle node must lie at the midpoint of the end nodes");
    const BeamParams beam = params.read(p);
    return std::make_unique<SvqBeam2d3>(beam.section, beam.mass, x[0], x[2]);
  };
  r.add(std::move(three));
}

}  // namespace

}  // namespace strand::svq

STRAND_PLUGIN("svq_beam2d", "1.0.0", strand::svq::register_svq_beam2d)
