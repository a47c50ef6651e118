#include "physics/taylor_hood_space.hpp"

namespace valvefsi::physics {

TaylorHoodSpace::TaylorHoodSpace(const mesh::Mesh& mesh, fem::BlockLayout& layout)
    : mesh_(mesh), p_of_node_(mesh.num_nodes(), -1) {
  for (const auto& c : mesh.cells)
    for (int v = 0; v < 3; ++v)
      if (p_of_node_[c[v]] < 0) p_of_node_[c[v]] = num_vertices_++;
  u0_ = layout.add("velocity", dim * mesh.num_nodes());
  p0_ = layout.add("pressure", num_vertices_);
}

std::array<int, TaylorHoodSpace::cell_dofs> TaylorHoodSpace::cell(int c) const {
  std::array<int, cell_dofs> d{};
  const auto& nodes = mesh_.cells[c];
  for (int a = 0; a < mesh::Mesh::nodes_per_cell; ++a)
    for (int i = 0; i < dim; ++i) d[dim * a + i] = velocity(nodes[a], i);
  for (int b = 0; b < 3; ++b) d[2 * mesh::Mesh::nodes_per_cell + b] = pressure(nodes[b]);
  return d;
}

std::vector<std::vector<int>> TaylorHoodSpace::couplings() const {
  // Velocity couples to velocity and to each pressure of the cell, but pressures do not
  // couple to each other (no pressure-pressure term): one group per cell vertex, made of
  // the cell's velocity unknowns and that vertex's pressure, keeps the zero p-p block out
  // of the pattern, which UMFPACK would otherwise factor as fill.
  std::vector<std::vector<int>> g;
  g.reserve(3 * mesh_.num_cells());
  for (int c = 0; c < mesh_.num_cells(); ++c) {
    const auto d = cell(c);
    for (int b = 0; b < 3; ++b) {
      std::vector<int> group(d.begin(), d.begin() + 2 * mesh::Mesh::nodes_per_cell);
      group.push_back(d[2 * mesh::Mesh::nodes_per_cell + b]);
      g.push_back(std::move(group));
    }
  }
  return g;
}

}  // namespace valvefsi::physics
