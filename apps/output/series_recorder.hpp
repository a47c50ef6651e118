#pragma once
// Every accepted step's values kept in memory (time, Δt, Newton iterations, then all the
// problem's columns, written to history.csv or not), so that a run's summary (maxima, cycle
// statistics, haemodynamic indices) is computed from the whole run, also after a restart:
// the series so far is a checkpoint section.

#include "solver/observer.hpp"

#include <string>
#include <vector>

namespace valvefsi::app {

class SeriesRecorder final : public solver::StepObserver {
 public:
  void started(const solver::RunStart& s) override;
  void observed(const solver::StepRecord& r) override;
  void save(solver::CheckpointWriter& w) const override;
  void load(const solver::CheckpointReader& r) override;

  std::size_t size() const { return rows_.size(); }
  bool has(const std::string& name) const;
  // The series of one column ("time", "dt", "newton_iterations" or a problem column); throws
  // std::logic_error for an unknown name.
  std::vector<double> column(const std::string& name) const;

 private:
  std::vector<std::string> names_;
  std::vector<Eigen::VectorXd> rows_;
};

}  // namespace valvefsi::app
