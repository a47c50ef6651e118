#pragma once
// The 3D mesh: isoparametric 10-node tetrahedra in Gmsh order (vertices 0-3, then the mid-edge
// nodes of the edges 0-1, 1-2, 2-0, 0-3, 2-3, 1-3: fem/lagrange_tetrahedron.hpp), positively
// oriented, and 6-node boundary triangles (vertices 0-2, then the mids of 0-1, 1-2, 2-0), each
// with the Gmsh physical group it belongs to. The 2D Mesh's layout, one dimension up.
// Units: metres.

#include <Eigen/Core>

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace valvefsi::mesh {

struct TetMesh {
  static constexpr int dim = 3;
  static constexpr int nodes_per_cell = 10;
  static constexpr int nodes_per_facet = 6;

  std::vector<Eigen::Vector3d> nodes;
  std::vector<std::array<int, nodes_per_cell>> cells;
  std::vector<std::array<int, nodes_per_facet>> facets;
  std::vector<int> facet_group;
  std::map<std::string, int> group_tags;

  int num_nodes() const { return static_cast<int>(nodes.size()); }
  int num_cells() const { return static_cast<int>(cells.size()); }
  // Tag of a named boundary; throws std::out_of_range naming the group if absent.
  int tag(const std::string& name) const;
  // Nodes on the facets of one physical group, sorted, unique.
  std::vector<int> nodes_on(int tag) const;
};

// A point of the mesh: its cell and its reference coordinates there (mesh::CellPoint in 3D).
struct TetPoint {
  int cell = -1;
  Eigen::Vector3d xi;
};
// The first cell (in cell order) holding x, with x's reference point found by Newton on the
// isoparametric map; nullopt if none does. A linear search: for the few probes of a run,
// located once.
std::optional<TetPoint> locate(const TetMesh& m, const Eigen::Vector3d& x);

// Throws std::runtime_error "WHAT: cell C is inverted ..." (naming the cell and its first
// vertex) if a cell's isoparametric map has det J <= 0 at one of its ten nodes or its centroid:
// a cell tangled by its curved edges, or whose vertices are ordered against the orientation
// every kernel assumes.
void check_tet_cells(const TetMesh& m, const std::string& what);

// Straight-sided cells (a case's mesh.order = 1): every mid-edge node at its edge's middle.
void straighten(TetMesh& m);

// The box [lo, hi] cut into n[0] x n[1] x n[2] cubes of six tetrahedra each (Kuhn's
// subdivision along the main diagonal: conforming, and halving the cubes halves h exactly, for
// convergence studies); straight-sided P2 cells. Its six faces are the groups "x0", "x1", "y0",
// "y1", "z0", "z1".
TetMesh box_tet_mesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const std::array<int, 3>& n);

}  // namespace valvefsi::mesh
