#pragma once
// The mesh every other layer works on: isoparametric quadratic simplices.
//
// 2D: 6-node triangles in Gmsh order (vertices 0,1,2, then the mid-edge nodes of the edges
// 0-1, 1-2, 2-0) and 3-node boundary edges (vertices 0,1, then the mid node). On a curved
// boundary the mid nodes lie on the curve, so the geometry is second order. The same
// layout carries over to 10-node tetrahedra / 6-node boundary triangles in 3D.
//
// Units: metres. Boundary edges carry the Gmsh physical group they belong to; the case
// file refers to boundaries by the group name.

#include <Eigen/Core>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace valvefsi::mesh {

struct Mesh {
  static constexpr int dim = 2;
  static constexpr int nodes_per_cell = 6;
  static constexpr int nodes_per_facet = 3;

  std::vector<Eigen::Vector2d> nodes;                   // all P2 nodes [m]
  std::vector<std::array<int, nodes_per_cell>> cells;   // counter-clockwise vertices
  std::vector<std::array<int, nodes_per_facet>> facets; // boundary edges
  std::vector<int> facet_group;                         // physical tag per facet
  std::map<std::string, int> group_tags;                // physical name -> tag

  int num_nodes() const { return static_cast<int>(nodes.size()); }
  int num_cells() const { return static_cast<int>(cells.size()); }

  // Tag of a named boundary; throws std::out_of_range naming the group if absent.
  int tag(const std::string& name) const;
  // Nodes (vertex and mid) on the facets of one physical group, sorted, unique.
  std::vector<int> nodes_on(int tag) const;
};

// Straight-sided cells (a case's mesh.order = 1): the quadratic elements kept (P2 velocity needs
// the mid nodes), every mid-edge node at its edge's middle.
void straighten(Mesh& m);

}  // namespace valvefsi::mesh
