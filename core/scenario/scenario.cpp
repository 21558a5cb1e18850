#include "core/scenario/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "core/api/host_keys.hpp"
#include "core/scenario/output_settings.hpp"
#include "core/scenario/geometry_sets.hpp"
#include "core/scenario/scenario_schemas.hpp"
#include "core/scenario/sweep_settings.hpp"
#include "core/linalg/linear_solver.hpp"
#include "core/plugin/plugin_loader.hpp"

namespace strand {

namespace {

std::string indexed(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

std::string compact_number(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

std::string join_names(const std::vector<std::string>& names, std::size_t limit = 12) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < limit; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > limit) out += ", ... (" + std::to_string(names.size()) + " in all)";
  return out;
}


const std::vector<std::string> kTopLevelKeys = {"format_version", "plugins", "model", "initial_conditions",
                                                "constraints", "loads", "controllers", "integrator",
                                                "run", "output", "checks", "modal_checks", "sweep",
                                                "description"};

// Calls plugin code. Whatever it throws is rethrown as an Error made here, by the host: an
// exception object made by plugin code must not outlive the plugin (unloaded while the
// exception unwinds past the registry). Other exceptions become errors located at p.
template <class Call>
auto call_plugin(const Params& p, Call&& call, const std::string& what = "") {
  try {
    return call();
  } catch (const Error& e) {
    throw Error(std::string(e.what()));
  } catch (const std::exception& e) {
    throw p.error(what + e.what());
  } catch (...) {
    throw p.error(what + "the plugin threw an unknown exception");
  }
}

class ScenarioBuilder final : public BuildContext {
 public:
  ScenarioBuilder(Scenario& scenario, Registry& registry)
      : sc_(scenario), reg_(registry), doc_(scenario.doc), root_(scenario.doc.root()) {}

  void build() {
    check_top_level();
    load_scenario_plugins();
    build_nodes();
    build_element_sets();
    build_constraints();
    build_initial_conditions();
    build_forces("controllers", kind::controller);
    build_forces("loads", kind::load);
    build_integrator();
    build_run();
    build_output();
    sc_.sweep = read_sweep_report(doc_, &sc_.output.probes);
    build_checks();
    build_modal_checks();
  }

  // BuildContext
  DofId dof(const Params& p, const std::string& node_key, const std::string& dof_name) override {
    const int node = node_of(p, node_key);
    if (auto d = sc_.model.find_dof(node, dof_name)) return *d;
    throw p.error(node_key, "node '" + p.text(node_key) + "' has no DOF '" + dof_name + "'" +
                                dof_list(node));
  }
  std::vector<std::string> dof_names(const Params& p, const std::string& node_key) override {
    std::vector<std::string> names;
    for (const auto& [n, id] : sc_.model.nodes[node_of(p, node_key)].dofs) names.push_back(n);
    return names;
  }
  Eigen::Vector2d position(const Params& p, const std::string& node_key) override {
    return sc_.model.nodes[node_of(p, node_key)].position;
  }
  double element_set_mass(const Params& p, const std::string& set_key) override {
    const std::string& name = p.text(set_key);
    for (const auto& set : sc_.model.element_sets)
      if (set.name == name) return translational_mass(set);
    std::vector<std::string> known;
    for (const auto& set : sc_.model.element_sets) known.push_back(set.name);
    throw p.error(set_key, "unknown element set '" + name + "'; known: " + join_names(known));
  }
  std::unique_ptr<TimeFunction> function(const Params& p, const std::string& key) override {
    const ObjectSpec& spec = p.object(key);
    const auto& entry = reg_.functions().at(spec.type);  // validated when parsed
    sc_.libraries.push_back(entry.library);
    note_use(kind::function, spec.type, entry.origin);
    return call_plugin(spec.params, [&] { return entry.type.make(spec.params, *this); });
  }
  void fix(DofId d) override { sc_.model.fixed[d] = true; }
  void prescribe(DofId d, std::unique_ptr<TimeFunction> motion) override {
    for (const auto& p : sc_.model.prescribed)
      if (p.dof == d) throw Error("DOF " + sc_.model.describe_dof(d) + " has two prescribed motions");
    sc_.model.fixed[d] = true;
    // The function was made through function(), which keeps its library loaded.
    sc_.model.prescribed.push_back(
        {d, PluginPtr<TimeFunction>(std::move(motion), sc_.libraries.empty() ? nullptr : sc_.libraries.back())});
  }

