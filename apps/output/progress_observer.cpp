#include "apps/output/progress_observer.hpp"

#include <cstdio>

namespace valvefsi::app {

void ProgressObserver::started(const solver::RunStart& s) {
  if (s.restart) std::printf("restart from step %d, t = %.6g s\n", s.step, s.time);
  line_ = std::make_unique<io::ProgressLine>(s.end, s.time);  // a restart estimates from its own progress
}

void ProgressObserver::observed(const solver::StepRecord& r) {
  if (r.steady) {
    const auto& f = r.newton.residual_norms;
    std::printf("steady: %d Newton iterations, |F| %.2e -> %.2e\n", r.newton.iterations, f.front(), f.back());
    for (std::size_t k = 0; k < f.size(); ++k) std::printf("  newton %zu  |F| = %.3e\n", k, f[k]);
    return;
  }
  if (r.newton.round_off > 0)
    std::printf("step %d at t = %.6g s: Newton stopped at the residual's round-off (|F| = %.3e <= %.3e, above the "
                "tolerance): accepted\n", r.step, r.time, r.newton.residual_norms.back(), r.newton.round_off);
  if (r.step == 0 || !(r.step % every_ == 0 || r.last || r.remeshed)) return;
  const std::string line = line_->format(r.step, r.time, r.newton.iterations, r.newton.residual_norms.back(),
                                         line_->elapsed_seconds());
  std::printf("%s%s%s%s\n", line.c_str(), r.note.empty() ? "" : "  ", r.note.c_str(), r.remeshed ? "  remeshed" : "");
  std::fflush(stdout);
}

void ProgressObserver::cut(int step, double time, const std::string& reason, double dt) {
  std::printf("step %d at t = %.6g s: %s; retrying with dt = %.4g s\n", step, time, reason.c_str(), dt);
  std::fflush(stdout);
}

}  // namespace valvefsi::app
