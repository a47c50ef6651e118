#pragma once
// One rigid body on a revolute hinge (or a prismatic slide, see HingeParameters::prismatic),
// coupled monolithically to ALE Navier–Stokes.
//
// Unknowns: the fluid (u, p) and the hinge angle θ [rad, right-handed about +z]. The mesh
// is not an unknown: its nodes follow θ through the linear extension d = E g(θ) of the
// body's rigid rotation about the hinge (mesh::MeshMotion), and the mesh velocity is the
// BDF formula of the node positions, the same formula as the fluid's time derivative.
//
// Equations:
//  - fluid momentum and continuity at every free node (NavierStokes, on the moved mesh);
//  - body surface: u_i = θ̇ e_z × (x_i − x_h) at every node of the body's boundary group
//    (these rows replace the fluid momentum rows there: the velocity is slaved);
//  - body: I θ̈ − M = 0, with the hydrodynamic moment M = Σ_i (x_i − x_h) × F_i and
//    F_i = −R_i the fluid's unreduced momentum residual at the slaved nodes — the
//    consistent (volume-form) reaction, no stress recovery. θ̇, θ̈ come from the body's
//    time integrator (affine in θ).
// Jacobian: the (u, p) columns are exact (the body row is the lever-weighted sum of the
// fluid's Jacobian rows at the slaved nodes); the θ column — the shape derivative of the
// whole residual through the mesh motion and mesh velocity, plus the slaving and inertia
// terms — is a central difference of the assembled residual in θ (one column, two residual
// assemblies and two mesh-extension solves per Newton iteration).

#include "fem/bdf.hpp"
#include "fem/dirichlet.hpp"
#include "mesh/mesh_motion.hpp"
#include "physics/body_time_integrator.hpp"
#include "physics/navier_stokes.hpp"

#include <string>
#include <vector>

namespace valvefsi::physics {

struct HingeParameters {
  Eigen::Vector2d hinge = Eigen::Vector2d::Zero();  // x_h [m]
  double inertia = 0;          // about the hinge [kg m² per metre of depth]
  double reference_angle = 0;  // θ at which the mesh is the reference mesh [rad]
  std::string body_group;      // boundary group of the body's surface
  double angle_step = 1e-6;    // central-difference step of the θ column [rad]
  // The fluid on the body surface takes the mesh velocity (the BDF formula of the node
  // positions: (xⁿ⁺¹ − xⁿ)/Δt for backward Euler) instead of θ̇ e_z × (x − x_h). This is the
  // thesis's coupling (eq. VII.9), needed with the (α, β, γ) body integrators, whose θ̇ is
  // not the fluid's difference quotient; with BDF for both the two agree to O(Δθ²).
  bool surface_velocity_from_mesh = false;
  // A prismatic joint instead (a block sliding along the unit `axis`): the coordinate is the
  // slide position s [m] (reference_angle is then the s the mesh was made at), the body
  // equation m s̈ − F·axis = 0 with the fluid force F, and `inertia` is the mass [kg/m].
  bool prismatic = false;
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();
};

class HingedFlow {
 public:
  // `mesh` is the mesh `space` was built on; its nodes are overwritten with the moved
  // positions at every assembly. `motion` extends displacements of `body_group`.
  // Appends the "hinge" block (one unknown) to `layout`.
  HingedFlow(mesh::Mesh& mesh, const TaylorHoodSpace& space, NavierStokes& ns, mesh::MeshMotion& motion,
             fem::BlockLayout& layout, HingeParameters p);

  int angle_dof() const { return theta_; }
  const std::vector<int>& body_nodes() const { return body_nodes_; }
  // The system matrix with the fluid pattern, the body row and the (dense) θ column.
  fem::CscMatrix make_matrix() const;

  // A further fluid term (e.g. an outlet's backflow stabilisation), assembled with the
  // Navier–Stokes residual wherever it is; not owned.
  void add_fluid_term(const fem::ResidualModel* term) { extra_.push_back(term); }
  // Conditions on the other boundaries (walls, inlet); must not include body nodes.
  void set_dirichlet(const fem::DirichletConditions* bc) { bc_ = bc; }
  // Prepares the step n → n+1: fluid time levels (for NavierStokes), the body's
  // integrator (already started for this step) and the node positions at n and n−1.
  void start_step(const TimeLevels& fluid, const BodyTimeIntegrator* body, const std::vector<Eigen::Vector2d>* x_now,
                  const std::vector<Eigen::Vector2d>* x_before);

  // The assembled residual and (optionally) Jacobian at x; moves the mesh to θ = x[angle].
  void assemble(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J);
  // Moves the mesh to the angle θ and sets the mesh velocity (used by assemble).
  void move_mesh(double theta);
  // The body's rigid displacement at θ from the reference mesh, on the body nodes (the data
  // of the mesh-motion extension).
  Eigen::VectorXd body_displacement(double theta) const;
  // Hydrodynamic moment about the hinge [N m per metre] at x (moves the mesh to x's θ); for a
  // prismatic body the fluid force along the axis [N/m].
  double fluid_moment(const Eigen::VectorXd& x);

  // Partitioned coupling: the body's motion (θ, θ̇) is given. The body row becomes
  // θ − θ_given = 0 and the θ column is not differenced, so a Newton solve with this is a
  // fluid solve on the mesh at θ_given, with the body surface moving at θ̇_given (or at the
  // mesh velocity, with surface_velocity_from_mesh) — the same fluid equations and the same
  // matrix pattern as the monolithic solve.
  void prescribe_motion(double theta, double thetadot);
  void release_motion() { prescribed_ = false; }

 private:
  void residual_only(const Eigen::VectorXd& x, Eigen::VectorXd& F);
  void assemble_at_current_mesh(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J);
  // ∂x_i/∂q at a body node: e_z × (x_i − x_h) for a hinge, the axis for a slide.
  Eigen::Vector2d direction(int node) const;

  mesh::Mesh& mesh_;
  const TaylorHoodSpace& space_;
  NavierStokes& ns_;
  mesh::MeshMotion& motion_;
  HingeParameters p_;
  int theta_;
  std::vector<int> body_nodes_;
  std::vector<Eigen::Vector2d> reference_;
  const fem::DirichletConditions* bc_ = nullptr;
  TimeLevels fluid_;
  const BodyTimeIntegrator* body_ = nullptr;
  const std::vector<Eigen::Vector2d>* x_now_ = nullptr;
  const std::vector<Eigen::Vector2d>* x_before_ = nullptr;
  Eigen::VectorXd w_;  // mesh velocity
  std::vector<const fem::ResidualModel*> extra_;
  bool prescribed_ = false;
  double theta_given_ = 0, thetadot_given_ = 0;
};

}  // namespace valvefsi::physics
