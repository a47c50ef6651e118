#include "apps/io/progress_line.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace valvefsi::io {

std::string format_hms(double seconds) {
  if (!std::isfinite(seconds)) return "--:--:--";
  const long long s = std::llround(std::max(0.0, seconds));
  char buf[48];
  std::snprintf(buf, sizeof buf, "%02lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
  return buf;
}

ProgressLine::ProgressLine(double end_time, double start_time, std::function<double()> clock)
    : end_time_(end_time), start_time_(start_time), clock_(std::move(clock)) {
  if (!clock_)
    clock_ = [] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
          .count();
    };
  wall_start_ = clock_();
}

double ProgressLine::elapsed_seconds() const { return clock_() - wall_start_; }

std::string ProgressLine::format(int step, double time, int newton_iterations, double residual,
                                 double elapsed) const {
  const double span = end_time_ - start_time_;
  const double done = span > 0 ? std::clamp((time - start_time_) / span, 0.0, 1.0) : 1.0;
  const double total = end_time_ > 0 ? std::clamp(time / end_time_, 0.0, 1.0) : 1.0;
  std::string left = "--:--:--";
  if (done > 0) {
    left = "~";
    left += format_hms(elapsed * (1.0 - done) / done);
  }
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "step %d  t = %.4f s (%.1f%%)  newton %d  |F| %.1e  elapsed %s  left %s", step, time, 100.0 * total, newton_iterations, residual,
                format_hms(elapsed).c_str(), left.c_str());
  return buf;
}

void ProgressLine::print(std::ostream& os, int step, double time, int newton_iterations,
                         double residual) const {
  os << format(step, time, newton_iterations, residual, elapsed_seconds()) << '\n';
  os.flush();
}

}  // namespace valvefsi::io