 private:
  Error error_at(const YAML::Node& node, const std::string& path, const std::string& msg) const {
    return located_error(doc_.locate(node, path), path, msg);
  }

  SchemaLookup lookup() {
    return [this](const std::string& k, const std::string& type, const SourceLocation& where,
                  const std::string& path) -> const ParamSchema& {
      const ParamSchema* s = reg_.schema(k, type);
      if (!s) throw located_error(where, path, reg_.unknown_type_message(k, type));
      return *s;
    };
  }

  Params validate(const ParamSchema& schema, const YAML::Node& block, const std::string& path,
                  const std::vector<std::string>& host_keys = {}) {
    return validate_params(schema, block, path, doc_, host_keys, lookup());
  }

  // A list section: absent or null is empty; anything else must be a list of maps.
  std::vector<YAML::Node> list_section(const YAML::Node& parent, const std::string& key,
                                       const std::string& path) {
    std::vector<YAML::Node> items;
    const YAML::Node node = parent[key];
    if (!node || node.IsNull()) return items;
    if (!node.IsSequence()) throw error_at(node, path, "expected a list");
    for (std::size_t i = 0; i < node.size(); ++i) {
      if (!node[i].IsMap()) throw error_at(node[i], indexed(path, i), "expected a map");
      items.push_back(node[i]);
    }
    return items;
  }

  std::string type_of(const YAML::Node& block, const std::string& path, const std::string& k) {
    // (operator[] on a scalar or a list throws yaml-cpp's own exception: found by tests/fuzz)
    if (!block.IsMap())
      throw error_at(block, path, "expected a map with the key 'type' (a " + k + " type: " + join_names(reg_.names(k)) + ")");
    const YAML::Node t = block["type"];
    if (!t) throw error_at(block, path, "missing required key 'type' (a " + k + " type: " +
                                            join_names(reg_.names(k)) + ")");
    if (!t.IsScalar()) throw error_at(t, path + ".type", "expected a type name");
    const std::string name = t.Scalar();
    if (!reg_.schema(k, name)) throw error_at(t, path + ".type", reg_.unknown_type_message(k, name));
    return name;
  }

  void note_use(const std::string& k, const std::string& type, const TypeOrigin& o) {
    for (const auto& u : sc_.types_used)
      if (u.kind == k && u.type == type) return;
    sc_.types_used.push_back({k, type, o.plugin, o.version, o.library});
  }

  int node_of(const Params& p, const std::string& key) {
    const std::string& name = p.text(key);
    if (auto n = sc_.model.find_node(name)) return *n;
    throw p.error(key, "unknown node '" + name + "'; known nodes: " + join_names(sc_.model.node_names()));
  }

  std::string dof_list(int node) const {
    std::vector<std::string> names;
    for (const auto& [n, id] : sc_.model.nodes[node].dofs) names.push_back(n);
    return names.empty() ? std::string(" (no element uses this node)") : "; its DOFs: " + join_names(names);
  }

  double translational_mass(const ElementSet& set) const {
    double total = 0.0;
    const std::size_t n = set.dofs_per_element;
    std::vector<double> m(n * n);
    for (std::size_t e = 0; e < set.elements.size(); ++e) {
      set.elements[e]->mass(m);
      for (std::size_t b = 0; b < n; ++b)
        for (std::size_t a = 0; a < n; ++a)
          if (set.node_dofs[a % set.node_dofs.size()] == "ux" && set.node_dofs[b % set.node_dofs.size()] == "ux")
            total += m[b * n + a];
    }
    return total;
  }

