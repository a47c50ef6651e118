#include "apps/study/curve_difference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace valvefsi::app {

Curve read_curve(const std::filesystem::path& dir, const std::string& column) {
  std::ifstream in(dir / "history.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) names.push_back(c);
  }
  const auto it = std::find(names.begin(), names.end(), column);
  if (it == names.end()) throw std::runtime_error((dir / "history.csv").string() + ": no column '" + column + "'");
  const std::size_t col = it - names.begin();
  Curve c;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> row;
    while (std::getline(ss, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
    if (row.size() <= col) continue;
    c.t.push_back(row[1]), c.v.push_back(row[col]);
  }
  return c;
}

double value_at(const Curve& c, double t) {
  auto it = std::lower_bound(c.t.begin(), c.t.end(), t - 1e-12);
  if (it == c.t.end()) return c.v.back();
  const std::size_t k = it - c.t.begin();
  if (k == 0 || std::abs(c.t[k] - t) < 1e-12) return c.v[k];
  const double s = (t - c.t[k - 1]) / (c.t[k] - c.t[k - 1]);
  return (1 - s) * c.v[k - 1] + s * c.v[k];
}

bool has_time(const Curve& c, double t) {
  constexpr double kTol = 1e-10;
  const auto it = std::lower_bound(c.t.begin(), c.t.end(), t - kTol);
  return it != c.t.end() && std::abs(*it - t) <= kTol;
}

double curve_difference(const Curve& grid, const Curve& a, const Curve& b, const std::array<double, 2>& w) {
  double e = 0;
  for (double t : grid.t)
    if (t >= w[0] && t <= w[1] && has_time(a, t) && has_time(b, t)) e = std::max(e, std::abs(value_at(a, t) - value_at(b, t)));
  return e;
}

double interpolated_difference(const Curve& grid, const Curve& a, const Curve& b, const std::array<double, 2>& w) {
  double e = 0;
  for (double t : grid.t)
    if (t >= w[0] && t <= w[1]) e = std::max(e, std::abs(value_at(a, t) - value_at(b, t)));
  return e;
}

}  // namespace valvefsi::app
