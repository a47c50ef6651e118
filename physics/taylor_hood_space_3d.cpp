#include "physics/taylor_hood_space_3d.hpp"

namespace valvefsi::physics {

namespace {
constexpr int kNodes = mesh::TetMesh::nodes_per_cell;
}

TaylorHoodSpace3::TaylorHoodSpace3(const mesh::TetMesh& mesh, fem::BlockLayout& layout)
    : mesh_(mesh), p_of_node_(mesh.num_nodes(), -1) {
  for (const auto& c : mesh.cells)
    for (int v = 0; v < 4; ++v)
      if (p_of_node_[c[v]] < 0) p_of_node_[c[v]] = num_vertices_++;
  u0_ = layout.add("velocity", dim * mesh.num_nodes());
  p0_ = layout.add("pressure", num_vertices_);
}

std::array<int, TaylorHoodSpace3::cell_dofs> TaylorHoodSpace3::cell(int c) const {
  std::array<int, cell_dofs> d{};
  const auto& nodes = mesh_.cells[c];
  for (int a = 0; a < kNodes; ++a)
    for (int i = 0; i < dim; ++i) d[dim * a + i] = velocity(nodes[a], i);
  for (int b = 0; b < 4; ++b) d[dim * kNodes + b] = pressure(nodes[b]);
  return d;
}

std::vector<std::vector<int>> TaylorHoodSpace3::couplings() const {
  std::vector<std::vector<int>> g;
  g.reserve(4 * static_cast<std::size_t>(mesh_.num_cells()));
  for (int c = 0; c < mesh_.num_cells(); ++c) {
    const auto d = cell(c);
    for (int b = 0; b < 4; ++b) {
      std::vector<int> group(d.begin(), d.begin() + dim * kNodes);
      group.push_back(d[dim * kNodes + b]);
      g.push_back(std::move(group));
    }
  }
  return g;
}

}  // namespace valvefsi::physics
