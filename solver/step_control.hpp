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

#include <algorithm>
#include <cmath>

namespace valvefsi::solver {

class StepControl {
 public:
  static constexpr int kWait = 8, kMaxWait = 256;

  StepControl(double dt, int max_cuts) : dt_max_(dt), proposal_(dt), max_cuts_(max_cuts) {}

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
    if (!(ramp_ > 0) || dt <= 2 * ramp_) return dt;  // a step up to twice the ramp's is taken whole:
    land_on(t + dt);                                  // no short remainder before a landing
    return ramp_;
  }
  // The next step ends at time t (the end of a step an event shortened), unless a later
  // landing is pending.
  void land_on(double t) { target_ = std::max(target_, t); }
  // After an impact: the next step is `dt`, the ones after double from it.
  void ramp_from(double dt) { ramp_ = dt; }
  // The run has reached time t: a target at or before it is done.
  void reached(double t) {
    if (target_ >= 0 && t >= target_ - 1e-9 * proposal_) target_ = -1;
  }
  // After the attempt with step dt failed: the smaller step to try, or false when the step
  // has been cut max_cuts times already.
  bool cut(int cuts_so_far, double& dt) const {
    if (cuts_so_far >= max_cuts_) return false;
    dt /= 2;
    return true;
  }
  // After a step of size dt was accepted (`was_cut`: it needed a cut).
  void accepted(double dt, bool was_cut) {
    if (ramp_ > 0) ramp_ = dt < (1 - 1e-9) * proposal_ ? 2 * dt : 0;  // on from the step taken, to a whole Δt
    if (was_cut) proposal_ = dt;
    since_cut_ = was_cut ? 0 : since_cut_ + 1;
    if (regrown_) wait_ = was_cut ? std::min(2 * wait_, kMaxWait) : kWait;
    regrown_ = false;
    if (since_cut_ >= wait_ && proposal_ < dt_max_) proposal_ = std::min(dt_max_, 2 * proposal_), regrown_ = true;
  }

  int max_cuts() const { return max_cuts_; }
  double proposal() const { return proposal_; }
  // The state a checkpoint keeps.
  struct State {
    double proposal;
    int since_cut, wait;
    bool regrown;
    double target = -1;
    double ramp = 0;
  };
  State state() const { return {proposal_, since_cut_, wait_, regrown_, target_, ramp_}; }
  void set_state(const State& s) {
    proposal_ = s.proposal, since_cut_ = s.since_cut, wait_ = s.wait, regrown_ = s.regrown, target_ = s.target;
    ramp_ = s.ramp;
  }

 private:
  double dt_max_, proposal_;
  int max_cuts_;
  int since_cut_ = 1000;  // steps accepted since the last cut
  int wait_ = kWait;      // successes needed before the step doubles
  bool regrown_ = false;  // the step just taken was the first at a doubled size
  double target_ = -1;    // a time the next step lands on (-1: none)
  double ramp_ = 0;       // the next step's largest size after an impact (0: no ramp)
};

}  // namespace valvefsi::solver
