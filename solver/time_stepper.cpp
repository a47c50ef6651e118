#include "solver/time_stepper.hpp"

#include "fem/solve_failure.hpp"
#include "solver/bdf_error_estimate.hpp"
#include "solver/failures.hpp"
#include "solver/interruption.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace valvefsi::solver {
namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
// The versions of the stepper's sections (time 3: with the pending second history restart,
// 4: with the adaptive steps' history; step_control 4: with the ramp after an impact, 5: with
// the adaptive cap, 6: with the graded ramp's start and time; levels 2: with x^{n-2};
// counters 2: with the error rejections, 3: with the profile's times).
constexpr int kTimeVersion = 4, kStepControlVersion = 6, kLevelsVersion = 2, kCountersVersion = 3;
constexpr int kFactorizationVersion = 1;
// Adaptive steps keep a factorization made at a step size within this ratio of the step's:
// its mass term a0/Δt is then off by at most a third, which the modified Newton iteration
// absorbs, or its contraction test refactorizes.
constexpr double kHeldStepRatio = 1.5;
}  // namespace

TimeStepper::TimeStepper(TransientProblem& problem, StepperSettings settings)
    : problem_(problem),
      s_(std::move(settings)),
      newton_(s_.newton),
      control_(s_.dt, s_.max_step_cuts, s_.adaptive) {
  ts_.order = s_.order;
  ts_.dt = s_.dt;
}

RunStatistics TimeStepper::statistics() const {
  RunStatistics r = stats_;
  r.end_time = ts_.time;
  r.lu = newton_.lu_statistics();
  r.factorizations = factorizations_prior_ + r.lu.factorizations;
  r.wall_seconds = wall_prior_ + seconds_since(start_);
  return r;
}

RunStart TimeStepper::run_start(bool restart) const {
  RunStart r;
  r.restart = restart, r.step = ts_.step, r.time = ts_.time, r.end = s_.end, r.steady = s_.steady;
  r.columns = problem_.columns();
  r.history_columns = {"step", "time [s]", "dt [s]", "newton_iterations", "residual_norm"};
  for (const auto& c : r.columns)
    if (c.written) r.history_columns.push_back(c.name);
  if (s_.adaptive.on) r.history_columns.push_back("error_estimate");  // over the tolerance (empty: none)
  r.tables = problem_.tables();
  r.remeshes = problem_.can_remesh();
  r.remesh_columns = problem_.remesh_columns();
  r.error_column = s_.adaptive.on;
  return r;
}

void TimeStepper::fail(const std::string& reason) const {
  char msg[160];
  std::snprintf(msg, sizeof msg, "step %d at t = %f s: Newton failed after %d step cuts (dt = %f s): ", ts_.step + 1,
                ts_.time, control_.max_cuts(), ts_.dt);
  throw StepFailure(msg + reason);
}

void TimeStepper::run(bool restart) {
  if (s_.steady) return run_steady();
  begin(restart);
  const double eps = 1e-12 * s_.end;
  while (ts_.time < s_.end - eps && stats_.stopped_early.empty()) {
    take_step();
    if (const int signal = stop_requested(); signal && ts_.time < s_.end - eps) stop(signal);
  }
}

void TimeStepper::stop(int signal) {
  const bool saved = s_.checkpoint_every > 0 && !s_.checkpoint.empty();
  if (saved && ts_.step % s_.checkpoint_every != 0) write_checkpoint();  // else written with the step
  char msg[192];
  std::snprintf(msg, sizeof msg, "interrupted by signal %d after step %d (t = %.6g s)%s", signal, ts_.step, ts_.time,
                saved ? "; continue it with --restart" : "");
  throw Interrupted(signal, msg);
}

void TimeStepper::run_steady() {
  for (auto* o : observers_) o->started(run_start(false));
  ts_ = TimeState{};
  ts_.order = s_.order, ts_.steady = true;
  levels_.now = levels_.before = problem_.initial_state();
  problem_.start_step(ts_, levels_);
  Eigen::VectorXd x = levels_.now;
  problem_.constrain(x);
  fem::NewtonReport rep;
  const StepCheck check = attempt(x, rep);
  if (check.verdict != Verdict::Accept) throw StepFailure("steady solve: Newton failed: " + check.reason);
  problem_.accept(x);
  const std::vector<double> values = problem_.observe(x);
  ts_.step = 1;
  stats_.steps = 1;
  const StepRecord r{1, 0.0, 0.0, rep, values, x, problem_, false, true, true, problem_.progress_note(values)};
  for (auto* o : observers_) o->observed(r);
  flush_tables();
}

