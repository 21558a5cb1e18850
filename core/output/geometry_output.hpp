#pragma once
// Geometry export (output.geometry): the deformed beams as tubes of a given radius around
// their centerlines, through assimp (core/geometry/mesh_export.hpp).
//
//   gltf2, glb2       OUT/geometry/deformed.gltf (+ .bin) or deformed.glb, written at the end
//                     of the run: a node per frame named "t=<time>" holding one mesh per
//                     chain of elements, and an animation that shows one frame at a time
//   obj, stl, ply     OUT/geometry/frame_<frame>.<ext>, one file per frame as the run goes
//
// OUT/geometry/frames.csv lists frame, t and file. The centerline of a set is the chain of
// its elements' nodes (a new chain where an element does not start at the previous one's
// last node), at their deformed positions; sets of one-node elements are not drawn.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/output/frame_writer.hpp"
#include "core/scenario/scenario.hpp"
#include "core/geometry/mesh_export.hpp"

namespace strand {

class GeometryWriter final : public FrameWriter {
 public:
  GeometryWriter(const Model& model, const std::filesystem::path& dir, const GeometryOutputSettings& settings);
  void write_frame(System& system, const State& state) override;
  void close() override;
  nlohmann::json save_frames() const override;
  void restore_frames(const nlohmann::json& frames) override;

 private:
  struct Chain {
    std::string name;        // the set's name, with .1, .2, ... for its second and later chains
    std::vector<int> nodes;  // model nodes along the chain
  };
  bool one_file() const;
  /// Lists the next frame in frames.csv; returns its file name.
  std::string index_frame(double t);
  /// The tubes around every chain's deformed centerline (points: the chains one after the other).
  geometry::MeshFrame mesh_frame(double t, const std::vector<Eigen::Vector2d>& points) const;
  /// One-file formats: keeps the frame until close() (and its points for checkpoints).
  void keep_frame(geometry::MeshFrame frame, const std::vector<Eigen::Vector2d>& points);

  const Model& model_;
  std::filesystem::path dir_;
  GeometryOutputSettings settings_;
  std::vector<Chain> chains_;
  std::vector<geometry::MeshFrame> frames_;  // gltf2 / glb2: kept until close()
  std::ofstream index_;
  int frame_ = 0;
  std::vector<double> frame_times_;
  std::vector<double> centerlines_;  // one-file formats: each frame's points (x, y), for checkpoints
};

}  // namespace strand
