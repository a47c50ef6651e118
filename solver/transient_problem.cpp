#include "solver/transient_problem.hpp"

#include <stdexcept>

namespace valvefsi::solver {

physics::TimeLevels time_levels(const TimeState& ts, const SolutionLevels& levels) {
  physics::TimeLevels tl;
  if (ts.steady) return tl;
  tl.steady = false, tl.dt = ts.dt, tl.time = ts.next_time(), tl.bdf = ts.bdf();
  tl.previous = &levels.now, tl.before_previous = &levels.before;
  return tl;
}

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
