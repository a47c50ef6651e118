// A partitioned step of the one-body rigid problem: the thesis's coupling modes
// (physics/partitioned_coupling.hpp) as an alternative to the monolithic solve.
#include "solver/rigid_bodies_problem.hpp"

#include <limits>
#include <stdexcept>

namespace valvefsi::solver {

// The fluid solved with the body's motion given by θ̈ (through the body's integrator, started
// for the step), the moment balance iterated outside it. x: in, the start; out, the last
// fluid solution. Returns the step as one Newton report: all fluid iterations summed, the
// last solve's residual norms. Every subiteration is a row of coupling.csv, a failed step's too.
fem::NewtonReport RigidBodiesProblem::solve_partitioned(fem::NewtonSolver& newton, Eigen::VectorXd& x) {
  const physics::BodyTimeIntegrator& body = bodies_.integrator(0);
  const int th = dof(0);
  // The accelerations whose positions stay within the stops (θ rises with θ̈).
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  if (body.implicit()) {
    const double q0 = body.position_from_acceleration(0), qa = body.dposition_dacceleration();
    lo = (s_.lower[0] - q0) / qa, hi = (s_.upper[0] - q0) / qa;
  }
  fem::NewtonReport last;
  last.residual_norms = {0.0};
  int total = 0, backtracks = 0, retries = 0;  // summed over the fluid solves
  std::vector<int> fluid_iterations;
  auto force = [&](double qddot) {
    const auto s = body.state_from_acceleration(qddot);
    disc_->hinged().prescribe_motion(s.q, s.qdot);
    x[th] = s.q;
    last = newton.solve(
        x, disc_->matrix(), [this](const Eigen::VectorXd& v, Eigen::VectorXd& F, fem::CscMatrix* J) { assemble(v, F, J); });
    total += last.iterations, backtracks += last.backtracks, retries += last.fresh_retries;
    fluid_iterations.push_back(last.iterations);
    if (!last.converged) throw std::runtime_error("the fluid solve did not converge: " + last.reason);
    return disc_->hinged().fluid_moment(x);
  };
  coupled_ = physics::solve_partitioned(s_.coupling, s_.setup.hinge().inertia, bodies_.now(0).qddot, force, lo, hi);
  disc_->hinged().release_motion();
  fem::NewtonReport rep = last;
  rep.iterations = total, rep.backtracks = backtracks, rep.fresh_retries = retries;
  rep.solves = int(coupled_.history.size());
  rep.converged = coupled_.converged;
  if (!rep.converged) rep.reason = "partitioned coupling: " + coupled_.reason;
  for (std::size_t k = 0; k < coupled_.history.size(); ++k) {
    const auto& h = coupled_.history[k];
    rows_.push_back({coupling_table_,
                     {double(ts_.step + 1), ts_.next_time(), ts_.dt, double(coupled_.converged), double(k), h.qddot,
                      body.position_from_acceleration(h.qddot), h.force, h.residual, coupled_.derivative,
                      double(fluid_iterations[k])}});
  }
  return rep;
}

}  // namespace valvefsi::solver
