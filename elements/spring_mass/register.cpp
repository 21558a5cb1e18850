// Registers `linear_spring` and `point_mass`, the elements of the spring–mass demo.
#include "core/api/param_binder.hpp"
#include "core/plugin/plugin_api.hpp"
#include "elements/spring_mass/linear_spring.hpp"
#include "elements/spring_mass/point_mass.hpp"

namespace strand::spring_mass {

namespace {

struct SpringParams {
  double k = 0.0;
};

struct MassParams {
  double m = 0.0;
};

void register_spring_mass(Registrar& r) {
  ParamBinder<SpringParams> spring_params;
  spring_params.real("k", &SpringParams::k, "axial stiffness").positive();
  ElementType spring;
  spring.name = "linear_spring";
  spring.doc = "linear axial spring between two nodes along its reference axis (massless)";
  spring.schema = spring_params.schema();
  spring.nodes_per_element = 2;
  spring.node_dofs = {"ux", "uy"};
  spring.make = [spring_params](const Params& p, std::span<const Eigen::Vector2d> x) -> std::unique_ptr<Element> {
    return std::make_unique<LinearSpring>(spring_params.read(p).k, x[0], x[1]);
  };
  r.add(std::move(spring));

  ParamBinder<MassParams> mass_params;
  mass_params.real("m", &MassParams::m, "mass").positive();
  ElementType mass;
  mass.name = "point_mass";
  mass.doc = "point mass on one node (ux, uy)";
  mass.schema = mass_params.schema();
  mass.nodes_per_element = 1;
  mass.node_dofs = {"ux", "uy"};
  mass.make = [mass_params](const Params& p, std::span<const Eigen::Vector2d>) -> std::unique_ptr<Element> {
    return std::make_unique<PointMass>(mass_params.read(p).m);
  };
  r.add(std::move(mass));
}

}  // namespace

}  // namespace strand::spring_mass

STRAND_PLUGIN("spring_mass", "1.0.0", strand::spring_mass::register_spring_mass)
