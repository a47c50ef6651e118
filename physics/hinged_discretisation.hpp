#pragma once
// Everything that lives on one mesh of a hinged-body flow — the mesh, its Taylor–Hood
// space, the Navier–Stokes model, the mesh motion and the coupling of the body (or bodies:
// the two leaflets of a bileaflet valve) — as one object, so a remesh replaces it whole. The
// mesh is a function of the bodies' coordinates q alone: a remesh at q builds a new
// reference mesh at q (Gmsh, through `mesh_at`), and the node positions of earlier time
// levels on the new mesh are its motion to the earlier coordinates, which keeps the BDF mesh
// velocity consistent across the remesh. The double overloads are the one-body case.

#include "fem/dirichlet.hpp"
#include "physics/backflow_stabilisation.hpp"
#include "physics/boundary_pressure.hpp"
#include "physics/hinged_flow.hpp"
#include "physics/solution_transfer.hpp"

#include <functional>
#include <memory>

namespace valvefsi::physics {

struct HingedSetup {
  std::function<mesh::Mesh(const Eigen::VectorXd& q)> mesh_at;  // a fresh mesh with the bodies at q
  FluidProperties fluid;
  mesh::MeshMotionOptions motion;
  mesh::TransferMethod transfer = mesh::TransferMethod::Interpolation;  // of the velocity at a remesh
  std::vector<HingeParameters> bodies = {HingeParameters{}};  // reference_angle is set per mesh
  HingeParameters& hinge() { return bodies.at(0); }  // the one body of a one-body flow
  const HingeParameters& hinge() const { return bodies.at(0); }
  std::vector<std::string> no_slip_groups;         // fixed walls (body nodes excluded)
  // Open boundaries with a backflow-stabilised (directional do-nothing) condition, and β.
  std::vector<std::pair<std::string, double>> backflow_groups;
  // Open boundaries with a prescribed pressure p(t) [Pa] (physics/boundary_pressure.hpp).
  std::vector<std::pair<std::string, std::function<double(double)>>> pressure_groups;
};

class HingedDiscretisation {
 public:
  HingedDiscretisation(const HingedSetup& setup, const Eigen::VectorXd& q);
  // On a given mesh whose bodies are at q (a restart's saved mesh).
  HingedDiscretisation(const HingedSetup& setup, const Eigen::VectorXd& q, mesh::Mesh mesh);
  HingedDiscretisation(const HingedSetup& setup, double theta) : HingedDiscretisation(setup, one(theta)) {}
  HingedDiscretisation(const HingedSetup& setup, double theta, mesh::Mesh mesh)
      : HingedDiscretisation(setup, one(theta), std::move(mesh)) {}

  mesh::Mesh& mesh() { return *mesh_; }
  const TaylorHoodSpace& space() const { return *space_; }
  HingedFlow& hinged() { return *hinged_; }
  mesh::MeshMotion& motion() { return *motion_; }
  const mesh::MeshMotion& motion() const { return *motion_; }
  fem::BlockLayout& layout() { return layout_; }
  fem::CscMatrix& matrix() { return J_; }
  fem::DirichletConditions& walls() { return walls_; }
  int size() const { return layout_.total(); }
  // An estimate of the memory held [bytes], for a cache's budget: the matrix (values, rows and
  // the row index, 20 bytes an entry), the element-matrix positions (0.9 kB a cell) and, as
  // much again as the matrix, the mesh-motion factorization and the rest.
  std::size_t memory_bytes() const {
    return std::size_t(40) * std::size_t(J_.nonzeros()) + std::size_t(900) * std::size_t(mesh_->num_cells());
  }
  const Eigen::VectorXd& reference() const { return q_ref_; }
  double reference_angle() const { return q_ref_[0]; }

  // Node positions of this mesh moved to q (restores the mesh to q_current after).
  std::vector<Eigen::Vector2d> positions_at(const Eigen::VectorXd& q, const Eigen::VectorXd& q_current);
  std::vector<Eigen::Vector2d> positions_at(double theta, double theta_current) {
    return positions_at(one(theta), one(theta_current));
  }
  // The state x of another discretisation carried over: velocity by the setup's transfer
  // (interpolation or L2 projection), the coordinates copied,
  // pressure zero (the next solve recomputes it).
  Eigen::VectorXd transfer_from(HingedDiscretisation& old, const Eigen::VectorXd& x_old, const Eigen::VectorXd& q_old,
                                TransferReport* report = nullptr);
  Eigen::VectorXd transfer_from(HingedDiscretisation& old, const Eigen::VectorXd& x_old, double theta_old,
                                TransferReport* report = nullptr) {
    return transfer_from(old, x_old, one(theta_old), report);
  }
  // Min radius ratio of the mesh at q, 0 if a cell is inverted.
  double quality_at(const Eigen::VectorXd& q);
  double quality_at(double theta) { return quality_at(one(theta)); }
  // Sets the prescribed boundary pressures to their values at time t.
  void set_time(double t);

 private:
  static Eigen::VectorXd one(double theta) { return Eigen::VectorXd::Constant(1, theta); }
  const HingedSetup& setup_;
  Eigen::VectorXd q_ref_;
  std::unique_ptr<mesh::Mesh> mesh_;
  fem::BlockLayout layout_;
  std::unique_ptr<TaylorHoodSpace> space_;
  std::unique_ptr<NavierStokes> ns_;
  std::unique_ptr<mesh::MeshMotion> motion_;
  std::unique_ptr<HingedFlow> hinged_;
  std::vector<std::unique_ptr<BackflowStabilisation>> backflow_;
  std::vector<std::unique_ptr<BoundaryPressure>> pressure_;
  fem::DirichletConditions walls_;
  fem::CscMatrix J_;
};

}  // namespace valvefsi::physics
