#pragma once
// Runs a solver::TransientProblem through the one time stepper, for the tests of the
// problems: history.csv, newton.csv, remeshes.csv and the problem's tables in `out` (when
// given), and the series of every accepted step kept in memory.

#include "apps/output/csv_observers.hpp"
#include "apps/output/series_recorder.hpp"
#include "solver/time_stepper.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace valvefsi::testsupport {

struct SteppedRun {
  solver::RunStatistics stats;
  app::SeriesRecorder series;
  std::vector<double> column(const std::string& name) const { return series.column(name); }
};

// Throws what the stepper throws (solver::StepFailure after the last cut).
inline SteppedRun run_steps(solver::TransientProblem& problem, const solver::StepperSettings& settings,
                            const std::filesystem::path& out = {}, bool restart = false) {
  SteppedRun r;
  solver::TimeStepper stepper(problem, settings);
  std::optional<app::CsvObservers> csv;
  if (!out.empty()) {
    csv.emplace(out);
    stepper.add_observer(*csv);
  }
  stepper.add_observer(r.series);
  stepper.run(restart);
  r.stats = stepper.statistics();
  return r;
}

// One of the problem's counters by name (solver::TransientProblem::counters).
inline double counter(const solver::TransientProblem& p, const std::string& name) {
  for (const auto& v : p.counters())
    if (v.name == name) return v.value;
  ADD_FAILURE() << "no counter '" << name << "'";
  return NAN;
}

// BDF2, the case files' Newton defaults, 4 cuts.
inline solver::StepperSettings stepper_settings(double dt, double end, fem::NewtonSettings newton = {1e-10, 1e-12, 15}) {
  solver::StepperSettings s;
  s.dt = dt, s.end = end, s.newton = newton;
  return s;
}

}  // namespace valvefsi::testsupport
