#include "solver/step_checks.hpp"

#include <cmath>

namespace valvefsi::solver {

StepCheck check_moving_mesh_step(const fem::NewtonReport& report, const physics::ContactSet* contact,
                                 const Eigen::VectorXd& x, const std::function<double()>& quality, double& q) {
  q = NAN;
  if (!report.converged) return {Verdict::Cut, report.reason};
  if (contact && contact->moved_beyond_search(x))
    return {Verdict::Cut, "contact: a leaflet point moved more than (search_distance - min_gap)/2"};
  q = quality();
  if (!(q > 0))
    return {Verdict::Cut, "the mesh at the step's solution has a cell with det J <= 0 at a corner or mid-edge node"};
  return {};
}

}  // namespace valvefsi::solver
