#pragma once
// Everything that lives on one mesh of a hinged-body flow — the mesh, its Taylor–Hood
// space, the Navier–Stokes model, the mesh motion and the hinge coupling — as one object,
// so a remesh replaces it whole. The mesh is a function of the hinge angle alone: a
// remesh at θ builds a new reference mesh at θ (Gmsh, through `mesh_at`), and the node
// positions of earlier time levels on the new mesh are its motion to the earlier angles,
// which keeps the BDF mesh velocity consistent across the remesh.

#include "fem/dirichlet.hpp"
#include "physics/backflow_stabilisation.hpp"
#include "physics/hinged_flow.hpp"
#include "physics/solution_transfer.hpp"

#include <functional>
#include <memory>

namespace valvefsi::physics {

struct HingedSetup {
  std::function<mesh::Mesh(double theta)> mesh_at;  // a fresh mesh with the body at θ
  FluidProperties fluid;
  mesh::MeshMotionOptions motion;
  HingeParameters hinge;                           // reference_angle is set per mesh
  std::vector<std::string> no_slip_groups;         // fixed walls (body nodes excluded)
  // Open boundaries with a backflow-stabilised (directional do-nothing) condition, and β.
  std::vector<std::pair<std::string, double>> backflow_groups;
};

class HingedDiscretisation {
 public:
  HingedDiscretisation(const HingedSetup& setup, double theta);
  // On a given mesh whose body is at θ (a restart's saved mesh).
  HingedDiscretisation(const HingedSetup& setup, double theta, mesh::Mesh mesh);

  mesh::Mesh& mesh() { return *mesh_; }
  const TaylorHoodSpace& space() const { return *space_; }
  HingedFlow& hinged() { return *hinged_; }
  mesh::MeshMotion& motion() { return *motion_; }
  fem::BlockLayout& layout() { return layout_; }
  fem::CscMatrix& matrix() { return J_; }
  fem::DirichletConditions& walls() { return walls_; }
  int size() const { return layout_.total(); }
  double reference_angle() const { return theta_ref_; }

  // Node positions of this mesh moved to angle θ (restores the mesh to θ_current after).
  std::vector<Eigen::Vector2d> positions_at(double theta, double theta_current);
  // The state x of another discretisation carried over: velocity by P2 interpolation, θ
  // copied, pressure zero (the next solve recomputes it).
  Eigen::VectorXd transfer_from(HingedDiscretisation& old, const Eigen::VectorXd& x_old, double theta_old,
                                TransferReport* report = nullptr);
  // Min radius ratio of the mesh at θ, 0 if a cell is inverted.
  double quality_at(double theta);

 private:
  const HingedSetup& setup_;
  double theta_ref_;
  std::unique_ptr<mesh::Mesh> mesh_;
  fem::BlockLayout layout_;
  std::unique_ptr<TaylorHoodSpace> space_;
  std::unique_ptr<NavierStokes> ns_;
  std::unique_ptr<mesh::MeshMotion> motion_;
  std::unique_ptr<HingedFlow> hinged_;
  std::vector<std::unique_ptr<BackflowStabilisation>> backflow_;
  fem::DirichletConditions walls_;
  fem::CscMatrix J_;
};

}  // namespace valvefsi::physics
