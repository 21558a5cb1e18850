// A well-formed plugin whose element's tangent is deliberately wrong, for run.check_tangents:
// test_bad_tangent_spring is linear_spring (P = k (n·(u2 − u1)) [−n; n]) with ∂P/∂d's entry
// (2, 0) given as half its value; everything else exact.
#include <algorithm>
#include <cmath>

#include "core/plugin/plugin_api.hpp"

namespace {

class BadTangentSpring final : public strand::Element {
 public:
  BadTangentSpring(double k, const Eigen::Vector2d& x1, const Eigen::Vector2d& x2) : k_(k), axis_((x2 - x1).normalized()) {}
  void mass(std::span<double> m) const override { std::fill(m.begin(), m.end(), 0.0); }
  void evaluate(const strand::ElementEvaluation& e) const override {
    const double b[4] = {-axis_.x(), -axis_.y(), axis_.x(), axis_.y()};
    double elongation = 0.0;
    for (int i = 0; i < 4; ++i) elongation += b[i] * e.d[i];
    for (int i = 0; i < 4; ++i) e.p[i] = k_ * b[i] * elongation;
    if (e.k.empty()) return;
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) e.k[j * 4 + i] = k_ * b[i] * b[j];
    e.k[0 * 4 + 2] *= 0.5;  // the wrong entry: row 2, column 0
  }

 private:
  double k_;
  Eigen::Vector2d axis_;
};

void register_bad_tangent(strand::Registrar& r) {
  strand::ElementType spring;
  spring.name = "test_bad_tangent_spring";
  spring.doc = "linear_spring with a wrong tangent entry (tests of run.check_tangents)";
  spring.schema.real("k", "axial stiffness").positive();
  spring.nodes_per_element = 2;
  spring.node_dofs = {"ux", "uy"};
  spring.make = [](const strand::Params& p, std::span<const Eigen::Vector2d> x) -> std::unique_ptr<strand::Element> {
    return std::make_unique<BadTangentSpring>(p.real("k"), x[0], x[1]);
  };
  r.add(std::move(spring));
}

}  // namespace
STRAND_PLUGIN("test_bad_tangent", "0.1.0", register_bad_tangent)
