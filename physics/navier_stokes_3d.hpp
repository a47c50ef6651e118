#pragma once
// Incompressible Navier–Stokes, Taylor–Hood P2/P1 on isoparametric 10-node tetrahedra: the
// weak form of NavierStokes (physics/navier_stokes.hpp), in 3D, on a fixed mesh:
//   R_u(v) = ∫ ρ (∂t u + (∇u)(u − w)) · v + μ ∇u : ∇v − p ∇·v − f · v  dΩ
//   R_p(q) = − ∫ q ∇·u dΩ
// with ∂t u the BDF formula of the nodal values, or absent when steady, w the mesh velocity (0 on
// a fixed mesh); the boundary term
// dropped (the do-nothing outflow wherever no Dirichlet row replaces the momentum equation),
// so the unreduced momentum residual at a boundary node is the consistent reaction: the force
// of the fluid on a boundary Γ is F = −Σ_{i∈Γ} R_u,i. Exact Jacobian.
//
// 3D has the ALE terms but no mesh motion of its own yet, and no SUPG; the 2D and 3D kernels
// should become one template on the cell. Threads as in 2D (fem/cell_partition).

#include "fem/cell_matrix_positions.hpp"
#include "fem/cell_partition.hpp"
#include "fem/residual_model.hpp"
#include "physics/navier_stokes.hpp"
#include "physics/taylor_hood_space_3d.hpp"

#include <Eigen/Core>

#include <functional>

namespace valvefsi::physics {

using BodyForce3 = std::function<Eigen::Vector3d(const Eigen::Vector3d& x, double t)>;

class NavierStokes3 final : public fem::ResidualModel {
 public:
  // Degree 4 integrates the P2 mass and convection terms of straight cells exactly up to
  // degree 4 (the convective term is degree 5: one order below it, as in 2D's default of 5 on
  // triangles, which costs 7 points there and 64 here).
  NavierStokes3(const TaylorHoodSpace3& space, FluidProperties fluid, int quadrature_degree = 4);

  void set_time_levels(const TimeLevels& levels) { levels_ = levels; }
  void set_body_force(BodyForce3 f) { force_ = std::move(f); }
  void set_convection(bool on) { convection_ = on; }
  // The ALE form on a moving mesh: the convective velocity is u − w, with w the mesh velocity
  // [m/s] at the nodes (node-major, w[3i + k]); nullptr: a fixed mesh. The caller keeps it.
  void set_mesh_velocity(const Eigen::VectorXd* w) { mesh_velocity_ = w; }
  // Only the cells [begin, end) are assembled (a rank's share, fem/mpi_ranks.hpp); all by default.
  void set_cells(int begin, int end) { cells_begin_ = begin, cells_end_ = end; }

  void add_couplings(std::vector<std::vector<int>>& groups) const override;
  void add(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const override;

 private:
  struct CellWork;
  void gather(int c, const Eigen::VectorXd& x, CellWork& w) const;
  void integrate(CellWork& w, bool jacobian) const;

  const TaylorHoodSpace3& space_;
  FluidProperties fluid_;
  int degree_;
  TimeLevels levels_;
  BodyForce3 force_;
  bool convection_ = true;
  int cells_begin_ = 0, cells_end_ = -1;
  const Eigen::VectorXd* mesh_velocity_ = nullptr;
  mutable fem::CellMatrixPositions positions_;
  fem::CellPartitionCache<mesh::TetMesh::nodes_per_cell, 3> partition_;
};

}  // namespace valvefsi::physics
