#include "solver/transient_problem.hpp"

#include <stdexcept>

namespace valvefsi::solver {

int cells(const FlowSpace& space) {
  return std::visit([](const auto* V) { return V->mesh().num_cells(); }, space);
}

VelocityBlock velocity_block(const FlowSpace& space) {
  return std::visit([](const auto* V) { return VelocityBlock{V->velocity(0, 0), V->dim * V->mesh().num_nodes()}; }, space);
}

fem::NewtonReport TransientProblem::solve(fem::NewtonSolver& newton, Eigen::VectorXd& x) {
  return newton.solve(
      x, matrix(), [this](const Eigen::VectorXd& v, Eigen::VectorXd& F, fem::CscMatrix* J) { assemble(v, F, J); },
      constraints());
}

StepCheck TransientProblem::check(const Eigen::VectorXd&, const fem::NewtonReport& report) {
  return report.converged ? StepCheck{} : StepCheck{Verdict::Cut, report.reason};
}

double TransientProblem::relative_error(const Eigen::VectorXd& e, const Eigen::VectorXd& x, bool transferred) const {
  if (transferred) return -1;
  const auto [u0, n] = velocity_block(flow_space());
  const double u = x.segment(u0, n).norm();
  return u > 0 ? e.segment(u0, n).norm() / u : 0.0;
}

RemeshReport TransientProblem::remesh(SolutionLevels&) {
  throw std::logic_error("TransientProblem::remesh: this problem does not remesh");
}

}  // namespace valvefsi::solver