  void check_top_level() {
    for (const auto& kv : root_) {
      const std::string key = kv.first.as<std::string>();
      if (std::find(kTopLevelKeys.begin(), kTopLevelKeys.end(), key) == kTopLevelKeys.end())
        throw error_at(kv.first, key, "unknown top-level key '" + key + "'; expected one of: " +
                                          join_names(kTopLevelKeys, 100));
    }
    YAML::Node fv(YAML::NodeType::Map);
    if (root_["format_version"]) fv["format_version"] = root_["format_version"];
    validate(format_schema(), fv, "");
    for (const char* required : {"model", "integrator", "run"})
      if (!root_[required])
        throw located_error(doc_.locate(root_, ""), "", std::string("missing required section '") + required + "'");
  }

  void load_scenario_plugins() {
    if (!root_["plugins"]) return;
    const Params p = validate(plugins_schema(), root_["plugins"], "plugins");
    if (!p.has("paths")) return;
    for (const auto& dir : p.text_list("paths")) {
      std::filesystem::path path(dir);
      if (path.is_relative()) path = doc_.directory() / path;
      if (!std::filesystem::is_directory(path))
        throw p.error("paths", "plugin directory '" + path.string() + "' does not exist");
      const std::string canonical = std::filesystem::canonical(path).string();
      if (already_searched(canonical)) continue;
      if (!allowed(canonical))
        throw p.error("paths", "plugin directory '" + canonical +
                                   "' is not on the plugin search path; plugins are code that runs with your "
                                   "rights: allow it with --allow-plugin " + canonical +
                                   " or put it on STRAND_PLUGIN_PATH (see docs/security.md)");
      load_plugin_directory(reg_, canonical);
    }
  }

  static bool same_directory(const std::string& a, const std::string& b) {
    std::error_code ec;
    return std::filesystem::equivalent(a, b, ec);
  }
  bool already_searched(const std::string& dir) const {
    return std::any_of(reg_.searched_directories.begin(), reg_.searched_directories.end(),
                       [&](const std::string& d) { return same_directory(d, dir); });
  }
  bool allowed(const std::string& dir) const {
    return std::any_of(reg_.allowed_directories.begin(), reg_.allowed_directories.end(),
                       [&](const std::string& d) { return same_directory(d, dir); });
  }

  void build_nodes() {
    const YAML::Node model = root_["model"];
    if (!model.IsMap()) throw error_at(model, "model", "expected a map with nodes: and element_sets:");
    for (const auto& kv : model) {
      const std::string key = kv.first.as<std::string>();
      if (key != "nodes" && key != "element_sets")
        throw error_at(kv.first, "model." + key, "unknown key '" + key + "'; expected one of: nodes, element_sets");
    }
    const auto nodes = list_section(model, "nodes", "model.nodes");
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const Params p = validate(node_schema(), nodes[i], indexed("model.nodes", i));
      add_node(p, "name", {p.real("x"), p.real("y")});
    }
  }

  int add_node(const Params& p, const std::string& key, const Eigen::Vector2d& x) {
    if (sc_.model.find_node(p.text(key))) throw p.error(key, "duplicate node name '" + p.text(key) + "'");
    return sc_.model.add_node(p.text(key), x);
  }

  int add_generated_node(const Params& where, const std::string& name, const Eigen::Vector2d& x) {
    if (sc_.model.find_node(name)) throw where.error("the generated node name '" + name + "' is already in use");
    return sc_.model.add_node(name, x);
  }

