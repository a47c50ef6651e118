#include "apps/bodies_run.hpp"

#include "apps/checkpoint.hpp"
#include "apps/io/csv_history.hpp"
#include "apps/io/progress_line.hpp"
#include "apps/run_loop_support.hpp"
#include "apps/step_regrowth.hpp"
#include "mesh/mesh_snapshot.hpp"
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

// Everything of the loop that a restart must restore, besides the two solution levels.
struct LoopState {
  Eigen::VectorXd mesh_q;  // the angles the mesh in use was generated at
  std::vector<physics::BodyState> now, before;
  std::vector<char> was_on_stop;
  bool pressure_phase = false;  // the inlet's kind in the last step
  // A leaflet seated on a wall is held at its seat angle (see run_bodies): seat_sign is 0 for
  // a free body, else the sign of ∂g/∂q of the seat contact, the sign its reaction must have.
  std::vector<double> seat_angle, seat_lever;
  std::vector<int> seat_sign;
};

// The angle near q at which body k's closest wall contact has zero gap (Newton on the gap,
// with a central-difference slope); q itself if it has no wall candidate.
double seat_on_wall(const physics::ContactSet& set, Eigen::VectorXd x, int dof, int k, double q) {
  auto wall_gap = [&](double qk) {
    x[dof] = qk;
    double g = INFINITY;
    for (const auto& s : set.states(x, fem::InequalityConstraints{}))
      if (s.surface == k && s.wall >= 0) g = std::min(g, s.gap);
    return g;
  };
  for (int it = 0; it < 4; ++it) {
    const double g = wall_gap(q);
    if (!std::isfinite(g) || std::abs(g) < 1e-14) break;
    const double h = 1e-7, slope = (wall_gap(q + h) - wall_gap(q - h)) / (2 * h);
    if (!(std::abs(slope) > 0)) break;
    q -= g / slope;
  }
  return q;
}

// Drops the held bodies' angles from every constraint row, keeping each row's value at x
// (those angles do not move in the step: they are Dirichlet values).
void strip_held(const std::vector<int>& held_dofs, const Eigen::VectorXd& x, fem::InequalityConstraints& c) {
  for (int i = 0; i < c.size(); ++i) {
    auto& row = c.rows[i];
    for (std::size_t j = row.size(); j-- > 0;)
      if (std::find(held_dofs.begin(), held_dofs.end(), row[j].first) != held_dofs.end()) {
        c.b[i] -= row[j].second * x[row[j].first];
        row.erase(row.begin() + std::ptrdiff_t(j));
      }
  }
}

// Checkpoint.extra layout: K, the loop state, the counters, then the per-step series.
std::vector<double> pack(const LoopState& s, const BodiesRunResult& r) {
  const int K = int(s.now.size());
  std::vector<double> e = {double(K)};
  for (int k = 0; k < K; ++k)
    e.insert(e.end(), {s.mesh_q[k], s.now[k].q, s.now[k].qdot, s.now[k].qddot, s.before[k].q, s.before[k].qdot,
                       s.before[k].qddot, double(s.was_on_stop[k]), s.seat_angle[k], s.seat_lever[k],
                       double(s.seat_sign[k])});
  e.insert(e.end(), {double(s.pressure_phase), double(r.remeshes), double(r.worst_iterations),
                     double(r.contact_active_steps), double(r.stop_active_steps), r.min_quality, r.min_gap,
                     double(r.seats), double(r.seat_releases), double(r.time.size())});
  for (std::size_t n = 0; n < r.time.size(); ++n) {
    e.push_back(r.time[n]);
    for (int k = 0; k < K; ++k) e.push_back(r.q[n][k]);
    e.insert(e.end(), {double(r.contacts[n]), r.flow_in[n], r.pressure_drop[n], r.orifice_velocity[n], double(r.seated[n])});
  }
  return e;
}

