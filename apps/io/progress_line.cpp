#include "apps/io/progress_line.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

namespace valvefsi::io {

namespace {
constexpr long long kMaxHours = 99999;
}  // namespace

std::string format_hms(double seconds) {
  if (!std::isfinite(seconds)) return "--:--:--";
  // llround of more than 2^63 s is undefined (it printed -2562047788015215:-30:-8); no run
  // here takes 11 years, so past 99 999 hours only the bound is printed.
  if (seconds >= kMaxHours * 3600.0) return "> " + std::to_string(kMaxHours) + " h";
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
    const std::string estimate = format_hms(elapsed * (1.0 - done) / done);
    left = estimate.front() == '>' ? estimate : "~" + estimate;  // a bound is not an estimate
  }
  char buf[256];
  // %.4f of a time past 1e9 s would print hundreds of digits into the line.
  std::snprintf(buf, sizeof buf,
                std::abs(time) < 1e9 ? "step %d  t = %.4f s (%.1f%%)  newton %d  |F| %.1e  elapsed %s  left %s"
                                     : "step %d  t = %.4e s (%.1f%%)  newton %d  |F| %.1e  elapsed %s  left %s",
                step, time, 100.0 * total, newton_iterations, residual, format_hms(elapsed).c_str(), left.c_str());
  return buf;
}

void ProgressLine::print(std::ostream& os, int step, double time, int newton_iterations,
                         double residual) const {
  os << format(step, time, newton_iterations, residual, elapsed_seconds()) << '\n';
  os.flush();
}

}  // namespace valvefsi::io
