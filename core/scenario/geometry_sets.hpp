#pragma once
// Element sets whose centerline comes from a geometry file:
//
//   element_sets:
//     - name: column
//       type: svq_beam2d
//       geometry: {file: frame.obj, group: column, element_size: 0.25}
//
// The file is read with assimp (core/geometry/centerline_file.hpp), the group's polylines
// are meshed into elements of at most element_size (core/geometry/polyline_mesh.hpp), and
// the nodes are named:
//
//   <set>.<i>            i = 0, 1, ... along the group's polylines, in the file's order
//   <set>.start, .end    the first and the last of them
//   <point>              each named point of the file (OBJ `p` in a group, a glTF node of
//                        POINTS) that lies on a node of the set, under its group's name
//
// A polyline vertex that lies on a node that exists already (an explicit node or a node of
// an earlier set) is that node (join: false keeps them apart), so that two sets from one
// file share the corner where they meet.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/geometry/centerline_file.hpp"
#include "core/model/model.hpp"
#include "core/api/params.hpp"

namespace strand {

/// The keys of an element set's geometry: block.
ParamSchema geometry_set_schema();

/// Geometry files read while a scenario is built, each once.
class CenterlineFiles {
 public:
  /// The file at path (already resolved); errors are located at p's `key`.
  const geometry::CenterlineFile& get(const std::filesystem::path& path, const Params& p, const std::string& key);

 private:
  std::map<std::string, geometry::CenterlineFile> files_;
};

/// Adds the nodes of a geometry-meshed element set to the model and returns the set's
/// connectivity (nodes_per_element node indices per element). `geometry` is the validated
/// block; its file is relative to scenario_dir.
std::vector<int> geometry_set_nodes(const Params& geometry, const std::filesystem::path& scenario_dir,
                                    const std::string& set_name, int nodes_per_element, Model& model,
                                    CenterlineFiles& files);

}  // namespace strand
