#include "core/scenario/geometry_sets.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "core/geometry/polyline_mesh.hpp"

namespace strand {

namespace {

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? std::string("(none)") : out;
}

const geometry::LineGroup& pick_group(const geometry::CenterlineFile& file, const Params& p) {
  const std::string surfaces =
      file.other_groups.empty() ? "" : " (groups without lines: " + join_names(file.other_groups) + ")";
  if (!p.has("group")) {
    if (file.groups.size() == 1) return file.groups.front();
    throw p.error("file", file.file + " has " + std::to_string(file.groups.size()) + " groups with lines (" +
                              join_names(file.group_names()) + "): name one with group:");
  }
  if (const geometry::LineGroup* g = file.find(p.text("group"))) return *g;
  throw p.error("group", file.file + " has no group '" + p.text("group") + "' with line primitives; groups with lines: " +
                             join_names(file.group_names()) + surfaces);
}

// The file's 3-D points in the model plane: (first, second) coordinates of the chosen plane
// and the third, which must be the same for every point of a plane model.
struct PlaneMap {
  int first = 0, second = 1, normal = 2;
  double scale = 1.0;
  Eigen::Vector2d in_plane(const Eigen::Vector3d& x) const { return scale * Eigen::Vector2d(x[first], x[second]); }
  double level(const Eigen::Vector3d& x) const { return scale * x[normal]; }
};

PlaneMap plane_of(const Params& p) {
  const std::string& plane = p.text("plane");
  PlaneMap m;
  if (plane == "xz") m = {0, 2, 1, 1.0};
  else if (plane == "yz") m = {1, 2, 0, 1.0};
  m.scale = p.real("scale");
  return m;
}

std::optional<int> node_at(const Model& model, const Eigen::Vector2d& x, double tolerance,
                           const std::vector<int>& among) {
  for (int n : among)
    if ((model.nodes[n].position - x).norm() <= tolerance) return n;
  return std::nullopt;
}

std::vector<int> all_nodes(const Model& model) {
  std::vector<int> nodes(model.nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) nodes[i] = static_cast<int>(i);
  return nodes;
}

void alias_if_free(Model& model, const std::string& alias, int node) {
  if (!model.find_node(alias)) model.add_alias(alias, node);
}

}  // namespace

ParamSchema geometry_set_schema() {
  ParamSchema s;
  s.text("file", "geometry file with line primitives (OBJ .obj or glTF 2 .gltf/.glb), relative to the scenario file");
  s.text("group", "the group (OBJ object or group, glTF node) of the centerline; optional when the file has one")
      .optional();
  s.real("element_size", "largest element length; each segment gets ceil(length / element_size) elements")
      .positive();
  s.choice("plane", {"xy", "xz", "yz"}, "the file's plane that is the model's x-y plane (xz: model y = file z)")
      .defaults_to(std::string("xy"));
  s.real("scale", "factor from file units to model units").positive().defaults_to(1.0);
  s.boolean("join", "a polyline vertex on an existing node is that node").defaults_to(true);
  return s;
}

const geometry::CenterlineFile& CenterlineFiles::get(const std::filesystem::path& path, const Params& p,
                                                     const std::string& key) {
  const std::string name = path.string();
  auto it = files_.find(name);
  if (it != files_.end()) return it->second;
  try {
    return files_.emplace(name, geometry::read_centerline_file(path)).first->second;
  } catch (const std::runtime_error& e) {
    throw p.error(key, e.what());
  }
}

namespace {

// The group's vertices in the model plane; every one must be at the same level.
std::vector<Eigen::Vector2d> plane_vertices(const geometry::CenterlineFile& file, const geometry::LineGroup& group,
                                            const PlaneMap& plane, double tolerance, const Params& g) {
  const double level = plane.level(group.vertices.front());
  std::vector<Eigen::Vector2d> vertices;
  for (const auto& x : group.vertices) {
    if (std::abs(plane.level(x) - level) > tolerance)
      throw g.error("plane", file.file + ": group '" + group.name + "' does not lie in a plane parallel to " +
                                 g.text("plane") + " (the model is plane; choose another plane: or flatten the file)");
    vertices.push_back(plane.in_plane(x));
  }
  return vertices;
}

// The model node of each mesh node: an existing node where a polyline vertex lies on one
// (with join), else a new node <set>.<i>.
std::vector<int> model_nodes(const geometry::PolylineMesh& mesh, const std::string& set_name, double tolerance,
                             Model& model, const Params& g) {
  std::vector<bool> is_vertex(mesh.nodes.size(), false);
  for (int n : mesh.node_of_vertex)
    if (n >= 0) is_vertex[n] = true;
  const std::vector<int> existing = g.boolean("join") ? all_nodes(model) : std::vector<int>{};
  std::vector<int> nodes;
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    const std::string name = set_name + "." + std::to_string(i);
    const std::optional<int> joined = is_vertex[i] ? node_at(model, mesh.nodes[i], tolerance, existing) : std::nullopt;
    if (joined) {
      alias_if_free(model, name, *joined);
      nodes.push_back(*joined);
      continue;
    }
    if (model.find_node(name)) throw g.error("the generated node name '" + name + "' is already in use");
    nodes.push_back(model.add_node(name, mesh.nodes[i]));
  }
  alias_if_free(model, set_name + ".start", nodes.front());
  alias_if_free(model, set_name + ".end", nodes.back());
  return nodes;
}

// Each named point of the file that lies on one of the set's nodes names that node.
void name_points(const geometry::CenterlineFile& file, const PlaneMap& plane, double level, double tolerance,
                 const std::vector<int>& nodes, Model& model, const Params& g) {
  for (const auto& point : file.points) {
    if (std::abs(plane.level(point.position) - level) > tolerance) continue;
    const std::optional<int> on = node_at(model, plane.in_plane(point.position), tolerance, nodes);
    if (!on) continue;
    const std::optional<int> named = model.find_node(point.name);
    if (named && *named != *on)
      throw g.error("file", file.file + ": the named point '" + point.name + "' lies on node " + model.nodes[*on].name +
                                ", but '" + point.name + "' already names node " + model.nodes[*named].name);
    if (!named) model.add_alias(point.name, *on);
  }
}

}  // namespace

std::vector<int> geometry_set_nodes(const Params& g, const std::filesystem::path& scenario_dir,
                                    const std::string& set_name, int nodes_per_element, Model& model,
                                    CenterlineFiles& files) {
  std::filesystem::path path(g.text("file"));
  if (path.is_relative()) path = scenario_dir / path;
  const geometry::CenterlineFile& file = files.get(path.lexically_normal(), g, "file");
  const geometry::LineGroup& group = pick_group(file, g);
  const PlaneMap plane = plane_of(g);
  const double tolerance = file.tolerance * plane.scale;
  const std::vector<Eigen::Vector2d> vertices = plane_vertices(file, group, plane, tolerance, g);
  geometry::PolylineMesh mesh;
  try {
    mesh = geometry::mesh_polylines(vertices, group.polylines, g.real("element_size"), nodes_per_element);
  } catch (const std::invalid_argument& e) {
    throw g.error(file.file + ": group '" + group.name + "': " + e.what());
  }
  const std::vector<int> nodes = model_nodes(mesh, set_name, tolerance, model, g);
  name_points(file, plane, plane.level(group.vertices.front()), tolerance, nodes, model, g);
  std::vector<int> connectivity;
  for (int n : mesh.connectivity) connectivity.push_back(nodes[n]);
  return connectivity;
}

}  // namespace strand
