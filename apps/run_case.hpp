#pragma once
// What every kind of case shares when it runs: the time stepper's settings from the case,
// the standard output (apps/output observers) in the --out folder, the resolved case.toml,
// and summary.json with the run's counters, completed or failed. Each kind (flow_case,
// valve_case, bileaflet_case, flexible_case) only builds its problem and adds its results.

#include "apps/case/case_config.hpp"
#include "apps/io/summary_json.hpp"
#include "apps/output/series_recorder.hpp"
#include "solver/time_stepper.hpp"

#include <filesystem>
#include <functional>
#include <stdexcept>

namespace valvefsi::app {

// A run that could not start or go on for a reason of the run, not of the case file (a
// restart without its checkpoint, ...). Exit code 3, like solver::StepFailure.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunOptions {
  std::filesystem::path out;
  bool restart = false;  // continue from out/checkpoint.bin
  bool force = false;    // with restart: although the checkpoint's version, time step or Newton settings differ
  bool quiet = false;    // no progress lines
};

fem::NewtonSettings newton_settings(const cases::CaseConfig& c);
solver::StepperSettings stepper_settings(const cases::CaseConfig& c, const RunOptions& opt, solver::Predictor predictor);

// The results a kind of case adds to summary.json once its run completed, from the series
// of the whole run and its counters.
using Summarise = std::function<void(io::SummaryJson&, const SeriesRecorder&, const solver::RunStatistics&)>;

// Runs `problem` to the end and writes summary.json: "completed" with the counters and
// summarise()'s results, or "failed" (or "interrupted", on a signal) with the error and the
// counters so far (and rethrows). The output folder is locked for the run (io::FolderLock).
// `until`, if given, may end the run before its end time (summary: stopped_early).
void run_problem(solver::TransientProblem& problem, const solver::StepperSettings& settings,
                 const cases::CaseConfig& config, const RunOptions& options, const Summarise& summarise,
                 solver::StopCriterion* until = nullptr);

}  // namespace valvefsi::app