void TimeStepper::begin(bool restart) {
  std::optional<CheckpointReader> checkpoint;
  if (restart) {
    checkpoint.emplace(s_.checkpoint);
    restore(*checkpoint);
  } else {
    levels_.now = levels_.before = problem_.initial_state();
  }
  const RunStart start = run_start(restart);
  for (auto* o : observers_) o->started(start);
  if (checkpoint)
    for (auto* o : observers_) o->load(*checkpoint);
  if (!restart) {
    fem::NewtonReport none;
    none.converged = true, none.residual_norms = {0.0};
    const std::vector<double> no_values;
    const StepRecord r{0, 0.0, 0.0, none, no_values, levels_.now, problem_, false, false, false, ""};
    for (auto* o : observers_) o->observed(r);
  }
  flush_tables();
}

bool TimeStepper::remesh_if_needed() {
  if (!problem_.can_remesh()) return false;
  const auto t0 = std::chrono::steady_clock::now();
  if (!problem_.needs_remesh(ts_, levels_)) return stats_.remesh_seconds += seconds_since(t0), false;
  const RemeshReport report = problem_.remesh(levels_);
  stats_.remesh_seconds += seconds_since(t0);
  newton_.invalidate_factorization();  // a new mesh, a new pattern
  ++stats_.remeshes;
  transferred_levels_ = 3;
  for (auto* o : observers_) o->remeshed(ts_.step + 1, ts_.time, report);
  return true;
}

StepCheck TimeStepper::attempt(Eigen::VectorXd& x, fem::NewtonReport& rep) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto& lu = newton_.lu_statistics();
  const double f0 = lu.factor_seconds, s0 = lu.solve_seconds, y0 = lu.symbolic_seconds;
  const int factorizations = lu.factorizations;
  try {
    rep = problem_.solve(newton_, x);
  } catch (const fem::SolveFailure& e) {  // an inverted cell at an iterate, a failed factorization
    rep = fem::NewtonReport{};
    rep.converged = false, rep.reason = e.what(), rep.residual_norms = {NAN};
    newton_.invalidate_factorization();
  }
  if (lu.factorizations != factorizations) factorized_dt_ = ts_.dt;  // Newton refactorized: of this step's operator
  const double factor = lu.factor_seconds - f0, solve = lu.solve_seconds - s0, symbolic = lu.symbolic_seconds - y0;
  stats_.assembly_seconds += seconds_since(t0) - factor - solve - symbolic - rep.constraint_seconds;
  stats_.factor_seconds += factor, stats_.solve_seconds += solve, stats_.symbolic_seconds += symbolic;
  stats_.constraint_seconds += rep.constraint_seconds;
  stats_.newton_iterations += rep.iterations, stats_.newton_backtracks += rep.backtracks;
  stats_.newton_fresh_retries += rep.fresh_retries, stats_.newton_solves += rep.solves;
  const StepCheck check = problem_.check(x, rep);
  flush_tables();  // rows of every attempt, a failed one's too (a partitioned step's subiterations)
  return check;
}

void TimeStepper::flush_tables() {
  const auto t0 = std::chrono::steady_clock::now();
  const auto rows = problem_.take_table_rows();
  if (!rows.empty())
    for (auto* o : observers_) o->table_rows(rows);
  stats_.output_seconds += seconds_since(t0);
}

void TimeStepper::size_step() {
  ts_.dt = control_.take(ts_.time, s_.end);
  if (!s_.next_kink) return;
  const double kink = s_.next_kink(ts_.time);
  if (!(kink < ts_.time + (1 - 1e-9) * ts_.dt)) return;  // beyond this step, or its end
  // A kink within 1e-3 of the step from its start is taken as at the start (a step of that
  // size is where Newton meets its round-off floor): BDF starts again with this step.
  if (kink - ts_.time <= 1e-3 * ts_.dt) {
    ts_.dt_previous = 0, smooth_levels_ = 1;
    control_.ramp_from(s_.event_step, ts_.time, s_.event_grading), ts_.dt = control_.take(ts_.time, s_.end);
    return;
  }
  control_.land_on(ts_.time + ts_.dt);
  ts_.dt = kink - ts_.time;
}

