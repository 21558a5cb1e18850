#pragma once
// Beam centerlines read from a geometry file (any format assimp reads that carries line
// primitives: OBJ `l` lines, glTF LINES / LINE_STRIP / LINE_LOOP, ...). No assimp type
// appears here: the reader is the only code that includes assimp.
#include <Eigen/Core>

#include "core/geometry/child_process.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace strand::geometry {

/// The line primitives of one group (an OBJ object or group, a glTF node), welded: points
/// closer than the file's tolerance are one vertex. A polyline lists vertex indices joined
/// by straight segments, in the direction the file gives; two polylines meet only at a
/// vertex where three or more segments meet (a junction) or where one ends.
struct LineGroup {
  std::string name;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<int>> polylines;
};

/// A point primitive (OBJ `p`, glTF POINTS) named by its group: NAME, or NAME.0, NAME.1, ...
/// when the group holds several points.
struct NamedPoint {
  std::string name;
  Eigen::Vector3d position;
};

struct CenterlineFile {
  std::string file;
  std::vector<LineGroup> groups;  ///< groups with line primitives, in file order
  std::vector<NamedPoint> points;
  std::vector<std::string> other_groups;  ///< groups with only triangles or polygons
  double tolerance = 0.0;  ///< distance below which two points are one (1e-6 of the file's size)

  const LineGroup* find(const std::string& group) const;
  std::vector<std::string> group_names() const;
};

/// Reads a file with assimp: node transforms applied, coordinates as written in the file
/// (assimp reads single precision; each coordinate is taken back to the shortest decimal
/// that gives the same float, so 0.1 in the file is 0.1). Throws std::runtime_error
/// "FILE: ..." when the file cannot be read (assimp's message) or holds no line primitive.
/// assimp reads the file in a child process within `limits`: a reader that crashes, hangs
/// or runs out of memory on a malformed file is that error too ("assimp's reader stopped by
/// signal SIGSEGV ..."), never a crash of the caller.
CenterlineFile read_centerline_file(const std::filesystem::path& file, const ChildLimits& limits = {});

}  // namespace strand::geometry