  // Nodes of a straight line meshed into `elements` elements of nodes_per_element nodes.
  std::vector<int> line_nodes(const Params& line, const std::string& set_name, int nodes_per_element) {
    auto end_point = [&](const std::string& point_key, const std::string& node_key,
                         std::optional<int>& node) -> Eigen::Vector2d {
      if (line.has(point_key) == line.has(node_key))
        throw line.error("give exactly one of '" + point_key + "' and '" + node_key + "'");
      if (line.has(node_key)) {
        node = node_of(line, node_key);
        return sc_.model.nodes[*node].position;
      }
      return {line.real_list(point_key)[0], line.real_list(point_key)[1]};
    };
    std::optional<int> first, last;
    const Eigen::Vector2d a = end_point("from", "from_node", first);
    const Eigen::Vector2d b = end_point("to", "to_node", last);
    if ((b - a).norm() <= 0.0) throw line.error("the line has zero length (from and to coincide)");
    const int segments = static_cast<int>(line.integer("elements")) * (nodes_per_element - 1);
    std::vector<int> nodes;
    for (int i = 0; i <= segments; ++i) {
      if (i == 0 && first) { nodes.push_back(*first); continue; }
      if (i == segments && last) { nodes.push_back(*last); continue; }
      const double s = static_cast<double>(i) / segments;
      nodes.push_back(add_generated_node(line, set_name + "." + std::to_string(i), a + s * (b - a)));
    }
    for (const auto& [alias, node] : {std::pair{".start", nodes.front()}, std::pair{".end", nodes.back()}})
      if (!sc_.model.find_node(set_name + alias)) sc_.model.add_alias(set_name + alias, node);
    return nodes;
  }

  void build_element_sets() {
    const auto sets = list_section(root_["model"], "element_sets", "model.element_sets");
    if (sets.empty()) throw error_at(root_["model"], "model.element_sets", "the model has no element sets");
    std::set<std::string> names;
    for (std::size_t i = 0; i < sets.size(); ++i) {
      const std::string path = indexed("model.element_sets", i);
      const std::string type = type_of(sets[i], path, kind::element);
      const auto& entry = reg_.elements().at(type);
      ParamSchema host_schema;
      host_schema.text("name", "element set name");
      YAML::Node host_block(YAML::NodeType::Map);
      if (sets[i]["name"]) host_block["name"] = sets[i]["name"];
      const Params host_params = validate(host_schema, host_block, path);
      const std::string name = host_params.text("name");
      if (!names.insert(name).second) throw host_params.error("name", "duplicate element set name '" + name + "'");
      const Params params = validate(entry.type.schema, sets[i], path, host_keys::element_set);
      note_use(kind::element, type, entry.origin);

      ElementSet set;
      set.name = name;
      set.type = type;
      set.nodes_per_element = entry.type.nodes_per_element;
      set.node_dofs = entry.type.node_dofs;
      set.dofs_per_element = set.nodes_per_element * static_cast<int>(set.node_dofs.size());
      set.nodes = element_nodes(sets[i], path, name, set.nodes_per_element);
      const std::size_t count = set.nodes.size() / set.nodes_per_element;
      std::vector<Eigen::Vector2d> x(set.nodes_per_element);
      for (std::size_t e = 0; e < count; ++e) {
        for (int a = 0; a < set.nodes_per_element; ++a) {
          const int node = set.nodes[e * set.nodes_per_element + a];
          x[a] = sc_.model.nodes[node].position;
          for (const auto& dof_name : set.node_dofs) set.dofs.push_back(sc_.model.dof(node, dof_name));
        }
        std::unique_ptr<Element> element = call_plugin(params, [&] { return entry.type.make(params, x); },
                                                       type + " element " + std::to_string(e) + ": ");
        if (!element) throw params.error("the " + type + " plugin made no element");
        set.velocity_dependent = set.velocity_dependent || element->velocity_dependent();
        set.elements.emplace_back(std::move(element), entry.library);
      }
      sc_.model.element_sets.push_back(std::move(set));
    }
  }

