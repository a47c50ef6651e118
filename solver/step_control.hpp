#pragma once
// The one step-size policy of every run (solver::TimeStepper applies it; nothing else
// changes Δt):
//
//  - a step whose solve fails is cut: taken again from the same state with half the step,
//    at most `max_cuts` times in a row, after which the run fails (solver::StepFailure);
//  - after a cut the step grows back by doubling, up to the case's Δt, once `wait` steps
//    have succeeded at its size (8). If the first step at a doubled size has to be cut again,
//    the wait doubles (up to 256): a closing valve's leak jets can keep Newton's region of
//    convergence below a step size for a whole closed phase, and trying that size every
//    8 steps cost one failed 20-iteration solve per 9 steps there. A doubled step that
//    succeeds resets the wait;
//  - the last step ends on the end time: the proposal is clipped to it, unless it already
//    ends there to round-off (1e-9 Δt), so a run continued from a shorter run's last
//    checkpoint keeps the uninterrupted run's times. The clip does not change the proposal
//    kept for the next step;
//  - after a step shortened to land on an event (an impact located in time), the next step
//    ends where the step would have ended (`land_on`), so the run returns to its time grid
//    and the levels of a Δt family keep common times; a remainder below 5 % of the step is
//    merged into the step after. A time to land on already pending is kept;
//  - after an impact (`ramp_from`), the next step is the impulse step and each step after it
//    at most twice the one before (four times, to land on a time), until one of the whole
//    proposal: the flow after an impulsive stop has a boundary layer growing like √(νt), whose
//    early times a step of Δt cannot follow, and BDF2's step ratio stays small (a short step
//    landing on the grid is not followed by a whole one). A step the ramp shortens lands again
//    where it would have ended, as an event's.
//
// With adaptive steps (`AdaptiveSteps::on`, time.adaptive) there is no grid: after each step
// the controller sets the next from the step's local error estimate (solver/bdf_error_estimate),
// Δt_new = Δt · clamp(0.9 (tol / err)^{1/(p+1)}, 0.2, 2) within [dt_min, dt_max], where p is
// the step's order, and a step whose error exceeds the tolerance is taken again at that
// smaller size (`retry`). Besides:
//  - an accepted step keeps its size unless the controller would grow it by 1.5× or more
//    (CVODE's fixed-step bounds [0, 1.5]); shrinking is left to the rejected steps. The held
//    factorization goes when Δt changes much, and a TU/e run that followed every small change
//    refactorized at 562 of its 530 steps;
//  - a step without an estimate (the first ones, those after an impact) doubles; one whose
//    estimate would only be a remesh's transfer error (kHoldStep) keeps its size; one whose
//    estimate is only the bodies' (`grow` false: the flow's levels came from another mesh) may
//    not grow: steps that grew on the bodies' error alone through a fast opening crossed a
//    remesh every step, and the remeshes' transfer errors added up (0.09 deg at tol 1e-4);
//  - Newton's failures are cut as above; after a cut the steps stay at most the size that
//    converged until `wait` steps have succeeded;
//  - after a step an event shortened, the next ends where it would have ended, as on the grid
//    (a departure located 2.5e-6 s into a step otherwise left steps of 5e-6 s, where Newton
//    meets its round-off floor), except after an impact: its impulse step comes first, and the
//    steps double from it while they have no estimate.

#include <algorithm>
#include <cmath>

namespace valvefsi::solver {

struct AdaptiveSteps {
  bool on = false;
  double tolerance = 0;           // of the local error estimate, relative (TransientProblem::relative_error)
  double dt_min = 0, dt_max = 0;  // s
};

class StepControl {
 public:
  static constexpr int kWait = 8, kMaxWait = 256;
  static constexpr double kSafety = 0.9, kMinFactor = 0.2, kMaxFactor = 2, kHold = 1.5;
  static constexpr double kNoEstimate = -1, kHoldStep = -2;  // `error` of a step without an estimate

  StepControl(double dt, int max_cuts, AdaptiveSteps adaptive = {})
      : dt_max_(adaptive.on ? adaptive.dt_max : dt), proposal_(dt), max_cuts_(max_cuts), adaptive_(adaptive) {}

