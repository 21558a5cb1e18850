#include "core/geometry/centerline_file.hpp"

#include "core/geometry/child_process.hpp"

#include <assimp/BaseImporter.h>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/importerdesc.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

namespace strand::geometry {

namespace {

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The shortest decimal that reads back to the same float, as a double: 0.1f -> 0.1.
double as_written(float value) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  double out = 0.0;
  std::from_chars(buffer, end, out);
  return out;
}

Eigen::Vector3d file_point(const aiVector3D& v, const Eigen::Matrix4d& transform) {
  const Eigen::Vector4d local(as_written(v.x), as_written(v.y), as_written(v.z), 1.0);
  return (transform * local).head<3>();
}

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out(r, c) = as_written(m[r][c]);
  return out;
}

// Raw primitives of one group before welding.
struct RawGroup {
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segments;
  std::vector<Eigen::Vector3d> points;
  int surfaces = 0;  // triangles and polygons
};

std::string group_name(const aiNode& node, const aiMesh& mesh, std::size_t index) {
  if (node.mName.length > 0) return node.mName.C_Str();
  if (mesh.mName.length > 0) return mesh.mName.C_Str();
  return "mesh" + std::to_string(index);
}

// assimp does not validate what its readers return unless asked to; a hostile file must
// not make us read past a mesh's vertices.
void check_indices(const aiMesh& mesh, const aiFace& face, const std::string& group) {
  for (unsigned k = 0; k < face.mNumIndices; ++k)
    if (!mesh.mVertices || face.mIndices[k] >= mesh.mNumVertices)
      throw std::runtime_error("group '" + group + "': a primitive refers to vertex " +
                               std::to_string(face.mIndices[k]) + " of " + std::to_string(mesh.mNumVertices));
}

// More primitives than a set may have elements (polyline_mesh.cpp): refused before they are
// copied, which also bounds what the reader's child process sends back.
constexpr std::size_t kMaxPrimitives = 10'000'000;

void collect(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& parent,
             std::vector<std::pair<std::string, RawGroup>>& groups, std::size_t& primitives) {
  const Eigen::Matrix4d transform = parent * to_eigen(node.mTransformation);
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    if (node.mMeshes[i] >= scene.mNumMeshes)
      throw std::runtime_error("node '" + std::string(node.mName.C_Str()) + "' refers to mesh " +
                               std::to_string(node.mMeshes[i]) + " of " + std::to_string(scene.mNumMeshes));
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    const std::string name = group_name(node, mesh, node.mMeshes[i]);
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == name; });
    if (it == groups.end()) it = groups.insert(groups.end(), {name, RawGroup{}});
    RawGroup& group = it->second;
    if (mesh.mNumFaces > 0 && !mesh.mFaces) throw std::runtime_error("group '" + name + "' has faces but no face list");
    primitives += mesh.mNumFaces;
    if (primitives > kMaxPrimitives)
      throw std::runtime_error("more than " + std::to_string(kMaxPrimitives) + " primitives");
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      check_indices(mesh, face, name);
      if (face.mNumIndices == 1) {
        group.points.push_back(file_point(mesh.mVertices[face.mIndices[0]], transform));
      } else if (face.mNumIndices == 2) {
        group.segments.emplace_back(file_point(mesh.mVertices[face.mIndices[0]], transform),
                                    file_point(mesh.mVertices[face.mIndices[1]], transform));
      } else {
        ++group.surfaces;
      }
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], transform, groups, primitives);
}

// Coordinates beyond single precision (1e39) are read as infinite, and a transform can make
// them so: a centerline needs finite points.
void check_finite(const std::string& name, const RawGroup& group) {
  auto finite = [](const Eigen::Vector3d& p) { return p.allFinite(); };
  const bool ok = std::all_of(group.points.begin(), group.points.end(), finite) &&
                  std::all_of(group.segments.begin(), group.segments.end(),
                              [&](const auto& s) { return finite(s.first) && finite(s.second); });
  if (!ok)
    throw std::runtime_error("group '" + name + "' has a point with a coordinate that is not a finite number");
}

// Index of p among vertices (within tolerance), adding it when new.
int weld(std::vector<Eigen::Vector3d>& vertices, const Eigen::Vector3d& p, double tolerance) {
  for (std::size_t i = 0; i < vertices.size(); ++i)
    if ((vertices[i] - p).norm() <= tolerance) return static_cast<int>(i);
  vertices.push_back(p);
  return static_cast<int>(vertices.size()) - 1;
}

