// Registers the Simo–Vu-Quoc plane beam: `svq_beam2d` (two nodes, one-point integration) and
// `svq_beam2d3` (three nodes, two-point integration).
#include "core/plugin/plugin_api.hpp"
#include "elements/svq_beam2d/svq_beam2d.hpp"

namespace strand::svq {

namespace {

ParamSchema section_schema() {
  ParamSchema s;
  s.real("E", "Young's modulus").positive();
  s.real("G", "shear modulus").positive();
  s.real("A", "cross-section area").positive();
  s.real("I", "second moment of area").positive();
  s.real("rho", "mass density (per unit volume)").positive();
  s.real("shear_factor", "shear correction factor k_s (shear stiffness k_s G A)").defaults_to(1.0).positive();
  s.real("rotary_inertia", "rotary inertia per unit length ρI of the sections (default rho·I)").optional().positive();
  s.choice("mass", {"consistent", "lumped"}, "mass matrix").defaults_to(std::string("consistent"));
  return s;
}

SvqBeamSection section_of(const Params& p) {
  SvqBeamSection s{p.real("E"), p.real("G"), p.real("A"), p.real("I"), p.real("rho"), p.real("shear_factor")};
  if (p.has("rotary_inertia")) s.rotary_inertia = p.real("rotary_inertia");
  return s;
}

MassKind mass_of(const Params& p) { return p.text("mass") == "lumped" ? MassKind::lumped : MassKind::consistent; }

void register_svq_beam2d(Registrar& r) {
  ElementType two;
  two.name = "svq_beam2d";
  two.doc = "Simo–Vu-Quoc geometrically exact plane beam, 2 nodes, linear, one-point reduced integration";
  two.schema = section_schema();
  two.nodes_per_element = 2;
  two.node_dofs = {"ux", "uy", "rz"};
  two.make = [](const Params& p, std::span<const Eigen::Vector2d> x) -> std::unique_ptr<Element> {
    return std::make_unique<SvqBeam2d>(section_of(p), mass_of(p), x[0], x[1]);
  };
  r.add(std::move(two));

  ElementType three;
  three.name = "svq_beam2d3";
  three.doc = "Simo–Vu-Quoc plane beam, 3 nodes (end, middle, end), quadratic, two-point reduced integration";
  three.schema = section_schema();
  three.nodes_per_element = 3;
  three.node_dofs = {"ux", "uy", "rz"};
  three.make = [](const Params& p, std::span<const Eigen::Vector2d> x) -> std::unique_ptr<Element> {
    if ((x[1] - 0.5 * (x[0] + x[2])).norm() > 1e-9 * (x[2] - x[0]).norm())
      throw std::invalid_argument("the middle node must lie at the midpoint of the end nodes");
    return std::make_unique<SvqBeam2d3>(section_of(p), mass_of(p), x[0], x[2]);
  };
  r.add(std::move(three));
}

}  // namespace

}  // namespace strand::svq

STRAND_PLUGIN("svq_beam2d", "1.0.0", strand::svq::register_svq_beam2d)
