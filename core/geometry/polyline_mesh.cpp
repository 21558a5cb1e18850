#include "core/geometry/polyline_mesh.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace strand::geometry {

PolylineMesh mesh_polylines(std::span<const Eigen::Vector2d> vertices, const std::vector<std::vector<int>>& polylines,
                            double element_size, int nodes_per_element) {
  if (!(element_size > 0.0)) throw std::invalid_argument("the element size must be > 0");
  if (nodes_per_element < 2) throw std::invalid_argument("a line is meshed into elements of 2 or more nodes");
  PolylineMesh mesh;
  mesh.node_of_vertex.assign(vertices.size(), -1);
  auto vertex_node = [&](int v) {
    if (mesh.node_of_vertex[v] < 0) {
      mesh.node_of_vertex[v] = static_cast<int>(mesh.nodes.size());
      mesh.nodes.push_back(vertices[v]);
    }
    return mesh.node_of_vertex[v];
  };
  double total = 0.0;  // elements so far, as a double: a tiny size must not overflow the count
  for (const auto& line : polylines) {
    for (std::size_t k = 0; k + 1 < line.size(); ++k) {
      const Eigen::Vector2d a = vertices[line[k]], b = vertices[line[k + 1]];
      const double length = (b - a).norm();
      if (!(length > 0.0)) throw std::invalid_argument("a segment has zero length");
      const double count = std::max(1.0, std::ceil(length / element_size - 1e-9));
      total += count;
      if (!(total <= kMaxElements))
        throw std::invalid_argument("the element size gives more than " + std::to_string(kMaxElements) +
                                    " elements; choose a larger element_size");
      const int elements = static_cast<int>(count);
      const int intervals = elements * (nodes_per_element - 1);
      std::vector<int> nodes = {vertex_node(line[k])};
      for (int i = 1; i < intervals; ++i) {
        nodes.push_back(static_cast<int>(mesh.nodes.size()));
        mesh.nodes.push_back(a + (static_cast<double>(i) / intervals) * (b - a));
      }
      nodes.push_back(vertex_node(line[k + 1]));
      for (int s = 0; s + 1 < static_cast<int>(nodes.size()); s += nodes_per_element - 1)
        for (int a_node = 0; a_node < nodes_per_element; ++a_node) mesh.connectivity.push_back(nodes[s + a_node]);
    }
  }
  return mesh;
}

}  // namespace strand::geometry
