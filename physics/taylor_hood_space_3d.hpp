#pragma once
// Taylor–Hood P2/P1 on 10-node tetrahedra: three velocity components at every node
// (node-major: u_x, u_y, u_z), one pressure at every cell vertex. Local cell order (34):
// u at node a, component i -> 3a + i; p at vertex b -> 30 + b. TaylorHoodSpace, in 3D.

#include "fem/block_layout.hpp"
#include "mesh/tet_mesh.hpp"

#include <array>
#include <vector>

namespace valvefsi::physics {

class TaylorHoodSpace3 {
 public:
  static constexpr int dim = 3;
  static constexpr int cell_dofs = dim * mesh::TetMesh::nodes_per_cell + 4;

  // Appends the "velocity" and "pressure" blocks to `layout`.
  TaylorHoodSpace3(const mesh::TetMesh& mesh, fem::BlockLayout& layout);

  int velocity(int node, int component) const { return u0_ + dim * node + component; }
  int pressure(int node) const { return p_of_node_[node] < 0 ? -1 : p0_ + p_of_node_[node]; }
  bool is_vertex(int node) const { return p_of_node_[node] >= 0; }
  int num_vertices() const { return num_vertices_; }
  std::array<int, cell_dofs> cell(int c) const;
  // One group per cell vertex: the cell's velocities and that vertex's pressure (no p-p block).
  std::vector<std::vector<int>> couplings() const;
  const mesh::TetMesh& mesh() const { return mesh_; }

 private:
  const mesh::TetMesh& mesh_;
  int u0_, p0_, num_vertices_ = 0;
  std::vector<int> p_of_node_;
};

}  // namespace valvefsi::physics
