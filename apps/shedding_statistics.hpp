#pragma once
// Statistics of a periodic force signal (vortex shedding): the period from the upward
// zero crossings of the lift about its mean, and the extremes over the last full period.

#include <vector>

namespace valvefsi::app {

struct PeriodicStats {
  double period = 0, cd_max = 0, cl_max = 0, dp_max = 0;
  bool found = false;  // false with fewer than three crossings (no periodic regime yet)
};

// Uses the second half of the series (t, c_D, c_L, Δp), so the start-up transient is left out.
PeriodicStats periodic_stats(const std::vector<double>& t, const std::vector<double>& cd,
                             const std::vector<double>& cl, const std::vector<double>& dp);

}  // namespace valvefsi::app
