#pragma once
// The one time loop of every run (flow, rigid bodies, flexible leaflet). It owns time and
// the step size (solver::TimeState, solver::StepControl), the two solution levels, the
// Newton solver and its initial guess, the held factorization's lifetime, checkpoints and
// restart, and calls its observers for all output. The problem (solver::TransientProblem)
// owns the physics.
//
// Policy, in one place:
//  - step size: solver/step_control.hpp (cut on failure, regrow after successes, clip to the
//    end time);
//  - initial guess: the last level (Predictor::Previous), or the linear extrapolation of the
//    last two (Predictor::Linear), which starts Newton O(Δt²) from the solution instead of
//    O(Δt); then the problem's prescribed values;
//  - the held factorization (modified Newton) is dropped when Δt changes (a cut, a regrowth,
//    the clip to the end; adaptive steps keep it within a ratio of 1.5), at a remesh (a new pattern), and when the problem reports that its
//    operator changed; a change of BDF order at the same Δt (the first BDF2 step, a restarted
//    history after an impact) keeps it, since Newton's contraction test refactorizes when
//    the held matrix stops contracting;
//  - a restarted history (an impact) makes the next two steps backward Euler: the first takes
//    the jump of the fluid next to the body brought to rest, and the second must not reach
//    back across that jump, as BDF2 would;
//  - kinks of the prescribed boundary data (settings.next_kink): a step that would cross one
//    ends on it, BDF starts again there (one backward Euler step) with the kink ramp, and the
//    run returns to its grid (step_control's land_on), so every Δt of a study meets the kink
//    the same way;
//  - after a remesh (settings.remesh_grading): graded steps from 1e-5 s, as after an event;
//  - adaptive steps (settings.adaptive): after a converged attempt, the local error estimate
//    (solver/bdf_error_estimate.hpp, sized by TransientProblem::relative_error) over the
//    tolerance decides: above 1 the step is taken again smaller (not a step located on an
//    event, whose size the event fixes), and either way it sets the next step (step_control).
//    The estimate needs levels of one smooth history: none for the first steps and for the
//    three after a restarted history (an impact), whose steps double;
//  - a checkpoint every `checkpoint_every` steps and after the last, with every part's
//    sections; a restart reads them back and continues as the uninterrupted run would.

#include "fem/newton.hpp"
#include "solver/observer.hpp"
#include "solver/step_control.hpp"
#include "solver/stop_criterion.hpp"
#include "solver/transient_problem.hpp"

#include <chrono>
#include <filesystem>
#include <functional>
#include <vector>

