#pragma once
// One console line per step:
//   step 120  t = 1.2000 s (15.0%)  newton 3  |F| 2.1e-11  elapsed 00:01:23  left ~00:07:50
// The time left assumes wall time per simulated second stays what it has been in this run
// (measured from start_time, so a restarted run estimates from its own progress).

#include <functional>
#include <ostream>
#include <string>

namespace valvefsi::io {

class ProgressLine {
 public:
  // clock returns wall seconds (any origin); default: std::chrono::steady_clock.
  // Elapsed time counts from construction.
  ProgressLine(double end_time, double start_time = 0.0, std::function<double()> clock = {});

  // The line for explicit elapsed wall seconds (no newline). Left is "--:--:--" before any
  // simulated time has passed.
  std::string format(int step, double time, int newton_iterations, double residual,
                     double elapsed_seconds) const;

  // Writes format(..., clock() - start) and '\n', then flushes.
  void print(std::ostream& os, int step, double time, int newton_iterations,
             double residual) const;

  double elapsed_seconds() const;

 private:
  double end_time_, start_time_;
  std::function<double()> clock_;
  double wall_start_;
};

// HH:MM:SS, rounded to the nearest second; hours grow past 99 as needed, up to 99 999
// ("> 99999 h" beyond); "--:--:--" when not finite; negative times are 00:00:00.
std::string format_hms(double seconds);

}  // namespace valvefsi::io
