#include "apps/output/csv_observers.hpp"

#include <algorithm>
#include <cmath>

namespace valvefsi::app {

std::unique_ptr<io::CsvHistory> CsvObservers::open(const std::string& file, std::vector<std::string> columns,
                                                   const solver::RunStart& s) const {
  if (s.restart) io::truncate_history(out_ / file, s.step);
  return std::make_unique<io::CsvHistory>(out_, std::move(columns),
                                          s.restart ? io::CsvHistory::Mode::append : io::CsvHistory::Mode::truncate,
                                          file);
}

void CsvObservers::started(const solver::RunStart& s) {
  std::filesystem::create_directories(out_);
  for (const auto& c : s.columns) written_.push_back(c.written);
  error_column_ = s.error_column;
  history_ = open("history.csv", s.history_columns, s);
  newton_ = open("newton.csv", {"step", "iteration", "residual_norm", "relative_residual"}, s);
  if (s.remeshes) {
    std::vector<std::string> cols = {"step", "time [s]"};
    cols.insert(cols.end(), s.remesh_columns.begin(), s.remesh_columns.end());
    cols.insert(cols.end(), {"quality_before", "quality_after", "nodes_before", "nodes_after"});
    remeshes_ = open("remeshes.csv", cols, s);
  }
  for (const auto& t : s.tables) tables_.push_back(open(t.file, t.columns, s));
}

void CsvObservers::observed(const solver::StepRecord& r) {
  if (r.step == 0) return;  // the initial state has no step
  const auto& norms = r.newton.residual_norms;
  std::vector<double> row = {double(r.step), r.time, r.dt, double(r.newton.iterations), norms.back()};
  for (std::size_t k = 0; k < r.values.size(); ++k)
    if (written_[k]) row.push_back(r.values[k]);
  if (error_column_) row.push_back(r.error >= 0 ? r.error : NAN);  // no estimate: empty
  history_->row(row);
  for (std::size_t k = 0; k < norms.size(); ++k)
    newton_->row({double(r.step), double(k), norms[k], norms[k] / std::max(norms[0], 1e-300)});
}

void CsvObservers::remeshed(int step, double time, const solver::RemeshReport& report) {
  std::vector<double> row = {double(step), time};
  row.insert(row.end(), report.coordinates.begin(), report.coordinates.end());
  row.insert(row.end(), {report.quality_before, report.quality_after, double(report.nodes_before),
                         double(report.nodes_after)});
  remeshes_->row(row);
}

void CsvObservers::table_rows(const std::vector<solver::TableRow>& rows) {
  for (const auto& r : rows) tables_.at(r.table)->row(r.values);
}

}  // namespace valvefsi::app
