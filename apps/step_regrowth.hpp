#pragma once
// The step control of the bileaflet loop (apps/bodies_run.cpp) after a cut: the step doubles
// again, up to the case's dt, once `wait` steps have succeeded at its size. If the first step
// at a doubled size is cut again, the wait doubles (up to kMaxWait); such a step that succeeds
// resets it. A closed valve's leak jets can keep Newton's region of convergence below a step
// size for a whole closed phase: trying that size again every 8 steps cost one failed
// 20-iteration solve per 9 steps there.

#include <algorithm>

namespace valvefsi::app {

struct StepRegrowth {
  static constexpr int kWait = 8, kMaxWait = 256;
  int since_cut = 1000;  // steps accepted since the last cut
  int wait = kWait;      // successes needed before the step doubles
  bool regrown = false;  // the step just taken was the first at a doubled size

  // After an accepted step of size dt (cut: it needed a cut); may double dt for the next.
  void after_step(bool cut, double& dt, double dt_max) {
    since_cut = cut ? 0 : since_cut + 1;
    if (regrown) wait = cut ? std::min(2 * wait, kMaxWait) : kWait;
    regrown = false;
    if (since_cut >= wait && dt < dt_max) dt = std::min(dt_max, 2 * dt), regrown = true;
  }
};

}  // namespace valvefsi::app
