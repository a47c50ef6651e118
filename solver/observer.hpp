#pragma once
// Output of a run, apart from its time loop: the stepper tells its observers what happened
// (the run starts, a step was accepted, the mesh was remade, a step was cut, a table row was
// produced) and lets them save and restore what they keep across a restart. The writers of
// history.csv, newton.csv, remeshes.csv, the fields, the progress line and the series a
// summary is computed from are observers (apps/observers); the stepper includes no writer.

#include "fem/newton.hpp"
#include "solver/checkpoint.hpp"
#include "solver/transient_problem.hpp"

#include <string>
#include <vector>

namespace valvefsi::solver {

struct RunStart {
  bool restart = false;
  int step = 0;       // the steps already taken (a restart's checkpoint step)
  double time = 0;    // where this process starts [s]
  double end = 0;     // the run's end time [s]
  bool steady = false;
  // history.csv's columns: the stepper's (step, time, dt, Newton iterations, residual), then
  // the problem's written columns.
  std::vector<std::string> history_columns;
  std::vector<Column> columns;  // the problem's, written or not, in observe()'s order
  std::vector<TableSpec> tables;
  bool remeshes = false;
  std::vector<std::string> remesh_columns;
  bool error_column = false;  // history.csv ends with the step's error estimate (adaptive steps)
};

// An accepted step (or, with step 0, the initial state: no Newton report, no values).
struct StepRecord {
  int step = 0;
  double time = 0, dt = 0;  // at the end of the step, and its size
  const fem::NewtonReport& newton;
  const std::vector<double>& values;  // the problem's columns
  const Eigen::VectorXd& x;
  const TransientProblem& problem;
  bool remeshed = false, last = false, steady = false;
  std::string note;  // the problem's progress note
  double error = -1;  // adaptive: the local error estimate over the tolerance (< 0: none)
};

class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void started(const RunStart&) {}
  virtual void observed(const StepRecord&) {}
  // The mesh was remade before step `step`, at time t.
  virtual void remeshed(int step, double time, const RemeshReport&) {}
  // Step `step` from time t failed (`reason`) and is tried again with dt.
  virtual void cut(int step, double time, const std::string& reason, double dt) {}
  virtual void table_rows(const std::vector<TableRow>&) {}
  virtual void save(CheckpointWriter&) const {}
  virtual void load(const CheckpointReader&) {}
};

}  // namespace valvefsi::solver
