#pragma once
// Degrees of freedom of the Taylor–Hood P2/P1 pair on a quadratic mesh: two velocity
// components at every node (node-major: u_x, u_y), one pressure at every cell vertex.
// Local cell order (15 in 2D): u at node a, component i -> 2a+i; p at vertex b -> 12+b.

#include "fem/block_layout.hpp"
#include "mesh/mesh.hpp"

#include <array>
#include <vector>

namespace valvefsi::physics {

class TaylorHoodSpace {
 public:
  static constexpr int dim = 2;
  static constexpr int cell_dofs = 2 * mesh::Mesh::nodes_per_cell + 3;

  // Appends the "velocity" and "pressure" blocks to `layout`.
  TaylorHoodSpace(const mesh::Mesh& mesh, fem::BlockLayout& layout);

  int velocity(int node, int component) const { return u0_ + dim * node + component; }
  // Pressure unknown of a vertex node (-1 for a mid node).
  int pressure(int node) const { return p_of_node_[node] < 0 ? -1 : p0_ + p_of_node_[node]; }
  bool is_vertex(int node) const { return p_of_node_[node] >= 0; }
  int num_vertices() const { return num_vertices_; }
  std::array<int, cell_dofs> cell(int c) const;
  // One coupling group per cell, for the sparsity pattern.
  std::vector<std::vector<int>> couplings() const;
  const mesh::Mesh& mesh() const { return mesh_; }

 private:
  const mesh::Mesh& mesh_;
  int u0_, p0_, num_vertices_ = 0;
  std::vector<int> p_of_node_;
};

}  // namespace valvefsi::physics