void TimeStepper::take_step() {
  size_step();
  const bool remeshed = remesh_if_needed();
  if (remeshed && s_.remesh_grading > 0 && !control_.adaptive()) {
    // The levels carried over are not a solution of the new mesh's equations: the flow next
    // to the body relaxes onto it in a few viscous times of the cells there (ρh²/μ ~ ms), in
    // the same graded steps at every Δt.
    control_.ramp_from(s_.event_step, ts_.time, s_.remesh_grading);
    size_step();
  }
  Eigen::VectorXd x;
  fem::NewtonReport rep;
  for (int cuts = 0;;) {
    if (problem_.start_step(ts_, levels_)) newton_.invalidate_factorization();
    if (ts_.dt != factorized_dt_ && !(control_.adaptive() && near_held_step(ts_.dt)))
      newton_.invalidate_factorization(), factorized_dt_ = ts_.dt;
    x = levels_.now;
    if (s_.predictor == Predictor::Linear && ts_.dt_previous > 0)
      x += (ts_.dt / ts_.dt_previous) * (levels_.now - levels_.before);
    problem_.constrain(x);
    const StepCheck check = attempt(x, rep);
    if (check.verdict == Verdict::Accept) {
      if (s_.adaptive.on && reject_for_error(x)) continue;
      accept(x, rep, remeshed, cuts > 0);
      return;
    }
    if (check.verdict == Verdict::Redo) {
      newton_.invalidate_factorization();
      continue;
    }
    if (check.verdict == Verdict::Shorten) {  // an event inside the step: end the step on it
      // After the event the next step ends where this one would have: on the grid, or with
      // adaptive steps where the controller had sized it (a departure located 2.5e-6 s into a
      // step left the next steps at 5e-6 s, where Newton meets its round-off floor).
      if (!event_) event_dt_ = ts_.dt, control_.land_on(ts_.time + ts_.dt), event_ = true;
      if (!(check.dt > 0 && check.dt <= event_dt_ * (1 + 1e-12)))
        throw std::logic_error("step " + std::to_string(ts_.step + 1) + ": an event outside the step (" + check.reason + ")");
      ts_.dt = check.dt;
      continue;
    }
    if (!control_.cut(cuts, ts_.dt)) fail(check.reason);
    ++cuts, ++stats_.step_cuts;
    newton_.invalidate_factorization();
    for (auto* o : observers_) o->cut(ts_.step + 1, ts_.time, check.reason, ts_.dt);
  }
}

