#pragma once
// Incompressible Navier–Stokes, Taylor–Hood P2/P1, in ALE form on an isoparametric mesh
// that may move (a fixed mesh is the case w = 0).
//
// Weak form (u, p) with test functions (v, q), on the current domain Ω(t):
//   R_u(v) = ∫ ρ (∂t u|_χ + (∇u)(u − w)) · v + μ ∇u : ∇v − p ∇·v − f · v  dΩ
//   R_p(q) = − ∫ q ∇·u dΩ
// w is the mesh velocity and ∂t u|_χ the time derivative following the mesh nodes: the
// BDF formula (a0 u^{n+1} + a1 u^n + a2 u^{n-1}) / Δt applied to nodal values, or absent
// when steady. This non-conservative form on the current configuration satisfies the
// discrete geometric conservation law: a uniform flow has ∇u = 0 and constant nodal
// values, so its residual vanishes on any mesh motion.
// The boundary term of integration by parts is dropped: that is the do-nothing outlet
// μ ∂u/∂n − p n = 0 wherever no Dirichlet condition replaces the momentum equation.
// The Jacobian is exact (Newton on the convective term).
//
// Streamline-upwind/Petrov–Galerkin (FluidProperties::streamline_stabilisation), for jets
// the mesh does not resolve (the leak of a closed valve: 4 m/s through a 0.1 mm gap into
// millimetre cells, a cell Reynolds number of ~10³, where Galerkin convection oscillates
// and Newton diverges unless Δt is cut to ~0.1 ms). Added to R_u:
//   Σ_cells ∫ τ (β · ∇v) · r  dΩ,   r = ρ (∂t u + (∇u)(u − w)) + ∇p − μ Δu − f,
// the strong momentum residual (Δu of the P2 field on the curved cell included), so it
// vanishes on the exact solution: the method stays consistent and keeps the orders.
// Taylor–Hood is inf–sup stable, so no pressure term (PSPG) is added. The streamline
// velocity β = uⁿ − w and τ = ((2/Δt)² + (2|β|/h)² + 9 (4ν/h²)²)^(−1/2) are taken from the
// previous time level, so within a step the weight is fixed and the Jacobian stays exact;
// h is half the side of the equilateral triangle of the cell's area (half, for quadratic
// elements).
// The unreduced momentum residual at a boundary node is the consistent (volume-form)
// reaction: the force of the fluid on a boundary Γ is F = −Σ_{i∈Γ} R_u,i.

#include "fem/bdf.hpp"
#include "fem/cell_matrix_positions.hpp"
#include "fem/cell_partition.hpp"
#include "fem/residual_model.hpp"
#include "physics/taylor_hood_space.hpp"

#include <Eigen/Core>

#include <functional>

namespace valvefsi::physics {

struct FluidProperties {
  double density = 1.0;     // kg/m^3
  double viscosity = 1e-3;  // dynamic [Pa s]
  // SUPG on the momentum equation (see NavierStokes), transient solves only. Off by default:
  // the verification and validation cases are resolved without it.
  bool streamline_stabilisation = false;
};

// The time levels the BDF formula needs; ignored when steady.
struct TimeLevels {
  bool steady = true;
  double dt = 0;
  double time = 0;                 // t^{n+1}, passed to the body force
  fem::BdfCoefficients bdf;
  const Eigen::VectorXd* previous = nullptr;        // x^n
  const Eigen::VectorXd* before_previous = nullptr; // x^{n-1} (BDF2)
};

// The mesh velocity of a moving mesh [m/s], node-major (w[2i], w[2i+1]): the BDF formula of
// the node positions x (now, at n+1), x_now (n) and x_before (n−1), the same formula as the
// fluid's time derivative (what keeps the geometric conservation law). Zero when steady or
// without earlier positions.
void bdf_mesh_velocity(const TimeLevels& tl, const std::vector<Eigen::Vector2d>& x,
                       const std::vector<Eigen::Vector2d>* x_now, const std::vector<Eigen::Vector2d>* x_before,
                       Eigen::VectorXd& w);

// Body force per unit volume [N/m^3] as a function of position and time (used for
// manufactured solutions; zero in the physical cases).
using BodyForce = std::function<Eigen::Vector2d(const Eigen::Vector2d& x, double t)>;

class NavierStokes final : public fem::ResidualModel {
 public:
  NavierStokes(const TaylorHoodSpace& space, FluidProperties fluid, int quadrature_degree = 5);

  void set_time_levels(const TimeLevels& levels) { levels_ = levels; }
  // Mesh velocity at the nodes [m/s], laid out like the velocity block (2 per node,
  // node-major, from offset 0); nullptr for a fixed mesh. The node positions are those of
  // the mesh the space was built on, read at every assembly.
  void set_mesh_velocity(const Eigen::VectorXd* w) { mesh_velocity_ = w; }
  void set_body_force(BodyForce f) { force_ = std::move(f); }
  // Stokes flow: drops the convective term (for verification).
  void set_convection(bool on) { convection_ = on; }

  void add_couplings(std::vector<std::vector<int>>& groups) const override;
  // On fem::thread_count() threads (fem/cell_partition): the same sums to the last bit as on
  // one thread.
  void add(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const override;

 private:
  struct CellWork;
  struct PointValues;
  bool supg() const;
  // Cell c's nodes, unknowns and history into w, its map evaluated (throws fem::SolveFailure
  // for an inverted cell).
  void gather(int c, const Eigen::VectorXd& x, CellWork& w) const;
  // w.Fe (and w.Ke): the element kernel, apart from the global loop.
  void integrate(CellWork& w, bool jacobian) const;
  PointValues point_residual(CellWork& w, int q) const;
  void point_jacobian(CellWork& w, int q, const PointValues& pv) const;

  const TaylorHoodSpace& space_;
  FluidProperties fluid_;
  int degree_;
  TimeLevels levels_;
  BodyForce force_;
  bool convection_ = true;
  const Eigen::VectorXd* mesh_velocity_ = nullptr;
  fem::CellPartitionCache<mesh::Mesh::nodes_per_cell> partition_;
  mutable fem::CellMatrixPositions positions_;  // of the last Jacobian's pattern
};

}  // namespace valvefsi::physics
