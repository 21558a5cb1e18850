#include "hinge_pd.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/api/build_context.hpp"
#include "core/api/param_binder.hpp"

namespace example {

HingePd::HingePd(const HingePdGains& gains, std::unique_ptr<strand::TimeFunction> path, strand::DofId rotation)
    : gains_(gains), path_(std::move(path)), coupling_{{rotation}, {rotation}} {
  if (!path_) throw std::invalid_argument("hinge_pd: the desired path is null");
  if (!(gains.kp >= 0.0 && gains.kd >= 0.0 && std::isfinite(gains.kp) && std::isfinite(gains.kd)))
    throw std::invalid_argument("hinge_pd: kp and kd must be finite and >= 0");
}

const std::vector<std::string>& HingePd::signal_names() const {
  static const std::vector<std::string> names{"theta0", "error", "torque", "peak_torque"};
  return names;
}

double HingePd::torque(double t, double theta, double theta_rate) const {
  const strand::TimeValue desired = path_->evaluate(t);
  return -gains_.kp * (theta - desired.value) - gains_.kd * (theta_rate - desired.rate);
}

void HingePd::evaluate(const strand::ControllerEvaluation& e) const {
  // One acted-on and one sensed DOF: every buffer has one entry. Nothing is allocated and
  // nothing in the controller changes: Newton calls this at every iterate.
  const double theta = e.d[0];
  const double M = torque(e.t, theta, e.v[0]);
  e.f[0] = M;
  if (!e.df_dd.empty()) e.df_dd[0] = -gains_.kp;
  if (!e.df_dv.empty()) e.df_dv[0] = -gains_.kd;
  if (!e.signals.empty()) {
    const double theta0 = path_->evaluate(e.t).value;
    e.signals[0] = theta0;
    e.signals[1] = theta - theta0;
    e.signals[2] = M;
    e.signals[3] = std::max(peak_torque_, std::abs(M));
  }
}

void HingePd::accept_step(const strand::ControllerEvaluation& at_new_state, double /*dt*/) {
  peak_torque_ = std::max(peak_torque_, std::abs(torque(at_new_state.t, at_new_state.d[0], at_new_state.v[0])));
}

void HingePd::restore_state(std::span<const double> state) {
  if (state.size() != 1) throw std::invalid_argument("hinge_pd: the saved state holds one value (peak torque)");
  peak_torque_ = state[0];
}

strand::ControllerType hinge_pd_type() {
  strand::ControllerType type;
  type.name = "hinge_pd";
  type.doc = "collocated PD torque on a node's rotation toward a desired path: "
             "−kp (θ − θ0(t)) − kd (θ̇ − θ0′(t))";
  // The gains are bound to HingePdGains; the node and the path are declared by hand because
  // the build context resolves them by key (ctx.dof, ctx.function), placing errors at the key.
  using G = HingePdGains;
  strand::ParamBinder<G> params;
  params.by_hand().text("node", "node whose rotation rz is sensed and driven (the root)");
  params.real("kp", &G::kp, "angle gain (torque per radian)").non_negative();
  params.real("kd", &G::kd, "rate gain (torque per radian per unit time)").defaults_to(0.0).non_negative();
  params.by_hand().object("path", "function",
                          "desired path θ0(t), e.g. {type: rest_to_rest_quintic, theta_end: 0.2, t_end: 2}");
  type.schema = params.schema();
  type.make = [params](const strand::Params& p, strand::BuildContext& ctx) {
    return std::make_unique<HingePd>(params.read(p), ctx.function(p, "path"), ctx.dof(p, "node", "rz"));
  };
  return type;
}

}  // namespace example
