#include "apps/flow_run.hpp"

#include "apps/boundary_data.hpp"
#include "apps/case_mesh.hpp"
#include "apps/checkpoint.hpp"
#include "apps/flow_fields.hpp"
#include "apps/io/csv_history.hpp"
#include "apps/io/progress_line.hpp"
#include "apps/io/pvd_collection.hpp"
#include "apps/io/summary_json.hpp"
#include "apps/shedding_statistics.hpp"
#include "fem/dirichlet.hpp"
#include "fem/newton.hpp"
#include "physics/backflow_stabilisation.hpp"
#include "physics/flow_functionals.hpp"
#include "physics/navier_stokes.hpp"

#include <chrono>
#include <memory>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace valvefsi::app {
namespace fs = std::filesystem;
using cases::CaseConfig;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string format_point(const std::array<double, 2>& p) {
  char b[64];
  std::snprintf(b, sizeof b, "(%g, %g)", p[0], p[1]);
  return b;
}

// Quantities written per step.
struct Observables {
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  double cd = NAN, cl = NAN;
  std::vector<double> pressures;
  double dp = NAN;
};

class FlowRun {
 public:
  FlowRun(const CaseConfig& config, const RunOptions& opt)
      : cfg_(config), opt_(opt), mesh_(build_case_mesh(config)), space_(mesh_, layout_),
        ns_(space_, {config.fluid.density, config.fluid.viscosity, config.fluid.supg}),
        newton_({config.newton.rtol, config.newton.atol, config.newton.max_iterations, 1e8,
                config.newton.reuse_factorization, config.newton.reuse_contraction, config.newton.max_backtracks}) {
    std::vector<std::vector<int>> groups;
    ns_.add_couplings(groups);
    for (const auto& b : config.boundaries)
      if (b.type == cases::BoundaryType::DoNothing && b.backflow_stabilisation > 0)
        backflow_.push_back(std::make_unique<physics::BackflowStabilisation>(
            space_, std::vector<std::string>{b.name}, config.fluid.density, b.backflow_stabilisation));
    J_ = fem::CscMatrix::from_couplings(layout_.total(), groups);
    if (!cfg_.forces.boundary.empty()) force_nodes_ = mesh_.nodes_on(mesh_.tag(cfg_.forces.boundary));
    for (std::size_t k = 0; k < cfg_.forces.pressure_points.size(); ++k) {
      const auto& p = cfg_.forces.pressure_points[k];
      auto at = mesh::locate(mesh_, Eigen::Vector2d(p[0], p[1]));
      if (!at)
        throw cases::CaseError(cfg_.file.string(), "forces.pressure_points",
                               "point " + format_point(p) + " lies outside the mesh");
      probes_.push_back(*at);
    }
    for (const auto& n : mesh_.nodes) fingerprint_ += n[0] + 0.5 * n[1];
  }

  void run() {
    fs::create_directories(opt_.out);
    fs::remove(opt_.out / "summary.json");
    {
      std::ofstream(opt_.out / "case.toml") << cases::to_toml(cfg_);
    }
    try {
      if (cfg_.time.scheme == cases::TimeScheme::Steady)
        run_steady();
      else
        run_unsteady();
    } catch (const std::exception& e) {
      summary_.set("status", "failed");
      summary_.set("error", std::string(e.what()));
      fill_common_summary();
      summary_.write(opt_.out / "summary.json");
      throw;
    }
  }

 private:
  fem::AssembleFn assembler() {
    return [this](const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) {
      F.setZero(x.size());
      if (J) J->set_zero();
      ns_.add(x, F, J);
      for (const auto& t : backflow_) t->add(x, F, J);
      bc_.apply(x, F, J);
    };
  }

  Observables observe(const Eigen::VectorXd& x) {
    Observables o;
    Eigen::VectorXd R = Eigen::VectorXd::Zero(x.size());
    ns_.add(x, R, nullptr);  // unreduced residual: the reactions
    const double rho = cfg_.fluid.density, U = cfg_.forces.reference_velocity, L = cfg_.forces.reference_length;
    if (!force_nodes_.empty()) {
      o.force = physics::boundary_force(space_, R, force_nodes_);
      o.cd = 2 * o.force[0] / (rho * U * U * L);
      o.cl = 2 * o.force[1] / (rho * U * U * L);
    }
    for (const auto& p : probes_) o.pressures.push_back(physics::pressure_at(space_, x, p));
    if (o.pressures.size() >= 2) o.dp = o.pressures[0] - o.pressures[1];
    return o;
  }

