#include "core/output/geometry_output.hpp"

#include <charconv>
#include <cstdio>
#include <stdexcept>

#include "core/output/double_bits.hpp"
#include "core/api/error.hpp"

namespace strand {

namespace {

namespace fs = std::filesystem;

std::string shortest(double value) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

}  // namespace

GeometryWriter::GeometryWriter(const Model& model, const fs::path& dir, const GeometryOutputSettings& settings)
    : model_(model), dir_(dir), settings_(settings) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw Error(dir_.string() + ": cannot create the folder: " + ec.message());
  for (const ElementSet& set : model.element_sets) {
    if (set.nodes_per_element < 2) continue;
    int chains_in_set = 0;
    for (std::size_t e = 0; e < set.elements.size(); ++e) {
      const int* nodes = set.nodes.data() + e * set.nodes_per_element;
      const bool continues = !chains_.empty() && chains_in_set > 0 && chains_.back().nodes.back() == nodes[0];
      if (!continues) {
        chains_.push_back({chains_in_set == 0 ? set.name : set.name + "." + std::to_string(chains_in_set), {nodes[0]}});
        ++chains_in_set;
      }
      chains_.back().nodes.insert(chains_.back().nodes.end(), nodes + 1, nodes + set.nodes_per_element);
    }
  }
  if (chains_.empty())
    throw Error("output.geometry: the model has no element set of two or more nodes per element to draw");
  index_.open(dir_ / "frames.csv");
  if (!index_) throw Error((dir_ / "frames.csv").string() + ": cannot open for writing");
  index_ << "frame,t,file\n";
}

bool GeometryWriter::one_file() const { return settings_.format == "gltf2" || settings_.format == "glb2"; }

void GeometryWriter::write_frame(System& system, const State& state) {
  system.set_time(state.t);
  auto value = [&](int node, const char* dof) {
    const std::optional<DofId> d = model_.find_dof(node, dof);
    return d ? system.dof_value(state.d, *d, 0) : 0.0;
  };
  std::vector<Eigen::Vector2d> points;
  for (const Chain& chain : chains_)
    for (int node : chain.nodes)
      points.push_back(model_.nodes[node].position + Eigen::Vector2d(value(node, "ux"), value(node, "uy")));
  geometry::MeshFrame frame = mesh_frame(state.t, points);
  const std::string file = index_frame(state.t);
  if (one_file()) {
    keep_frame(std::move(frame), points);
    return;
  }
  try {
    geometry::export_frames(dir_ / file, settings_.format, {frame});
  } catch (const std::exception& e) {
    throw Error(e.what());
  }
}

std::string GeometryWriter::index_frame(double t) {
  char number[16];
  std::snprintf(number, sizeof number, "%06d", frame_);
  const std::string ext = geometry::export_extension(settings_.format);
  const std::string file = one_file() ? "deformed" + ext : "frame_" + std::string(number) + ext;
  index_ << frame_ << ',' << shortest(t) << ',' << file << '\n';
  index_.flush();
  ++frame_;
  frame_times_.push_back(t);
  return file;
}

geometry::MeshFrame GeometryWriter::mesh_frame(double t, const std::vector<Eigen::Vector2d>& points) const {
  geometry::MeshFrame frame;
  frame.name = "t=" + shortest(t);
  frame.time = t;
  std::size_t next = 0;
  for (const Chain& chain : chains_) {
    const std::span<const Eigen::Vector2d> centerline(points.data() + next, chain.nodes.size());
    next += chain.nodes.size();
    frame.meshes.push_back({chain.name, geometry::tube_around(centerline, settings_.radius, settings_.segments)});
  }
  return frame;
}

void GeometryWriter::keep_frame(geometry::MeshFrame frame, const std::vector<Eigen::Vector2d>& points) {
  for (const Eigen::Vector2d& p : points) centerlines_.insert(centerlines_.end(), {p.x(), p.y()});
  frames_.push_back(std::move(frame));
}

nlohmann::json GeometryWriter::save_frames() const {
  return {{"times", double_bits(frame_times_)}, {"centerlines", double_bits(centerlines_)}};
}

void GeometryWriter::restore_frames(const nlohmann::json& saved) {
  const std::vector<double> times = doubles_from_bits(saved.at("times"));
  const std::vector<double> centerlines = doubles_from_bits(saved.at("centerlines"));
  std::size_t points_per_frame = 0;
  for (const Chain& chain : chains_) points_per_frame += chain.nodes.size();
  if (centerlines.size() != (one_file() ? 2 * points_per_frame * times.size() : 0))
    throw Error("output.geometry: the checkpoint's frames do not fit this model's centerlines");
  std::vector<Eigen::Vector2d> points(points_per_frame);
  for (std::size_t f = 0; f < times.size(); ++f) {  // frames.csv was just started: list them again
    index_frame(times[f]);
    if (!one_file()) continue;  // their files are in the folder already
    for (std::size_t i = 0; i < points_per_frame; ++i)
      points[i] = {centerlines[2 * (f * points_per_frame + i)], centerlines[2 * (f * points_per_frame + i) + 1]};
    keep_frame(mesh_frame(times[f], points), points);
  }
}

void GeometryWriter::close() {
  if (!one_file() || frames_.empty()) return;
  try {
    geometry::export_frames(dir_ / ("deformed" + geometry::export_extension(settings_.format)), settings_.format,
                            frames_);
  } catch (const std::exception& e) {
    throw Error(e.what());
  }
}

}  // namespace strand
