#pragma once
// Rigid bodies on revolute hinges (or prismatic slides, see HingeParameters::prismatic),
// coupled monolithically to ALE Navier–Stokes: one body (a leaflet, a block), or several
// that move independently (the two leaflets of a bileaflet valve).
//
// Unknowns: the fluid (u, p) and one coordinate per body q_k (a hinge angle θ_k [rad,
// right-handed about +z] or a slide position [m]), the block "hinge" of size K. The mesh is
// not an unknown: its nodes follow the q_k through the linear extension d = E Σ_k g_k(q_k)
// of the bodies' rigid motions (mesh::MeshMotion, linear in its boundary data), and the mesh
// velocity is the BDF formula of the node positions, the same formula as the fluid's time
// derivative.
//
// The system is a sum of residual models and constraints, evaluated on the mesh configured
// to the iterate's q (configure(): the mesh moved and its velocity set, the state update):
//  - the fluid: NavierStokes on the moved mesh, and the boundary terms (add_fluid_term);
//  - each body's own equation, RigidHingeBody: I_k q̈_k (q̈ from the body's time integrator,
//    affine in q);
//  - the body surface slaved to the body (fem::SlavedRows): u_i = q̇_k ∂x_i/∂q_k at every node
//    of body k's boundary group, with ∂x_i/∂θ = e_z × (x_i − x_h) for a hinge and the axis
//    for a slide; the fluid's momentum residual R_i there is condensed into the body's row
//    with the weight ∂x_i/∂q_k, so the body equation is I_k q̈_k + Σ_i ∂x_i/∂q_k · R_i = 0:
//    −Σ is the hydrodynamic moment (force for a slide), the consistent (volume-form) reaction;
//  - the other boundaries' conditions (set_dirichlet), and in a partitioned step the body's
//    prescribed coordinate.
// Jacobian: the (u, p) columns are exact (a body row is the lever-weighted sum of the fluid's
// Jacobian rows at its slaved nodes); each q_k column — the shape derivative of the whole
// residual through the mesh motion and mesh velocity, plus the slaving and inertia terms — is
// a central difference of the assembled residual in q_k (fem::assemble_with_differenced_
// columns: two residual assemblies and two mesh-extension solves per body per Jacobian).

#include "fem/bdf.hpp"
#include "fem/dirichlet.hpp"
#include "fem/slaved_rows.hpp"
#include "mesh/mesh_motion.hpp"
#include "physics/body_time_integrator.hpp"
#include "physics/navier_stokes.hpp"
#include "physics/rigid_hinge_body.hpp"

