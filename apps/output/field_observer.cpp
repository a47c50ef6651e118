#include "apps/output/field_observer.hpp"

namespace valvefsi::app {

void FieldObserver::observed(const solver::StepRecord& r) {
  if (r.step == 0 || r.last || (every_ > 0 && r.step % every_ == 0)) series_.write(r.step, r.time, r.problem.flow_space(), r.x);
}

void FieldObserver::save(solver::CheckpointWriter& w) const {
  auto& s = w.section("fields", 1);
  const auto& files = series_.files();
  s.put(std::int64_t(files.size()));
  for (const auto& [t, name] : files) s.put(t).put(name);
}

void FieldObserver::load(const solver::CheckpointReader& r) {
  auto s = r.section("fields", 1);
  auto& files = series_.files();
  files.clear();
  for (std::int64_t k = 0, n = s.integer(); k < n; ++k) {
    const double t = s.real();
    files.emplace_back(t, s.text());
  }
  s.finish();
}

}  // namespace valvefsi::app