  // The size of the step from t towards `end`.
  double step_size(double t, double end) const {
    double dt = proposal_;
    if (target_ > t + 1e-9 * proposal_) {
      dt = target_ - t;
      if (dt < 0.05 * proposal_) dt += proposal_;
    }
    return std::abs((end - t) - dt) > 1e-9 * dt ? std::min(dt, end - t) : dt;
  }
  // The size of the next step from t, with the ramp after an impact (which may set the time
  // to land on).
  double take(double t, double end) {
    const double dt = step_size(t, end);
    if (adaptive_.on) return dt;
    if (!(ramp_ > 0) || dt <= 2 * ramp_) return dt;  // a step up to twice the ramp's is taken whole:
    land_on(t + dt);                                  // no short remainder before a landing
    return ramp_;
  }
  // The next step ends at time t (the end of a step an event shortened), unless a later
  // landing is pending.
  void land_on(double t) { target_ = std::max(target_, t); }
  // After an impact: the next step is `dt`, the ones after double from it. With a grading
  // time T > 0 (after an event at time `from`): the steps of the graded grid
  // t_k = from + k² Δt² / (4T), each Δt √((t − from) / T) + Δt² / (4T), until they reach Δt.
  // Every Δt of a study refines this grid alike, its first step Δt² / (4T) included: a first
  // step of a fixed size (1e-5 s), or a floor under the steps, left the first steps after the
  // event the same at every level, and the TU/e arrival on the open stop at an order of 1.5.
  void ramp_from(double dt, double from = 0, double grading = 0) {
    if (adaptive_.on) proposal_ = dt, target_ = -1;  // the impulse step first; the steps then grow from it
    else if (grading > 0) ramp_start_ = from, grading_ = grading, ramp_ = graded_step(from);
    else ramp_ = dt, ramp_start_ = from, grading_ = 0;
  }
  // The run has reached time t: a target at or before it is done.
  void reached(double t) {
    if (target_ >= 0 && t >= target_ - 1e-9 * proposal_) target_ = -1;
    if (ramp_ > 0 && grading_ > 0) {
      const double graded = graded_step(t);
      ramp_ = graded >= proposal_ ? 0 : graded;
    }
    if (!(ramp_ > 0)) grading_ = 0;
  }
  // After the attempt with step dt failed: the smaller step to try, or false when the step
  // has been cut max_cuts times already.
  bool cut(int cuts_so_far, double& dt) const {
    if (cuts_so_far >= max_cuts_) return false;
    dt /= 2;
    return true;
  }
  // After a step of size dt was accepted (`was_cut`: it needed a cut). Adaptive: `error` is
  // its local error over the tolerance (kNoEstimate, kHoldStep: none) and `order` its method's.
  void accepted(double dt, bool was_cut, double error = kNoEstimate, int order = 2, bool grow = true) {
    if (adaptive_.on) return adapt(dt, was_cut, error, order, grow);
    if (ramp_ > 0) ramp_ = dt < (1 - 1e-9) * proposal_ ? 2 * dt : 0;  // on from the step taken, to a whole Δt
    if (was_cut) proposal_ = dt;
    since_cut_ = was_cut ? 0 : since_cut_ + 1;
    if (regrown_) wait_ = was_cut ? std::min(2 * wait_, kMaxWait) : kWait;
    regrown_ = false;
    if (since_cut_ >= wait_ && proposal_ < dt_max_) proposal_ = std::min(dt_max_, 2 * proposal_), regrown_ = true;
  }

  // Adaptive: after a step of size dt whose error over the tolerance is `error` > 1, the
  // smaller size to take it again; false when dt is dt_min already (the step is then taken).
  bool retry(double error, int order, double& dt) const {
    if (dt <= adaptive_.dt_min * (1 + 1e-12)) return false;
    dt = std::max(adaptive_.dt_min, dt * std::max(kMinFactor, kSafety * std::pow(error, -1.0 / (order + 1))));
    return true;
  }

  bool adaptive() const { return adaptive_.on; }
  int max_cuts() const { return max_cuts_; }
  double proposal() const { return proposal_; }
  // The state a checkpoint keeps.
  struct State {
    double proposal;
    int since_cut, wait;
    bool regrown;
    double target = -1;
    double ramp = 0;
    double cap = 0;
    double ramp_start = 0, grading = 0;
  };
  State state() const { return {proposal_, since_cut_, wait_, regrown_, target_, ramp_, cap_, ramp_start_, grading_}; }
  void set_state(const State& s) {
    proposal_ = s.proposal, since_cut_ = s.since_cut, wait_ = s.wait, regrown_ = s.regrown, target_ = s.target;
    ramp_ = s.ramp, cap_ = s.cap, ramp_start_ = s.ramp_start, grading_ = s.grading;
  }

 private:
  void adapt(double dt, bool was_cut, double error, int order, bool grow) {
    double f = error == kHoldStep ? 1.0 : kMaxFactor;
    if (error >= 0) f = std::clamp(kSafety * std::pow(std::max(error, 1e-12), -1.0 / (order + 1)), kMinFactor, kMaxFactor);
    if (f < kHold || (!grow && error >= 0)) f = 1;
    if (was_cut) cap_ = dt;
    since_cut_ = was_cut ? 0 : since_cut_ + 1;
    if (regrown_) wait_ = was_cut ? std::min(2 * wait_, kMaxWait) : kWait;
    regrown_ = false;
    double next = std::clamp(dt * f, adaptive_.dt_min, dt_max_);
    if (cap_ > 0 && next > cap_) {
      if (since_cut_ < wait_) next = cap_;
      else cap_ = 0, regrown_ = true;  // the first step above the size that converged
    }
    proposal_ = next;
  }

  double dt_max_, proposal_;
  int max_cuts_;
  int since_cut_ = 1000;  // steps accepted since the last cut
  int wait_ = kWait;      // successes needed before the step doubles
  bool regrown_ = false;  // the step just taken was the first at a doubled size
  double target_ = -1;    // a time the next step lands on (-1: none)
  // The graded grid's step from t (StepControl::ramp_from).
  double graded_step(double t) const {
    return proposal_ * std::sqrt(std::max(0.0, t - ramp_start_) / grading_) + proposal_ * proposal_ / (4 * grading_);
  }
  double ramp_ = 0;       // the next step's largest size after an impact (0: no ramp)
  double ramp_start_ = 0, grading_ = 0;  // a graded ramp's start [s] and grading time T [s] (0: doubling only)
  AdaptiveSteps adaptive_;
  double cap_ = 0;        // adaptive: the size a cut step converged at, until `wait` successes (0: none)
};

}  // namespace valvefsi::solver
