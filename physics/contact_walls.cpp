#include "physics/contact_walls.hpp"

#include <map>
#include <stdexcept>
#include <utility>

namespace valvefsi::physics {

std::vector<std::vector<Eigen::Vector2d>> wall_polylines(const mesh::Mesh& mesh, const std::string& group) {
  // Each cell's vertices run counter-clockwise, so the cell (the fluid) is on the left of
  // its edges v_k → v_{k+1}: a facet runs the same way as its cell's edge.
  std::map<std::pair<int, int>, bool> forward;  // (a, b) with a < b → the cell runs a → b
  for (const auto& c : mesh.cells)
    for (int k = 0; k < 3; ++k) {
      const int a = c[k], b = c[(k + 1) % 3];
      forward[{std::min(a, b), std::max(a, b)}] = a < b;
    }
  const int tag = mesh.tag(group);
  std::vector<std::vector<Eigen::Vector2d>> out;
  for (std::size_t f = 0; f < mesh.facets.size(); ++f) {
    if (mesh.facet_group[f] != tag) continue;
    const auto& e = mesh.facets[f];
    const auto it = forward.find({std::min(e[0], e[1]), std::max(e[0], e[1])});
    if (it == forward.end()) throw std::runtime_error("wall_polylines: facet of '" + group + "' is no cell's edge");
    const bool a_first = it->second == (e[0] < e[1]);
    const int a = a_first ? e[0] : e[1], b = a_first ? e[1] : e[0];
    out.push_back({mesh.nodes[a], mesh.nodes[e[2]], mesh.nodes[b]});
  }
  return out;
}

}  // namespace valvefsi::physics