// Chains the segments into polylines, keeping the file's order and direction: a polyline
// starts with the first unused segment and grows at both ends through vertices where
// exactly two segments meet.
std::vector<std::vector<int>> chain(const std::vector<std::pair<int, int>>& edges, std::size_t vertex_count) {
  std::vector<std::vector<int>> edges_at(vertex_count);
  for (std::size_t e = 0; e < edges.size(); ++e) {
    edges_at[edges[e].first].push_back(static_cast<int>(e));
    edges_at[edges[e].second].push_back(static_cast<int>(e));
  }
  std::vector<bool> used(edges.size(), false);
  auto other_end = [&](int e, int v) { return edges[e].first == v ? edges[e].second : edges[e].first; };
  // The unused segment continuing the polyline through v, or -1 at an end or a junction.
  auto next_edge = [&](int v) {
    if (edges_at[v].size() != 2) return -1;
    for (int e : edges_at[v])
      if (!used[e]) return e;
    return -1;
  };
  std::vector<std::vector<int>> polylines;
  for (std::size_t first = 0; first < edges.size(); ++first) {
    if (used[first]) continue;
    used[first] = true;
    std::vector<int> line = {edges[first].first, edges[first].second};
    for (int e = next_edge(line.back()); e >= 0; e = next_edge(line.back())) {
      used[e] = true;
      line.push_back(other_end(e, line.back()));
    }
    std::vector<int> head;
    for (int e = next_edge(line.front()); e >= 0; e = next_edge(head.empty() ? line.front() : head.back())) {
      used[e] = true;
      head.push_back(other_end(e, head.empty() ? line.front() : head.back()));
    }
    line.insert(line.begin(), head.rbegin(), head.rend());
    polylines.push_back(std::move(line));
  }
  return polylines;
}

LineGroup weld_group(const std::string& name, const RawGroup& raw, double tolerance) {
  LineGroup group;
  group.name = name;
  std::vector<std::pair<int, int>> edges;
  std::set<std::pair<int, int>> seen;
  for (const auto& [a, b] : raw.segments) {
    const int i = weld(group.vertices, a, tolerance);
    const int j = weld(group.vertices, b, tolerance);
    if (i == j || !seen.insert({std::min(i, j), std::max(i, j)}).second) continue;  // degenerate or repeated
    edges.emplace_back(i, j);
  }
  group.polylines = chain(edges, group.vertices.size());
  return group;
}

double size_of(const std::vector<std::pair<std::string, RawGroup>>& groups) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  auto grow = [&](const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& [name, g] : groups) {
    for (const auto& [a, b] : g.segments) {
      grow(a);
      grow(b);
    }
    for (const auto& p : g.points) grow(p);
  }
  return lo.allFinite() && hi.allFinite() ? (hi - lo).norm() : 0.0;
}

// The one assimp reader for a centerline file, chosen by the file's extension: OBJ or glTF 2,
// the formats that carry line primitives and that tests/fuzz fuzzes. Never assimp's guess
// from the content, which hands a file to any of its ~40 readers (its PLY reader hangs on
// some 200-byte files), nor the other formats (assimp 5.2 reads no lines from PLY or STL).
Assimp::BaseImporter& reader_for(Assimp::Importer& importer, const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  const char* name = extension == ".obj"                          ? "Wavefront Object Importer"
                     : extension == ".gltf" || extension == ".glb" ? "glTF2 Importer"
                                                                   : nullptr;
  if (!name)
    throw std::runtime_error(file.string() + ": the centerline file must be OBJ (.obj) or glTF 2 (.gltf, .glb), not '" +
                             extension + "'");
  for (std::size_t i = 0; i < importer.GetImporterCount(); ++i)
    if (std::string(importer.GetImporterInfo(i)->mName) == name) return *importer.GetImporter(i);
  throw std::runtime_error(file.string() + ": this assimp has no " + name);
}

// The reader's message; for an exception that is not its own (std::bad_alloc) it says only
// "Internal error", so the exception's text.
std::string read_error(const Assimp::BaseImporter& reader) {
  if (reader.GetException()) {
    try {
      std::rethrow_exception(reader.GetException());
    } catch (const std::exception& e) {
      return e.what();
    } catch (...) {
    }
  }
  return reader.GetErrorText();
}

// Everything that touches assimp's data, run in the child process: the scene assimp returns
// for a hostile file can be inconsistent (a face listing more indices than it holds), and
// reading it must not take strand down. Errors are "FILE: ...".
std::vector<std::pair<std::string, RawGroup>> read_raw_groups(const std::filesystem::path& file) {
  Assimp::Importer importer;
  Assimp::BaseImporter& reader = reader_for(importer, file);
  // The reader alone, with no post-processing: triangulation or vertex joining would drop or
  // merge line primitives.
  const std::unique_ptr<aiScene> owned(reader.ReadFile(&importer, file.string(), importer.GetIOHandler()));
  const aiScene* scene = owned.get();
  if (!scene || !scene->mRootNode)
    throw std::runtime_error(file.string() + ": cannot read the geometry file: " + read_error(reader));
  std::vector<std::pair<std::string, RawGroup>> raw;
  try {
    std::size_t primitives = 0;
    collect(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), raw, primitives);
    for (const auto& [name, g] : raw) check_finite(name, g);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
  return raw;
}

