// Registers `linear_spring` and `point_mass`, the elements of the spring–mass demo.
#include "core/plugin/plugin_api.hpp"
#include "elements/spring_mass/linear_spring.hpp"
#include "elements/spring_mass/point_mass.hpp"

namespace strand::spring_mass {

namespace {

void register_spring_mass(Registrar& r) {
  ElementType spring;
  spring.name = "linear_spring";
  spring.doc = "linear axial spring between two nodes along its reference axis (massless)";
  spring.schema.real("k", "axial stiffness").positive();
  spring.nodes_per_element = 2;
  spring.node_dofs = {"ux", "uy"};
  spring.make = [](const Params& p, std::span<const Eigen::Vector2d> x) -> std::unique_ptr<Element> {
    return std::make_unique<LinearSpring>(p.real("k"), x[0], x[1]);
  };
  r.add(std::move(spring));

  ElementType mass;
  mass.name = "point_mass";
  mass.doc = "point mass on one node (ux, uy)";
  mass.schema.real("m", "mass").positive();
  mass.nodes_per_element = 1;
  mass.node_dofs = {"ux", "uy"};
  mass.make = [](const Params& p, std::span<const Eigen::Vector2d>) -> std::unique_ptr<Element> {
    return std::make_unique<PointMass>(p.real("m"));
  };
  r.add(std::move(mass));
}

}  // namespace

}  // namespace strand::spring_mass

STRAND_PLUGIN("spring_mass", "1.0.0", strand::spring_mass::register_spring_mass)
