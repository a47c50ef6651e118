#pragma once
// The boundary facets of named mesh groups with their outward side, and the P2 facet
// quadrature data the boundary terms share (backflow stabilisation, prescribed pressure).

#include "mesh/mesh.hpp"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace valvefsi::physics {

struct BoundaryFacet {
  std::array<int, 3> nodes;  // v0, v1, mid (the facet's P2 nodes)
  int interior;              // a vertex of the adjacent cell off the facet: fixes the outward side
};

// Throws std::out_of_range naming a group the mesh does not have, std::runtime_error
// ("`what`: ...") for a facet that is no cell's edge.
std::vector<BoundaryFacet> boundary_facets(const mesh::Mesh& m, const std::vector<std::string>& groups,
                                           const std::string& what);

// At the edge parameter s ∈ [0, 1] of a facet on the current node positions: the P2 shape
// values in the facet's node order (v0, v1, mid), and the outward normal scaled by the
// length element, so that ∫ f ds = Σ_q w_q f(s_q) |n| and ∫ f n̂ ds = Σ_q w_q f(s_q) n.
struct FacetPoint {
  Eigen::Vector3d N;
  Eigen::Vector2d n;
};
FacetPoint facet_point(const mesh::Mesh& m, const BoundaryFacet& f, double s);

}  // namespace valvefsi::physics