#include <memory>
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
  // positions at every assembly. `motion` extends displacements of every body group.
  // Appends the "hinge" block (one unknown per body) to `layout`.
  HingedFlow(mesh::Mesh& mesh, const TaylorHoodSpace& space, NavierStokes& ns, mesh::MeshMotion& motion,
             fem::BlockLayout& layout, std::vector<HingeParameters> bodies);
  HingedFlow(mesh::Mesh& mesh, const TaylorHoodSpace& space, NavierStokes& ns, mesh::MeshMotion& motion,
             fem::BlockLayout& layout, HingeParameters p)
      : HingedFlow(mesh, space, ns, motion, layout, std::vector<HingeParameters>{std::move(p)}) {}

  int bodies() const { return static_cast<int>(p_.size()); }
  int angle_dof(int k = 0) const { return theta_ + k; }
  // The surface nodes of every body, sorted (of body k with body_nodes(k)).
  const std::vector<int>& body_nodes() const { return all_body_nodes_; }
  const std::vector<int>& body_nodes(int k) const { return body_nodes_[k]; }
  // The coordinates q_k in x.
  Eigen::VectorXd coordinates(const Eigen::VectorXd& x) const { return x.segment(theta_, bodies()); }
  // The system matrix with the fluid pattern, the body rows and the (dense) q columns.
  fem::CscMatrix make_matrix() const;

  // A further fluid term (e.g. an outlet's backflow stabilisation), assembled with the
  // Navier–Stokes residual wherever it is; not owned.
  void add_fluid_term(const fem::ResidualModel* term) { extra_.push_back(term); }
  // Conditions on the other boundaries (walls, inlet); must not include body nodes.
  void set_dirichlet(const fem::DirichletConditions* bc) { bc_ = bc; }
  // Prepares the step n → n+1: fluid time levels (for NavierStokes), each body's
  // integrator (already started for this step) and the node positions at n and n−1.
  void start_step(const TimeLevels& fluid, std::vector<const BodyTimeIntegrator*> bodies,
                  const std::vector<Eigen::Vector2d>* x_now, const std::vector<Eigen::Vector2d>* x_before);
  void start_step(const TimeLevels& fluid, const BodyTimeIntegrator* body, const std::vector<Eigen::Vector2d>* x_now,
                  const std::vector<Eigen::Vector2d>* x_before) {
    start_step(fluid, std::vector<const BodyTimeIntegrator*>(bodies(), body), x_now, x_before);
  }

  // The assembled residual and (optionally) Jacobian at x; configures the mesh to x's q first
  // (and to q ± h for the difference columns).
  void assemble(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J);
  // Moves the mesh to the coordinates q and sets the mesh velocity (used by assemble); the
  // node positions of start_step's levels must still exist.
  void move_mesh(const Eigen::VectorXd& q);
  // Moves the nodes only, between steps (no mesh velocity: the levels may be gone).
  void place_mesh(const Eigen::VectorXd& q);
  void move_mesh(double theta) { move_mesh(Eigen::VectorXd::Constant(1, theta)); }
  // The bodies' rigid displacements at q from the reference mesh, on the body nodes (the
  // data of the mesh-motion extension).
  Eigen::VectorXd body_displacement(const Eigen::VectorXd& q) const;
  Eigen::VectorXd body_displacement(double theta) const { return body_displacement(Eigen::VectorXd::Constant(1, theta)); }
  // The displacement of every node at q, E g(q). E is linear, and a rotation's data is
  // (cos Δ − 1) g_c + sin Δ g_s with g_c = X − c and g_s = e_z × (X − c) on the body's nodes
  // (a slide's: Δ·axis), so d(q) superposes two solutions per body (one per slide), made once
  // per mesh, in place of a pair of triangular solves at every placement of the mesh (about a
  // fifth of a TU/e run: every Newton iterate, the difference columns, the remesh checks).
  // The body's own nodes get g(q) exactly.
  Eigen::VectorXd mesh_displacement(const Eigen::VectorXd& q);
  // Hydrodynamic moment about body k's hinge [N m per metre] at x (moves the mesh to x's q);
  // for a prismatic body the fluid force along the axis [N/m].
  double fluid_moment(const Eigen::VectorXd& x, int k = 0);

  // Partitioned coupling (one body only): the body's motion (θ, θ̇) is given. The body row
  // becomes θ − θ_given = 0 and the θ column is not differenced, so a Newton solve with this
  // is a fluid solve on the mesh at θ_given, with the body surface moving at θ̇_given (or at
  // the mesh velocity, with surface_velocity_from_mesh) — the same fluid equations and the
  // same matrix pattern as the monolithic solve.
  void prescribe_motion(double theta, double thetadot);
  void release_motion() { prescribed_ = false; }

 private:
  // The state update of an iterate: the mesh at x's q with its velocity, and the surface
  // rows slaved at that configuration.
  void configure(const Eigen::VectorXd& x);
  // The models' sum, the slaved rows and the conditions, on the configured mesh.
  void evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const;
  // ∂x_i/∂q_k at a node of body k: e_z × (x_i − x_h) for a hinge, the axis for a slide.
  Eigen::Vector2d direction(int k, int node) const;

  mesh::Mesh& mesh_;
  const TaylorHoodSpace& space_;
  NavierStokes& ns_;
  mesh::MeshMotion& motion_;
  std::vector<Eigen::VectorXd> unit_motion_;  // E g_c, E g_s per hinge (E axis per slide), once made
  std::vector<HingeParameters> p_;
  int theta_;
  std::vector<std::vector<int>> body_nodes_;
  std::vector<int> all_body_nodes_;
  std::vector<Eigen::Vector2d> reference_;
  const fem::DirichletConditions* bc_ = nullptr;
  TimeLevels fluid_;
  std::vector<const BodyTimeIntegrator*> body_;
  const std::vector<Eigen::Vector2d>* x_now_ = nullptr;
  const std::vector<Eigen::Vector2d>* x_before_ = nullptr;
  Eigen::VectorXd w_;  // mesh velocity
  std::vector<const fem::ResidualModel*> extra_;
  std::vector<std::unique_ptr<RigidHingeBody>> body_models_;
  fem::SlavedRows slaved_;
  bool prescribed_ = false;
  double thetadot_given_ = 0;
  fem::DirichletConditions prescribed_rows_;  // θ = θ_given in a partitioned step
};

}  // namespace valvefsi::physics
