#pragma once
// The L2 (Galerkin) projection of P2 nodal fields from one mesh of a domain onto another
// (after a remesh): M_to u_to = M_mixed u_from, with M_mixed_ij = ∫ φ_i^to φ_j^from over
// the two meshes' intersection. Where a new cell and an old one are both straight-sided,
// the integral runs over their intersection polygon (a supermesh piece) with a rule exact
// for the product, so a field the new space holds is reproduced to round-off and ∫u is
// conserved; interpolation at the new nodes has neither property. A new cell on a curved
// boundary, or one the old straight-sided cells do not cover (a boundary the two
// discretisations draw differently), is integrated with its own rule and the old field
// located at each point.

#include "mesh/mesh.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace valvefsi::mesh {

// How a solution moves to a new mesh: evaluated at the new nodes, projected in L2, or
// projected in L2 and then onto the discretely divergence-free fields of the new mesh
// (physics/divergence_free_projection.hpp).
enum class TransferMethod { Interpolation, Projection, DivergenceFreeProjection };

struct GalerkinTransferStats {
  int cell_pairs = 0;     // intersection polygons integrated
  int located_cells = 0;  // new cells integrated by point location instead
  double located_area = 0;  // their area [m²]
};

class GalerkinTransfer {
 public:
  // Both meshes are read as they are now (place them at the pose of the level first).
  GalerkinTransfer(const Mesh& from, const Mesh& to);

  // Columns of nodal values on `from` (num_nodes(from) rows) projected onto `to`.
  Eigen::MatrixXd apply(const Eigen::MatrixXd& from_values) const;
  const GalerkinTransferStats& stats() const { return stats_; }
  // The consistent P2 mass matrix of `to` (∫ u_to = 1ᵀ M_to u_to).
  const Eigen::SparseMatrix<double>& mass() const { return mass_; }

 private:
  Eigen::SparseMatrix<double> mass_, mixed_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
  GalerkinTransferStats stats_;
};

// The consistent P2 mass matrix of a mesh (isoparametric, exact to the geometry's degree).
Eigen::SparseMatrix<double> p2_mass_matrix(const Mesh& m);

}  // namespace valvefsi::mesh
