#include "nodal_load.hpp"

#include <cmath>
#include <stdexcept>

#include "core/api/build_context.hpp"

namespace example {

NodalLoad::NodalLoad(double value, std::unique_ptr<strand::TimeFunction> history, strand::DofId dof)
    : value_(value), history_(std::move(history)), coupling_{{dof}, {}} {
  if (!history_) throw std::invalid_argument("nodal_load: the load history is null");
  if (!std::isfinite(value)) throw std::invalid_argument("nodal_load: value must be finite");
}

const std::vector<std::string>& NodalLoad::signal_names() const {
  static const std::vector<std::string> names{"F"};
  return names;
}

void NodalLoad::evaluate(const strand::ControllerEvaluation& e) const {
  const double F = force(e.t);
  e.f[0] = F;
  if (!e.signals.empty()) e.signals[0] = F;
  // Nothing sensed: e.df_dd and e.df_dv have no entries to write.
}

strand::ControllerType nodal_load_type() {
  strand::ControllerType type;
  type.name = "nodal_load";
  type.doc = "dead force or moment on one DOF of a node: F = value · history(t)";
  type.schema.text("node", "node the force acts on");
  type.schema.choice("dof", {"ux", "uy", "rz"}, "DOF it acts on: ux, uy (a force) or rz (a moment)");
  type.schema.real("value", "magnitude (the force when the history is 1)");
  type.schema.object("history", "function", "load history f(t), e.g. {type: exponential_rise, tau: 0.5}");
  type.make = [](const strand::Params& p, strand::BuildContext& ctx) {
    return std::make_unique<NodalLoad>(p.real("value"), ctx.function(p, "history"), ctx.dof(p, "node", p.text("dof")));
  };
  return type;
}

}  // namespace example