namespace valvefsi::solver {

enum class Predictor { Previous, Linear };

struct StepperSettings {
  bool steady = false;  // one nonlinear solve, no time
  fem::BdfOrder order = fem::BdfOrder::Two;
  double dt = 0, end = 0;  // s
  int max_step_cuts = 4;
  fem::NewtonSettings newton;
  Predictor predictor = Predictor::Previous;
  int checkpoint_every = 0;            // steps; 0: none
  // The first step after an event that starts a ramp of doubling steps (solver/step_control.hpp)
  // [s]: an impact (with ramp_after_impacts), a kink (with next_kink), without a grading time
  // (a graded ramp starts with its grid's first step, Δt² / (4T)). Short
  // against a heart cycle's time scales and a leaflet's viscous time ρh²/μ (about 3 ms next to
  // the TU/e leaflet), so that an impact's backward Euler step is the impulsive stop of the
  // flow, the same at every Δt; long enough that Newton reaches its tolerance (at 5e-9 s, ρ/τ
  // swamped the residual's last digits).
  double event_step = 1e-5;
  // After an impact: a step of event_step, then steps doubling to Δt (located impacts), or the
  // steps of event_grading's grid.
  bool ramp_after_impacts = false;
  // When set: the first time after t at which prescribed boundary data have a kink (a jump of
  // their time derivative). A step that would cross one ends on it, the next step returns to
  // the grid, and BDF starts again from the kink: a BDF2 step whose three levels straddle the
  // kink differences the velocity across it, an error whose size depends on where the kink
  // falls in the step, so that the levels of a time-step study differ erratically (the TU/e
  // pulse's joint at t' = 0.40 s: validation/README.md, issue 19).
  std::function<double(double)> next_kink;
  // After a kink the steps ramp from event_step: the wall layers answer a jump of the inflow's
  // acceleration like √(νt) (Stokes' first problem), a response no step of Δt follows.
  // > 0: the steps after an impact or a kink are instead those of the graded grid
  // s_k = k² Δt² / (4 event_grading), s the time since the event [s], until they reach Δt
  // (solver/step_control.hpp). For a response ~ √s, steps that only double from the event leave
  // level differences ~ Δt^{3/2} where they reach Δt; a grid that every Δt refines alike, its
  // first step included, keeps second order.
  double event_grading = 0;
  // > 0: after a remesh, the steps of the graded grid s_k = k² Δt² / (4 remesh_grading)
  // (fixed steps only).
  double remesh_grading = 0;
  AdaptiveSteps adaptive;              // error-controlled step sizes (solver/step_control.hpp)
  std::filesystem::path checkpoint;    // the file (needed for checkpoints and restarts)
};

// The counters of a run (those of the steps before a restart included).
struct RunStatistics {
  int steps = 0, step_cuts = 0, remeshes = 0, worst_newton_iterations = 0;
  long newton_iterations = 0, newton_backtracks = 0, newton_fresh_retries = 0, newton_solves = 0;
  long factorizations = 0;
  int error_rejections = 0;    // adaptive: steps taken again for their local error
  int error_floor_steps = 0;   // adaptive: steps accepted at dt_min above the tolerance
  double end_time = 0, wall_seconds = 0, assembly_seconds = 0;
  // Where the rest of the wall time went (with the LU's factor and solve seconds): the
  // constraints' complementarity problems, remeshing (with the quality checks that decide it),
  // the observers' output, the checkpoints.
  double constraint_seconds = 0, remesh_seconds = 0, output_seconds = 0, checkpoint_seconds = 0;
  double factor_seconds = 0, solve_seconds = 0, symbolic_seconds = 0;  // the LU's, over the whole run
  fem::LuStatistics lu;  // of this process's factorizations
  std::string stopped_early;  // the stop criterion's reason, if it ended the run before its end time
};

class TimeStepper {
 public:
  TimeStepper(TransientProblem& problem, StepperSettings settings);
  // Not owned; called in the order added.
  void add_observer(StepObserver& o) { observers_.push_back(&o); }
  // Not owned: ends the run at the first step that meets it (solver/stop_criterion.hpp).
  void set_stop_criterion(StopCriterion& c) { until_ = &c; }
  // Runs to the end time (or the one steady solve). Throws StepFailure when a step fails
  // after all its cuts, CheckpointError when a restart cannot read its checkpoint, and
  // Interrupted after the step during which a stop was requested (solver/interruption.hpp),
  // with its checkpoint written.
  void run(bool restart);
  // So far (also after run threw).
  RunStatistics statistics() const;

 private:
  void run_steady();
  void begin(bool restart);
  // The stepper's and the problem's sections (the observers read theirs once started).
  void restore(const CheckpointReader& r);
  void take_step();
  // The step's size: the step control's, ended on a kink inside it.
  void size_step();
  bool remesh_if_needed();
  // One attempt at the step ts_ from the levels: start, guess, solve, check.
  StepCheck attempt(Eigen::VectorXd& x, fem::NewtonReport& rep);
  void accept(Eigen::VectorXd& x, const fem::NewtonReport& rep, bool remeshed, bool was_cut);
  // Adaptive: the local error of the attempt x over the tolerance (StepControl::kNoEstimate
  // or kHoldStep: none), and the order of the step's method.
  double local_error(const Eigen::VectorXd& x, int& order) const;
  // Adaptive: whether the held factorization's step size is near enough dt to keep it.
  bool near_held_step(double dt) const;
  // Adaptive: whether the attempt x must be taken again, smaller (ts_.dt set to the size).
  bool reject_for_error(const Eigen::VectorXd& x);
  void write_checkpoint() const;
  [[noreturn]] void stop(int signal);
  void flush_tables();
  RunStart run_start(bool restart) const;
  [[noreturn]] void fail(const std::string& reason) const;

  TransientProblem& problem_;
  StepperSettings s_;
  std::vector<StepObserver*> observers_;
  StopCriterion* until_ = nullptr;
  fem::NewtonSolver newton_;
  StepControl control_;
  TimeState ts_;
  SolutionLevels levels_;
  RunStatistics stats_;  // counters, from the checkpoint a restart read on
  long factorizations_prior_ = 0;
  double wall_prior_ = 0;
  double factorized_dt_ = -1;  // Δt of the operator the held factorization is of
  bool event_ = false;         // the step being taken was shortened onto an event
  double event_dt_ = 0;        // ... from this step size
  bool jump_in_next_step_ = false;  // the step after a restarted history (see accept)
  // Adaptive: the sizes of the last two steps (t^n − t^{n-1}, t^{n-1} − t^{n-2}), the levels
  // of the current smooth history (x^n counts one), and the last attempt's estimate.
  double level_steps_[2] = {0, 0};
  int smooth_levels_ = 1;
  int transferred_levels_ = 0;  // of the three, those a remesh carried over
  double error_ = -1;
  int error_order_ = 2;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace valvefsi::solver
