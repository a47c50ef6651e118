#pragma once
// The boundary facets (6-node triangles) of named groups of a tetrahedral mesh, each turned so
// that its normal points out of the fluid, and their P2 surface quadrature: the 3D counterpart
// of physics/boundary_facets.hpp, for the boundary terms on tetrahedra.

#include "mesh/tet_mesh.hpp"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace valvefsi::physics {

struct BoundaryFacet3 {
  std::array<int, 6> nodes;  // v0, v1, v2, then the mids of 0-1, 1-2, 2-0: (x1 − x0) × (x2 − x0) points out
};

// Throws std::out_of_range naming a group the mesh does not have, std::runtime_error
// ("`what`: ...") for a facet that is no cell's face.
std::vector<BoundaryFacet3> boundary_facets_3d(const mesh::TetMesh& m, const std::vector<std::string>& groups,
                                               const std::string& what);

// At the reference point (ξ, η) of a facet: the P2 shape values in the facet's node order and
// the outward normal scaled by the area element, ∂x/∂ξ × ∂x/∂η, so that
// ∫ f n̂ dA = Σ_q w_q f(ξ_q) n(ξ_q) with the reference triangle's weights.
struct FacetPoint3 {
  Eigen::Matrix<double, 6, 1> N;
  Eigen::Vector3d n;
};
FacetPoint3 facet_point(const mesh::TetMesh& m, const BoundaryFacet3& f, const Eigen::Vector2d& xi);

}  // namespace valvefsi::physics
