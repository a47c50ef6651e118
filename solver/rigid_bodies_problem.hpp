#pragma once
// Rigid bodies in a flow, solved monolithically per step: ALE Navier–Stokes, each body's
// coordinate (a hinge angle or a slide position) and the mesh motion in one Newton system
// (physics/hinged_flow.hpp), one body (a leaflet, a block) or several (a bileaflet valve's
// two leaflets). Inside the Newton step, as inequality constraints: the opening stops and,
// with contact, the bodies' contact with each other and with the walls (physics/contact_set),
// so a valve closes on contact with the fluid gap g_min kept open. A leaflet seated on a wall
// is held there until its wall would pull (physics/leaflet_seats); an arrival on a stop is
// inelastic (physics/rigid_body_set). The mesh is remade at the current angles when the
// quality at the predicted next angles would fall below a threshold.
//
// For one body, the thesis's partitioned coupling modes replace the monolithic solve: the
// same fluid solver with the body's motion given, the moment balance iterated outside it
// (physics/partitioned_coupling.hpp); their subiterations go to coupling.csv.
//
// The inlet is a velocity inlet, a pressure boundary, or a velocity inlet that turns into a
// pressure boundary while inlet_pressure_phase(t) holds (a valve's closed phase).

#include "physics/contact_set.hpp"
#include "physics/contact_surface.hpp"
#include "physics/hinged_discretisation.hpp"
#include "physics/leaflet_seats.hpp"
#include "physics/partitioned_coupling.hpp"
#include "physics/rigid_body_set.hpp"
#include "physics/wall_shear_stress.hpp"
#include "solver/lattice_discretisations.hpp"
#include "solver/stop_event_locator.hpp"
#include "solver/remesh_lattice.hpp"
#include "solver/transient_problem.hpp"

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace valvefsi::solver {

struct RigidBodiesSetup {
  physics::HingedSetup setup;  // geometry, fluid, mesh motion, the bodies, walls, open boundaries
  std::string inlet_group = "inlet";
  // Velocity at an inlet node x at time t [m/s]; empty for a pressure inlet.
  std::function<Eigen::Vector2d(const Eigen::Vector2d& x, double t)> inflow;
  // With an inflow and a pressure group on the inlet: a pressure boundary while this holds.
  std::function<bool(double t)> inlet_pressure_phase;
  std::optional<physics::NewmarkFamily> body_family;  // the thesis's (α, β, γ) integrator instead
  physics::PartitionedCouplingSettings coupling{physics::CouplingMode::Monolithic};  // one body only
  Eigen::VectorXd initial, lower, upper;  // per body: q at t = 0 (at rest) and the stops (±inf: none)
  struct Contact {
    std::vector<physics::RigidLeafletShape> shapes;  // per body (hinge and angle index set here)
    physics::ContactSettings settings;
    std::vector<std::string> groups = {"wall"};  // the walls the leaflets touch
  };
  std::optional<Contact> contact;
  double remesh_quality = 0.3;
  RemeshLattice remesh_lattice;  // new meshes at shared coordinates (solver/remesh_lattice.hpp)
  bool locate_impacts = false;   // arrivals on and departures from stops: solver/stop_event_locator.hpp
  std::vector<Eigen::Vector2d> pressure_points;  // history: p at each, and p0 − p1
  Eigen::Vector2d orifice_point = Eigen::Vector2d::Zero();  // u_x here, for the indices
  // One leaflet of this length and thickness from its hinge along (sin θ, −cos θ): the wall
  // shear stress on its two faces, and its profiles at these times [s] (wss_profiles.csv).
  double leaflet_length = 0, leaflet_thickness = 0;
  std::vector<double> wss_profile_times;
  double end_time = 0;  // of the run: the tolerance of the profile times
};

class RigidBodiesProblem final : public TransientProblem {
 public:
  explicit RigidBodiesProblem(RigidBodiesSetup setup);
  ~RigidBodiesProblem() override;

  Eigen::VectorXd initial_state() override;
  fem::CscMatrix& matrix() override { return disc_->matrix(); }
  FlowSpace flow_space() const override { return &disc_->space(); }
  bool start_step(const TimeState& ts, const SolutionLevels& levels) override;
  void constrain(Eigen::VectorXd& x) const override { bc_.set_values(x); }
  void assemble(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) override;
  fem::InequalityConstraints* constraints() override { return &c_; }
  fem::NewtonReport solve(fem::NewtonSolver& newton, Eigen::VectorXd& x) override;
  StepCheck check(const Eigen::VectorXd& x, const fem::NewtonReport& report) override;
  bool accept(Eigen::VectorXd& x) override;
  // The flow's, or a body coordinate's error over its range between the stops (1 rad or 1 m
  // without both), whichever is larger.
  double relative_error(const Eigen::VectorXd& e, const Eigen::VectorXd& x, bool transferred) const override;

  bool can_remesh() const override { return true; }
  bool needs_remesh(const TimeState& ts, const SolutionLevels& levels) override;
  RemeshReport remesh(SolutionLevels& levels) override;
  std::vector<std::string> remesh_columns() const override;

  void save(CheckpointWriter& w) const override;
  void load(const CheckpointReader& r) override;

  std::vector<Column> columns() const override;
  std::vector<double> observe(const Eigen::VectorXd& x) override;
  std::vector<TableSpec> tables() const override;
  std::vector<TableRow> take_table_rows() override;
  std::string progress_note(const std::vector<double>& observed) const override;
  std::vector<NamedValue> counters() const override;

  physics::HingedDiscretisation& discretisation() { return *disc_; }
  const physics::RigidBodySet& bodies() const { return bodies_; }

 private:
  struct MeshParts;  // what is rebuilt with every mesh: inlet nodes, flow rate, shear, contact
  void build_mesh_parts();
  int dof(int k) const { return disc_->hinged().angle_dof(k); }
  bool partitioned() const { return s_.coupling.mode != physics::CouplingMode::Monolithic; }
  // Shorten the step onto a body's arrival on or departure from a stop, or nothing
  // (time.locate_impacts).
  std::optional<StepCheck> locate_stop_event(const Eigen::VectorXd& x);
  std::optional<StepCheck> start_departure();
  // The reaction of body k's stop (≥ 0: the wall pushes) when the step held it there.
  double held_stop_reaction(const Eigen::VectorXd& x, int k);
  // The residual at x without the held angles' rows (a seat's or a departure trial's hold).
  Eigen::VectorXd unheld_residual(const Eigen::VectorXd& x);
  double resting_stop(int k) const;  // the stop body k rests on
  double stop_row_sign(int k) const { return resting_stop(k) == bodies_.lower(k) ? 1.0 : -1.0; }
  void record_stop_reactions(const std::vector<char>& on_stop);
  // One body without contact: the hinged valve's layout (θ and its rates, the fluid's and the
  // stops' moment, wall shear, closed on its lower stop). Bodies on contact, also a single one
  // (a tilting disc), write every angle, the contacts and the seats, and close on their seats.
  bool one_body() const { return bodies_.size() == 1 && !s_.contact; }
  fem::NewtonReport solve_partitioned(fem::NewtonSolver& newton, Eigen::VectorXd& x);
  void accept_contacts(const Eigen::VectorXd& x);
  void wall_shear(const Eigen::VectorXd& x, double t, std::vector<double>& row);

  RigidBodiesSetup s_;
  physics::RigidBodySet bodies_;
  physics::LeafletSeats seats_;
  std::shared_ptr<physics::HingedDiscretisation> disc_;
  std::unique_ptr<MeshParts> parts_;
  Eigen::VectorXd mesh_q_;  // the coordinates the mesh in use was made at
  StopEventLocator events_;  // an arrival on or departure from a stop being located in the step
  double trial_dt_ = 0;      // the step size the locator asked for
  int located_body_ = -1;    // the body whose impact the step being accepted ends on
  int departing_body_ = -1;  // the body held to the departure the step being accepted ends on
  // Per body, its stop's reaction at the last two accepted steps (0: not on a stop), and the
  // last step's size: the first guess of a departure's time.
  std::vector<double> reaction_, reaction_before_;
  double reaction_dt_ = 0, held_reaction_now_ = 0;
  std::vector<int> rest_steps_;  // per body: the accepted steps it has ended on its stop, in a row
  bool pressure_phase_ = false;

  // The step being taken.
  TimeState ts_;
  std::vector<Eigen::Vector2d> x_now_, x_before_;  // node positions at n and n−1 on this mesh
  bool positions_ready_ = false, remeshed_ = false;
  fem::DirichletConditions bc_, free_bc_;
  fem::InequalityConstraints c_;
  std::vector<int> stop_body_, held_dofs_;
  std::vector<double> held_reaction_;
  physics::CouplingReport coupled_;  // a partitioned step's
  double quality_before_ = 0, step_quality_ = 0;

  // What the accepted step gave, for observe().
  double stop_moment_ = 0, moment_ = 0, gap_ = INFINITY, force_ = 0;
  bool on_stop_ = false, closed_ = false;
  int contacts_ = 0, stops_ = 0, seated_ = 0;

  // Counters of the run.
  int stop_active_steps_ = 0, contact_active_steps_ = 0, remeshes_ = 0, off_lattice_remeshes_ = 0;
  // The meshes and discretisations made at lattice points (solver/lattice_discretisations):
  // 1 GiB holds the TU/e case's 21 (about 20 MB each).
  static constexpr std::size_t kLatticeBudgetBytes = std::size_t(1) << 30;
  LatticeDiscretisations<physics::HingedDiscretisation, mesh::Mesh> lattice_{kLatticeBudgetBytes};
  double min_quality_ = 1, min_gap_ = INFINITY;
  std::size_t next_profile_ = 0;
  std::vector<TableRow> rows_;
  int profile_table_ = -1, coupling_table_ = -1;  // indices into tables(), -1: none
};

}  // namespace valvefsi::solver