  std::vector<std::string> history_columns() const {
    std::vector<std::string> c = {"step", "time [s]", "dt [s]", "newton_iterations", "residual_norm",
                                  "drag [N/m]", "lift [N/m]", "drag_coefficient", "lift_coefficient"};
    for (std::size_t k = 0; k < probes_.size(); ++k) c.push_back("pressure_" + std::to_string(k) + " [Pa]");
    c.push_back("pressure_difference [Pa]");
    return c;
  }

  void history_row(io::CsvHistory& h, int step, double t, double dt, const fem::NewtonReport& rep,
                   const Observables& o) {
    std::vector<double> row = {double(step), t, dt, double(rep.iterations), rep.residual_norms.back(),
                               o.force[0], o.force[1], o.cd, o.cl};
    row.insert(row.end(), o.pressures.begin(), o.pressures.end());
    row.push_back(o.dp);
    h.row(row);
  }

  std::string write_fields(const Eigen::VectorXd& x, int step) { return write_flow_fields(opt_.out, step, space_, x); }

  void fill_common_summary() {
    summary_.set("case", cfg_.name);
    summary_.set("dofs", layout_.total());
    summary_.set("cells", mesh_.num_cells());
    summary_.set("newton_iterations", newton_iterations_);
    summary_.set("factorizations", factorizations_prior_ + newton_.lu_statistics().factorizations);
    summary_.set("assembly_seconds", assembly_seconds_);
    summary_.set("factorization_seconds", newton_.lu_statistics().factor_seconds);
    summary_.set("solve_seconds", newton_.lu_statistics().solve_seconds);
    summary_.set("lu_nonzeros", newton_.lu_statistics().lu_nonzeros);
    summary_.set("lu_flops", newton_.lu_statistics().flops);
    summary_.set("umfpack_strategy", newton_.lu_statistics().strategy_used);
    summary_.set("wall_seconds", wall_prior_ + seconds_since(start_));
  }

  void run_steady() {
    flow_dirichlet(cfg_, space_, 0.0, bc_);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(layout_.total());
    bc_.set_values(x);
    ns_.set_time_levels(physics::TimeLevels{});
    const auto rep = solve(x);
    if (!rep.converged) throw RunError("steady solve: Newton failed: " + rep.reason);
    newton_iterations_ += rep.iterations;
    const auto o = observe(x);
    io::CsvHistory history(opt_.out, history_columns());
    history_row(history, 1, 0.0, 0.0, rep, o);
    io::PvdCollection pvd(opt_.out / "fields.pvd");
    pvd.add(0.0, write_fields(x, 1));
    if (!opt_.quiet) {
      std::printf("steady: %d Newton iterations, |F| %.2e -> %.2e\n", rep.iterations, rep.residual_norms.front(),
                  rep.residual_norms.back());
      for (std::size_t k = 0; k < rep.residual_norms.size(); ++k)
        std::printf("  newton %zu  |F| = %.3e\n", k, rep.residual_norms[k]);
    }
    summary_.set("status", "completed");
    summary_.set("drag_coefficient", o.cd);
    summary_.set("lift_coefficient", o.cl);
    summary_.set("pressure_difference", o.dp);
    summary_.set("drag", o.force[0]);
    summary_.set("lift", o.force[1]);
    fill_common_summary();
    summary_.write(opt_.out / "summary.json");
  }

  fem::NewtonReport solve(Eigen::VectorXd& x) {
    const auto t0 = std::chrono::steady_clock::now();
    const double factor0 = newton_.lu_statistics().factor_seconds + newton_.lu_statistics().solve_seconds;
    auto rep = newton_.solve(x, J_, assembler());
    assembly_seconds_ += seconds_since(t0) - (newton_.lu_statistics().factor_seconds +
                                              newton_.lu_statistics().solve_seconds - factor0);
    return rep;
  }