  std::vector<int> element_nodes(const YAML::Node& block, const std::string& path, const std::string& name,
                                 int nodes_per_element) {
    const bool has_line = static_cast<bool>(block["line"]);
    const bool has_geometry = static_cast<bool>(block["geometry"]);
    const bool has_conn = static_cast<bool>(block["connectivity"]);
    if (int(has_line) + int(has_geometry) + int(has_conn) != 1)
      throw error_at(block, path, "give exactly one of 'line', 'geometry' and 'connectivity'");
    if (has_geometry) {
      const Params geometry = validate(geometry_set_schema(), block["geometry"], path + ".geometry");
      return geometry_set_nodes(geometry, doc_.directory(), name, nodes_per_element, sc_.model, centerline_files_);
    }
    if (has_line) {
      const Params line = validate(line_schema(), block["line"], path + ".line");
      const std::vector<int> nodes = line_nodes(line, name, nodes_per_element);
      std::vector<int> conn;
      for (std::size_t s = 0; s + 1 < nodes.size(); s += nodes_per_element - 1)
        for (int a = 0; a < nodes_per_element; ++a) conn.push_back(nodes[s + a]);
      return conn;
    }
    const YAML::Node list = block["connectivity"];
    const std::string cpath = path + ".connectivity";
    if (!list.IsSequence() || list.size() == 0)
      throw error_at(list, cpath, "expected a non-empty list of node-name lists");
    std::vector<int> conn;
    for (std::size_t e = 0; e < list.size(); ++e) {
      const YAML::Node item = list[e];
      const std::string epath = indexed(cpath, e);
      if (!item.IsSequence() || static_cast<int>(item.size()) != nodes_per_element)
        throw error_at(item, epath, "expected a list of " + std::to_string(nodes_per_element) + " node names");
      for (std::size_t a = 0; a < item.size(); ++a) {
        const std::string node = item[a].IsScalar() ? item[a].Scalar() : std::string();
        auto index = sc_.model.find_node(node);
        if (!index)
          throw error_at(item[a], indexed(epath, a),
                         "unknown node '" + node + "'; known nodes: " + join_names(sc_.model.node_names()));
        conn.push_back(*index);
      }
    }
    return conn;
  }

  void build_constraints() {
    const auto items = list_section(root_, "constraints", "constraints");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string path = indexed("constraints", i);
      const std::string type = type_of(items[i], path, kind::constraint);
      const auto& entry = reg_.constraints().at(type);
      const Params p = validate(entry.type.schema, items[i], path, host_keys::constraint);
      note_use(kind::constraint, type, entry.origin);
      call_plugin(p, [&] {
        entry.type.apply(p, *this);
        return 0;
      });
    }
  }

