#include "solver/transient_problem.hpp"

#include <stdexcept>

namespace valvefsi::solver {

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
  const physics::TaylorHoodSpace& V = space();
  const int u0 = V.velocity(0, 0), n = 2 * V.mesh().num_nodes();
  const double u = x.segment(u0, n).norm();
  return u > 0 ? e.segment(u0, n).norm() / u : 0.0;
}

RemeshReport TransientProblem::remesh(SolutionLevels&) {
  throw std::logic_error("TransientProblem::remesh: this problem does not remesh");
}

}  // namespace valvefsi::solver
