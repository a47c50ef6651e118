#pragma once
// A flexible leaflet (the ch. XI segment chain) in a flow, solved monolithically per step:
// ALE Navier–Stokes, the beam's angles and the mesh motion in one Newton system
// (physics/flexible_leaflet_flow.hpp), with the leaflet's contact with the walls as
// inequality constraints when it has contact. The mesh is remade with the leaflet in its
// deformed shape when the quality at the predicted next angles would fall below a threshold.
//
// Per step it writes the tip's position, the root and tip angles, the wall shear stress on
// both faces (mean and maximum), the probes and, with contact, the contacts; shape.csv has
// every joint of the chain, wss_profiles.csv the shear along both faces at chosen times.

#include "physics/contact_set.hpp"
#include "physics/contact_surface.hpp"
#include "physics/flexible_discretisation.hpp"
#include "physics/wall_shear_stress.hpp"
#include "solver/remesh_lattice.hpp"
#include "solver/transient_problem.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace valvefsi::solver {

struct FlexibleLeafletSetup {
  physics::FlexibleSetup setup;
  std::string inlet_group = "inlet";
  // Plug inflow along +x [m/s] at time t; empty for a pressure inlet (setup.pressure_groups).
  std::function<double(double t)> inflow;
  Eigen::VectorXd initial_angles;             // the leaflet at rest at t = 0
  double remesh_quality = 0.3;
  RemeshLattice remesh_lattice;  // new meshes at shared coordinates (solver/remesh_lattice.hpp)
  std::vector<Eigen::Vector2d> pressure_points;
  std::optional<physics::ContactSettings> contact;  // with the walls of contact_group
  std::string contact_group = "wall";
  Eigen::Vector2d orifice_point = Eigen::Vector2d::Zero();
  std::vector<double> wss_profile_times;
  double end_time = 0;  // of the run: the tolerance of the profile times
};

class FlexibleLeafletProblem final : public TransientProblem {
 public:
  explicit FlexibleLeafletProblem(FlexibleLeafletSetup setup);
  ~FlexibleLeafletProblem() override;

  Eigen::VectorXd initial_state() override;
  fem::CscMatrix& matrix() override { return disc_->matrix(); }
  FlowSpace flow_space() const override { return &disc_->space(); }
  bool start_step(const TimeState& ts, const SolutionLevels& levels) override;
  void constrain(Eigen::VectorXd& x) const override { bc_.set_values(x); }
  void assemble(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) override;
  fem::InequalityConstraints* constraints() override;
  StepCheck check(const Eigen::VectorXd& x, const fem::NewtonReport& report) override;
  bool accept(Eigen::VectorXd& x) override;
  // The flow's, or the beam angles' error over 1 rad, whichever is larger.
  double relative_error(const Eigen::VectorXd& e, const Eigen::VectorXd& x, bool transferred) const override;

  bool can_remesh() const override { return true; }
  bool needs_remesh(const TimeState& ts, const SolutionLevels& levels) override;
  RemeshReport remesh(SolutionLevels& levels) override;

  void save(CheckpointWriter& w) const override;
  void load(const CheckpointReader& r) override;

  std::vector<Column> columns() const override;
  std::vector<double> observe(const Eigen::VectorXd& x) override;
  std::vector<TableSpec> tables() const override;
  std::vector<TableRow> take_table_rows() override;
  std::string progress_note(const std::vector<double>& observed) const override;
  std::vector<NamedValue> counters() const override;

  physics::FlexibleDiscretisation& discretisation() { return *disc_; }

 private:
  struct MeshParts;  // rebuilt with every mesh: inlet nodes, flow rate, shear, contact
  void build_mesh_parts();
  Eigen::VectorXd angles(const Eigen::VectorXd& x) const { return disc_->beam().angles(x); }
  void shape_row(int step, double t, const Eigen::VectorXd& theta);
  void wall_shear(const Eigen::VectorXd& x, double t, std::vector<double>& row);

  FlexibleLeafletSetup s_;
  std::unique_ptr<physics::FlexibleDiscretisation> disc_;
  std::unique_ptr<MeshParts> parts_;
  Eigen::VectorXd reference_;  // the angles the mesh in use was made at

  TimeState ts_;
  std::vector<Eigen::Vector2d> x_now_, x_before_;
  bool positions_ready_ = false, remeshed_ = false;
  fem::DirichletConditions bc_;
  fem::InequalityConstraints c_;
  double quality_before_ = 0, step_quality_ = 0;
  int contacts_ = 0;
  double contact_force_ = 0, contact_gap_ = NAN;

  int contact_active_steps_ = 0, remeshes_ = 0;
  double contact_force_max_ = 0, min_quality_ = 1;
  std::size_t next_profile_ = 0;
  std::vector<TableRow> rows_;
};

}  // namespace valvefsi::solver