  void run_unsteady() {
    const auto& tc = cfg_.time;
    const fem::BdfOrder order = tc.scheme == cases::TimeScheme::BDF2 ? fem::BdfOrder::Two : fem::BdfOrder::One;
    const fs::path ckfile = opt_.out / "checkpoint.bin";

    Checkpoint st;
    st.dt = tc.dt;
    st.x = Eigen::VectorXd::Zero(layout_.total());  // the flow starts from rest
    st.x_previous = st.x;
    if (opt_.restart) {
      try {
        st = read_checkpoint(ckfile);
      } catch (const std::exception& e) {
        throw RunError(e.what());
      }
      if (st.x.size() != layout_.total() || std::abs(st.mesh_fingerprint - fingerprint_) > 1e-9 * std::abs(fingerprint_))
        throw RunError(ckfile.string() + ": checkpoint was written for another mesh or case");
      io::truncate_history(opt_.out / "history.csv", st.step);
      newton_iterations_ = st.newton_iterations;
      factorizations_prior_ = st.factorizations;
      wall_prior_ = st.wall_seconds;
      reload_series(opt_.out / "history.csv");
      if (!opt_.quiet) std::printf("restart from step %d, t = %.6g s\n", st.step, st.time);
    }
    io::CsvHistory history(opt_.out, history_columns(),
                           opt_.restart ? io::CsvHistory::Mode::append : io::CsvHistory::Mode::truncate);
    io::PvdCollection pvd(opt_.out / "fields.pvd");
    for (const auto& [t, f] : st.field_files) pvd.add(t, f);
    if (!opt_.restart) {
      st.field_files.emplace_back(0.0, write_fields(st.x, 0));
      pvd.add(0.0, st.field_files.back().second);
    }
    io::ProgressLine progress(tc.end, st.time);

    const double eps = 1e-12 * tc.end;
    Eigen::VectorXd x;
    while (st.time < tc.end - eps) {
      double dt = std::min(st.dt, tc.end - st.time);
      int cuts = 0;
      fem::NewtonReport rep;
      while (true) {
        physics::TimeLevels tl;
        tl.steady = false;
        tl.dt = dt;
        tl.time = st.time + dt;
        tl.bdf = fem::bdf_coefficients(order, dt, st.dt_previous);
        tl.previous = &st.x;
        tl.before_previous = &st.x_previous;
        ns_.set_time_levels(tl);
        flow_dirichlet(cfg_, space_, st.time + dt, bc_);
        // The mass term a0/Δt changes with Δt and with the BDF order: a held factorization
        // is then of another operator.
        const double a0dt = tl.bdf.a[0] / dt;
        if (a0dt != last_a0dt_) newton_.invalidate_factorization(), last_a0dt_ = a0dt;
        // Linear extrapolation of the last two levels as the initial guess: it starts
        // Newton O(Δt²) from the solution instead of O(Δt), saving about one iteration.
        x = st.x;
        if (st.dt_previous > 0) x += (dt / st.dt_previous) * (st.x - st.x_previous);
        bc_.set_values(x);
        rep = solve(x);
        newton_iterations_ += rep.iterations;
        if (rep.converged) break;
        if (++cuts > tc.max_step_cuts)
          throw RunError("step " + std::to_string(st.step + 1) + " at t = " + std::to_string(st.time) +
                         " s: Newton failed after " + std::to_string(tc.max_step_cuts) +
                         " step cuts (dt = " + std::to_string(dt) + " s): " + rep.reason);
        ++st.step_cuts;
        if (!opt_.quiet)
          std::printf("step %d at t = %.6g s: %s; retrying with dt = %.4g s\n", st.step + 1, st.time,
                      rep.reason.c_str(), dt / 2);
        dt /= 2;
        st.successes_since_cut = 0;
      }
      // Accept the step. After a cut, grow back towards the case's dt once two steps pass.
      st.x_previous = st.x;
      st.x = x;
      st.dt_previous = dt;
      st.time += dt;
      ++st.step;
      st.dt = dt;
      if (dt < tc.dt && ++st.successes_since_cut >= 2) st.dt = std::min(tc.dt, 2 * dt), st.successes_since_cut = 0;
      if (std::abs(st.time - tc.end) <= eps) st.dt = std::max(st.dt, tc.dt);

      const auto o = observe(st.x);
      history_row(history, st.step, st.time, dt, rep, o);
      record(st.time, o);
      const bool last = st.time >= tc.end - eps;
      if ((cfg_.output.fields_every > 0 && st.step % cfg_.output.fields_every == 0) || last) {
        st.field_files.emplace_back(st.time, write_fields(st.x, st.step));
        pvd.add(st.time, st.field_files.back().second);
      }
      if (st.step % cfg_.output.checkpoint_every == 0 || last) {
        st.newton_iterations = newton_iterations_;
        st.factorizations = factorizations_prior_ + newton_.lu_statistics().factorizations;
        st.wall_seconds = wall_prior_ + seconds_since(start_);
        st.mesh_fingerprint = fingerprint_;
        write_checkpoint(ckfile, st);
      }
      if (!opt_.quiet && (st.step % cfg_.output.progress_every == 0 || last))
        progress.print(std::cout, st.step, st.time, rep.iterations, rep.residual_norms.back());
    }

    summary_.set("status", "completed");
    summary_.set("steps", st.step);
    summary_.set("step_cuts", st.step_cuts);
    summary_.set("end_time", st.time);
    if (!t_.empty()) {
      std::size_t kd = 0, kl = 0;
      for (std::size_t k = 0; k < t_.size(); ++k) {
        if (cd_[k] > cd_[kd]) kd = k;
        if (cl_[k] > cl_[kl]) kl = k;
      }
      summary_.set("drag_coefficient_max", cd_[kd]);
      summary_.set("t_drag_coefficient_max", t_[kd]);
      summary_.set("lift_coefficient_max", cl_[kl]);
      summary_.set("t_lift_coefficient_max", t_[kl]);
      summary_.set("pressure_difference_final", dp_.back());
      // A shedding period means something only under a steady inflow (constant, or ramped
      // to a constant); under a time-varying inflow (2D-3) it is not reported.
      bool steady_inflow = true;
      for (const auto& b : cfg_.boundaries)
        if (b.type == cases::BoundaryType::Velocity && b.time_function == cases::TimeFunction::Sine)
          steady_inflow = false;
      const auto ps = steady_inflow ? periodic_stats(t_, cd_, cl_, dp_) : PeriodicStats{};
      if (ps.found) {
        summary_.set("lift_period", ps.period);
        summary_.set("strouhal_number", cfg_.forces.reference_length / (ps.period * cfg_.forces.reference_velocity));
        summary_.set("drag_coefficient_max_last_period", ps.cd_max);
        summary_.set("lift_coefficient_max_last_period", ps.cl_max);
        summary_.set("pressure_difference_max_last_period", ps.dp_max);
      }
    }
    fill_common_summary();
    summary_.write(opt_.out / "summary.json");
  }

