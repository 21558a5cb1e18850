#pragma once
// Meshes polylines into beam elements of a requested size: every polyline vertex is a node
// (a straight element cannot turn a corner), and each segment gets ceil(length / size)
// elements of equal length.
#include <Eigen/Core>

#include <span>
#include <vector>

namespace strand::geometry {

struct PolylineMesh {
  std::vector<Eigen::Vector2d> nodes;  ///< numbered along the polylines, in their order
  std::vector<int> node_of_vertex;     ///< per polyline vertex: its node, -1 when no polyline uses it
  std::vector<int> connectivity;       ///< nodes_per_element node numbers per element
};

/// The most elements one call meshes (as many as a `line:` element set may have).
inline constexpr int kMaxElements = 10000000;

/// polylines list indices into vertices. nodes_per_element >= 2: the nodes of an element are
/// equally spaced along its segment (end, middle, end for three). Throws std::invalid_argument
/// for element_size <= 0, nodes_per_element < 2, a zero-length segment or more than
/// kMaxElements elements.
PolylineMesh mesh_polylines(std::span<const Eigen::Vector2d> vertices, const std::vector<std::vector<int>>& polylines,
                            double element_size, int nodes_per_element);

}  // namespace strand::geometry