// The groups as bytes across the pipe: counts as uint64, coordinates as doubles, in this
// machine's byte order (both ends are the same program).
class Bytes {
 public:
  void put(std::uint64_t n) { append(&n, sizeof n); }
  void put(const Eigen::Vector3d& p) { append(p.data(), 3 * sizeof(double)); }
  void put(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    out_ += s;
  }
  std::string take() { return std::move(out_); }

 private:
  void append(const void* p, std::size_t n) { out_.append(static_cast<const char*>(p), n); }
  std::string out_;
};

class Reader {
 public:
  explicit Reader(const std::string& in) : in_(in) {}
  std::uint64_t count() {
    std::uint64_t n = 0;
    take(&n, sizeof n);
    return n;
  }
  Eigen::Vector3d point() {
    Eigen::Vector3d p;
    take(p.data(), 3 * sizeof(double));
    return p;
  }
  std::string text() {
    const std::uint64_t n = count();
    if (n > in_.size() - at_) throw std::runtime_error("the geometry reader's answer is cut short");
    std::string s = in_.substr(at_, n);
    at_ += n;
    return s;
  }
  bool done() const { return at_ == in_.size(); }

 private:
  void take(void* p, std::size_t n) {
    if (n > in_.size() - at_) throw std::runtime_error("the geometry reader's answer is cut short");
    std::memcpy(p, in_.data() + at_, n);
    at_ += n;
  }
  const std::string& in_;
  std::size_t at_ = 0;
};

std::string encode(const std::vector<std::pair<std::string, RawGroup>>& groups) {
  Bytes out;
  out.put(groups.size());
  for (const auto& [name, g] : groups) {
    out.put(name);
    out.put(g.segments.size());
    for (const auto& [a, b] : g.segments) {
      out.put(a);
      out.put(b);
    }
    out.put(g.points.size());
    for (const auto& p : g.points) out.put(p);
    out.put(static_cast<std::uint64_t>(g.surfaces));
  }
  return out.take();
}

std::vector<std::pair<std::string, RawGroup>> decode(const std::string& bytes) {
  Reader in(bytes);
  std::vector<std::pair<std::string, RawGroup>> groups;
  const std::uint64_t group_count = in.count();
  for (std::uint64_t i = 0; i < group_count; ++i) {
    std::pair<std::string, RawGroup> g;
    g.first = in.text();
    const std::uint64_t segments = in.count();
    for (std::uint64_t s = 0; s < segments; ++s) {
      const Eigen::Vector3d a = in.point();
      g.second.segments.emplace_back(a, in.point());
    }
    const std::uint64_t points = in.count();
    for (std::uint64_t p = 0; p < points; ++p) g.second.points.push_back(in.point());
    g.second.surfaces = static_cast<int>(in.count());
    groups.push_back(std::move(g));
  }
  if (!in.done()) throw std::runtime_error("the geometry reader's answer has bytes left over");
  return groups;
}

}  // namespace

const LineGroup* CenterlineFile::find(const std::string& group) const {
  for (const auto& g : groups)
    if (g.name == group) return &g;
  return nullptr;
}

std::vector<std::string> CenterlineFile::group_names() const {
  std::vector<std::string> names;
  for (const auto& g : groups) names.push_back(g.name);
  return names;
}

CenterlineFile read_centerline_file(const std::filesystem::path& file, const ChildLimits& limits) {
  {
    Assimp::Importer importer;
    reader_for(importer, file);  // an unknown extension is refused here, without a child
    if (!importer.GetIOHandler()->Exists(file.string().c_str()))
      throw std::runtime_error(file.string() + ": cannot read the geometry file: Unable to open file");
  }
  std::vector<std::pair<std::string, RawGroup>> raw;
  try {
    raw = decode(run_in_child([&] { return encode(read_raw_groups(file)); }, limits));
  } catch (const ChildFailure& e) {
    throw std::runtime_error(file.string() + ": cannot read the geometry file: assimp's reader " + e.what() +
                             " (a malformed file; see docs/security.md)");
  }

  CenterlineFile out;
  out.file = file.string();
  const double size = size_of(raw);
  out.tolerance = size > 0.0 ? 1e-6 * size : 1e-12;
  for (const auto& [name, g] : raw) {
    if (!g.segments.empty()) out.groups.push_back(weld_group(name, g, out.tolerance));
    else if (g.surfaces > 0) out.other_groups.push_back(name);
    for (std::size_t i = 0; i < g.points.size(); ++i)
      out.points.push_back({g.points.size() == 1 ? name : name + "." + std::to_string(i), g.points[i]});
  }
  if (out.groups.empty()) {
    const std::string surfaces =
        out.other_groups.empty() ? "" : " (only surfaces, in the groups: " + join(out.other_groups) + ")";
    throw std::runtime_error(file.string() + ": no line primitives" + surfaces +
                             "; a beam centerline is made of lines (OBJ 'l', glTF LINES or LINE_STRIP)");
  }
  return out;
}

}  // namespace strand::geometry
