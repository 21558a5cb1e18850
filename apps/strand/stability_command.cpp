// strand stability: the closed loop linearized about the maneuver's final rest state (or the
// initial state), its eigenvalues and the stable/unstable verdict, with and without a
// frequency cut-off.
#include <CLI/CLI.hpp>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/strand/command.hpp"
#include "core/api/error.hpp"
#include "core/plugin/plugin_loader.hpp"
#include "core/scenario/scenario.hpp"
#include "core/analysis/stability.hpp"
#include "core/assembly/system.hpp"

namespace strand::cli {

namespace {

/// strand stability: where to linearize and the frequency cut-off.
struct StabilityCommandOptions {
  std::string about = "rest";  ///< rest (the maneuver's final rest state) or initial
  std::string cutoff;          ///< ω_c, "nyquist" (π/Δt) or "" / "none"
  bool json = false;
};

std::string number(double x, int precision = 6) {
  std::ostringstream o;
  o << std::setprecision(precision) << x;
  return o.str();
}

std::string complex_text(std::complex<double> z) {
  return number(z.real()) + (z.imag() < 0 ? " - " : " + ") + number(std::abs(z.imag())) + "i";
}

/// What the linearization point is, in words and as JSON.
struct PointDescription {
  std::string text;
  nlohmann::json json;
};

PointDescription describe_point(const Scenario& scenario, const State& state, const std::string& about) {
  if (about == "rest") {
    if (const auto end = find_maneuver_end(scenario.model))
      return {"the final rest state of " + end->controller + "'s maneuver: rotated rigidly by θ0(T) = " +
                  number(end->angle) + " about " + end->root + ", at rest, t = " + number(state.t) + " > T = " +
                  number(end->time),
              {{"about", "rest"}, {"controller", end->controller}, {"root", end->root}, {"angle", end->angle},
               {"t_end", end->time}, {"t", state.t}}};
  }
  return {"the initial state, t = " + number(state.t), {{"about", "initial"}, {"t", state.t}}};
}

State linearization_state(const Scenario& scenario, const System& system, const std::string& about) {
  if (about == "initial") return system.initial_state();
  if (!find_maneuver_end(scenario.model))
    throw Error(scenario.doc.file() + ": --about rest needs a controller that declares the rest state it steers the "
                "model to (shadow_beam does, with a rest-to-rest path); use --about initial");
  return default_linearization_state(system);
}

const char* verdict_word(const StabilityVerdict& v) { return v.stable ? "stable" : "UNSTABLE"; }

std::string verdict_text(const StabilityResult& r, const StabilityVerdict& v) {
  if (v.critical < 0) return "no modes";
  return std::string(verdict_word(v)) + " (largest Re λ = " + number(v.largest_real_part, 4) + " at λ = " +
         complex_text(r.eigenvalues[v.critical]) + "; " + std::to_string(v.growing) + " growing)";
}

void print_text(const ScenarioArgs& args, const StabilityResult& r, const PointDescription& point,
                const StabilityOptions& options) {
  std::cout << args.file << ": " << r.equations << " equations, linearized about " << point.text
            << " (‖F − P‖ = " << number(r.equilibrium_residual, 3) << ")\n"
            << "zero modes (left out of the verdict): |λ| ≤ " << number(options.zero_tolerance, 2)
            << " × max|λ| = " << number(r.zero_threshold, 3) << "; growing: Re λ > "
            << number(options.growth_tolerance, 2) << " × max|λ| = " << number(r.neutral_band, 3) << "\n";
  std::cout << std::setw(5) << "#" << std::setw(16) << "Re λ" << std::setw(16) << "±Im λ" << std::setw(14) << "|λ|"
            << std::setw(12) << "ζ" << "  \n";
  int row = 0;
  for (std::size_t i = 0; i < r.eigenvalues.size(); ++i) {
    const auto z = r.eigenvalues[i];
    if (z.imag() < 0) continue;  // conjugate pairs once
    const double magnitude = std::abs(z);
    std::cout << std::setw(5) << ++row << std::setw(16) << number(z.real()) << std::setw(16) << number(z.imag())
              << std::setw(14) << number(magnitude) << std::setw(12)
              << (magnitude > 0 ? number(-z.real() / magnitude, 3) : std::string("-")) << "  " << to_string(r.growth[i])
              << (r.cutoff && magnitude > *r.cutoff ? ", above the cut-off" : "") << "\n";
  }
  std::cout << "all modes: " << verdict_text(r, r.all) << "\n";
  if (r.cutoff)
    std::cout << "modes with |λ| ≤ " << number(*r.cutoff, 4) << " (cut-off): " << verdict_text(r, r.below_cutoff)
              << "\n";
}

nlohmann::json pair_json(std::complex<double> z) { return nlohmann::json::array({z.real(), z.imag()}); }

nlohmann::json verdict_json(const StabilityResult& r, const StabilityVerdict& v) {
  return {{"stable", v.stable},
          {"largest_real_part", v.critical >= 0 ? nlohmann::json(v.largest_real_part) : nlohmann::json(nullptr)},
          {"critical_eigenvalue", v.critical >= 0 ? pair_json(r.eigenvalues[v.critical]) : nlohmann::json(nullptr)},
          {"growing", v.growing}};
}

nlohmann::json result_json(const ScenarioArgs& args, const StabilityResult& r, const PointDescription& point,
                           const StabilityOptions& options) {
  nlohmann::json eigenvalues = nlohmann::json::array(), growth = nlohmann::json::array();
  for (std::size_t i = 0; i < r.eigenvalues.size(); ++i) {
    eigenvalues.push_back(pair_json(r.eigenvalues[i]));
    growth.push_back(to_string(r.growth[i]));
  }
  nlohmann::json j{{"file", args.file},
                   {"overrides", args.overrides},
                   {"equations", r.equations},
                   {"linearized_about", point.json},
                   {"equilibrium_residual", r.equilibrium_residual},
                   {"zero_tolerance", options.zero_tolerance},
                   {"zero_threshold", r.zero_threshold},
                   {"growth_tolerance", options.growth_tolerance},
                   {"neutral_band", r.neutral_band},
                   {"eigenvalues", eigenvalues},
                   {"growth", growth},
                   {"all_modes", verdict_json(r, r.all)},
                   {"cutoff", r.cutoff ? nlohmann::json(*r.cutoff) : nlohmann::json(nullptr)},
                   {"below_cutoff", verdict_json(r, r.below_cutoff)}};
  // The headline numbers at the top level too: the verdict over all modes.
  j["largest_real_part"] = j["all_modes"]["largest_real_part"];
  j["stable"] = r.all.stable;
  j["stable_below_cutoff"] = r.below_cutoff.stable;
  j["largest_real_part_below_cutoff"] = j["below_cutoff"]["largest_real_part"];
  return j;
}

int stability_command(const ScenarioArgs& args, const StabilityCommandOptions& options) {
  Registry registry;  // declared first: outlives every object its plugins made
  Scenario scenario = load_scenario(args, registry);
  System system(scenario.model, scenario.run.solver);
  StabilityOptions stability;
  stability.cutoff = parse_frequency_cutoff(options.cutoff, scenario.run.dt);
  const State state = linearization_state(scenario, system, options.about);
  const StabilityResult r = stability_analysis(system, state.t, state.d, state.v, stability);
  const PointDescription point = describe_point(scenario, state, options.about);
  if (options.json) std::cout << result_json(args, r, point, stability).dump(2) << "\n";
  else print_text(args, r, point, stability);
  return kOk;
}

}  // namespace

CommandAction setup_stability(CLI::App& command) {
  auto args = std::make_shared<ScenarioArgs>();
  auto o = std::make_shared<StabilityCommandOptions>();
  add_scenario_options(command, *args);
  command.add_option("--about", o->about,
                     "rest: the final rest state of the maneuver (rotated rigidly to theta0(T), t > T); "
                     "initial: the initial state")
      ->check(CLI::IsMember({"rest", "initial"}))
      ->capture_default_str();
  command.add_option("--cutoff", o->cutoff,
                     "also give the verdict for the modes with |lambda| <= OMEGA alone: a number, "
                     "'nyquist' (pi/dt) or 'none'");
  command.add_flag("--json", o->json, "print a JSON object instead of the table");
  return [args, o] { return stability_command(*args, *o); };
}

}  // namespace strand::cli
