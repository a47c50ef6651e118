#pragma once
// A flexible leaflet (BeamSegmentLeaflet, N segment angles) coupled monolithically to ALE
// Navier–Stokes: the fluid (u, p) and the beam angles θ_1..θ_N in one Newton system.
//
// Interface. The leaflet is the meshed thin body of the given thickness (not a zero-thickness
// double-sided interface): its two faces, tip and root are the mesh boundary group
// `body_group`, so the fluid on both faces is an ordinary no-slip boundary and the mesh
// needs no duplicated nodes. Each boundary node X is attached, at the reference angles θ_ref
// the mesh was made at, to the segment i whose centre line is nearest, with coordinates
// (s, n) along and normal to it: x(θ) = joint_i(θ) + s d(θ_i) + n d'(θ_i) (see
// BeamSegmentLeaflet::point). So the surface moves with the segments; the mesh follows by
// the elastic extension of x(θ) − X.
//
// The system is a sum of residual models and constraints, on the mesh configured to the
// iterate's angles (configure(): the mesh moved and its velocity set, the state update):
//  - the fluid: NavierStokes on the moved mesh, and the boundary terms (add_fluid_term);
//  - the leaflet surface slaved to the beam (fem::SlavedRows): u_k = Σ_j ∂x_k/∂θ_j θ̇_j (the
//    beam's BDF rates), or the mesh velocity with surface_velocity_from_mesh; the fluid's
//    momentum residual R_k there is condensed into the beam's rows with the weights
//    ∂x_k/∂θ_j, so beam row j reads r_j(θ) + Σ_k ∂x_k/∂θ_j · R_k = 0, −R_k the fluid's
//    consistent force at node k (pressure and viscous) as the virtual work along δθ_j;
//  - the other boundaries' conditions (set_dirichlet);
//  - the beam's own residual r_j (BeamSegmentLeaflet: springs, inertia, loads).
// Jacobian: exact in the (u, p) columns and in the beam's own terms; the θ columns of the
// fluid-dependent terms (shape derivative through the mesh motion and mesh velocity, the
// slaving, the fluid force's levers) by central differences of the residual, one column per
// angle (fem::assemble_with_differenced_columns: 2N assemblies and mesh-extension solves per
// Jacobian), the beam's terms added after, exactly.

#include "fem/bdf.hpp"
#include "fem/dirichlet.hpp"
#include "fem/slaved_rows.hpp"
#include "mesh/mesh_motion.hpp"
#include "physics/beam_segment_leaflet.hpp"
#include "physics/navier_stokes.hpp"

#include <string>
#include <vector>

namespace valvefsi::physics {

struct FlexibleLeafletParameters {
  std::string body_group = "leaflet";
  double angle_step = 1e-7;              // central-difference step of the θ columns [rad]
  bool surface_velocity_from_mesh = false;
};

class FlexibleLeafletFlow {
 public:
  // `mesh` is the mesh `space` was built on (its nodes are overwritten with the moved
  // positions); `beam` has already added its block to the layout; `reference_angles` are the
  // angles the mesh was made at.
  FlexibleLeafletFlow(mesh::Mesh& mesh, const TaylorHoodSpace& space, NavierStokes& ns, mesh::MeshMotion& motion,
                      BeamSegmentLeaflet& beam, const Eigen::VectorXd& reference_angles, FlexibleLeafletParameters p);

  const std::vector<int>& body_nodes() const { return body_nodes_; }
  fem::CscMatrix make_matrix(int size) const;
  void set_dirichlet(const fem::DirichletConditions* bc) { bc_ = bc; }
  // A further fluid term (an outlet's backflow stabilisation), assembled with Navier–Stokes.
  void add_fluid_term(const fem::ResidualModel* term) { extra_.push_back(term); }
  // The surface nodes' displacement from the reference mesh at θ (the mesh motion's data).
  Eigen::VectorXd body_displacement(const Eigen::VectorXd& theta) const;
  // The step n → n+1: fluid time levels, the beam already started (BeamSegmentLeaflet::
  // start_step), and the node positions at n and n−1 (for the mesh velocity).
  void start_step(const TimeLevels& fluid, const std::vector<Eigen::Vector2d>* x_now,
                  const std::vector<Eigen::Vector2d>* x_before);
  void assemble(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J);
  // Moves the mesh to the angles θ and sets the mesh velocity.
  void move_mesh(const Eigen::VectorXd& theta);
  // Moves the nodes only, between steps (no mesh velocity: start_step's levels may be gone).
  void place_mesh(const Eigen::VectorXd& theta);
  // Positions of the body nodes at the angles θ.
  Eigen::Vector2d surface_point(int k, const Eigen::VectorXd& theta) const;

 private:
  struct Attachment {
    int segment;
    double s, n;
  };
  // The state update of an iterate: the mesh at x's angles with its velocity, and the
  // surface rows slaved at that configuration.
  void configure(const Eigen::VectorXd& x);
  // Residual without the beam's own terms (so its exact Jacobian is not differenced), on the
  // configured mesh.
  void coupled_terms(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const;

  mesh::Mesh& mesh_;
  const TaylorHoodSpace& space_;
  NavierStokes& ns_;
  mesh::MeshMotion& motion_;
  BeamSegmentLeaflet& beam_;
  FlexibleLeafletParameters p_;
  std::vector<int> body_nodes_;
  std::vector<Attachment> attach_;
  std::vector<Eigen::Vector2d> reference_;
  const fem::DirichletConditions* bc_ = nullptr;
  TimeLevels fluid_;
  const std::vector<Eigen::Vector2d>* x_now_ = nullptr;
  const std::vector<Eigen::Vector2d>* x_before_ = nullptr;
  Eigen::VectorXd w_;
  std::vector<const fem::ResidualModel*> extra_;
  fem::SlavedRows slaved_;
};

}  // namespace valvefsi::physics