  void record(double t, const Observables& o) {
    t_.push_back(t), cd_.push_back(o.cd), cl_.push_back(o.cl), dp_.push_back(o.dp);
  }

  // After a restart, the time series of the steps before it come from history.csv.
  void reload_series(const fs::path& file) {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::vector<double> v;
      std::stringstream ss(line);
      std::string cell;
      while (std::getline(ss, cell, ',')) v.push_back(cell == "nan" ? NAN : std::stod(cell));
      if (v.size() < 10) continue;
      Observables o;
      o.cd = v[7], o.cl = v[8], o.dp = v.back();
      record(v[1], o);
    }
  }

  const CaseConfig& cfg_;
  RunOptions opt_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  mesh::Mesh mesh_;
  fem::BlockLayout layout_;
  physics::TaylorHoodSpace space_;
  physics::NavierStokes ns_;
  std::vector<std::unique_ptr<physics::BackflowStabilisation>> backflow_;  // stabilised outlets
  fem::NewtonSolver newton_;
  fem::CscMatrix J_;
  fem::DirichletConditions bc_;
  std::vector<int> force_nodes_;
  std::vector<mesh::CellPoint> probes_;
  double fingerprint_ = 0;
  io::SummaryJson summary_;
  long newton_iterations_ = 0, factorizations_prior_ = 0;
  double wall_prior_ = 0, assembly_seconds_ = 0;
  double last_a0dt_ = 0;
  std::vector<double> t_, cd_, cl_, dp_;
};

}  // namespace

void run_flow_case(const CaseConfig& config, const RunOptions& options) {
  FlowRun(config, options).run();
}

}  // namespace valvefsi::app
