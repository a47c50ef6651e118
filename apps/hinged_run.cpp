#include "apps/hinged_run.hpp"

#include "apps/io/csv_history.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>

namespace valvefsi::app {

HingedRunResult run_hinged(const HingedRunParameters& p) {
  const auto start = std::chrono::steady_clock::now();
  HingedRunResult res;
  auto disc = std::make_unique<physics::HingedDiscretisation>(p.setup, p.initial_angle);
  // Fluid at rest, body at rest at its initial angle.
  Eigen::VectorXd xn = Eigen::VectorXd::Zero(disc->size()), xnn = xn, x;
  xn[disc->hinged().angle_dof()] = xnn[disc->hinged().angle_dof()] = p.initial_angle;
  physics::BodyState now{p.initial_angle, 0, 0}, before = now;
  double dt_prev = 0, t = 0, dt = p.dt;
  bool was_on_stop = false;
  auto body = physics::BodyTimeIntegrator::bdf(p.scheme);
  fem::NewtonSolver newton(p.newton);
  std::unique_ptr<io::CsvHistory> history;
  if (!p.out.empty()) {
    std::filesystem::create_directories(p.out);
    history = std::make_unique<io::CsvHistory>(
        p.out, std::vector<std::string>{"step", "time [s]", "dt [s]", "newton_iterations", "residual_norm",
                                        "inflow_velocity [m/s]", "theta [rad]", "theta [deg]", "theta_dot [rad/s]",
                                        "fluid_moment [N m/m]", "stop_moment [N m/m]", "remeshed", "nodes"});
  }
  // Inlet nodes that carry the inflow (not on a wall or the body); per mesh, not per step.
  auto free_inlet_nodes = [&p](physics::HingedDiscretisation& d) {
    std::set<int> taken(d.hinged().body_nodes().begin(), d.hinged().body_nodes().end());
    for (const auto& g : p.setup.no_slip_groups)
      for (int node : d.mesh().nodes_on(d.mesh().tag(g))) taken.insert(node);
    std::vector<int> free;
    for (int node : d.mesh().nodes_on(d.mesh().tag(p.inlet_group)))
      if (!taken.count(node)) free.push_back(node);
    return free;
  };
  std::vector<int> inlet_nodes = free_inlet_nodes(*disc);
  while (t < p.end - 1e-12 * p.end) {
    dt = std::min(dt, p.end - t);
    // Remesh at the current angle if the mesh moved to the predicted next angle would be
    // poor (the prediction is clamped to the stops).
    bool remeshed = false;
    const double predicted = std::clamp(now.q + dt * now.qdot, p.lower, p.upper);
    if (disc->quality_at(predicted) < p.remesh_quality) {
      auto fresh = std::make_unique<physics::HingedDiscretisation>(p.setup, now.q);
      Eigen::VectorXd xn2 = fresh->transfer_from(*disc, xn, now.q), xnn2 = fresh->transfer_from(*disc, xnn, before.q);
      disc = std::move(fresh), xn = xn2, xnn = xnn2;
      inlet_nodes = free_inlet_nodes(*disc);
      ++res.remeshes;
      remeshed = true;
    }
    const int th = disc->hinged().angle_dof();

    fem::NewtonReport rep;
    fem::InequalityConstraints stops;  // θ − lower ≥ 0, upper − θ ≥ 0
    stops.rows = {{{th, 1.0}}, {{th, -1.0}}};
    stops.b = Eigen::Vector2d(p.lower, -p.upper);
    // Held by pointer in the coupling until the step's outputs are written: they live here.
    const auto Xn = disc->positions_at(now.q, now.q), Xnn = disc->positions_at(before.q, now.q);
    fem::DirichletConditions bc;
    for (int cuts = 0;; ++cuts) {
      body.start_step(dt, dt_prev, now, before);
      physics::TimeLevels tl;
      tl.steady = false, tl.dt = dt, tl.time = t + dt;
      tl.bdf = fem::bdf_coefficients(p.scheme, dt, dt_prev);
      tl.previous = &xn, tl.before_previous = &xnn;
      bc = disc->walls();
      const double U = p.inflow(t + dt);
      for (int node : inlet_nodes) bc.add(disc->space().velocity(node, 0), U), bc.add(disc->space().velocity(node, 1), 0.0);
      disc->hinged().set_dirichlet(&bc);
      disc->hinged().start_step(tl, &body, &Xn, &Xnn);
      x = xn;
      bc.set_values(x);
      try {
        rep = newton.solve(
            x, disc->matrix(),
            [&](const Eigen::VectorXd& v, Eigen::VectorXd& F, fem::CscMatrix* J) { disc->hinged().assemble(v, F, J); },
            &stops);
      } catch (const std::runtime_error& e) {  // an inverted cell during the iteration
        rep.converged = false;
        rep.reason = e.what();
      }
      res.newton_iterations += rep.iterations;
      if (rep.converged) break;
      if (cuts >= p.max_step_cuts) {
        char msg[256];
        std::snprintf(msg, sizeof msg, "step %d at t = %.6g s: Newton failed after %d step cuts (dt = %.3g s): %s",
                      res.steps + 1, t, cuts, dt, rep.reason.c_str());
        throw std::runtime_error(msg);
      }
      dt /= 2;
      ++res.step_cuts;
    }
    disc->hinged().move_mesh(x[th]);
    const double moment = disc->hinged().fluid_moment(x);
    const double stop_moment = stops.lambda.size() ? stops.lambda[0] - stops.lambda[1] : 0.0;
    const bool on_stop = stops.lambda.size() && stops.lambda.maxCoeff() > 0;
    if (on_stop) ++res.stop_active_steps;
    before = now, now = body.state(x[th]);
    xnn = xn, xn = x;
    dt_prev = dt, t += dt, ++res.steps;
    if (on_stop && !was_on_stop) {
      // Impact: inelastic (restitution 0). The body's velocity history is dropped and the
      // next step restarts with backward Euler; BDF2's memory of the approach velocity
      // would otherwise throw the leaflet back off the stop, step after step (chatter).
      now.qdot = now.qddot = 0;
      before = now;
      dt_prev = 0;
      ++res.impacts;
    }
    was_on_stop = on_stop;
    dt = std::min(p.dt, 2 * dt);
    res.worst_iterations = std::max(res.worst_iterations, rep.iterations);
    res.time.push_back(t), res.theta.push_back(now.q);
    if (now.q > res.theta_max) res.theta_max = now.q, res.t_theta_max = t;
    res.theta_min = std::min(res.theta_min, now.q);
    if (history)
      history->row({double(res.steps), t, dt_prev, double(rep.iterations), rep.residual_norms.back(), p.inflow(t),
                    now.q, now.q * 180 / M_PI, now.qdot, moment, stop_moment, remeshed ? 1.0 : 0.0,
                    double(disc->mesh().num_nodes())});
    if (p.progress_every > 0 && res.steps % p.progress_every == 0)
      std::printf("step %d  t = %.4f s  theta = %.2f deg  newton %d  remeshes %d\n", res.steps, t, now.q * 180 / M_PI,
                  rep.iterations, res.remeshes);
  }
  res.factorizations = newton.lu_statistics().factorizations;  // a new mesh's pattern is analysed anew
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace valvefsi::app