void unpack(const std::vector<double>& e, int K, LoopState& s, BodiesRunResult& r, const fs::path& file) {
  const std::size_t head = 1 + 11 * std::size_t(K) + 10;
  if (e.empty() || int(e[0]) != K || e.size() < head)
    throw std::runtime_error(file.string() + ": not a checkpoint of a run with " + std::to_string(K) + " bodies");
  const double* v = &e[1];
  for (int k = 0; k < K; ++k, v += 11) {
    s.mesh_q[k] = v[0], s.now[k] = {v[1], v[2], v[3]}, s.before[k] = {v[4], v[5], v[6]}, s.was_on_stop[k] = v[7] != 0;
    s.seat_angle[k] = v[8], s.seat_lever[k] = v[9], s.seat_sign[k] = int(v[10]);
  }
  s.pressure_phase = v[0] != 0, r.remeshes = int(v[1]), r.worst_iterations = int(v[2]);
  r.contact_active_steps = int(v[3]), r.stop_active_steps = int(v[4]), r.min_quality = v[5], r.min_gap = v[6];
  r.seats = int(v[7]), r.seat_releases = int(v[8]);
  const std::size_t n = std::size_t(v[9]), per_step = 6 + std::size_t(K);
  if (e.size() != head + per_step * n) throw std::runtime_error(file.string() + ": checkpoint is corrupt");
  v = &e[head];
  for (std::size_t i = 0; i < n; ++i, v += per_step) {
    r.time.push_back(v[0]);
    r.q.push_back(Eigen::Map<const Eigen::VectorXd>(v + 1, K));
    r.contacts.push_back(int(v[1 + K])), r.flow_in.push_back(v[2 + K]);
    r.pressure_drop.push_back(v[3 + K]), r.orifice_velocity.push_back(v[4 + K]), r.seated.push_back(int(v[5 + K]));
  }
}
}  // namespace

