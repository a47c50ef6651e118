#include "solver/flow_problem.hpp"

#include "physics/flow_functionals.hpp"
#include "solver/mesh_section.hpp"

#include <cmath>
#include <stdexcept>

namespace valvefsi::solver {
namespace {
double fingerprint(const mesh::Mesh& m) {
  double f = 0;
  for (const auto& n : m.nodes) f += n[0] + 0.5 * n[1];
  return f;
}
}  // namespace

FlowProblem::FlowProblem(mesh::Mesh mesh, FlowSetup setup)
    : setup_(std::move(setup)), mesh_(std::make_unique<mesh::Mesh>(std::move(mesh))) {
  space_ = std::make_unique<physics::TaylorHoodSpace>(*mesh_, layout_);
  ns_ = std::make_unique<physics::NavierStokes>(*space_, setup_.fluid);
  std::vector<std::vector<int>> groups;
  ns_->add_couplings(groups);
  for (const auto& [group, beta] : setup_.backflow_groups)
    backflow_.push_back(std::make_unique<physics::BackflowStabilisation>(*space_, std::vector<std::string>{group},
                                                                        setup_.fluid.density, beta));
  J_ = fem::CscMatrix::from_couplings(layout_.total(), groups);
  if (!setup_.force_boundary.empty()) force_nodes_ = mesh_->nodes_on(mesh_->tag(setup_.force_boundary));
  for (const auto& p : setup_.pressure_points) {
    auto at = mesh::locate(*mesh_, p);
    if (!at) throw std::invalid_argument("FlowProblem: a pressure point lies outside the mesh");
    probes_.push_back(*at);
  }
}

bool FlowProblem::start_step(const TimeState& ts, const SolutionLevels& levels) {
  ns_->set_time_levels(time_levels(ts, levels));
  setup_.dirichlet(*space_, ts.steady ? 0.0 : ts.next_time(), bc_);
  return false;
}

void FlowProblem::assemble(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) {
  F.setZero(x.size());
  if (J) J->set_zero();
  ns_->add(x, F, J);
  for (const auto& t : backflow_) t->add(x, F, J);
  bc_.apply(x, F, J);
}

std::vector<Column> FlowProblem::columns() const {
  std::vector<Column> c = {{"drag [N/m]"}, {"lift [N/m]"}, {"drag_coefficient"}, {"lift_coefficient"}};
  for (std::size_t k = 0; k < probes_.size(); ++k) c.push_back({"pressure_" + std::to_string(k) + " [Pa]"});
  c.push_back({"pressure_difference [Pa]"});
  return c;
}

std::vector<double> FlowProblem::observe(const Eigen::VectorXd& x) {
  Eigen::VectorXd R = Eigen::VectorXd::Zero(x.size());
  ns_->add(x, R, nullptr);  // unreduced residual: the reactions
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  double cd = NAN, cl = NAN;
  if (!force_nodes_.empty()) {
    const double U = setup_.reference_velocity, L = setup_.reference_length;
    force = physics::boundary_force(*space_, R, force_nodes_);
    cd = 2 * force[0] / (setup_.fluid.density * U * U * L);
    cl = 2 * force[1] / (setup_.fluid.density * U * U * L);
  }
  std::vector<double> v = {force[0], force[1], cd, cl};
  for (const auto& p : probes_) v.push_back(physics::pressure_at(*space_, x, p));
  v.push_back(probes_.size() >= 2 ? v[4] - v[5] : NAN);
  return v;
}

void FlowProblem::save(CheckpointWriter& w) const { save_mesh_fingerprint(w, fingerprint(*mesh_)); }

void FlowProblem::load(const CheckpointReader& r) { check_mesh_fingerprint(r, fingerprint(*mesh_)); }

}  // namespace valvefsi::solver