  void build_initial_conditions() {
    const auto items = list_section(root_, "initial_conditions", "initial_conditions");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const Params p = validate(initial_condition_schema(), items[i], indexed("initial_conditions", i));
      const DofId d = dof(p, "node", p.text("dof"));
      if (sc_.model.fixed[d] && (p.real("d") != 0.0 || p.real("v") != 0.0))
        throw p.error("dof", "DOF " + sc_.model.describe_dof(d) + " is fixed; it cannot have a nonzero initial value");
      sc_.model.initial_d[d] = p.real("d");
      sc_.model.initial_v[d] = p.real("v");
    }
  }

  void build_forces(const std::string& section, const std::string& k) {
    const auto items = list_section(root_, section, section);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string path = indexed(section, i);
      const std::string type = type_of(items[i], path, k);
      const auto& entry = k == kind::load ? reg_.loads().at(type) : reg_.controllers().at(type);
      ParamSchema host_schema;
      host_schema.text("name", "name used by probes (CONTROLLER.SIGNAL)").defaults_to(type + std::to_string(i));
      YAML::Node host_block(YAML::NodeType::Map);
      if (items[i]["name"]) host_block["name"] = items[i]["name"];
      const Params host = validate(host_schema, host_block, path);
      const std::string name = host.text("name");
      for (const auto& f : sc_.model.forces)
        if (f.name == name) throw host.error("name", "duplicate controller/load name '" + name + "'");
      const Params p = validate(entry.type.schema, items[i], path, host_keys::controller);
      note_use(k, type, entry.origin);
      std::unique_ptr<Controller> made = call_plugin(p, [&] { return entry.type.make(p, *this); });
      if (!made) throw p.error("the " + type + " plugin made no object");
      check_coupling(*made, p);
      sc_.model.forces.push_back({name, type, k == kind::load, PluginPtr<Controller>(std::move(made), entry.library)});
    }
  }

  void check_coupling(const Controller& c, const Params& p) const {
    for (const auto* list : {&c.coupling().acts_on, &c.coupling().senses})
      for (DofId d : *list)
        if (d < 0 || d >= sc_.model.dof_count()) throw p.error("internal: the plugin declared an invalid DOF id");
  }

  void build_integrator() {
    const std::string type = type_of(root_["integrator"], "integrator", kind::integrator);
    const auto& entry = reg_.integrators().at(type);
    const Params p = validate(entry.type.schema, root_["integrator"], "integrator", host_keys::integrator);
    note_use(kind::integrator, type, entry.origin);
    sc_.integrator = PluginPtr<Integrator>(call_plugin(p, [&] { return entry.type.make(p); }), entry.library);
    sc_.integrator_type = type;
  }

  void build_run() {
    const Params p = validate(run_schema(), root_["run"], "run", {"step_control"});
    sc_.run.t_end = p.real("t_end");
    sc_.run.dt = p.real("dt");
    sc_.run.dt_min = p.has("dt_min") ? p.real("dt_min") : sc_.run.dt / 1024.0;
    if (sc_.run.dt_min > sc_.run.dt) throw p.error("dt_min", "must be <= dt");
    if (sc_.run.dt > sc_.run.t_end) throw p.error("dt", "must be <= t_end");
    // A run that cannot end in any reasonable time is a typo, not a job.
    constexpr double kMaxSteps = 1e9;
    if (sc_.run.t_end / sc_.run.dt > kMaxSteps)
      throw p.error("dt", "t_end / dt = " + compact_number(sc_.run.t_end / sc_.run.dt) + " steps; at most 1e9 are allowed");
    if (sc_.run.t_end / sc_.run.dt_min > 1e3 * kMaxSteps)
      throw p.error("dt_min", "t_end / dt_min is above 1e12 steps");
    sc_.run.grow_after = static_cast<int>(p.integer("grow_after"));
    sc_.run.solver = p.text("solver");
    sc_.run.threads = static_cast<int>(p.integer("threads"));
    sc_.run.fixed_step = p.boolean("fixed_step");
    sc_.run.check_tangents = p.boolean("check_tangents");
    if (p.has("tangent_tolerance")) {
      if (!sc_.run.check_tangents) throw p.error("tangent_tolerance", "is used only with check_tangents: true");
      sc_.run.tangent_tolerance = p.real("tangent_tolerance");
    }
    const YAML::Node run_block = root_["run"];
    if (const YAML::Node block = run_block["step_control"]) build_step_control(block, p);
  }

  // run.step_control: the local error estimate is that of the Newmark family.
  void build_step_control(const YAML::Node& block, const Params& run) {
    const Params p = validate(step_control_schema(), block, "run.step_control");
    if (sc_.run.fixed_step) throw run.error("fixed_step", "cannot be true with run.step_control (which sets the step)");
    static const std::set<std::string> family = {"newmark", "hht", "generalized_alpha"};
    if (!family.count(sc_.integrator_type))
      throw p.error("step control needs an integrator of the Newmark family (newmark, hht, generalized_alpha); "
                    "this scenario's is '" + sc_.integrator_type + "'");
    sc_.run.step_control = StepControlSettings{p.real("relative_tolerance"), p.real("absolute_tolerance")};
  }

  void build_output() {
    const YAML::Node out = root_["output"];
    const Params p = validate(output_schema(), out, "output", {"probes", "vtk", "geometry"});
    sc_.output.every = static_cast<int>(p.integer("every"));
    sc_.output.flush_every = static_cast<int>(p.integer("flush_every"));
    if (!out) return;
    if (out["vtk"]) sc_.output.vtk = vtk_output_settings(validate(vtk_output_schema(), out["vtk"], "output.vtk"));
    if (out["geometry"])
      sc_.output.geometry =
          geometry_output_settings(validate(geometry_output_schema(), out["geometry"], "output.geometry"));
    std::set<std::string> names;
    const auto probes = list_section(out, "probes", "output.probes");
    for (std::size_t i = 0; i < probes.size(); ++i) {
      const Params q = validate(probe_schema(), probes[i], indexed("output.probes", i));
      ProbeSpec probe = q.has("system") ? system_probe(q) : q.has("signal") ? signal_probe(q) : dof_probe(q);
      if (probe.name == "t") throw q.error("name", "'t' is the time column; choose another name");
      if (!names.insert(probe.name).second) throw q.error("name", "duplicate probe name '" + probe.name + "'");
      sc_.output.probes.push_back(probe);
    }
  }

  void build_checks() {
    const auto items = list_section(root_, "checks", "checks");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const Params p = validate(check_schema(), items[i], indexed("checks", i));
      CheckSpec c;
      c.name = p.text("name");
      c.probe = p.text("probe");
      std::vector<std::string> names;
      for (std::size_t k = 0; k < sc_.output.probes.size(); ++k) {
        names.push_back(sc_.output.probes[k].name);
        if (sc_.output.probes[k].name == c.probe) c.column = k + 1;
      }
      if (c.probe == "t") c.column = 0;
      else if (c.column == 0) throw p.error("probe", "unknown probe '" + c.probe + "'; probes: " + join_names(names, 40));
      const std::string& at = p.text("at");
      c.at = at == "max" ? CheckSpec::At::max : at == "min" ? CheckSpec::At::min
             : at == "max_abs" ? CheckSpec::At::max_abs : at == "time" ? CheckSpec::At::time : CheckSpec::At::end;
      if ((c.at == CheckSpec::At::time) != p.has("time")) throw p.error("time", "give 'time' exactly when at: time");
      if (p.has("time")) c.time = p.real("time");
      c.expected = p.real("expected");
      if (!p.has("abs_tolerance") && !p.has("rel_tolerance")) throw p.error("give abs_tolerance or rel_tolerance");
      if (p.has("abs_tolerance")) c.abs_tolerance = p.real("abs_tolerance");
      if (p.has("rel_tolerance")) c.rel_tolerance = p.real("rel_tolerance");
      c.source = p.text("source");
      sc_.checks.push_back(c);
    }
  }

  void build_modal_checks() {
    const auto items = list_section(root_, "modal_checks", "modal_checks");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const Params p = validate(modal_check_schema(), items[i], indexed("modal_checks", i));
      ModalCheckSpec c;
      c.mode = static_cast<int>(p.integer("mode"));
      const std::pair<const char*, ModalCheckSpec::Quantity> quantities[] = {
          {"period", ModalCheckSpec::Quantity::period},
          {"frequency", ModalCheckSpec::Quantity::frequency},
          {"omega", ModalCheckSpec::Quantity::omega}};
      int given = 0;
      for (const auto& [quantity, kind] : quantities) {
        const std::string key = std::string("expected_") + quantity;
        if (!p.has(key)) continue;
        ++given;
        c.quantity = kind;
        c.expected = p.real(key);
        c.name = "mode_" + std::to_string(c.mode) + "_" + quantity;
      }
      if (given != 1) throw p.error("give exactly one of expected_period, expected_frequency and expected_omega");
      if (p.has("name")) c.name = p.text("name");
      if (!p.has("abs_tolerance") && !p.has("rel_tolerance")) throw p.error("give abs_tolerance or rel_tolerance");
      if (p.has("abs_tolerance")) c.abs_tolerance = p.real("abs_tolerance");
      if (p.has("rel_tolerance")) c.rel_tolerance = p.real("rel_tolerance");
      c.source = p.text("source");
      sc_.modal_checks.push_back(c);
    }
  }

  ProbeSpec signal_probe(const Params& q) {
    if (q.has("node") || q.has("dof")) throw q.error("give either 'signal' or 'node' and 'dof', not both");
    const std::string& full = q.text("signal");
    const std::size_t dot = full.find('.');
    std::vector<std::string> known;
    for (const auto& f : sc_.model.forces)
      for (const auto& s : f.controller->signal_names()) known.push_back(f.name + "." + s);
    if (dot == std::string::npos)
      throw q.error("signal", "expected CONTROLLER.SIGNAL (got '" + full + "'); known: " + join_names(known, 40));
    const std::string owner = full.substr(0, dot), signal = full.substr(dot + 1);
    for (std::size_t c = 0; c < sc_.model.forces.size(); ++c) {
      if (sc_.model.forces[c].name != owner) continue;
      const auto& names = sc_.model.forces[c].controller->signal_names();
      for (std::size_t s = 0; s < names.size(); ++s)
        if (names[s] == signal) {
          ProbeSpec probe;
          probe.kind = ProbeSpec::Kind::signal;
          probe.name = q.has("name") ? q.text("name") : signal;
          probe.force = c;
          probe.signal = s;
          return probe;
        }
    }
    throw q.error("signal", "unknown signal '" + full + "'; known: " + (known.empty() ? "(none)" : join_names(known, 40)));
  }

  ProbeSpec system_probe(const Params& q) {
    if (q.has("node") || q.has("dof") || q.has("signal")) throw q.error("system", "a system probe takes no 'node', 'dof' or 'signal'");
    using Q = ProbeSpec::SystemQuantity;
    const std::string& quantity = q.text("system");
    ProbeSpec probe;
    probe.kind = ProbeSpec::Kind::system;
    probe.system = quantity == "kinetic_energy"      ? Q::kinetic_energy
                   : quantity == "strain_energy"     ? Q::strain_energy
                   : quantity == "total_energy"      ? Q::total_energy
                   : quantity == "linear_momentum_x" ? Q::linear_momentum_x
                   : quantity == "linear_momentum_y" ? Q::linear_momentum_y
                                                     : Q::angular_momentum;
    probe.name = q.has("name") ? q.text("name") : quantity;
    return probe;
  }

  ProbeSpec dof_probe(const Params& q) {
    if (!q.has("node") || !q.has("dof")) throw q.error("a probe needs 'signal', or 'node' and 'dof'");
    ProbeSpec probe;
    probe.dof = dof(q, "node", q.text("dof"));
    const std::string& quantity = q.text("quantity");
    probe.quantity = quantity == "velocity"       ? ProbeSpec::Quantity::velocity
                     : quantity == "acceleration" ? ProbeSpec::Quantity::acceleration
                                                  : ProbeSpec::Quantity::displacement;
    const std::string suffix = quantity == "displacement" ? "" : quantity == "velocity" ? ".v" : ".a";
    probe.name = q.has("name") ? q.text("name") : q.text("node") + "." + q.text("dof") + suffix;
    return probe;
  }

  Scenario& sc_;
  Registry& reg_;
  const ScenarioDocument& doc_;
  YAML::Node root_;
  CenterlineFiles centerline_files_;
};

}  // namespace

Scenario build_scenario(ScenarioDocument doc, Registry& registry) {
  Scenario scenario(std::move(doc));
  ScenarioBuilder(scenario, registry).build();
  return scenario;
}

}  // namespace strand