void TimeStepper::accept(Eigen::VectorXd& x, const fem::NewtonReport& rep, bool remeshed, bool was_cut) {
  // An impact brings the body to rest at the end of this step; the fluid next to it follows in
  // the next step, a backward Euler one. BDF2 in the step after that would difference the
  // fluid across that jump, (3u^{n+1} - 4u^n + u^{n-1}) / 2Δt with u^{n-1} still moving with
  // the body: a force ~ 1/Δt for one step, an impulse that does not shrink with Δt, which
  // threw the TU/e leaflet off its stop at 0.8-1.8 rad/s depending on Δt. So the history is
  // restarted once more after the step that holds the jump.
  const bool impact = problem_.accept(x);
  const bool on_kink = s_.next_kink && std::abs(s_.next_kink(ts_.time) - (ts_.time + ts_.dt)) <= 1e-9 * ts_.dt;
  const bool restart_history = impact || jump_in_next_step_ || on_kink;
  jump_in_next_step_ = impact;
  // Observed before the levels roll: a force from the unreduced residual needs the step's
  // own time levels x^n, x^{n-1}.
  const std::vector<double> values = problem_.observe(x);
  const double dt = ts_.dt;
  if (s_.adaptive.on) levels_.older = std::move(levels_.before);
  else levels_.older.resize(0);  // (a fixed-step run restarted from an adaptive one's checkpoint)
  levels_.before = std::move(levels_.now);
  levels_.now = x;
  ts_.time += dt;
  ts_.dt_previous = restart_history ? 0.0 : dt;
  level_steps_[1] = level_steps_[0], level_steps_[0] = dt;
  smooth_levels_ = restart_history ? 1 : smooth_levels_ + 1;
  ++ts_.step;
  stats_.steps = ts_.step;
  stats_.worst_newton_iterations = std::max(stats_.worst_newton_iterations, rep.iterations);
  const double error = s_.adaptive.on ? error_ : StepControl::kNoEstimate;
  control_.accepted(dt, was_cut, error, error_order_, transferred_levels_ == 0);
  transferred_levels_ = std::max(0, transferred_levels_ - 1);
  control_.reached(ts_.time);
  if ((impact && s_.ramp_after_impacts) || on_kink) control_.ramp_from(s_.event_step, ts_.time, s_.event_grading);
  event_ = false;
  if (until_ && until_->met(ts_.time, values)) stats_.stopped_early = until_->reason();
  const bool last = ts_.time >= s_.end - 1e-12 * s_.end || !stats_.stopped_early.empty();
  const StepRecord r{ts_.step, ts_.time, dt, rep, values, x, problem_, remeshed, last, false,
                     problem_.progress_note(values), error};
  const auto t0 = std::chrono::steady_clock::now();
  for (auto* o : observers_) o->observed(r);
  stats_.output_seconds += seconds_since(t0);
  flush_tables();
  if (s_.checkpoint_every > 0 && (ts_.step % s_.checkpoint_every == 0 || last)) {
    const auto t1 = std::chrono::steady_clock::now();
    write_checkpoint();
    stats_.checkpoint_seconds += seconds_since(t1);
  }
}

bool TimeStepper::near_held_step(double dt) const {
  return factorized_dt_ > 0 && dt <= kHeldStepRatio * factorized_dt_ && kHeldStepRatio * dt >= factorized_dt_;
}

double TimeStepper::local_error(const Eigen::VectorXd& x, int& order) const {
  const int method = ts_.bdf().order;
  // (x^{n-2} is missing after a restart of a fixed-step run's checkpoint with adaptive steps.)
  const bool older = levels_.older.size() == levels_.now.size();
  const double h1 = smooth_levels_ >= 2 ? level_steps_[0] : 0, h2 = smooth_levels_ >= 3 && older ? level_steps_[1] : 0;
  const BdfErrorEstimate e = bdf_error_estimate(method, ts_.dt, h1, h2);
  order = method;
  if (e.order == 0) return StepControl::kNoEstimate;
  Eigen::VectorXd d = x - e.predictor[0] * levels_.now - e.predictor[1] * levels_.before;
  if (e.order == 2) d -= e.predictor[2] * levels_.older;
  const double r = problem_.relative_error(e.factor * d, x, transferred_levels_ > 0);
  return r >= 0 ? r / s_.adaptive.tolerance : StepControl::kHoldStep;
}

bool TimeStepper::reject_for_error(const Eigen::VectorXd& x) {
  error_ = local_error(x, error_order_);
  if (!(error_ > 1) || event_) return false;  // an event's step has the event's size
  double dt = ts_.dt;
  if (!control_.retry(error_, error_order_, dt)) {
    ++stats_.error_floor_steps;  // at dt_min: taken, and counted
    return false;
  }
  ts_.dt = dt;
  ++stats_.error_rejections;
  return true;
}

