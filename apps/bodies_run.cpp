#include "apps/bodies_run.hpp"

#include "apps/io/csv_history.hpp"
#include "apps/run_loop_support.hpp"
#include "physics/contact_walls.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace valvefsi::app {
namespace {
namespace fs = std::filesystem;

// The leaflets' contact, rebuilt with every mesh (its walls are the mesh's facets).
struct LeafletsContact {
  std::vector<physics::RigidLeafletSurface> surfaces;
  physics::ContactSet set;
  LeafletsContact(const BodiesRunParameters& p, physics::HingedDiscretisation& d) : set(p.contact) {
    for (std::size_t k = 0; k < p.shapes.size(); ++k) {
      physics::RigidLeafletShape s = p.shapes[k];
      s.hinge = p.setup.bodies[k].hinge, s.angle_index = d.hinged().angle_dof(int(k));
      surfaces.emplace_back(s);
    }
    for (auto& w : physics::wall_polylines(d.mesh(), p.contact_group)) set.add_wall(std::move(w));
    for (const auto& s : surfaces) set.add_surface(&s);
  }
};
}  // namespace

BodiesRunResult run_bodies(const BodiesRunParameters& p) {
  const auto start = std::chrono::steady_clock::now();
  const int K = static_cast<int>(p.setup.bodies.size());
  if (p.initial.size() != K || p.lower.size() != K || p.upper.size() != K || int(p.shapes.size()) != K)
    throw std::invalid_argument("run_bodies: initial, lower, upper and shapes need one entry per body");
  BodiesRunResult res;
  std::vector<physics::BodyState> now(K), before(K);
  for (int k = 0; k < K; ++k) now[k] = before[k] = {p.initial[k], 0, 0};
  auto coordinates = [&](const std::vector<physics::BodyState>& s) {
    Eigen::VectorXd q(K);
    for (int k = 0; k < K; ++k) q[k] = s[k].q;
    return q;
  };
  auto disc = std::make_unique<physics::HingedDiscretisation>(p.setup, p.initial);
  Eigen::VectorXd xn = Eigen::VectorXd::Zero(disc->size()), xnn, x;
  for (int k = 0; k < K; ++k) xn[disc->hinged().angle_dof(k)] = p.initial[k];
  xnn = xn;
  auto contact = std::make_unique<LeafletsContact>(p, *disc);
  auto inlet_of = [&](physics::HingedDiscretisation& d) {
    if (!p.inflow) return std::vector<int>{};  // a pressure inlet
    return free_inlet_nodes(d.mesh(), p.inlet_group, d.hinged().body_nodes(), p.setup.no_slip_groups);
  };
  std::vector<int> inlet = inlet_of(*disc);
  auto rate_of = [&](physics::HingedDiscretisation& d) {
    return std::make_unique<physics::BoundaryFlowRate>(d.space(), std::vector<std::string>{p.inlet_group});
  };
  auto inflow_rate = rate_of(*disc);
  std::vector<physics::BodyTimeIntegrator> integrators(K, physics::BodyTimeIntegrator::bdf(p.scheme));
  fem::NewtonSolver newton(p.newton);
  fem::NewtonReport rep;

  std::unique_ptr<io::CsvHistory> history, remesh_log;
  if (!p.out.empty()) {
    fs::create_directories(p.out);
    std::vector<std::string> cols = {"step", "time [s]", "dt [s]", "newton_iterations", "residual_norm",
                                     "inflow_velocity [m/s]"};
    for (int k = 0; k < K; ++k)
      for (const char* c : {"q [rad]", "q [deg]", "q_dot [rad/s]"})
        cols.push_back(std::string(c).insert(1, std::to_string(k)));
    cols.insert(cols.end(), {"contacts", "contact_force [N/m]", "contact_gap_min [m]", "stops", "remeshed", "nodes"});
    for (std::size_t k = 0; k < p.pressure_points.size(); ++k) cols.push_back("pressure_" + std::to_string(k) + " [Pa]");
    if (p.pressure_points.size() >= 2) cols.push_back("pressure_difference [Pa]");
    history = std::make_unique<io::CsvHistory>(p.out, cols, io::CsvHistory::Mode::truncate);
    remesh_log = std::make_unique<io::CsvHistory>(
        p.out, std::vector<std::string>{"step", "time [s]", "quality_before", "quality_after", "nodes_before", "nodes_after"},
        io::CsvHistory::Mode::truncate, "remeshes.csv");
  }

  double t = 0, dt = p.dt, dt_prev = 0;
  std::vector<char> was_on_stop(K, 0);
  const double eps = 1e-12 * p.end;
  while (t < p.end - eps) {
    if (std::abs((p.end - t) - dt) > 1e-9 * dt) dt = std::min(dt, p.end - t);
    const Eigen::VectorXd q_now = coordinates(now), q_before = coordinates(before);
    Eigen::VectorXd predicted(K);
    for (int k = 0; k < K; ++k) predicted[k] = std::clamp(now[k].q + dt * now[k].qdot, p.lower[k], p.upper[k]);
    bool remeshed = false;
    if (const double quality = disc->quality_at(predicted); quality < p.remesh_quality) {
      const int nodes_before = disc->mesh().num_nodes();
      auto fresh = std::make_unique<physics::HingedDiscretisation>(p.setup, q_now);
      Eigen::VectorXd xn2 = fresh->transfer_from(*disc, xn, q_now), xnn2 = fresh->transfer_from(*disc, xnn, q_before);
      disc = std::move(fresh), xn = xn2, xnn = xnn2;
      contact = std::make_unique<LeafletsContact>(p, *disc);
      inlet = inlet_of(*disc);
      inflow_rate = rate_of(*disc);
      newton.invalidate_factorization();
      ++res.remeshes, remeshed = true;
      if (remesh_log)
        remesh_log->row({double(res.steps + 1), t, quality, disc->quality_at(q_now), double(nodes_before),
                         double(disc->mesh().num_nodes())});
    }
    const auto Xn = disc->positions_at(q_now, q_now), Xnn = disc->positions_at(q_before, q_now);
    fem::DirichletConditions bc;
    fem::InequalityConstraints c;
    std::vector<int> stop_body;  // the body of each stop row
    for (int cuts = 0;; ++cuts) {
      std::vector<const physics::BodyTimeIntegrator*> ptrs;
      for (int k = 0; k < K; ++k) integrators[k].start_step(dt, dt_prev, now[k], before[k]), ptrs.push_back(&integrators[k]);
      physics::TimeLevels tl;
      tl.steady = false, tl.dt = dt, tl.time = t + dt;
      tl.bdf = fem::bdf_coefficients(p.scheme, dt, dt_prev);
      tl.previous = &xn, tl.before_previous = &xnn;
      bc = disc->walls();
      for (int node : inlet) {
        const Eigen::Vector2d u = p.inflow(disc->mesh().nodes[node], t + dt);
        bc.add(disc->space().velocity(node, 0), u[0]), bc.add(disc->space().velocity(node, 1), u[1]);
      }
      disc->hinged().set_dirichlet(&bc);
      disc->set_time(t + dt);
      disc->hinged().start_step(tl, ptrs, &Xn, &Xnn);
      x = xn;
      bc.set_values(x);
      // The stops (q − lower ≥ 0, upper − q ≥ 0), then the contacts.
      c = fem::InequalityConstraints();
      stop_body.clear();
      std::vector<double> b;
      for (int k = 0; k < K; ++k) {
        const int dof = disc->hinged().angle_dof(k);
        if (std::isfinite(p.lower[k])) c.rows.push_back({{dof, 1.0}}), b.push_back(p.lower[k]), stop_body.push_back(k);
        if (std::isfinite(p.upper[k])) c.rows.push_back({{dof, -1.0}}), b.push_back(-p.upper[k]), stop_body.push_back(k);
      }
      c.b = Eigen::Map<Eigen::VectorXd>(b.data(), Eigen::Index(b.size()));
      contact->set.select_candidates(xn, dt);
      contact->set.attach(c);
      try {
        rep = newton.solve(
            x, disc->matrix(),
            [&](const Eigen::VectorXd& v, Eigen::VectorXd& F, fem::CscMatrix* J) { disc->hinged().assemble(v, F, J); }, &c);
      } catch (const std::runtime_error& e) {  // an inverted cell during the iteration
        rep.converged = false, rep.reason = e.what();
      }
      if (rep.converged && contact->set.moved_beyond_search(x))
        rep.converged = false, rep.reason = "contact: a leaflet point moved more than (search_distance - min_gap)/2";
      res.newton_iterations += rep.iterations;
      if (rep.converged) break;
      cut_step_or_fail(res.steps + 1, t, cuts, p.max_step_cuts, dt, rep.reason, p.progress_every > 0, newton,
                       res.step_cuts);
    }
    // Accept. A body arriving on a stop drops its velocity history (inelastic, as the
    // one-body loop does); contact impacts are inelastic by the constraint itself.
    std::vector<char> on_stop(K, 0);
    int stops = 0;
    for (std::size_t i = 0; i < stop_body.size(); ++i)
      if (c.lambda[int(i)] > 0) on_stop[stop_body[i]] = 1, ++stops;
    for (int k = 0; k < K; ++k) {
      before[k] = now[k];
      now[k] = integrators[k].state(x[disc->hinged().angle_dof(k)]);
      if (on_stop[k] && !was_on_stop[k]) now[k].qdot = now[k].qddot = 0, before[k] = now[k];
    }
    was_on_stop = on_stop;
    const Eigen::VectorXd q = coordinates(now);
    disc->hinged().move_mesh(q);
    int contacts = 0;
    double force = 0, gap = INFINITY;
    for (const auto& s : contact->set.accept_step(x, c, dt)) contacts += s.force > 0, force += s.force, gap = std::min(gap, s.gap);
    xnn = xn, xn = x;
    dt_prev = dt, t += dt, ++res.steps;
    dt = std::min(p.dt, 2 * dt);
    res.worst_iterations = std::max(res.worst_iterations, rep.iterations);
    res.min_quality = std::min(res.min_quality, disc->quality_at(q));
    res.min_gap = std::min(res.min_gap, gap);
    res.contact_active_steps += contacts > 0, res.stop_active_steps += stops > 0;
    res.time.push_back(t), res.q.push_back(q), res.contacts.push_back(contacts);
    const ValveProbes probes = sample_valve_probes(disc->space(), x, p.pressure_points, p.orifice_point, *inflow_rate);
    res.flow_in.push_back(probes.flow_in);
    res.pressure_drop.push_back(probes.pressure_drop);
    res.orifice_velocity.push_back(probes.orifice_velocity);
    if (history) {
      const double inflow = probes.flow_in / inflow_rate->length();
      std::vector<double> row = {double(res.steps), t, dt_prev, double(rep.iterations), rep.residual_norms.back(), inflow};
      for (int k = 0; k < K; ++k) row.insert(row.end(), {now[k].q, now[k].q * 180 / M_PI, now[k].qdot});
      row.insert(row.end(), {double(contacts), force, gap, double(stops), remeshed ? 1.0 : 0.0,
                             double(disc->mesh().num_nodes())});
      row.insert(row.end(), probes.pressures.begin(), probes.pressures.end());
      if (probes.pressures.size() >= 2) row.push_back(probes.pressure_drop);
      history->row(row);
    }
    if (p.progress_every > 0 && (res.steps % p.progress_every == 0 || t >= p.end - eps)) {
      std::printf("step %d  t = %.4f s  q =", res.steps, t);
      for (int k = 0; k < K; ++k) std::printf(" %.2f", now[k].q * 180 / M_PI);
      std::printf(" deg  contacts %d  newton %d  remeshes %d\n", contacts, rep.iterations, res.remeshes);
      std::fflush(stdout);
    }
  }
  res.dofs = disc->size();
  res.factorizations = newton.lu_statistics().factorizations;
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace valvefsi::app
