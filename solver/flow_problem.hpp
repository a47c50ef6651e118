#pragma once
// A Navier–Stokes flow on a fixed mesh (the Schäfer–Turek cylinders), steady or
// time-dependent: ALE Navier–Stokes with w = 0 (physics/navier_stokes.hpp), backflow-
// stabilised open boundaries, and velocity conditions on the other boundaries at each t^{n+1}.
//
// Observed per step: the force on one boundary (the consistent, volume-form reaction),
// its coefficients 2F/(ρ U² L), the pressure at probe points and the difference of the first
// two.

#include "fem/dirichlet.hpp"
#include "mesh/mesh.hpp"
#include "mesh/point_locator.hpp"
#include "physics/backflow_stabilisation.hpp"
#include "physics/navier_stokes.hpp"
#include "solver/transient_problem.hpp"

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace valvefsi::solver {

struct FlowSetup {
  physics::FluidProperties fluid;
  // The velocity conditions of every boundary at time t [s].
  std::function<void(const physics::TaylorHoodSpace&, double t, fem::DirichletConditions&)> dirichlet;
  std::vector<std::pair<std::string, double>> backflow_groups;  // open boundaries and their β
  std::string force_boundary;  // "" for none
  double reference_velocity = 1, reference_length = 1;  // of the coefficients [m/s], [m]
  std::vector<Eigen::Vector2d> pressure_points;  // [m], inside the mesh
};

class FlowProblem final : public TransientProblem {
 public:
  // The pressure points must lie inside the mesh (std::invalid_argument otherwise).
  FlowProblem(mesh::Mesh mesh, FlowSetup setup);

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

  const mesh::Mesh& mesh() const { return *mesh_; }
  int cells() const { return mesh_->num_cells(); }

 private:
  FlowSetup setup_;
  std::unique_ptr<mesh::Mesh> mesh_;
  fem::BlockLayout layout_;
  std::unique_ptr<physics::TaylorHoodSpace> space_;
  std::unique_ptr<physics::NavierStokes> ns_;
  std::vector<std::unique_ptr<physics::BackflowStabilisation>> backflow_;
  fem::CscMatrix J_;
  fem::DirichletConditions bc_;
  std::vector<int> force_nodes_;
  std::vector<mesh::CellPoint> probes_;
};

}  // namespace valvefsi::solver