BodiesRunResult run_bodies(const BodiesRunParameters& p) {
  const auto start = std::chrono::steady_clock::now();
  const int K = static_cast<int>(p.setup.bodies.size());
  if (p.initial.size() != K || p.lower.size() != K || p.upper.size() != K || int(p.shapes.size()) != K)
    throw std::invalid_argument("run_bodies: initial, lower, upper and shapes need one entry per body");
  BodiesRunResult res;
  const fs::path ckfile = p.out.empty() ? fs::path() : p.out / "checkpoint.bin";
  LoopState st;
  st.mesh_q = p.initial, st.was_on_stop.assign(K, 0);
  st.seat_angle.assign(K, 0.0), st.seat_lever.assign(K, 0.0), st.seat_sign.assign(K, 0);
  st.now.assign(K, {}), st.before.assign(K, {});
  for (int k = 0; k < K; ++k) st.now[k] = st.before[k] = {p.initial[k], 0, 0};
  Checkpoint ck;
  if (p.restart) {
    if (ckfile.empty()) throw std::runtime_error("restart needs an output folder");
    ck = read_checkpoint(ckfile);
    unpack(ck.extra, K, st, res, ckfile);
    if (p.field_files) *p.field_files = ck.field_files;
  }
  auto& now = st.now;
  auto& before = st.before;
  auto coordinates = [&](const std::vector<physics::BodyState>& s) {
    Eigen::VectorXd q(K);
    for (int k = 0; k < K; ++k) q[k] = s[k].q;
    return q;
  };
  auto disc = p.restart ? std::make_unique<physics::HingedDiscretisation>(
                              p.setup, st.mesh_q, mesh::read_mesh_snapshot(checkpoint_mesh_file(p.out, res.remeshes)))
                        : std::make_unique<physics::HingedDiscretisation>(p.setup, st.mesh_q);
  bool mesh_saved = p.restart;
  double fingerprint = mesh_fingerprint(disc->mesh());  // of the mesh as generated
  Eigen::VectorXd xn, xnn, x;
  double t = 0, dt = p.dt, dt_prev = 0, wall_prior = 0;
  long factorizations_prior = 0;
  int step0 = 0;
  StepRegrowth regrowth;
  if (p.restart) {
    if (ck.x.size() != disc->size() ||
        std::abs(ck.mesh_fingerprint - fingerprint) > 1e-9 * std::abs(ck.mesh_fingerprint))
      throw std::runtime_error(ckfile.string() + ": checkpoint was written for another mesh or case");
    xn = ck.x, xnn = ck.x_previous, t = ck.time, dt = ck.dt, dt_prev = ck.dt_previous;
    regrowth = {ck.successes_since_cut, ck.regrow_wait, ck.regrown != 0};
    restore_counters(ck, res), step0 = ck.step;
    factorizations_prior = ck.factorizations, wall_prior = ck.wall_seconds;
    disc->hinged().move_mesh(coordinates(now));
  } else {
    xn = Eigen::VectorXd::Zero(disc->size());
    for (int k = 0; k < K; ++k) xn[disc->hinged().angle_dof(k)] = p.initial[k];
    xnn = xn;
  }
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
    cols.insert(cols.end(), {"contacts", "contact_force [N/m]", "contact_gap_min [m]", "stops", "seated", "remeshed", "nodes"});
    for (std::size_t k = 0; k < p.pressure_points.size(); ++k) cols.push_back("pressure_" + std::to_string(k) + " [Pa]");
    if (p.pressure_points.size() >= 2) cols.push_back("pressure_difference [Pa]");
    // What the indices are computed from, so a stopped run's can be recomputed from the file.
    cols.insert(cols.end(), {"flow_in [m2/s]", "orifice_velocity [m/s]"});
    const auto mode = p.restart ? io::CsvHistory::Mode::append : io::CsvHistory::Mode::truncate;
    if (p.restart) io::truncate_history(p.out / "history.csv", step0), io::truncate_history(p.out / "remeshes.csv", step0);
    history = std::make_unique<io::CsvHistory>(p.out, cols, mode);
    remesh_log = std::make_unique<io::CsvHistory>(
        p.out, std::vector<std::string>{"step", "time [s]", "quality_before", "quality_after", "nodes_before", "nodes_after"},
        mode, "remeshes.csv");
  }

  const double eps = 1e-12 * p.end;
  const io::ProgressLine progress(p.end, t);  // a restart's estimate is its own
  if (!p.restart && p.on_step) p.on_step(BodiesStep{0, 0.0, 0.0, xn, *disc, false, false});
  while (t < p.end - eps) {
    if (std::abs((p.end - t) - dt) > 1e-9 * dt) dt = std::min(dt, p.end - t);
    const Eigen::VectorXd q_now = coordinates(now), q_before = coordinates(before);
    Eigen::VectorXd predicted(K);
    for (int k = 0; k < K; ++k) predicted[k] = std::clamp(now[k].q + dt * now[k].qdot, p.lower[k], p.upper[k]);
    bool remeshed = false;
    if (const double quality = disc->quality_at(predicted); quality < p.remesh_quality) {
      const int nodes_before = disc->mesh().num_nodes();
      auto fresh = std::make_unique<physics::HingedDiscretisation>(p.setup, q_now);
      fingerprint = mesh_fingerprint(fresh->mesh());  // as generated (the transfer moves it)
      Eigen::VectorXd xn2 = fresh->transfer_from(*disc, xn, q_now), xnn2 = fresh->transfer_from(*disc, xnn, q_before);
      disc = std::move(fresh), xn = xn2, xnn = xnn2;
      contact = std::make_unique<LeafletsContact>(p, *disc);
      inlet = inlet_of(*disc);
      inflow_rate = rate_of(*disc);
      newton.invalidate_factorization();
      ++res.remeshes, remeshed = true;
      mesh_saved = false, st.mesh_q = q_now;
      if (remesh_log)
        remesh_log->row({double(res.steps + 1), t, quality, disc->quality_at(q_now), double(nodes_before),
                         double(disc->mesh().num_nodes())});
    }
    const auto Xn = disc->positions_at(q_now, q_now), Xnn = disc->positions_at(q_before, q_now);
    fem::DirichletConditions bc;
    fem::InequalityConstraints c;
    std::vector<double> held_reaction(K, 0.0);  // a held leaflet's contact force [N/m]
    bool cut_this_step = false;
    std::vector<int> stop_body;  // the body of each stop row
    double step_quality = 0;     // the mesh's quality at the converged angles
    for (int cuts = 0;; ++cuts) {
      std::vector<const physics::BodyTimeIntegrator*> ptrs;
      for (int k = 0; k < K; ++k) integrators[k].start_step(dt, dt_prev, now[k], before[k]), ptrs.push_back(&integrators[k]);
      physics::TimeLevels tl;
      tl.steady = false, tl.dt = dt, tl.time = t + dt;
      tl.bdf = fem::bdf_coefficients(p.scheme, dt, dt_prev);
      tl.previous = &xn, tl.before_previous = &xnn;
      contact->set.select_candidates(xn, dt);
      // A held leaflet is put exactly on its wall at every step: the angle it was accepted at,
      // and after a remesh the wall's new facets, leave its gap off by up to ~1e-8 m, which the
      // held (constant) rows could not correct. (Doing this only after remeshes fails
      // test_bodies_run's back-pressure case.)
      for (int k = 0; k < K; ++k)
        if (st.seat_sign[k]) st.seat_angle[k] = seat_on_wall(contact->set, xn, disc->hinged().angle_dof(k), k, st.seat_angle[k]);
      bc = disc->walls();
      // Switching the inlet's kind replaces its rows of the matrix: refactorize.
      const bool pressure_phase = p.inlet_pressure_phase && p.inlet_pressure_phase(t + dt);
      if (pressure_phase != st.pressure_phase) newton.invalidate_factorization();
      st.pressure_phase = pressure_phase;
      if (!pressure_phase)
        for (int node : inlet) {
          const Eigen::Vector2d u = p.inflow(disc->mesh().nodes[node], t + dt);
          bc.add(disc->space().velocity(node, 0), u[0]), bc.add(disc->space().velocity(node, 1), u[1]);
        }
      const fem::DirichletConditions free_bc = bc;  // without the held angles: for their reactions
      std::vector<int> held_dofs;
      for (int k = 0; k < K; ++k)
        if (st.seat_sign[k]) {
          held_dofs.push_back(disc->hinged().angle_dof(k));
          bc.add(held_dofs.back(), st.seat_angle[k]);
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
      contact->set.attach(c);
      if (!held_dofs.empty())
        c.relinearise = [inner = c.relinearise, held_dofs](const Eigen::VectorXd& v, fem::InequalityConstraints& cc) {
          inner(v, cc);
          strip_held(held_dofs, v, cc);
        };
      try {
        rep = newton.solve(
            x, disc->matrix(),
            [&](const Eigen::VectorXd& v, Eigen::VectorXd& F, fem::CscMatrix* J) { disc->hinged().assemble(v, F, J); }, &c);
      } catch (const std::runtime_error& e) {  // an inverted cell during the iteration
        rep.converged = false, rep.reason = e.what();
      }
      if (rep.converged && contact->set.moved_beyond_search(x))
        rep.converged = false, rep.reason = "contact: a leaflet point moved more than (search_distance - min_gap)/2";
      Eigen::VectorXd q_step(K);
      for (int k = 0; k < K; ++k) q_step[k] = x[disc->hinged().angle_dof(k)];
      step_quality = fail_step_on_folded_mesh(*disc, q_step, rep);
      count_newton_solve(res, rep);
      cut_this_step = cuts > 0;
      // A held leaflet's reaction, the residual of its moment balance: the wall can only push.
      // Pulled, it is released and the step solved again with its contact as a constraint.
      bool released = false;
      if (rep.converged && !held_dofs.empty()) {
        Eigen::VectorXd F(x.size());
        disc->hinged().set_dirichlet(&free_bc);
        disc->hinged().assemble(x, F, nullptr);
        disc->hinged().set_dirichlet(&bc);
        for (int k = 0; k < K; ++k) {
          if (!st.seat_sign[k]) continue;
          held_reaction[k] = F[disc->hinged().angle_dof(k)] * st.seat_sign[k] / st.seat_lever[k];
          if (held_reaction[k] < 0) st.seat_sign[k] = 0, released = true, ++res.seat_releases;
        }
      }
      if (released) {
        newton.invalidate_factorization();
        --cuts;  // not a failure: the same step with the leaflet free
        continue;
      }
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
      if (on_stop[k] && !st.was_on_stop[k]) now[k].qdot = now[k].qddot = 0, before[k] = now[k];
    }
    st.was_on_stop = on_stop;
    const Eigen::VectorXd q = coordinates(now);
    disc->hinged().move_mesh(q);
    int contacts = 0;
    double force = 0, gap = INFINITY;
    const int first_contact = c.size() - contact->set.candidates();
    const auto states = contact->set.accept_step(x, c, dt);
    for (std::size_t i = 0; i < states.size(); ++i) {
      const auto& s = states[i];
      contacts += s.force > 0, force += s.force, gap = std::min(gap, s.gap);
      // A leaflet pressed on a wall is held there from the next step on.
      const int k = s.surface;
      if (s.force > 0 && s.wall >= 0 && !st.seat_sign[k])
        for (const auto& [col, v] : c.rows[first_contact + int(i)])
          if (col == disc->hinged().angle_dof(k) && v != 0) {
            st.seat_sign[k] = v > 0 ? 1 : -1, st.seat_lever[k] = std::abs(v), st.seat_angle[k] = now[k].q;
            now[k].qdot = now[k].qddot = 0, before[k] = now[k];
            ++res.seats;
          }
    }
    std::vector<char> on_wall(K, 0);
    for (const auto& s : states)
      if (s.force > 0 && s.wall >= 0) on_wall[s.surface] = 1;
    int seated = 0;
    for (int k = 0; k < K; ++k) {
      if (held_reaction[k] > 0) ++contacts, force += held_reaction[k];
      seated += on_wall[k] || st.seat_sign[k] != 0;
    }
    xnn = xn, xn = x;
    dt_prev = dt, t += dt, ++res.steps;
    // After a cut, the step grows back (doubling) only once some steps have succeeded at its
    // size: a cut that came from the flow (a closing valve's jets) lasts a while.
    regrowth.after_step(cut_this_step, dt, p.dt);
    res.worst_iterations = std::max(res.worst_iterations, rep.iterations);
    res.min_quality = std::min(res.min_quality, step_quality);
    res.min_gap = std::min(res.min_gap, gap);
    res.contact_active_steps += contacts > 0, res.stop_active_steps += stops > 0;
    res.time.push_back(t), res.q.push_back(q), res.contacts.push_back(contacts), res.seated.push_back(seated);
    const ValveProbes probes = sample_valve_probes(disc->space(), x, p.pressure_points, p.orifice_point, *inflow_rate);
    res.flow_in.push_back(probes.flow_in);
    res.pressure_drop.push_back(probes.pressure_drop);
    res.orifice_velocity.push_back(probes.orifice_velocity);
    if (history) {
      const double inflow = probes.flow_in / inflow_rate->length();
      std::vector<double> row = {double(res.steps), t, dt_prev, double(rep.iterations), rep.residual_norms.back(), inflow};
      for (int k = 0; k < K; ++k) row.insert(row.end(), {now[k].q, now[k].q * 180 / M_PI, now[k].qdot});
      row.insert(row.end(), {double(contacts), force, gap, double(stops), double(seated), remeshed ? 1.0 : 0.0,
                             double(disc->mesh().num_nodes())});
      row.insert(row.end(), probes.pressures.begin(), probes.pressures.end());
      if (probes.pressures.size() >= 2) row.push_back(probes.pressure_drop);
      row.insert(row.end(), {probes.flow_in, probes.orifice_velocity});
      history->row(row);
    }
    const bool last = t >= p.end - eps;
    if (p.on_step) p.on_step(BodiesStep{res.steps, t, dt_prev, x, *disc, remeshed, last});
    if (!ckfile.empty() && p.checkpoint_every > 0 && (res.steps % p.checkpoint_every == 0 || last)) {
      Checkpoint ckp;
      ckp.time = t, ckp.dt = dt, ckp.dt_previous = dt_prev;
      ckp.successes_since_cut = regrowth.since_cut, ckp.regrow_wait = regrowth.wait, ckp.regrown = regrowth.regrown;
      ckp.mesh_fingerprint = fingerprint;
      save_counters(res, ckp);
      ckp.factorizations = factorizations_prior + newton.lu_statistics().factorizations;
      ckp.wall_seconds = wall_prior + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      ckp.x = xn, ckp.x_previous = xnn;
      if (p.field_files) ckp.field_files = *p.field_files;
      ckp.extra = pack(st, res);
      write_run_checkpoint(p.out, ckp, res.remeshes, mesh_saved, [&](const fs::path& f) {
        disc->hinged().move_mesh(st.mesh_q);  // its reference positions
        mesh::write_mesh_snapshot(f, disc->mesh());
        disc->hinged().move_mesh(q);
      });
    }
    if (p.progress_every > 0 && (res.steps % p.progress_every == 0 || last)) {
      const std::string line =
          progress.format(res.steps, t, rep.iterations, rep.residual_norms.back(), progress.elapsed_seconds());
      std::printf("%s  q =", line.c_str());
      for (int k = 0; k < K; ++k) std::printf(" %.2f", now[k].q * 180 / M_PI);
      std::printf(" deg  contacts %d  remeshes %d%s\n", contacts, res.remeshes, remeshed ? "  remeshed" : "");
      std::fflush(stdout);
    }
  }
  res.dofs = disc->size();
  res.factorizations = factorizations_prior + newton.lu_statistics().factorizations;
  res.wall_seconds = wall_prior + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace valvefsi::app
