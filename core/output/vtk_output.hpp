#pragma once
// ParaView output (output.vtk): per frame and element set a VTK XML UnstructuredGrid file
// OUT/vtk/<set>_<frame>.vtu, and OUT/vtk/run.pvd listing them with their times (one part
// per set), rewritten after each frame so that ParaView opens the animation so far.
//
//   points      the set's nodes at their deformed positions (x + ux, y + uy, 0)
//   cells       one per element: VTK_VERTEX (1 node), VTK_LINE (2), VTK_QUADRATIC_EDGE (3,
//               end, middle, end as in strand), VTK_POLY_LINE (more)
//   point data  displacement (ux, uy, 0), rotation (rz), velocity (vx, vy, 0); 0 for a DOF
//               the node does not have
//   cell data   the element's results when its type implements ElementResults
//               (core/api/element_results.hpp): N, V, M for the svq beams
//   field data  TimeValue
//
// Numbers are ASCII, each the shortest decimal that reads back to the same double.
#include <filesystem>
#include <string>
#include <vector>

#include "core/api/element_results.hpp"
#include "core/output/frame_writer.hpp"
#include "core/scenario/scenario.hpp"

namespace strand {

class VtkWriter final : public FrameWriter {
 public:
  VtkWriter(const Model& model, const std::filesystem::path& dir);
  void write_frame(System& system, const State& state) override;
  nlohmann::json save_frames() const override;
  void restore_frames(const nlohmann::json& frames) override;

 private:
  struct SetLayout {
    std::string name;
    std::string file_stem;         // the set name with only [A-Za-z0-9_-]
    std::size_t set = 0;           // index in Model::element_sets
    std::vector<int> points;       // model node of each point
    std::vector<int> cell_points;  // point numbers, VTK order, nodes_per_element per cell
    std::vector<std::string> result_names;  // empty when the elements have no results
  };
  struct PvdEntry {
    double t;
    int part;
    std::string file;
  };
  void add_entries(double t);
  void write_set(const SetLayout& layout, System& system, const State& state, const std::filesystem::path& file);
  void write_pvd() const;

  const Model& model_;
  std::filesystem::path dir_;
  std::vector<SetLayout> sets_;
  std::vector<PvdEntry> entries_;
  std::vector<double> frame_times_;
  int frame_ = 0;
};

/// Escapes & < > " ' for an XML attribute or text.
std::string xml_escaped(const std::string& text);

}  // namespace strand
