#pragma once
// A Navier–Stokes flow on a fixed mesh of 10-node tetrahedra (the Schäfer–Turek 3D channels),
// steady or time-dependent (physics/navier_stokes_3d.hpp), with velocity conditions at each
// t^{n+1}, and open boundaries at a prescribed pressure or do-nothing, either backflow-stabilised. FlowProblem's 3D counterpart, driven by the same
// time stepper.
//
// Observed per step: the force on one boundary (the consistent, volume-form reaction), its
// coefficients 2F/(ρ U² A), the pressure at probe points and the difference of the first two.

#include "fem/dirichlet.hpp"
#include "mesh/tet_mesh.hpp"
#include "physics/backflow_stabilisation_3d.hpp"
#include "physics/boundary_pressure_3d.hpp"
#include "physics/navier_stokes_3d.hpp"
#include "solver/transient_problem.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace valvefsi::solver {

// An open boundary at a prescribed pressure p(t) [Pa] (physics/boundary_pressure_3d.hpp).
struct PressureBoundary3 {
  std::string group;
  std::function<double(double t)> pressure;
};

struct FlowSetup3 {
  physics::FluidProperties fluid;
  // The velocity conditions of every boundary at time t [s].
  std::function<void(const physics::TaylorHoodSpace3&, double t, fem::DirichletConditions&)> dirichlet;
  std::vector<PressureBoundary3> pressure_boundaries;
  std::vector<std::pair<std::string, double>> backflow_groups;  // open boundaries and their β
  std::string force_boundary;                           // "" for none
  double reference_velocity = 1, reference_area = 1;    // of the coefficients [m/s], [m²]
  std::vector<Eigen::Vector3d> pressure_points;         // [m], inside the mesh
};

class FlowProblem3 final : public TransientProblem {
 public:
  // The pressure points must lie inside the mesh (std::invalid_argument otherwise).
  FlowProblem3(mesh::TetMesh mesh, FlowSetup3 setup);

  Eigen::VectorXd initial_state() override { return Eigen::VectorXd::Zero(layout_.total()); }
  fem::CscMatrix& matrix() override { return J_; }
  FlowSpace flow_space() const override { return space_.get(); }
  bool start_step(const TimeState& ts, const SolutionLevels& levels) override;
  void constrain(Eigen::VectorXd& x) const override { bc_.set_values(x); }
  void assemble(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) override;
  bool accept(Eigen::VectorXd&) override { return false; }
  void save(CheckpointWriter& w) const override;
  void load(const CheckpointReader& r) override;
  std::vector<Column> columns() const override;
  std::vector<double> observe(const Eigen::VectorXd& x) override;

  const mesh::TetMesh& mesh() const { return *mesh_; }

 private:
  FlowSetup3 setup_;
  std::unique_ptr<mesh::TetMesh> mesh_;
  fem::BlockLayout layout_;
  std::unique_ptr<physics::TaylorHoodSpace3> space_;
  std::unique_ptr<physics::NavierStokes3> ns_;
  std::vector<std::unique_ptr<physics::BoundaryPressure3>> pressures_;
  std::vector<std::unique_ptr<physics::BackflowStabilisation3>> backflow_;
  fem::CscMatrix J_;
  fem::DirichletConditions bc_;
  int force_tag_ = -1;
  std::vector<mesh::TetPoint> probes_;  // the pressure points, located once

  // The unreduced residual: every rank's cells summed, then the boundary terms (whole on each rank).
  void add_residual(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const;
};

}  // namespace valvefsi::solver
