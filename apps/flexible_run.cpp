#include "apps/flexible_run.hpp"

#include "apps/checkpoint.hpp"
#include "apps/io/csv_history.hpp"
#include "apps/run_loop_support.hpp"
#include "mesh/mesh_snapshot.hpp"
#include "mesh/point_locator.hpp"
#include "physics/contact_walls.hpp"
#include "physics/flow_functionals.hpp"
#include "physics/wall_shear_stress.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>
#include <stdexcept>

namespace valvefsi::app {
namespace {
namespace fs = std::filesystem;

std::vector<int> free_inlet_nodes(const FlexibleRunParameters& p, physics::FlexibleDiscretisation& d) {
  if (!p.inflow) return {};  // a pressure inlet
  return app::free_inlet_nodes(d.mesh(), p.inlet_group, d.flow().body_nodes(), p.setup.no_slip_groups);
}

// The leaflet's contact with the walls, rebuilt with every mesh (its walls are the mesh's
// facets, its surface the mesh's beam).
struct LeafletContact {
  physics::BeamLeafletSurface surface;
  physics::ContactSet set;
  LeafletContact(physics::FlexibleDiscretisation& d, const physics::ContactSettings& s, const std::string& group)
      : surface(d.beam()), set(s) {
    for (auto& w : physics::wall_polylines(d.mesh(), group)) set.add_wall(std::move(w));
    set.add_surface(&surface);
  }
};

// Checkpoint.extra: the mesh's reference angles, the beam's history, counters, the series.
void put(std::vector<double>& e, const Eigen::VectorXd& v) { e.insert(e.end(), v.data(), v.data() + v.size()); }
void put(std::vector<double>& e, const std::vector<Eigen::Vector2d>& v) {
  for (const auto& p : v) e.push_back(p[0]), e.push_back(p[1]);
}
constexpr int kPerStep = 12;

std::vector<double> pack(const Eigen::VectorXd& reference, const physics::BeamHistory& h, const FlexibleRunResult& r,
                         std::size_t next_profile) {
  std::vector<double> e = {double(reference.size())};
  put(e, reference), put(e, h.theta_n), put(e, h.theta_nn), put(e, h.rate_n), put(e, h.rate_nn);
  put(e, h.centre_n), put(e, h.centre_nn), put(e, h.velocity_n), put(e, h.velocity_nn);
  e.insert(e.end(), {double(r.remeshes), double(r.worst_iterations), r.min_quality, double(next_profile),
                     double(r.contact_active_steps), r.contact_force_max, double(r.time.size())});
  for (std::size_t k = 0; k < r.time.size(); ++k)
    e.insert(e.end(), {r.time[k], r.tip_x[k], r.tip_y[k], double(r.iterations[k]), r.wss_ventricular_avg[k],
                       r.wss_ventricular_max[k], r.wss_aortic_avg[k], r.wss_aortic_max[k], r.flow_in[k],
                       r.pressure_drop[k], r.orifice_velocity[k], double(r.contacts[k])});
  return e;
}

void unpack(const std::vector<double>& e, int N, Eigen::VectorXd& reference, physics::BeamHistory& h,
            FlexibleRunResult& r, std::size_t& next_profile, const fs::path& file) {
  const auto bad = [&] { return std::runtime_error(file.string() + ": not a checkpoint of this flexible-leaflet run"); };
  std::size_t k = 0;
  auto take = [&](int n) {
    if (k + n > e.size()) throw bad();
    Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(e.data() + k, n);
    k += n;
    return v;
  };
  auto points = [&](int n) {
    const Eigen::VectorXd v = take(2 * n);
    std::vector<Eigen::Vector2d> p(n);
    for (int i = 0; i < n; ++i) p[i] = v.segment<2>(2 * i);
    return p;
  };
  if (e.empty() || int(e[0]) != N) throw bad();
  k = 1;
  reference = take(N), h.theta_n = take(N), h.theta_nn = take(N), h.rate_n = take(N), h.rate_nn = take(N);
  h.centre_n = points(N), h.centre_nn = points(N), h.velocity_n = points(N), h.velocity_nn = points(N);
  const Eigen::VectorXd c = take(7);
  r.remeshes = int(c[0]), r.worst_iterations = int(c[1]), r.min_quality = c[2], next_profile = std::size_t(c[3]);
  r.contact_active_steps = int(c[4]), r.contact_force_max = c[5];
  const int n = int(c[6]);
  const Eigen::VectorXd series = take(kPerStep * n);
  if (k != e.size()) throw bad();
  for (int i = 0; i < n; ++i) {
    const double* v = series.data() + kPerStep * i;
    r.time.push_back(v[0]), r.tip_x.push_back(v[1]), r.tip_y.push_back(v[2]), r.iterations.push_back(int(v[3]));
    r.wss_ventricular_avg.push_back(v[4]), r.wss_ventricular_max.push_back(v[5]);
    r.wss_aortic_avg.push_back(v[6]), r.wss_aortic_max.push_back(v[7]);
    r.flow_in.push_back(v[8]), r.pressure_drop.push_back(v[9]), r.orifice_velocity.push_back(v[10]);
    r.contacts.push_back(int(v[11]));
  }
}
}  // namespace

FlexibleRunResult run_flexible(const FlexibleRunParameters& p) {
  const auto start = std::chrono::steady_clock::now();
  FlexibleRunResult res;
  const int N = p.setup.beam.segments;
  const fs::path ckfile = p.out.empty() ? fs::path() : p.out / "checkpoint.bin";
  std::size_t next_profile = 0;
  Checkpoint ck;
  Eigen::VectorXd reference = p.initial_angles;  // the angles the mesh in use was made at
  physics::BeamHistory beam_history;
  std::unique_ptr<physics::FlexibleDiscretisation> disc;
  if (p.restart) {
    if (ckfile.empty()) throw std::runtime_error("restart needs an output folder");
    ck = read_checkpoint(ckfile);
    unpack(ck.extra, N, reference, beam_history, res, next_profile, ckfile);
    if (p.field_files) *p.field_files = ck.field_files;
    disc = std::make_unique<physics::FlexibleDiscretisation>(p.setup, reference,
                                                             mesh::read_mesh_snapshot(checkpoint_mesh_file(p.out, res.remeshes)));
  } else {
    disc = std::make_unique<physics::FlexibleDiscretisation>(p.setup, p.initial_angles);
  }
  bool mesh_saved = p.restart;
  double fingerprint = mesh_fingerprint(disc->mesh());  // of the mesh as generated
  auto angles = [&](const Eigen::VectorXd& v) { return disc->beam().angles(v); };
  Eigen::VectorXd xn, xnn, x;
  double t = 0, dt = p.dt, dt_prev = 0, wall_prior = 0;
  long factorizations_prior = 0;
  int step0 = 0;
  if (p.restart) {
    if (ck.x.size() != disc->size() ||
        std::abs(ck.mesh_fingerprint - fingerprint) > 1e-9 * std::abs(ck.mesh_fingerprint))
      throw std::runtime_error(ckfile.string() + ": checkpoint was written for another mesh or case");
    xn = ck.x, xnn = ck.x_previous, t = ck.time, dt = ck.dt, dt_prev = ck.dt_previous;
    restore_counters(ck, res), step0 = ck.step;
    factorizations_prior = ck.factorizations, wall_prior = ck.wall_seconds;
    disc->beam().set_history(beam_history);
    disc->flow().move_mesh(angles(xn));
  } else {
    disc->beam().set_state(p.initial_angles);
    xn = Eigen::VectorXd::Zero(disc->size());
    xn.segment(disc->beam().offset(), N) = p.initial_angles;
    xnn = xn;
  }
  std::unique_ptr<io::CsvHistory> history, shape, remesh_log, newton_log, profiles;
  if (!p.out.empty()) {
    fs::create_directories(p.out);
    const auto mode = p.restart ? io::CsvHistory::Mode::append : io::CsvHistory::Mode::truncate;
    if (p.restart)
      for (const char* f : {"history.csv", "shape.csv", "remeshes.csv", "newton.csv", "wss_profiles.csv"})
        if (fs::exists(p.out / f)) io::truncate_history(p.out / f, step0);
    std::vector<std::string> cols = {"step", "time [s]", "dt [s]", "newton_iterations", "residual_norm",
                                     "inflow_velocity [m/s]", "tip_x [m]", "tip_y [m]", "root_angle [rad]",
                                     "tip_angle [rad]", "wss_ventricular_avg [Pa]", "wss_ventricular_max [Pa]",
                                     "wss_aortic_avg [Pa]", "wss_aortic_max [Pa]", "remeshed", "nodes"};
    for (std::size_t k = 0; k < p.pressure_points.size(); ++k) cols.push_back("pressure_" + std::to_string(k) + " [Pa]");
    if (p.pressure_points.size() >= 2) cols.push_back("pressure_difference [Pa]");
    if (p.contact) cols.insert(cols.end(), {"contacts", "contact_force [N/m]", "contact_gap_min [m]"});
    history = std::make_unique<io::CsvHistory>(p.out, cols, mode);
    std::vector<std::string> sc = {"step", "time [s]"};
    for (int i = 0; i <= N; ++i) sc.push_back("x" + std::to_string(i) + " [m]"), sc.push_back("y" + std::to_string(i) + " [m]");
    shape = std::make_unique<io::CsvHistory>(p.out, sc, mode, "shape.csv");
    remesh_log = std::make_unique<io::CsvHistory>(
        p.out, std::vector<std::string>{"step", "time [s]", "quality_before", "quality_after", "nodes_before", "nodes_after"},
        mode, "remeshes.csv");
    newton_log = std::make_unique<io::CsvHistory>(
        p.out, std::vector<std::string>{"step", "iteration", "residual_norm", "relative_residual"},
        mode, "newton.csv");
    if (!p.wss_profile_times.empty())
      profiles = std::make_unique<io::CsvHistory>(
          p.out, std::vector<std::string>{"step", "time [s]", "face (-1 ventricular, 1 aortic)", "s [m]", "wss [Pa]"},
          mode, "wss_profiles.csv");
  }
  auto shear_of = [&](physics::FlexibleDiscretisation& d) {
    return std::make_unique<physics::WallShearStress>(d.space(), p.setup.coupling.body_group, p.setup.fluid.viscosity);
  };
  auto shear = shear_of(*disc);
  auto inflow_of = [&](physics::FlexibleDiscretisation& d) {
    return std::make_unique<physics::BoundaryFlowRate>(d.space(), std::vector<std::string>{p.inlet_group});
  };
  auto inflow_rate = inflow_of(*disc);
  auto write_shape = [&](int step, double t, const Eigen::VectorXd& th) {
    if (!shape) return;
    std::vector<double> row = {double(step), t};
    for (const auto& j : disc->beam().joints(th)) row.push_back(j[0]), row.push_back(j[1]);
    shape->row(row);
  };
  std::vector<int> inlet = free_inlet_nodes(p, *disc);
  auto contact_of = [&](physics::FlexibleDiscretisation& d) {
    return p.contact ? std::make_unique<LeafletContact>(d, *p.contact, p.contact_group) : nullptr;
  };
  auto contact = contact_of(*disc);
  fem::InequalityConstraints constraints;
  fem::NewtonSolver newton(p.newton);
  fem::NewtonReport rep;
  rep.converged = true, rep.residual_norms = {0.0};
  if (!p.restart) {
    write_shape(0, 0, p.initial_angles);
    if (p.on_step) p.on_step(FlexibleStep{0, 0.0, 0.0, xn, *disc, rep, false, false});
  }
  const double eps = 1e-12 * p.end;
  while (t < p.end - eps) {
    if (std::abs((p.end - t) - dt) > 1e-9 * dt) dt = std::min(dt, p.end - t);
    bool remeshed = false;
    const Eigen::VectorXd th_n = angles(xn);
    const Eigen::VectorXd predicted = th_n + dt * disc->beam().history().rate_n;
    const double quality = disc->quality_at(predicted);
    if (quality < p.remesh_quality) {
      const int nodes_before = disc->mesh().num_nodes();
      auto fresh = std::make_unique<physics::FlexibleDiscretisation>(p.setup, th_n);
      fingerprint = mesh_fingerprint(fresh->mesh());  // as generated (the transfer moves it)
      reference = th_n, mesh_saved = false;
      fresh->beam().set_history(disc->beam().history());
      Eigen::VectorXd xn2 = fresh->transfer_from(*disc, xn), xnn2 = fresh->transfer_from(*disc, xnn);
      disc = std::move(fresh), xn = xn2, xnn = xnn2;
      inlet = free_inlet_nodes(p, *disc);
      shear = shear_of(*disc);
      inflow_rate = inflow_of(*disc);
      contact = contact_of(*disc);
      ++res.remeshes, remeshed = true;
      if (remesh_log)
        remesh_log->row({double(res.steps + 1), t, quality, disc->quality_at(th_n), double(nodes_before),
                         double(disc->mesh().num_nodes())});
      newton.invalidate_factorization();  // a new matrix (its pattern is analysed anew)
    }
    const auto Xn = disc->positions_at(th_n, th_n), Xnn = disc->positions_at(angles(xnn), th_n);
    fem::DirichletConditions bc;
    double step_quality = 0;  // the mesh's quality at the accepted shape
    for (int cuts = 0;; ++cuts) {
      disc->beam().start_step(p.scheme, dt, dt_prev);
      physics::TimeLevels tl;
      tl.steady = false, tl.dt = dt, tl.time = t + dt;
      tl.bdf = fem::bdf_coefficients(p.scheme, dt, dt_prev);
      tl.previous = &xn, tl.before_previous = &xnn;
      bc = disc->walls();
      const double U = p.inflow ? p.inflow(t + dt) : 0.0;
      for (int node : inlet) bc.add(disc->space().velocity(node, 0), U), bc.add(disc->space().velocity(node, 1), 0.0);
      disc->set_time(t + dt);
      disc->flow().set_dirichlet(&bc);
      disc->flow().start_step(tl, &Xn, &Xnn);
      x = xn;
      bc.set_values(x);
      constraints = fem::InequalityConstraints();
      if (contact) {
        contact->set.select_candidates(xn, dt);
        contact->set.attach(constraints);
      }
      try {
        rep = newton.solve(
            x, disc->matrix(),
            [&](const Eigen::VectorXd& v, Eigen::VectorXd& F, fem::CscMatrix* J) { disc->flow().assemble(v, F, J); },
            contact ? &constraints : nullptr);
      } catch (const std::runtime_error& e) {  // an inverted cell during the iteration
        rep.converged = false, rep.reason = e.what();
      }
      if (rep.converged && contact && contact->set.moved_beyond_search(x))
        rep.converged = false, rep.reason = "contact: a leaflet point moved more than (search_distance - min_gap)/2";
      step_quality = fail_step_on_folded_mesh(*disc, angles(x), rep);
      count_newton_solve(res, rep);
      if (rep.converged) break;
      cut_step_or_fail(res.steps + 1, t, cuts, p.max_step_cuts, dt, rep.reason, p.progress_every > 0, newton,
                       res.step_cuts);
    }
    disc->beam().accept_step(x);
    disc->flow().move_mesh(angles(x));
    int contacts = 0;
    double contact_force = 0, contact_gap = NAN;
    if (contact) {
      contact_gap = INFINITY;
      for (const auto& c : contact->set.accept_step(x, constraints, dt)) {
        contacts += c.force > 0, contact_force += c.force;
        contact_gap = std::min(contact_gap, c.gap);
      }
      res.contact_active_steps += contacts > 0;
      res.contact_force_max = std::max(res.contact_force_max, contact_force);
    }
    xnn = xn, xn = x;
    dt_prev = dt, t += dt, ++res.steps;
    dt = std::min(p.dt, 2 * dt);
    res.worst_iterations = std::max(res.worst_iterations, rep.iterations);
    const Eigen::VectorXd th = angles(x);
    res.min_quality = std::min(res.min_quality, step_quality);
    const Eigen::Vector2d tip = disc->beam().joints(th).back();
    res.time.push_back(t), res.tip_x.push_back(tip[0]), res.tip_y.push_back(tip[1]);
    res.iterations.push_back(rep.iterations);
    const auto samples = shear->samples(x, physics::segment_chain_faces(disc->beam().joints(th), p.setup.beam.thickness));
    const auto ls = physics::WallShearStress::summarise(samples);
    res.wss_ventricular_avg.push_back(ls.ventricular.average), res.wss_ventricular_max.push_back(ls.ventricular.maximum);
    res.wss_aortic_avg.push_back(ls.aortic.average), res.wss_aortic_max.push_back(ls.aortic.maximum);
    if (profiles && next_profile < p.wss_profile_times.size() && t >= p.wss_profile_times[next_profile] - eps) {
      for (const auto& s : samples)
        if (s.where.face != physics::LeafletFace::Neither)
          profiles->row({double(res.steps), t, s.where.face == physics::LeafletFace::Aortic ? 1.0 : -1.0, s.where.s, s.wss});
      while (next_profile < p.wss_profile_times.size() && t >= p.wss_profile_times[next_profile] - eps) ++next_profile;
    }
    const bool last = t >= p.end - eps;
    // The series of the indices, and the probes.
    const ValveProbes probes = sample_valve_probes(disc->space(), x, p.pressure_points, p.orifice_point, *inflow_rate);
    res.flow_in.push_back(probes.flow_in);
    res.pressure_drop.push_back(probes.pressure_drop);
    res.orifice_velocity.push_back(probes.orifice_velocity);
    res.contacts.push_back(contacts);
    if (history) {
      const double inflow = p.inflow ? p.inflow(t) : probes.flow_in / inflow_rate->length();
      std::vector<double> row = {double(res.steps), t, dt_prev, double(rep.iterations), rep.residual_norms.back(),
                                 inflow, tip[0], tip[1], th[0], th[N - 1], ls.ventricular.average,
                                 ls.ventricular.maximum, ls.aortic.average, ls.aortic.maximum, remeshed ? 1.0 : 0.0,
                                 double(disc->mesh().num_nodes())};
      row.insert(row.end(), probes.pressures.begin(), probes.pressures.end());
      if (probes.pressures.size() >= 2) row.push_back(probes.pressure_drop);
      if (contact) row.insert(row.end(), {double(contacts), contact_force, contact_gap});
      history->row(row);
    }
    write_shape(res.steps, t, th);
    if (newton_log)
      for (std::size_t k = 0; k < rep.residual_norms.size(); ++k)
        newton_log->row({double(res.steps), double(k), rep.residual_norms[k],
                         rep.residual_norms[k] / std::max(rep.residual_norms[0], 1e-300)});
    if (p.on_step) p.on_step(FlexibleStep{res.steps, t, dt_prev, x, *disc, rep, remeshed, last});
    if (!ckfile.empty() && p.checkpoint_every > 0 && (res.steps % p.checkpoint_every == 0 || last)) {
      Checkpoint c;
      c.time = t, c.dt = dt, c.dt_previous = dt_prev;
      c.mesh_fingerprint = fingerprint;
      save_counters(res, c);
      c.factorizations = factorizations_prior + newton.lu_statistics().factorizations;
      c.wall_seconds = wall_prior + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      c.x = xn, c.x_previous = xnn;
      if (p.field_files) c.field_files = *p.field_files;
      c.extra = pack(reference, disc->beam().history(), res, next_profile);
      write_run_checkpoint(p.out, c, res.remeshes, mesh_saved, [&](const fs::path& f) {
        disc->flow().move_mesh(reference);  // the mesh at its reference angles
        mesh::write_mesh_snapshot(f, disc->mesh());
        disc->flow().move_mesh(th);
      });
    }
    if (p.progress_every > 0 && (res.steps % p.progress_every == 0 || last))
      std::printf("step %d  t = %.4f s  tip (%.2f, %.2f) mm  newton %d  remeshes %d\n", res.steps, t, tip[0] * 1e3,
                  tip[1] * 1e3, rep.iterations, res.remeshes);
    if (p.progress_every > 0) std::fflush(stdout);
  }
  res.dofs = disc->size();
  res.factorizations = factorizations_prior + newton.lu_statistics().factorizations;
  res.wall_seconds = wall_prior + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace valvefsi::app
