#include "apps/hinged_run.hpp"

#include "apps/checkpoint.hpp"
#include "apps/io/csv_history.hpp"
#include "apps/run_loop_support.hpp"
#include "mesh/mesh_snapshot.hpp"
#include "mesh/point_locator.hpp"
#include "physics/flow_functionals.hpp"
#include "physics/wall_shear_stress.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <limits>
#include <set>
#include <stdexcept>

namespace valvefsi::app {
namespace {

namespace fs = std::filesystem;

// history.csv columns 6–11 for a prismatic body.
const std::array<std::string, 6> kSlideColumns = {"s [m]", "s [mm]", "s_dot [m/s]", "s_ddot [m/s2]",
                                                  "fluid_force [N/m]", "stop_force [N/m]"};

// Everything of the loop that a restart must restore, besides the two solution levels.
struct LoopState {
  double mesh_angle = 0;  // the angle the mesh in use was generated at
  physics::BodyState now, before;
  bool was_on_stop = false;
  std::size_t next_profile = 0;  // the next of wss_profile_times to write
};

// Checkpoint.extra layout: loop state, counters, then the per-step series.
std::vector<double> pack(const LoopState& s, const HingedRunResult& r) {
  std::vector<double> e = {s.mesh_angle, s.now.q, s.now.qdot, s.now.qddot, s.before.q, s.before.qdot,
                           s.before.qddot, double(s.was_on_stop), double(r.remeshes), double(r.stop_active_steps),
                           double(r.impacts), double(r.worst_iterations), r.min_quality, double(r.fluid_solves),
                           double(s.next_profile), double(r.time.size())};
  for (std::size_t k = 0; k < r.time.size(); ++k)
    e.insert(e.end(), {r.time[k], r.theta[k], r.pressure_difference[k], double(r.iterations[k]), r.wss_ventricular_avg[k],
                       r.wss_aortic_avg[k], r.flow_in[k], r.orifice_velocity[k], double(r.closed[k])});
  return e;
}

void unpack(const std::vector<double>& e, LoopState& s, HingedRunResult& r, const fs::path& file) {
  constexpr std::size_t head = 16;
  if (e.size() < head) throw std::runtime_error(file.string() + ": not a checkpoint of a hinged-body run");
  s.mesh_angle = e[0], s.now = {e[1], e[2], e[3]}, s.before = {e[4], e[5], e[6]}, s.was_on_stop = e[7] != 0;
  r.remeshes = int(e[8]), r.stop_active_steps = int(e[9]), r.impacts = int(e[10]), r.worst_iterations = int(e[11]);
  r.min_quality = e[12], r.fluid_solves = long(e[13]), s.next_profile = std::size_t(e[14]);
  const std::size_t n = std::size_t(e[15]);
  constexpr std::size_t per_step = 9;
  if (e.size() != head + per_step * n) throw std::runtime_error(file.string() + ": hinged-run checkpoint is corrupt");
  for (std::size_t k = 0; k < n; ++k) {
    const double* v = &e[head + per_step * k];
    r.time.push_back(v[0]), r.theta.push_back(v[1]), r.pressure_difference.push_back(v[2]);
    r.iterations.push_back(int(v[3]));
    r.wss_ventricular_avg.push_back(v[4]), r.wss_aortic_avg.push_back(v[5]);
    r.flow_in.push_back(v[6]), r.orifice_velocity.push_back(v[7]), r.closed.push_back(v[8] != 0);
  }
}

struct PartitionedStep {
  fem::CouplingReport report;
  std::vector<int> fluid_iterations;  // Newton iterations of each fluid solve
};

// One step of a partitioned mode: the fluid solved with the body's motion given by θ̈ (through
// the body's integrator, started for the step), the moment balance iterated outside it
// (fem::solve_partitioned). x: in, the start; out, the last fluid solution. rep: the step as
// one Newton report (all fluid iterations; the last solve's residual norms).
PartitionedStep solve_partitioned_step(const HingedRunParameters& p, const physics::BodyTimeIntegrator& body,
                                       double predictor, physics::HingedDiscretisation& disc, fem::NewtonSolver& newton,
                                       const fem::AssembleFn& assemble, Eigen::VectorXd& x, fem::NewtonReport& rep) {
  PartitionedStep out;
  const int th = disc.hinged().angle_dof();
  // The accelerations whose positions stay within the stops (θ rises with θ̈).
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  if (body.implicit()) {
    const double q0 = body.position_from_acceleration(0), qa = body.dposition_dacceleration();
    lo = (p.lower - q0) / qa, hi = (p.upper - q0) / qa;
  }
  fem::NewtonReport last;
  last.residual_norms = {0.0};
  int total = 0, backtracks = 0, retries = 0;  // summed over the fluid solves
  auto force = [&](double qddot) {
    const auto s = body.state_from_acceleration(qddot);
    disc.hinged().prescribe_motion(s.q, s.qdot);
    x[th] = s.q;
    last = newton.solve(x, disc.matrix(), assemble);
    total += last.iterations, backtracks += last.backtracks, retries += last.fresh_retries;
    out.fluid_iterations.push_back(last.iterations);
    if (!last.converged) throw std::runtime_error("the fluid solve did not converge: " + last.reason);
    return disc.hinged().fluid_moment(x);
  };
  out.report = fem::solve_partitioned(p.coupling, p.setup.hinge().inertia, predictor, force, lo, hi);
  disc.hinged().release_motion();
  rep = last;
  rep.iterations = total, rep.backtracks = backtracks, rep.fresh_retries = retries;
  rep.converged = out.report.converged;
  if (!rep.converged) rep.reason = "partitioned coupling: " + out.report.reason;
  return out;
}

}  // namespace

HingedRunResult run_hinged(const HingedRunParameters& p) {
  const auto start = std::chrono::steady_clock::now();
  HingedRunResult res;
  const fs::path ckfile = p.out.empty() ? fs::path() : p.out / "checkpoint.bin";
  LoopState st;
  st.mesh_angle = p.initial_angle;
  st.now = st.before = physics::BodyState{p.initial_angle, 0, 0};
  Checkpoint ck;
  if (p.restart) {
    if (ckfile.empty()) throw std::runtime_error("restart needs an output folder");
    ck = read_checkpoint(ckfile);
    unpack(ck.extra, st, res, ckfile);
    if (p.field_files) *p.field_files = ck.field_files;
  }
  std::unique_ptr<physics::HingedDiscretisation> disc;
  if (p.restart)
    disc = std::make_unique<physics::HingedDiscretisation>(p.setup, st.mesh_angle,
                                                           mesh::read_mesh_snapshot(checkpoint_mesh_file(p.out, res.remeshes)));
  else
    disc = std::make_unique<physics::HingedDiscretisation>(p.setup, st.mesh_angle);
  bool mesh_saved = p.restart;
  double fingerprint = mesh_fingerprint(disc->mesh());  // of the mesh as generated
  Eigen::VectorXd xn, xnn, x;
  double dt_prev = 0, t = 0, dt = p.dt, wall_prior = 0;
  long factorizations_prior = 0;
  int step0 = 0;
  if (p.restart) {
    if (ck.x.size() != disc->size() || std::abs(ck.mesh_fingerprint - fingerprint) >
                                           1e-9 * std::abs(ck.mesh_fingerprint))
      throw std::runtime_error(ckfile.string() + ": checkpoint was written for another mesh or case");
    xn = ck.x, xnn = ck.x_previous, t = ck.time, dt = ck.dt, dt_prev = ck.dt_previous;
    restore_counters(ck, res), step0 = ck.step;
    factorizations_prior = ck.factorizations, wall_prior = ck.wall_seconds;
    disc->hinged().move_mesh(st.now.q);
  } else {
    // Fluid at rest, body at rest at its initial angle.
    xn = Eigen::VectorXd::Zero(disc->size());
    xn[disc->hinged().angle_dof()] = p.initial_angle;
    xnn = xn;
  }
  const bool partitioned = p.coupling.mode != fem::CouplingMode::Monolithic;
  const bool prismatic = p.setup.hinge().prismatic;
  const double display = prismatic ? 1000.0 : 180 / M_PI;  // the second position column: mm or deg
  auto body = p.body_family ? physics::BodyTimeIntegrator::newmark(*p.body_family, partitioned)
                            : physics::BodyTimeIntegrator::bdf(p.scheme);
  fem::NewtonSolver newton(p.newton);
  std::unique_ptr<io::CsvHistory> history, remesh_log, newton_log, coupling_log, profiles;
  if (!p.out.empty()) {
    fs::create_directories(p.out);
    const auto mode = p.restart ? io::CsvHistory::Mode::append : io::CsvHistory::Mode::truncate;
    if (p.restart) io::truncate_history(p.out / "history.csv", step0), io::truncate_history(p.out / "remeshes.csv", step0);
    std::vector<std::string> columns = {"step", "time [s]", "dt [s]", "newton_iterations", "residual_norm",
                                        "inflow_velocity [m/s]", "theta [rad]", "theta [deg]", "theta_dot [rad/s]", "theta_ddot [rad/s2]",
                                        "fluid_moment [N m/m]", "stop_moment [N m/m]", "remeshed", "nodes"};
    if (prismatic)  // a slide: position s, its derivatives, the force along the axis
      std::copy(kSlideColumns.begin(), kSlideColumns.end(), columns.begin() + 6);
    for (std::size_t k = 0; k < p.pressure_points.size(); ++k) columns.push_back("pressure_" + std::to_string(k) + " [Pa]");
    if (p.pressure_points.size() >= 2) columns.push_back("pressure_difference [Pa]");
    if (p.leaflet_length > 0)
      for (const char* c : {"wss_ventricular_avg [Pa]", "wss_ventricular_max [Pa]", "wss_aortic_avg [Pa]", "wss_aortic_max [Pa]"})
        columns.push_back(c);
    history = std::make_unique<io::CsvHistory>(p.out, columns, mode);
    remesh_log = std::make_unique<io::CsvHistory>(
        p.out,
        std::vector<std::string>{"step", "time [s]", "theta [rad]", "quality_before", "quality_after", "nodes_before",
                                 "nodes_after"},
        mode, "remeshes.csv");
    if (p.restart) io::truncate_history(p.out / "newton.csv", step0);
    newton_log = std::make_unique<io::CsvHistory>(
        p.out, std::vector<std::string>{"step", "iteration", "residual_norm", "relative_residual"}, mode, "newton.csv");
    if (p.leaflet_length > 0 && !p.wss_profile_times.empty()) {
      if (p.restart) io::truncate_history(p.out / "wss_profiles.csv", step0);
      profiles = std::make_unique<io::CsvHistory>(
          p.out, std::vector<std::string>{"step", "time [s]", "face (-1 ventricular, 1 aortic)", "s [m]", "wss [Pa]"},
          mode, "wss_profiles.csv");
    }
    if (partitioned) {
      if (p.restart) io::truncate_history(p.out / "coupling.csv", step0);
      coupling_log = std::make_unique<io::CsvHistory>(
          p.out,
          prismatic ? std::vector<std::string>{"step", "time [s]", "dt [s]", "converged", "subiteration", "s_ddot [m/s2]",
                                               "s [m]", "fluid_force [N/m]", "residual [N/m]", "dF_dsddot [kg/m]",
                                               "fluid_newton_iterations"}
                    : std::vector<std::string>{"step", "time [s]", "dt [s]", "converged", "subiteration",
                                               "theta_ddot [rad/s2]", "theta [rad]", "fluid_moment [N m/m]",
                                               "residual [N m/m]", "dM_dthetaddot [kg m2/m]", "fluid_newton_iterations"},
          mode, "coupling.csv");
    }
  }
  // Inlet nodes that carry the inflow; per mesh, not per step.
  auto free_inlet_nodes = [&p](physics::HingedDiscretisation& d) {
    return app::free_inlet_nodes(d.mesh(), p.inlet_group, d.hinged().body_nodes(), p.setup.no_slip_groups);
  };
  std::vector<int> inlet_nodes = free_inlet_nodes(*disc);
  // Wall shear stress on the leaflet's faces: its edge/cell lookup is built once per mesh.
  auto shear_of = [&p](physics::HingedDiscretisation& d) {
    return p.leaflet_length > 0
               ? std::make_unique<physics::WallShearStress>(d.space(), p.setup.hinge().body_group, p.setup.fluid.viscosity)
               : nullptr;
  };
  auto wss = shear_of(*disc);
  auto inflow_of = [&p](physics::HingedDiscretisation& d) {
    return std::make_unique<physics::BoundaryFlowRate>(d.space(), std::vector<std::string>{p.inlet_group});
  };
  auto inflow_rate = inflow_of(*disc);
  fem::NewtonReport rep;
  rep.converged = true, rep.residual_norms = {0.0};
  if (!p.restart && p.on_step) p.on_step(HingedStep{0, 0.0, 0.0, xn, *disc, rep, st.now, 0, 0, 0, false, false, false});
  const double eps = 1e-12 * p.end;
  while (t < p.end - eps) {
    // The last step ends on `end` (unless it is within round-off of the step anyway, so a run
    // restarted from a shorter one's final checkpoint keeps the straight run's times).
    if (std::abs((p.end - t) - dt) > 1e-9 * dt) dt = std::min(dt, p.end - t);
    // Remesh at the current angle if the mesh moved to the predicted next angle would be
    // poor (the prediction is clamped to the stops).
    bool remeshed = false;
    const double predicted = std::clamp(st.now.q + dt * st.now.qdot, p.lower, p.upper);
    const double quality = disc->quality_at(predicted);
    if (quality < p.remesh_quality) {
      const int nodes_before = disc->mesh().num_nodes();
      auto fresh = std::make_unique<physics::HingedDiscretisation>(p.setup, st.now.q);
      fingerprint = mesh_fingerprint(fresh->mesh());  // as generated (the transfer moves it)
      Eigen::VectorXd xn2 = fresh->transfer_from(*disc, xn, st.now.q), xnn2 = fresh->transfer_from(*disc, xnn, st.before.q);
      disc = std::move(fresh), xn = xn2, xnn = xnn2;
      mesh_saved = false;
      st.mesh_angle = st.now.q;
      inlet_nodes = free_inlet_nodes(*disc);
      wss = shear_of(*disc);
      inflow_rate = inflow_of(*disc);
      ++res.remeshes;
      remeshed = true;
      const double after = disc->quality_at(st.now.q);
      if (remesh_log)
        remesh_log->row({double(res.steps + 1), t, st.now.q, quality, after, double(nodes_before),
                         double(disc->mesh().num_nodes())});
    }
    const int th = disc->hinged().angle_dof();

    fem::InequalityConstraints stops;  // θ − lower ≥ 0, upper − θ ≥ 0
    stops.rows = {{{th, 1.0}}, {{th, -1.0}}};
    stops.b = Eigen::Vector2d(p.lower, -p.upper);
    // Held by pointer in the coupling until the step's outputs are written: they live here.
    const auto Xn = disc->positions_at(st.now.q, st.now.q), Xnn = disc->positions_at(st.before.q, st.now.q);
    fem::DirichletConditions bc;
    PartitionedStep coupled;  // partitioned modes
    double step_quality = 0;  // the mesh's quality at the accepted angle
    for (int cuts = 0;; ++cuts) {
      body.start_step(dt, dt_prev, st.now, st.before);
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
      const auto assemble = [&](const Eigen::VectorXd& v, Eigen::VectorXd& F, fem::CscMatrix* J) {
        disc->hinged().assemble(v, F, J);
      };
      if (partitioned) {
        coupled = solve_partitioned_step(p, body, st.now.qddot, *disc, newton, assemble, x, rep);
        const auto& cr = coupled.report;
        res.fluid_solves += long(cr.history.size());
        // Every attempt, also those that fail (a diverging subiteration is the point of Table VII.4).
        if (coupling_log)
          for (std::size_t k = 0; k < cr.history.size(); ++k) {
            const auto& h = cr.history[k];
            coupling_log->row({double(res.steps + 1), t + dt, dt, double(cr.converged), double(k), h.qddot,
                               body.position_from_acceleration(h.qddot), h.force, h.residual, cr.derivative,
                               double(coupled.fluid_iterations[k])});
          }
      } else {
        try {
          rep = newton.solve(x, disc->matrix(), assemble, &stops);
        } catch (const std::runtime_error& e) {  // an inverted cell during the iteration
          rep.converged = false;
          rep.reason = e.what();
        }
        ++res.fluid_solves;
      }
      // A partitioned mode accepts the angle its last θ̈ gives: check that one.
      step_quality = fail_step_on_folded_mesh(
          *disc, partitioned ? body.position_from_acceleration(coupled.report.qddot) : x[th], rep);
      count_newton_solve(res, rep);
      if (rep.converged) break;
      cut_step_or_fail(res.steps + 1, t, cuts, p.max_step_cuts, dt, rep.reason, p.progress_every > 0, newton,
                       res.step_cuts);
    }
    double stop_moment = stops.lambda.size() ? stops.lambda[0] - stops.lambda[1] : 0.0;
    bool on_stop = stops.lambda.size() && stops.lambda.maxCoeff() > 0;
    const auto& cr = coupled.report;
    physics::BodyState next = partitioned ? body.state_from_acceleration(cr.qddot) : body.state(x[th]);
    if (partitioned) {
      stop_moment = cr.stop_force, on_stop = cr.on_lower || cr.on_upper;
      x[th] = next.q;  // the explicit mode accepts F/I after its solve: the angle follows it
    }
    disc->hinged().move_mesh(x[th]);
    const double moment = disc->hinged().fluid_moment(x);
    if (on_stop) ++res.stop_active_steps;
    st.before = st.now, st.now = next;
    xnn = xn, xn = x;
    dt_prev = dt, t += dt, ++res.steps;
    if (on_stop && !st.was_on_stop) {
      // Impact: inelastic (restitution 0). The body's velocity history is dropped and the
      // next step restarts with backward Euler; BDF2's memory of the approach velocity
      // would otherwise throw the leaflet back off the stop, step after step (chatter).
      st.now.qdot = st.now.qddot = 0;
      st.before = st.now;
      dt_prev = 0;
      ++res.impacts;
    }
    st.was_on_stop = on_stop;
    dt = std::min(p.dt, 2 * dt);
    res.worst_iterations = std::max(res.worst_iterations, rep.iterations);
    res.min_quality = std::min(res.min_quality, step_quality);
    const ValveProbes probes = sample_valve_probes(disc->space(), x, p.pressure_points, p.orifice_point, *inflow_rate);
    const auto& pressures = probes.pressures;
    res.orifice_velocity.push_back(probes.orifice_velocity);
    res.flow_in.push_back(probes.flow_in);
    res.closed.push_back(on_stop && st.now.q <= p.lower + 1e-9 * std::max(1.0, std::abs(p.lower)));
    physics::LeafletShear shear;
    if (wss) {
      const Eigen::Vector2d H = p.setup.hinge().hinge;
      const Eigen::Vector2d tip = H + p.leaflet_length * Eigen::Vector2d(std::sin(st.now.q), -std::cos(st.now.q));
      const auto samples = wss->samples(x, physics::segment_chain_faces({H, tip}, p.leaflet_thickness));
      shear = physics::WallShearStress::summarise(samples);
      const auto& times = p.wss_profile_times;
      if (profiles && st.next_profile < times.size() && t >= times[st.next_profile] - eps) {
        for (const auto& s : samples)
          if (s.where.face != physics::LeafletFace::Neither)
            profiles->row({double(res.steps), t, s.where.face == physics::LeafletFace::Aortic ? 1.0 : -1.0, s.where.s, s.wss});
        while (st.next_profile < times.size() && t >= times[st.next_profile] - eps) ++st.next_profile;
      }
    }
    res.wss_ventricular_avg.push_back(shear.ventricular.average), res.wss_aortic_avg.push_back(shear.aortic.average);
    const double dp = pressures.size() >= 2 ? pressures[0] - pressures[1] : NAN;
    res.time.push_back(t), res.theta.push_back(st.now.q), res.pressure_difference.push_back(dp);
    res.iterations.push_back(rep.iterations);
    const bool last = t >= p.end - eps;
    if (history) {
      std::vector<double> row = {double(res.steps), t, dt_prev, double(rep.iterations), rep.residual_norms.back(),
                                 p.inflow(t), st.now.q, st.now.q * display, st.now.qdot, st.now.qddot, moment, stop_moment,
                                 remeshed ? 1.0 : 0.0, double(disc->mesh().num_nodes())};
      row.insert(row.end(), pressures.begin(), pressures.end());
      if (pressures.size() >= 2) row.push_back(dp);
      if (p.leaflet_length > 0)
        row.insert(row.end(), {shear.ventricular.average, shear.ventricular.maximum, shear.aortic.average, shear.aortic.maximum});
      history->row(row);
    }
    if (newton_log)
      for (std::size_t k = 0; k < rep.residual_norms.size(); ++k)
        newton_log->row({double(res.steps), double(k), rep.residual_norms[k],
                         rep.residual_norms[k] / std::max(rep.residual_norms[0], 1e-300)});
    if (p.on_step)
      p.on_step(HingedStep{res.steps, t, dt_prev, x, *disc, rep, st.now, moment, stop_moment, dp, on_stop, remeshed, last});
    if (!ckfile.empty() && p.checkpoint_every > 0 && (res.steps % p.checkpoint_every == 0 || last)) {
      Checkpoint c;
      c.time = t, c.dt = dt, c.dt_previous = dt_prev;
      c.mesh_fingerprint = fingerprint;
      save_counters(res, c);
      c.factorizations = factorizations_prior + newton.lu_statistics().factorizations;
      c.wall_seconds = wall_prior + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      c.x = xn, c.x_previous = xnn;
      if (p.field_files) c.field_files = *p.field_files;
      c.extra = pack(st, res);
      write_run_checkpoint(p.out, c, res.remeshes, mesh_saved, [&](const fs::path& f) {
        disc->hinged().move_mesh(st.mesh_angle);  // its reference positions
        mesh::write_mesh_snapshot(f, disc->mesh());
        disc->hinged().move_mesh(st.now.q);
      });
    }
    if (p.progress_every > 0 && (res.steps % p.progress_every == 0 || last))
      std::printf("step %d  t = %.4f s  %s = %.2f %s  newton %d  remeshes %d\n", res.steps, t, prismatic ? "s" : "theta",
                  st.now.q * display, prismatic ? "mm" : "deg", rep.iterations, res.remeshes);
  }
  res.dofs = disc->size();
  res.factorizations = factorizations_prior + newton.lu_statistics().factorizations;  // a new mesh's pattern is analysed anew
  res.wall_seconds =
      wall_prior + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace valvefsi::app
