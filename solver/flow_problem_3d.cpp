#include "solver/flow_problem_3d.hpp"

#include "fem/mpi_ranks.hpp"
#include "physics/flow_functionals_3d.hpp"
#include "solver/mesh_section.hpp"

#include <cmath>
#include <stdexcept>

namespace valvefsi::solver {
namespace {
// What a checkpoint checks the mesh by: a restart on another mesh is refused.
double fingerprint(const mesh::TetMesh& m) {
  double f = 0;
  for (const auto& n : m.nodes) f += n[0] + 0.5 * n[1] + 0.25 * n[2];
  return f;
}
}  // namespace

FlowProblem3::FlowProblem3(mesh::TetMesh mesh, FlowSetup3 setup)
    : setup_(std::move(setup)), mesh_(std::make_unique<mesh::TetMesh>(std::move(mesh))) {
  space_ = std::make_unique<physics::TaylorHoodSpace3>(*mesh_, layout_);
  ns_ = std::make_unique<physics::NavierStokes3>(*space_, setup_.fluid);
  // Under mpirun each rank assembles its block of cells; the sums are every rank's.
  const fem::CellRange own = fem::own_cells(mesh_->num_cells());
  ns_->set_cells(own.begin, own.end);
  std::vector<std::vector<int>> groups;
  ns_->add_couplings(groups);
  J_ = fem::CscMatrix::from_couplings(layout_.total(), groups);
  for (const auto& b : setup_.pressure_boundaries)
    pressures_.push_back(std::make_unique<physics::BoundaryPressure3>(*space_, std::vector<std::string>{b.group}));
  for (const auto& [group, beta] : setup_.backflow_groups)
    backflow_.push_back(std::make_unique<physics::BackflowStabilisation3>(*space_, std::vector<std::string>{group},
                                                                         setup_.fluid.density, beta));
  if (!setup_.force_boundary.empty()) force_tag_ = mesh_->tag(setup_.force_boundary);
  for (const auto& p : setup_.pressure_points) {
    const auto at = mesh::locate(*mesh_, p);
    if (!at) throw std::invalid_argument("FlowProblem3: a pressure point lies outside the mesh");
    probes_.push_back(*at);
  }
}

bool FlowProblem3::start_step(const TimeState& ts, const SolutionLevels& levels) {
  ns_->set_time_levels(time_levels(ts, levels));
  const double t = ts.steady ? 0.0 : ts.next_time();
  setup_.dirichlet(*space_, t, bc_);
  for (std::size_t k = 0; k < pressures_.size(); ++k) pressures_[k]->set_pressure(setup_.pressure_boundaries[k].pressure(t));
  return false;
}

void FlowProblem3::assemble(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) {
  F.setZero(x.size());
  if (J) J->set_zero();
  add_residual(x, F, J);
  bc_.apply(x, F, J);
}

void FlowProblem3::add_residual(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const {
  ns_->add(x, F, J);
  fem::sum_over_ranks(F, J);
  for (const auto& p : pressures_) p->add(x, F, J);
  for (const auto& b : backflow_) b->add(x, F, J);
}

std::vector<Column> FlowProblem3::columns() const {
  std::vector<Column> c = {{"drag [N]"}, {"lift [N]"}, {"force_z [N]"}, {"drag_coefficient"}, {"lift_coefficient"}};
  for (std::size_t k = 0; k < setup_.pressure_points.size(); ++k) c.push_back({"pressure_" + std::to_string(k) + " [Pa]"});
  c.push_back({"pressure_difference [Pa]"});
  return c;
}

std::vector<double> FlowProblem3::observe(const Eigen::VectorXd& x) {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  double cd = NAN, cl = NAN;
  if (force_tag_ >= 0) {
    Eigen::VectorXd R = Eigen::VectorXd::Zero(x.size());
    add_residual(x, R, nullptr);  // unreduced: the reactions
    force = physics::boundary_reaction(*space_, R, force_tag_);
    const double U = setup_.reference_velocity, scale = 2 / (setup_.fluid.density * U * U * setup_.reference_area);
    cd = scale * force[0], cl = scale * force[1];
  }
  std::vector<double> v = {force[0], force[1], force[2], cd, cl};
  for (const auto& p : probes_) v.push_back(physics::pressure_at(*space_, x, p));
  v.push_back(setup_.pressure_points.size() >= 2 ? v[5] - v[6] : NAN);
  return v;
}

void FlowProblem3::save(CheckpointWriter& w) const { save_mesh_fingerprint(w, fingerprint(*mesh_)); }

void FlowProblem3::load(const CheckpointReader& r) { check_mesh_fingerprint(r, fingerprint(*mesh_)); }

}  // namespace valvefsi::solver
