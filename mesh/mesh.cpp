#include "mesh/mesh.hpp"

#include "mesh/boundary_groups.hpp"

namespace valvefsi::mesh {

int Mesh::tag(const std::string& name) const { return group_tag(*this, name); }

std::vector<int> Mesh::nodes_on(int t) const { return group_nodes(*this, t); }

void straighten(Mesh& m) {
  static constexpr int edge[3][2] = {{0, 1}, {1, 2}, {2, 0}};
  for (const auto& c : m.cells)
    for (int e = 0; e < 3; ++e) m.nodes[c[3 + e]] = 0.5 * (m.nodes[c[edge[e][0]]] + m.nodes[c[edge[e][1]]]);
}

}  // namespace valvefsi::mesh
