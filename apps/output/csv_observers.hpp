#pragma once
// The CSV files of a run, as observers of the time stepper (solver/observer.hpp):
// history.csv (one row per accepted step: the stepper's columns, then the problem's),
// newton.csv (every Newton iteration's residual of every accepted step), remeshes.csv (one
// row per remesh) and the problem's own tables (shape.csv, wss_profiles.csv, coupling.csv).
// Rows are flushed as they are written. On a restart every file is cut back to the
// checkpoint's step and appended to, so no row is lost or written twice.

#include "apps/io/csv_history.hpp"
#include "solver/observer.hpp"

#include <filesystem>
#include <memory>
#include <vector>

namespace valvefsi::app {

class CsvObservers final : public solver::StepObserver {
 public:
  explicit CsvObservers(std::filesystem::path out) : out_(std::move(out)) {}
  void started(const solver::RunStart& s) override;
  void observed(const solver::StepRecord& r) override;
  void remeshed(int step, double time, const solver::RemeshReport& report) override;
  void table_rows(const std::vector<solver::TableRow>& rows) override;

 private:
  std::unique_ptr<io::CsvHistory> open(const std::string& file, std::vector<std::string> columns,
                                       const solver::RunStart& s) const;
  std::filesystem::path out_;
  std::vector<char> written_;  // which of the problem's columns go to history.csv
  bool error_column_ = false;  // the step's error estimate ends each row
  std::unique_ptr<io::CsvHistory> history_, newton_, remeshes_;
  std::vector<std::unique_ptr<io::CsvHistory>> tables_;
};

}  // namespace valvefsi::app
