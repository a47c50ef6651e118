#pragma once
// Everything that lives on one mesh of a flexible-leaflet flow — the mesh, its Taylor–Hood
// space, Navier–Stokes, the mesh motion, the beam and its coupling — as one object, so a
// remesh replaces it whole (as HingedDiscretisation does for a rigid leaflet). The mesh is a
// function of the beam's angles: a remesh at θ builds a new reference mesh with the leaflet
// at θ (`mesh_at`), and earlier node positions on the new mesh are its motion to the earlier
// angles, which keeps the BDF mesh velocity consistent across the remesh.

#include "fem/dirichlet.hpp"
#include "physics/backflow_stabilisation.hpp"
#include "physics/boundary_pressure.hpp"
#include "physics/flexible_leaflet_flow.hpp"
#include "physics/solution_transfer.hpp"

#include <functional>
#include <memory>

namespace valvefsi::physics {

struct FlexibleSetup {
  std::function<mesh::Mesh(const Eigen::VectorXd& angles)> mesh_at;  // a fresh mesh, leaflet at θ
  FluidProperties fluid;
  mesh::MeshMotionOptions motion;
  mesh::TransferMethod transfer = mesh::TransferMethod::Interpolation;  // of the velocity at a remesh
  BeamSegmentParameters beam;
  FlexibleLeafletParameters coupling;
  std::vector<std::string> no_slip_groups;                    // fixed walls (body nodes excluded)
  std::vector<std::pair<std::string, double>> backflow_groups;  // backflow-stabilised open boundaries, β
  // Open boundaries with a prescribed pressure p(t) [Pa] (physics/boundary_pressure.hpp).
  std::vector<std::pair<std::string, std::function<double(double)>>> pressure_groups;
};

class FlexibleDiscretisation {
 public:
  FlexibleDiscretisation(const FlexibleSetup& setup, const Eigen::VectorXd& angles);
  // On a given mesh whose leaflet is at the angles θ (a restart's saved mesh).
  FlexibleDiscretisation(const FlexibleSetup& setup, const Eigen::VectorXd& angles, mesh::Mesh mesh);

  mesh::Mesh& mesh() { return *mesh_; }
  const TaylorHoodSpace& space() const { return *space_; }
  FlexibleLeafletFlow& flow() { return *flow_; }
  BeamSegmentLeaflet& beam() { return *beam_; }
  const BeamSegmentLeaflet& beam() const { return *beam_; }
  const mesh::MeshMotion& motion() const { return *motion_; }
  fem::CscMatrix& matrix() { return J_; }
  const fem::DirichletConditions& walls() const { return walls_; }
  int size() const { return layout_.total(); }
  const Eigen::VectorXd& reference_angles() const { return reference_; }

  // Node positions of this mesh moved to the angles θ (restores the mesh to θ_current after).
  std::vector<Eigen::Vector2d> positions_at(const Eigen::VectorXd& theta, const Eigen::VectorXd& theta_current);
  // The state of another discretisation carried over: velocity by the setup's transfer
  // (interpolation or L2 projection), the angles copied,
  // pressure zero (the next solve recomputes it).
  Eigen::VectorXd transfer_from(FlexibleDiscretisation& old, const Eigen::VectorXd& x_old, TransferReport* report = nullptr);
  // Min radius ratio of the mesh moved to θ, 0 if a cell is inverted.
  double quality_at(const Eigen::VectorXd& theta);
  // Sets the prescribed boundary pressures to their values at time t.
  void set_time(double t);

 private:
  const FlexibleSetup& setup_;
  Eigen::VectorXd reference_;
  std::unique_ptr<mesh::Mesh> mesh_;
  fem::BlockLayout layout_;
  std::unique_ptr<TaylorHoodSpace> space_;
  std::unique_ptr<NavierStokes> ns_;
  std::unique_ptr<mesh::MeshMotion> motion_;
  std::unique_ptr<BeamSegmentLeaflet> beam_;
  std::unique_ptr<FlexibleLeafletFlow> flow_;
  std::vector<std::unique_ptr<BackflowStabilisation>> backflow_;
  std::vector<std::unique_ptr<BoundaryPressure>> pressure_;
  fem::DirichletConditions walls_;
  fem::CscMatrix J_;
};

}  // namespace valvefsi::physics
