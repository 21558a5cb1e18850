// Registers the desired-path functions: rest-to-rest quintic (the note's Eqs. 5–9), cubic
// and cycloidal profiles.
#include "controllers/paths/rest_to_rest_cubic.hpp"
#include "controllers/paths/rest_to_rest_cycloidal.hpp"
#include "controllers/paths/rest_to_rest_quintic.hpp"
#include "core/api/param_binder.hpp"
#include "core/plugin/plugin_api.hpp"

namespace strand::paths {

namespace {

struct RestToRestParams {
  double theta_start = 0.0;
  double theta_end = 0.0;
  double t_start = 0.0;
  double t_end = 0.0;
};

ParamBinder<RestToRestParams> rest_to_rest_params() {
  using S = RestToRestParams;
  ParamBinder<S> b;
  b.real("theta_start", &S::theta_start, "angle at rest before t_start [rad]").defaults_to(0.0);
  b.real("theta_end", &S::theta_end, "angle at rest from t_end on [rad]");
  b.real("t_start", &S::t_start, "start of the maneuver").defaults_to(0.0);
  b.real("t_end", &S::t_end, "end of the maneuver (the slewing time T when t_start = 0)");
  return b;
}

template <class Path>
FunctionType path_type(std::string name, std::string doc) {
  const ParamBinder<RestToRestParams> b = rest_to_rest_params();
  return FunctionType{std::move(name), std::move(doc), b.schema(),
                      [b](const Params& p, BuildContext&) -> std::unique_ptr<TimeFunction> {
                        const RestToRestParams in = b.read(p);
                        if (!(in.t_end > in.t_start)) throw p.error("t_end", "must be > t_start");
                        return std::make_unique<Path>(in.theta_start, in.theta_end, in.t_end, in.t_start);
                      }};
}

void register_paths(Registrar& r) {
  r.add(path_type<RestToRestQuintic>(
      "rest_to_rest_quintic", "quintic θ0(t) with zero rate and acceleration at both ends (slewing note Eqs. 5–9)"));
  r.add(path_type<RestToRestCubic>("rest_to_rest_cubic",
                                   "cubic θ0(t) with zero rate at both ends (acceleration jumps)"));
  r.add(path_type<RestToRestCycloidal>("rest_to_rest_cycloidal", "cycloidal θ0(t) = θs + Δ(τ/T − sin(2πτ/T)/2π)"));
}

}  // namespace

}  // namespace strand::paths

STRAND_PLUGIN("paths", "1.0.0", strand::paths::register_paths)
