#pragma once
// The whole-curve differences of a time-step study (`curve` in [study]): the largest difference
// of two levels' time series over a window, sampled at the times all three compared levels
// share. A level with events (located impacts) or graded steps after them has times of its
// own; comparing there needs the other level interpolated, and linear interpolation over a
// step of h leaves an error of h²/8 times the curve's second derivative, of the size of the
// differences themselves (the TU/e graded family's finest pair: 9.8e-5° against 9.1e-5°).

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace valvefsi::app {

struct Curve {
  std::vector<double> t, v;  // times [s], increasing, and the column's values
};

// The column of OUT/history.csv; throws naming the file when it has no such column.
Curve read_curve(const std::filesystem::path& dir, const std::string& column);
// The value at t: c's own where t is one of its times (to 1e-12 s), else linear interpolation.
double value_at(const Curve& c, double t);
// Whether t is one of c's times (to 1e-10 s: far below any step, above the 12 digits written).
bool has_time(const Curve& c, double t);
// max |a(t) − b(t)| over the times of `grid` in the window [w0, w1] that a and b have too (each
// curve may be `grid` itself); 0 when there is none.
double curve_difference(const Curve& grid, const Curve& a, const Curve& b, const std::array<double, 2>& w);
// max |a(t) − b(t)| over all the times of `grid` in the window, a and b interpolated where they
// lack them: for levels that share no times (adaptive steps).
double interpolated_difference(const Curve& grid, const Curve& a, const Curve& b, const std::array<double, 2>& w);

}  // namespace valvefsi::app
