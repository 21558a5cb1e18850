// strand modes: natural frequencies and mode shapes of the scenario linearized about its
// initial state, with the scenario's modal_checks: compared.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "apps/strand/command.hpp"
#include "core/api/error.hpp"
#include "core/analysis/modal_analysis.hpp"
#include "core/plugin/plugin_loader.hpp"
#include "core/scenario/scenario.hpp"
#include "core/assembly/system.hpp"

namespace strand::cli {

namespace {

/// strand modes: what to compute and where to write it.
struct ModesOptions {
  int count = 10;               ///< modes of smallest |ω| (more when modal_checks ask for them)
  std::string method = "auto";  ///< auto, dense, spectra
  std::optional<double> shift;  ///< σ for the Spectra path (default: see ModalOptions)
  bool json = false;            ///< print a JSON object instead of the table
  std::string out_dir;          ///< write modes.csv and mode_shapes.csv here ("" for none)
};

/// Enough modes for the requested count and for every modal check.
int modes_needed(const ModesOptions& options, const Scenario& scenario) {
  int count = options.count;
  for (const auto& c : scenario.modal_checks) count = std::max(count, c.mode);
  return count;
}

std::string format_number(double x, int precision) {
  std::ostringstream o;
  o << std::setprecision(precision) << x;
  return o.str();
}

std::string format_omega(const Mode& m) {
  if (m.omega.imag() == 0.0) return format_number(m.omega.real(), 8);
  return format_number(m.omega.real(), 6) + (m.omega.imag() < 0 ? " - " : " + ") +
         format_number(std::abs(m.omega.imag()), 6) + "i";
}

std::string mode_remark(const Mode& m) {
  if (m.rigid) return "rigid";
  if (m.omega.imag() != 0.0 && m.omega.real() == 0.0) return "unstable (λ < 0)";
  if (m.omega.imag() != 0.0) return "complex";
  return "";
}

void print_table(const std::string& file, const ModalResult& r) {
  std::cout << file << ": " << r.equations << " equations, K " << (r.symmetric ? "symmetric" : "not symmetric")
            << " (max|K − Kᵀ|/max|K| = " << format_number(r.asymmetry, 3) << "), " << to_string(r.method)
            << " eigensolver";
  if (r.method == ModalMethod::spectra)
    std::cout << " (shift σ = " << format_number(r.shift, 6) << ", " << r.iterations << " restarts)";
  std::cout << "\nrigid-body modes: |ω| ≤ " << format_number(r.rigid_tolerance, 3) << " × the largest |ω| listed = "
            << format_number(r.rigid_threshold, 3) << "\n";
  std::cout << std::setw(5) << "mode" << std::setw(28) << "omega" << std::setw(16) << "frequency"
            << std::setw(16) << "period" << "\n";
  for (std::size_t i = 0; i < r.modes.size(); ++i) {
    const Mode& m = r.modes[i];
    const bool has_period = std::isfinite(m.period()) && !m.rigid;
    std::cout << std::setw(5) << i + 1 << std::setw(28) << format_omega(m) << std::setw(16)
              << (m.rigid ? std::string("-") : format_number(m.frequency(), 8)) << std::setw(16)
              << (has_period ? format_number(m.period(), 8) : std::string("-")) << "  " << mode_remark(m) << "\n";
  }
}

nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json result_json(const ScenarioArgs& args, const ModalResult& r,
                           const std::vector<ModalCheckResult>& checks) {
  nlohmann::json modes = nlohmann::json::array();
  for (std::size_t i = 0; i < r.modes.size(); ++i) {
    const Mode& m = r.modes[i];
    modes.push_back({{"mode", i + 1},
                     {"omega", m.omega.real()},
                     {"omega_imag", m.omega.imag()},
                     {"eigenvalue", m.eigenvalue.real()},
                     {"eigenvalue_imag", m.eigenvalue.imag()},
                     {"frequency", m.frequency()},
                     {"period", finite_or_null(m.period())},
                     {"rigid", m.rigid}});
  }
  static const char* quantity_names[] = {"period", "frequency", "omega"};
  nlohmann::json check_list = nlohmann::json::array();
  for (const auto& c : checks)
    check_list.push_back({{"name", c.spec->name},
                          {"mode", c.spec->mode},
                          {"quantity", quantity_names[static_cast<int>(c.spec->quantity)]},
                          {"value", finite_or_null(c.value)},
                          {"expected", c.spec->expected},
                          {"abs_error", finite_or_null(c.abs_error)},
                          {"rel_error", finite_or_null(c.rel_error)},
                          {"passed", c.passed},
                          {"source", c.spec->source}});
  nlohmann::json out{{"file", args.file},
                     {"overrides", args.overrides},
                     {"equations", r.equations},
                     {"method", to_string(r.method)},
                     {"symmetric", r.symmetric},
                     {"asymmetry", r.asymmetry},
                     {"rigid_tolerance", r.rigid_tolerance},
                     {"rigid_threshold", r.rigid_threshold},
                     {"modes", modes},
                     {"modal_checks", check_list}};
  if (r.method == ModalMethod::spectra) {
    out["shift"] = r.shift;
    out["iterations"] = r.iterations;
  }
  return out;
}

std::ofstream open_output(const std::filesystem::path& path) {
  std::ofstream f(path);
  if (!f) throw Error("cannot write " + path.string());
  f << std::setprecision(17);
  return f;
}

/// modes.csv: one row per mode.
void write_modes_csv(const std::filesystem::path& path, const ModalResult& r) {
  std::ofstream f = open_output(path);
  f << "mode,omega,omega_imag,frequency,period,rigid\n";
  for (std::size_t i = 0; i < r.modes.size(); ++i) {
    const Mode& m = r.modes[i];
    f << i + 1 << "," << m.omega.real() << "," << m.omega.imag() << "," << m.frequency() << "," << m.period()
      << "," << (m.rigid ? 1 : 0) << "\n";
  }
}

/// mode_shapes.csv: one row per equation, one column per mode (φᴴMφ = 1; a complex mode has
/// a second column with its imaginary part).
void write_mode_shapes_csv(const std::filesystem::path& path, const ModalResult& r, const System& system) {
  std::ofstream f = open_output(path);
  f << "equation,node,dof";
  for (std::size_t i = 0; i < r.modes.size(); ++i) {
    f << ",mode_" << i + 1;
    if (!r.modes[i].is_real()) f << ",mode_" << i + 1 << "_imag";
  }
  f << "\n";
  const Model& model = system.model();
  for (int e = 0; e < system.size(); ++e) {
    const DofId dof = system.dofs().dof(e);
    f << e << "," << model.nodes[model.dof_node(dof)].name << "," << model.dof_name(dof);
    for (const Mode& m : r.modes) {
      f << "," << m.shape[e];
      if (!m.is_real()) f << "," << m.shape_imag[e];
    }
    f << "\n";
  }
}

/// Exit code kChecksFailed when a modal_checks: entry fails.
int modes_command(const ScenarioArgs& args, const ModesOptions& options) {
  Registry registry;  // declared first: outlives every object its plugins made
  Scenario scenario = load_scenario(args, registry);
  System system(scenario.model, scenario.run.solver);

  ModalOptions modal;
  modal.count = modes_needed(options, scenario);
  modal.method = parse_modal_method(options.method);
  modal.shift = options.shift;
  modal.solver = scenario.run.solver;
  const ModalResult result = modal_analysis(system, modal);
  const std::vector<ModalCheckResult> checks = evaluate_modal_checks(scenario.modal_checks, result);

  if (!options.out_dir.empty()) {
    const std::filesystem::path dir(options.out_dir);
    std::filesystem::create_directories(dir);
    write_modes_csv(dir / "modes.csv", result);
    write_mode_shapes_csv(dir / "mode_shapes.csv", result, system);
  }
  if (options.json) {
    std::cout << result_json(args, result, checks).dump(2) << "\n";
  } else {
    print_table(args.file, result);
    for (const auto& c : checks) std::cout << format_modal_check(c) << "\n";
    if (!options.out_dir.empty())
      std::cout << "wrote " << options.out_dir << "/modes.csv and mode_shapes.csv\n";
  }
  bool passed = true;
  for (const auto& c : checks)
    if (!c.passed) {
      passed = false;
      std::cerr << "error: " << args.file << ": " << format_modal_check(c) << "\n";
    }
  return passed ? kOk : kChecksFailed;
}

}  // namespace

CommandAction setup_modes(CLI::App& command) {
  auto args = std::make_shared<ScenarioArgs>();
  auto o = std::make_shared<ModesOptions>();
  add_scenario_options(command, *args);
  command.add_option("--count", o->count, "number of modes (smallest |omega|)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command.add_option("--method", o->method,
                     "eigensolver: dense (all modes), spectra (shift-invert), auto (dense up to 600 equations)")
      ->check(CLI::IsMember({"auto", "dense", "spectra"}))
      ->capture_default_str();
  command.add_option("--shift", o->shift, "spectra: shift sigma in omega^2 units (default: just below 0)");
  command.add_flag("--json", o->json, "print a JSON object instead of the table");
  command.add_option("--out", o->out_dir, "write modes.csv and mode_shapes.csv to this folder");
  return [args, o] { return modes_command(*args, *o); };
}

}  // namespace strand::cli
