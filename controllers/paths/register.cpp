// Registers the desired-path functions: rest-to-rest quintic (the note's Eqs. 5–9), cubic
// and cycloidal profiles.
#include "controllers/paths/rest_to_rest_cubic.hpp"
#include "controllers/paths/rest_to_rest_cycloidal.hpp"
#include "controllers/paths/rest_to_rest_quintic.hpp"
#include "core/plugin/plugin_api.hpp"

namespace strand::paths {

namespace {

ParamSchema rest_to_rest_schema() {
  ParamSchema s;
  s.real("theta_start", "angle at rest before t_start [rad]").defaults_to(0.0);
  s.real("theta_end", "angle at rest from t_end on [rad]");
  s.real("t_start", "start of the maneuver").defaults_to(0.0);
  s.real("t_end", "end of the maneuver (the slewing time T when t_start = 0)");
  return s;
}

template <class Path>
std::unique_ptr<TimeFunction> make_path(const Params& p, BuildContext&) {
  if (!(p.real("t_end") > p.real("t_start"))) throw p.error("t_end", "must be > t_start");
  return std::make_unique<Path>(p.real("theta_start"), p.real("theta_end"), p.real("t_end"), p.real("t_start"));
}

void register_paths(Registrar& r) {
  r.add(FunctionType{"rest_to_rest_quintic",
                     "quintic θ0(t) with zero rate and acceleration at both ends (slewing note Eqs. 5–9)",
                     rest_to_rest_schema(), make_path<RestToRestQuintic>});
  r.add(FunctionType{"rest_to_rest_cubic", "cubic θ0(t) with zero rate at both ends (acceleration jumps)",
                     rest_to_rest_schema(), make_path<RestToRestCubic>});
  r.add(FunctionType{"rest_to_rest_cycloidal", "cycloidal θ0(t) = θs + Δ(τ/T − sin(2πτ/T)/2π)",
                     rest_to_rest_schema(), make_path<RestToRestCycloidal>});
}

}  // namespace

}  // namespace strand::paths

STRAND_PLUGIN("paths", "1.0.0", strand::paths::register_paths)
