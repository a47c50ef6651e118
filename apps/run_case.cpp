#include "apps/run_case.hpp"

#include "apps/boundary_data.hpp"
#include "apps/case_identity.hpp"
#include "apps/io/folder_lock.hpp"
#include "apps/output/csv_observers.hpp"
#include "apps/output/field_observer.hpp"
#include "apps/output/progress_observer.hpp"
#include "fem/mpi_ranks.hpp"
#include "fem/threads.hpp"
#include "solver/interruption.hpp"

#include <fstream>

namespace valvefsi::app {
namespace fs = std::filesystem;

fem::NewtonSettings newton_settings(const cases::CaseConfig& c) {
  fem::NewtonSettings s{c.newton.rtol, c.newton.atol, c.newton.max_iterations, 1e8, c.newton.reuse_factorization,
                        c.newton.reuse_contraction};
  s.acceleration_depth = c.newton.anderson_depth;
  s.refactorization_cost = c.newton.refactorization_cost;
  s.max_backtracks = c.newton.max_backtracks;
  s.petsc = c.linear_solver.type == cases::LinearSolverType::Petsc;
  s.petsc_options = c.linear_solver.petsc_options;
  return s;
}

solver::StepperSettings stepper_settings(const cases::CaseConfig& c, const RunOptions& opt, solver::Predictor predictor) {
  solver::StepperSettings s;
  s.steady = c.time.scheme == cases::TimeScheme::Steady;
  s.order = c.time.scheme == cases::TimeScheme::BDF2 ? fem::BdfOrder::Two : fem::BdfOrder::One;
  s.dt = c.time.dt, s.end = c.time.end, s.max_step_cuts = c.time.max_step_cuts;
  s.newton = newton_settings(c);
  s.predictor = predictor;
  s.checkpoint_every = c.output.checkpoint_every;
  s.checkpoint = opt.out / "checkpoint.bin";
  // A located impact's impulse step and the steps after it: solver/time_stepper.hpp (event_step).
  s.ramp_after_impacts = c.time.locate_impacts && c.body.present;
  if (c.time.land_on_kinks) s.next_kink = [c](double t) { return app::next_kink(c, t); };
  s.event_grading = c.time.event_grading;
  s.remesh_grading = c.mesh_motion.remesh_grading;
  s.adaptive = {c.time.adaptive, c.time.tolerance, c.time.dt_min > 0 ? c.time.dt_min : c.time.dt / 1000,
                c.time.dt_max > 0 ? c.time.dt_max : 10 * c.time.dt};
  return s;
}

namespace {
void set_counters(io::SummaryJson& s, solver::TransientProblem& p, const solver::RunStatistics& r, bool adaptive) {
  s.set("dofs", p.matrix().size());
  s.set("cells", solver::cells(p.flow_space()));
  s.set("steps", r.steps);
  s.set("end_time", r.end_time);
  s.set("step_cuts", r.step_cuts);
  if (adaptive) s.set("error_rejections", r.error_rejections), s.set("error_floor_steps", r.error_floor_steps);
  if (p.can_remesh()) s.set("remeshes", r.remeshes);
  for (const auto& v : p.counters()) {
    if (v.integer) s.set(v.name, static_cast<long>(v.value));
    else s.set(v.name, v.value);
  }
  s.set("newton_iterations", r.newton_iterations);
  s.set("worst_newton_iterations", r.worst_newton_iterations);
  s.set("newton_backtracks", r.newton_backtracks);      // step halvings (newton.max_backtracks)
  s.set("newton_fresh_retries", r.newton_fresh_retries);  // iterations redone on a fresh plain Jacobian
  s.set("fluid_solves", r.newton_solves);
  s.set("factorizations", r.factorizations);
  s.set("wall_seconds", r.wall_seconds);
  s.set("threads", fem::thread_count());  // of the assembly (--threads); the results do not depend on it
  s.set("assembly_seconds", r.assembly_seconds);
  s.set("factorization_seconds", r.factor_seconds);
  s.set("solve_seconds", r.solve_seconds);
  // The rest of the profile (with assembly, factorization and solves above; mesh motion is in
  // the assembly): wall = their sum + other.
  s.set("constraint_seconds", r.constraint_seconds);
  s.set("remesh_seconds", r.remesh_seconds);
  s.set("output_seconds", r.output_seconds);
  s.set("checkpoint_seconds", r.checkpoint_seconds);
  s.set("symbolic_seconds", r.symbolic_seconds);
  s.set("other_seconds", r.wall_seconds - r.assembly_seconds - r.factor_seconds - r.solve_seconds - r.symbolic_seconds -
                             r.constraint_seconds - r.remesh_seconds - r.output_seconds - r.checkpoint_seconds);
  s.set("lu_nonzeros", r.lu.lu_nonzeros);
  s.set("lu_flops", r.lu.flops);
  s.set("umfpack_strategy", r.lu.strategy_used);
}
}  // namespace

namespace {
// Under mpirun every rank steps the same problem and only rank 0 writes (fem/mpi_ranks.hpp):
// the others keep no checkpoint, observe nothing and write no summary. A restart reads rank 0's
// checkpoint on every rank: each holds the whole state, and rank 0 cannot write the next one
// before every rank has read it, since the first step's factorization waits for all of them.
void run_problem_quietly(solver::TransientProblem& problem, solver::StepperSettings settings,
                         solver::StopCriterion* until, bool restart) {
  settings.checkpoint_every = 0;
  solver::TimeStepper stepper(problem, settings);
  if (until) stepper.set_stop_criterion(*until);
  stepper.run(restart);
}
}  // namespace

void run_problem(solver::TransientProblem& problem, const solver::StepperSettings& settings,
                 const cases::CaseConfig& config, const RunOptions& options, const Summarise& summarise,
                 solver::StopCriterion* until) {
  CaseIdentity identity(config);
  // A checkpoint of another case is refused before anything of the folder is touched, on every
  // rank alike (none may be left waiting for the others' first step).
  if (options.restart && fs::exists(settings.checkpoint))
    identity.check(solver::CheckpointReader(settings.checkpoint), options.force);
  if (fem::ranks().rank > 0) return run_problem_quietly(problem, settings, until, options.restart);
  const io::FolderLock lock(options.out);  // one run per folder
  fs::remove(options.out / "summary.json");
  std::ofstream(options.out / "case.toml") << cases::to_toml(config);
  solver::TimeStepper stepper(problem, settings);
  if (until) stepper.set_stop_criterion(*until);
  CsvObservers csv(options.out);
  FieldObserver fields(options.out, config.output.fields_every);
  ProgressObserver progress(config.output.progress_every);
  SeriesRecorder series;
  stepper.add_observer(csv);
  stepper.add_observer(fields);
  stepper.add_observer(series);
  stepper.add_observer(identity);
  if (!options.quiet) stepper.add_observer(progress);
  io::SummaryJson summary;
  summary.set("case", config.name);
  auto record = [&](const char* status, const std::exception& e) {
    summary.set("status", status);
    summary.set("error", std::string(e.what()));
    set_counters(summary, problem, stepper.statistics(), settings.adaptive.on);
    summary.write(options.out / "summary.json");
  };
  try {
    stepper.run(options.restart);
  } catch (const solver::Interrupted& e) {
    record("interrupted", e);
    throw;
  } catch (const std::exception& e) {
    record("failed", e);
    throw;
  }
  summary.set("status", "completed");
  const solver::RunStatistics statistics = stepper.statistics();
  set_counters(summary, problem, statistics, settings.adaptive.on);
  if (!statistics.stopped_early.empty()) summary.set("stopped_early", statistics.stopped_early);
  summarise(summary, series, statistics);
  summary.write(options.out / "summary.json");
}

}  // namespace valvefsi::app
