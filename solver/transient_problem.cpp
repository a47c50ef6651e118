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

RemeshReport TransientProblem::remesh(SolutionLevels&) {
  throw std::logic_error("TransientProblem::remesh: this problem does not remesh");
}

}  // namespace valvefsi::solver