void TimeStepper::write_checkpoint() const {
  CheckpointWriter w;
  w.section("time", kTimeVersion)
      .put(ts_.step).put(ts_.time).put(ts_.dt_previous).put(jump_in_next_step_)
      .put(level_steps_[0]).put(level_steps_[1]).put(smooth_levels_).put(transferred_levels_)
      .put(error_).put(error_order_);
  const StepControl::State c = control_.state();
  w.section("step_control", kStepControlVersion)
      .put(c.proposal).put(c.since_cut).put(c.wait).put(c.regrown).put(c.target).put(c.ramp).put(c.cap)
      .put(c.ramp_start).put(c.grading);
  w.section("levels", kLevelsVersion).put(levels_.now).put(levels_.before).put(levels_.older);
  const RunStatistics st = statistics();
  w.section("counters", kCountersVersion)
      .put(st.step_cuts)
      .put(st.remeshes)
      .put(st.worst_newton_iterations)
      .put(std::int64_t(st.newton_iterations))
      .put(std::int64_t(st.newton_backtracks))
      .put(std::int64_t(st.newton_fresh_retries))
      .put(std::int64_t(st.newton_solves))
      .put(std::int64_t(st.factorizations))
      .put(st.wall_seconds)
      .put(st.assembly_seconds)
      .put(st.error_rejections)
      .put(st.error_floor_steps)
      .put(st.constraint_seconds)
      .put(st.remesh_seconds)
      .put(st.output_seconds)
      .put(st.checkpoint_seconds)
      .put(st.factor_seconds)
      .put(st.solve_seconds)
      .put(st.symbolic_seconds);
  // The held factorization's matrix: a restart factorizes it again, so the next step's Newton
  // iterates are those of the uninterrupted run (a step on another factorization converges to
  // the same tolerance by another path, and a remesh can magnify that to another mesh).
  const bool held = newton_.holds_factorization(problem_.matrix());
  auto& f = w.section("factorization", kFactorizationVersion).put(held).put(factorized_dt_);
  if (held) f.put(problem_.matrix().values());
  problem_.save(w);
  if (until_) until_->save(w);
  for (const auto* o : observers_) o->save(w);
  w.write(s_.checkpoint);
}

void TimeStepper::restore(const CheckpointReader& r) {
  auto t = r.section("time", kTimeVersion);
  ts_.step = int(t.integer()), ts_.time = t.real(), ts_.dt_previous = t.real();
  jump_in_next_step_ = t.flag();
  level_steps_[0] = t.real(), level_steps_[1] = t.real(), smooth_levels_ = int(t.integer());
  transferred_levels_ = int(t.integer());
  error_ = t.real(), error_order_ = int(t.integer());
  t.finish();
  auto c = r.section("step_control", kStepControlVersion);
  StepControl::State cs;
  cs.proposal = c.real(), cs.since_cut = int(c.integer()), cs.wait = int(c.integer()), cs.regrown = c.flag();
  cs.target = c.real(), cs.ramp = c.real(), cs.cap = c.real();
  cs.ramp_start = c.real(), cs.grading = c.real();
  c.finish();
  control_.set_state(cs);
  auto l = r.section("levels", kLevelsVersion);
  levels_.now = l.vector(), levels_.before = l.vector(), levels_.older = l.vector();
  l.finish();
  auto n = r.section("counters", kCountersVersion);
  stats_.step_cuts = int(n.integer()), stats_.remeshes = int(n.integer()), stats_.worst_newton_iterations = int(n.integer());
  stats_.newton_iterations = n.integer(), stats_.newton_backtracks = n.integer();
  stats_.newton_fresh_retries = n.integer(), stats_.newton_solves = n.integer();
  factorizations_prior_ = n.integer(), wall_prior_ = n.real(), stats_.assembly_seconds = n.real();
  stats_.error_rejections = int(n.integer()), stats_.error_floor_steps = int(n.integer());
  stats_.constraint_seconds = n.real(), stats_.remesh_seconds = n.real();
  stats_.output_seconds = n.real(), stats_.checkpoint_seconds = n.real();
  stats_.factor_seconds = n.real(), stats_.solve_seconds = n.real(), stats_.symbolic_seconds = n.real();
  n.finish();
  stats_.steps = ts_.step;
  problem_.load(r);
  if (until_) until_->load(r);
  const bool older_fits = levels_.older.size() == 0 || levels_.older.size() == levels_.now.size();
  if (levels_.now.size() != problem_.matrix().size() || levels_.before.size() != levels_.now.size() || !older_fits)
    throw CheckpointError(r.file().string() + ": checkpoint was written for another mesh or case");
  auto f = r.section("factorization", kFactorizationVersion);
  const bool held = f.flag();
  factorized_dt_ = f.real();
  if (held) {
    fem::CscMatrix& J = problem_.matrix();
    const std::vector<double> values = f.reals();
    if (values.size() != J.values().size()) f.corrupt("a matrix of another pattern");
    J.values() = values;
    newton_.hold_factorization(J);
    --factorizations_prior_;  // rebuilt, not the run's own: the counters stay those of the uninterrupted run
  }
  f.finish();
}

}  // namespace valvefsi::solver
