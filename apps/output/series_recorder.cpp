#include "apps/output/series_recorder.hpp"

#include <algorithm>
#include <stdexcept>

namespace valvefsi::app {

void SeriesRecorder::started(const solver::RunStart& s) {
  names_ = {"time", "dt", "newton_iterations"};
  for (const auto& c : s.columns) names_.push_back(c.name);
}

void SeriesRecorder::observed(const solver::StepRecord& r) {
  if (r.step == 0) return;
  Eigen::VectorXd row(3 + r.values.size());
  row[0] = r.time, row[1] = r.dt, row[2] = r.newton.iterations;
  for (std::size_t k = 0; k < r.values.size(); ++k) row[3 + Eigen::Index(k)] = r.values[k];
  rows_.push_back(std::move(row));
}

void SeriesRecorder::save(solver::CheckpointWriter& w) const { w.section("series", 1).put(rows_); }

void SeriesRecorder::load(const solver::CheckpointReader& r) {
  auto s = r.section("series", 1);
  rows_ = s.rows();
  s.finish();
  for (const auto& row : rows_)
    if (row.size() != Eigen::Index(names_.size())) s.corrupt("a row of another case's columns");
}

bool SeriesRecorder::has(const std::string& name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

std::vector<double> SeriesRecorder::column(const std::string& name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) throw std::logic_error("SeriesRecorder: no column '" + name + "'");
  const auto k = Eigen::Index(it - names_.begin());
  std::vector<double> v;
  v.reserve(rows_.size());
  for (const auto& row : rows_) v.push_back(row[k]);
  return v;
}

}  // namespace valvefsi::app
